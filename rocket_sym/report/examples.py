"""``rocket-sym examples``: the report's worked numerical examples, computed.

Each example is evaluated through the generated formulas of :mod:`rocket_sym.numeric.dispersion`, with
y/x from the integrator at the example's exact K, J, τ₁ (J = 0: the examples use figures 7, 9 and 11,
the J = 0 plots).  The report's printed value, where this copy gives one, is a quotation (data), never an
input.  JSON: ``{"<id>": {"value": float, "unit": "mil", "report": str|null, "formula": str,
"inputs": {...}, "note": str}}``.

Ids:

* ``weathercocking_delta_alpha_A``, ``weathercocking_delta_alpha_A_speed``: Δα_A by (34) for α_A = .04 rad
  and a 10 % change in W′, or a 5 % change in speed (report: 4 mils);
* ``weathercocking``: (31) with y/x from the coarse formula (30) at τ₁ = 1 (the report's 2.5 mils comes
  from (30): e^(−1) = .368); ``weathercocking_computed``: the same with the computed y/x (K = .05);
* ``cross_flow_deviation`` (41), ``cross_flow_dispersion`` (42), ``cross_flow_dispersion_slope`` (with the
  computed slope of figure 13): C = 12 ft, λ = 1200 ft, θ_F = .1, τ₁ = 2, K = .05, ΔV₁/V₁ = .10;
* ``cross_flow_deviation_window``, ``cross_flow_dispersion_window``: the same example with the cross flow as it
  acts (:mod:`rocket_sym.symbolic.forcing`), e_V from the same model, beside (41)-(42) with the difference;
* ``off_axis_thrust`` (x − x₁ = 36, 5.73 yaw cycles) and ``off_axis_thrust_one_cycle`` (x − x₁ = 2π):
  B = 1, τ₁ = 1, K = .05 (report: .30 of the range, 300 mils);
* ``launch_speed_sweep_tau1_0_5`` ... ``_3_0``: the weathercocking example (α_A = .04 at τ₁ = 1, 10 % in W′,
  K = .05) at τ₁ = .5, 1, 2, 3 with α_A ∝ 1/V_A² by (32): the report's conclusion "accuracy is enhanced by
  firing at the highest practicable flying speed", with the dispersion at α_A held in ``inputs``;
* ``roll_reduction_8_rev_s``, ``roll_reduction_16_rev_s`` (unit "1": the report's heuristic factor
  R_Ω = Ω t_r with its implied t_r = 1 s) and ``off_axis_thrust_rolled_8_rev_s``,
  ``off_axis_thrust_rolled_16_rev_s`` (mils): computed by the two-plane model (:func:`rocket_sym.rolling_drift`)
  at ω̂ = Ω k^(−1/4), with the time unit k^(−1/4) of the generic rocket (``examples/generic.toml``) since the
  example names none; the note gives the computed reduction beside R_Ω.
"""

from __future__ import annotations

import math

from rocket_sym.numeric.dispersion import ONE_YAW_CYCLE, REFERENCE_LENGTH, REPORT_ROLL_TIME_S, formulas
from rocket_sym.numeric.roll_error import MILS as MILS_PER_RADIAN
from rocket_sym.numeric.rocket import unit_registry

__all__ = ["compute_examples", "render_markdown"]


def _m(text: str) -> float:
    """A quantity the report states (``"12 ft"``) in SI, through pint."""
    q = unit_registry().Quantity(text)
    return float(q.to_base_units().magnitude)


def _entry(f, name, inputs, unit="mil", report=None, note="", value=None):
    value = float(getattr(f, name)(**inputs)) if value is None else value
    return {"value": value, "unit": unit, "report": report, "formula": f.FORMULA_TEXT[name],
            "inputs": inputs, "note": note}


def compute_examples() -> dict:
    """All worked examples.

    Returns
    -------
    dict
        ``{id: {"value", "unit", "report", "formula", "inputs", "note"}}``.
    """
    from importlib.resources import files

    from rocket_sym.numeric.api import drift_ratio, sensitivities
    from rocket_sym.numeric.parameters import rocket_parameters
    from rocket_sym.numeric.rocket import load_rocket
    from rocket_sym.numeric.rolling import rolling_drift
    from rocket_sym.report.empirical import PRINTED

    time_unit = rocket_parameters(load_rocket(files("rocket_sym.data") / "generic.toml")).thetadot_factor_s

    f = formulas()
    out = {}

    # Weathercocking: alpha_A = .04 rad; 10 % in W' or 5 % in speed; tau1 = 1.
    alpha_A, tau1_w = 0.04, 1.0
    for key, change, what in (("weathercocking_delta_alpha_A", {"dW_over_W": 0.10}, "a 10 % change in W′"),
                              ("weathercocking_delta_alpha_A_speed", {"dV_A_over_V_A": -0.05},
                               "a 5 % change (decrease) in the airplane's speed")):
        variations = {"dW_over_W": 0.0, "drho_over_rho": 0.0, "dV_A_over_V_A": 0.0, **change}
        delta = float(f.eq34(alpha_A=alpha_A, **variations))
        out[key] = {"value": 1000 * delta, "unit": "mil", "report": "Δα_A = 4 mils",
                    "formula": f.FORMULA_TEXT["eq34"], "inputs": {"alpha_A": alpha_A, **variations},
                    "note": f"Δα_A from (34) for {what}, in mils (1000 × rad)"}
    delta_alpha = out["weathercocking_delta_alpha_A"]["value"] / 1000
    coarse = float(PRINTED["30"](0.0, tau1_w))
    out["weathercocking"] = _entry(
        f, "eq31", {"y_over_x": coarse, "Delta_alpha_A": delta_alpha}, report="m = 2.5 mils",
        note="(31) with y/x from the coarse formula (30), exp(−τ₁) at τ₁ = 1: the report's 2.5 mils "
             "comes from (30)")
    K_w = 0.05
    computed = float(drift_ratio(K_w, 0.0, 0.0, tau1_w, theta1=1.0))
    out["weathercocking_computed"] = _entry(
        f, "eq31", {"y_over_x": computed, "Delta_alpha_A": delta_alpha}, report=None,
        note=f"(31) with the computed y/x (θ₁ = 1, K = {K_w}, J = 0, τ₁ = 1, x − x₁ = 36); the report "
             "names no K for this example")

    # Cross flow: C = 12 ft, lambda = 1200 ft, theta_F = .1, tau1 = 2, K = .05, dV1/V1 = .10.
    C, lam = _m("12 ft"), _m("1200 ft")
    K_c, tau1_c = 0.05, 2.0
    s = sensitivities(K_c, 0.0, 0.0, tau1_c, thetadot1=1.0, length=REFERENCE_LENGTH)
    base = {"C": C, "lambda_": lam, "theta_F": 0.1, "tau1": tau1_c, "y_over_x": float(s.y_over_x)}
    out["cross_flow_deviation"] = _entry(
        f, "eq41", base, report=None,
        note="(41) with y/x computed for θ̇₁ = 1, K = .05, J = 0, τ₁ = 2 (figure 9); the report expects it "
             "to be 'perhaps ten times' the dispersion (its value is not in this copy); C and λ converted "
             "from feet by pint (the formula is dimensionless)")
    out["cross_flow_dispersion"] = _entry(
        f, "eq42", {**base, "dV1_over_V1": 0.10}, report=None,
        note="(42): the dispersion is the fraction ΔV₁/V₁ of the deviation (the report's value is left out "
             "of this copy)")
    e_V = float(f.e_V(tau1=tau1_c, y_over_x=float(s.y_over_x), dy_over_x_dtau1=float(s.d_tau1)))
    out["cross_flow_dispersion_slope"] = _entry(
        f, "cross_flow_dispersion_general", {**base, "dV1_over_V1": 0.10, "e_V": e_V}, report=None,
        note=f"the same with the slope of figure 13 from the integrator's sensitivities: "
             f"d(y/x)/dτ₁ = {float(s.d_tau1):.4g}, e_V = d ln(τ₁² y/x)/d ln τ₁ = {e_V:.4g} (the report "
             "assumes 1)")
    out["cross_flow_dispersion_slope"]["value"] = abs(out["cross_flow_dispersion_slope"]["value"])
    out.update(_cross_flow_window(C, lam, K_c, tau1_c, out))

    # Off-axis thrust: B = 1, tau1 = 1, K = .05.
    K_o, tau1_o = 0.05, 1.0
    for key, length, where, report in (
            ("off_axis_thrust", REFERENCE_LENGTH, "after 5.73 yaw cycles (x − x₁ = 36)",
             ".30 of the range, or 300 mils"),
            ("off_axis_thrust_one_cycle", ONE_YAW_CYCLE, "after one yaw cycle (x − x₁ = 2π)", None)):
        ratio = float(drift_ratio(K_o, 0.0, 1.0, tau1_o, length=length))
        out[key] = _entry(f, "off_axis_thrust_error", {"B": 1.0, "y_over_x": ratio}, report=report,
                          note=f"B = 1, K = .05, J = 0, τ₁ = 1, {where}")
    unrolled_ratio = out["off_axis_thrust"]["inputs"]["y_over_x"]
    for rev in (8, 16):
        omega = _m(f"{rev} rev/s")
        inputs = {"Omega": omega, "t_ref": REPORT_ROLL_TIME_S}
        out[f"roll_reduction_{rev}_rev_s"] = _entry(
            f, "roll_reduction", inputs, unit="ratio",
            report="a reduction of the order of a factor of 50 to 100 (8 to 16 rev/s, 50 to 100 rad/s)",
            note="R_Ω = Ω t_r: the rolled angular impulse is on average 1/Ω (at most 2/Ω) times the "
                 "moment (the report's \"most probable\" is the mean: erratum roll_most_probable), against t_r "
                 "times it unrolled. The report states no t_r; its factor of 50 to 100 "
                 "at 50 to 100 rad/s means t_r = 1 s, which is therefore the report's assumption, not a "
                 "result; the two-plane model computes the reduction instead (off_axis_thrust_rolled_*)")
        reduction = out[f"roll_reduction_{rev}_rev_s"]["value"]
        heuristic = float(f.off_axis_thrust_rolled(B=1.0, y_over_x=unrolled_ratio, roll_reduction=reduction))
        # The two-plane model at ω̂ = Ω k^(-1/4); the example names no rocket, so its time unit is the
        # generic 2.75-inch rocket's (examples/generic.toml), the report's "rocket of the type considered".
        omega_hat = omega * time_unit
        rolled = rolling_drift(K_o, 0.0, 1.0, tau1_o, omega_hat, roll_phase=[0.0, 2.0])
        size = float(abs(rolled[0]))
        out[f"off_axis_thrust_rolled_{rev}_rev_s"] = {
            "value": MILS_PER_RADIAN * size, "unit": "mil", "report": None,
            "formula": "two-plane model rolling_22 (rocket-sym derive), rocket_sym.rolling_drift",
            "inputs": {"K": K_o, "J": 0.0, "B": 1.0, "tau1": tau1_o, "omega_hat": omega_hat,
                       "k_to_the_minus_quarter_s": time_unit, "Omega": omega},
            "note": f"the off-axis-thrust example rolled at {rev} rev/s, computed by the two-plane model at "
                    f"ω̂ = Ω k^(-1/4) = {omega_hat:.4g} (k^(-1/4) = {time_unit:.4g} s of examples/generic.toml): "
                    f"a reduction by {unrolled_ratio / size:.3g} (the report's R_Ω = Ω × 1 s gives "
                    f"{reduction:.3g}, i.e. {heuristic:.3g} mils); the roll phase turns the "
                    f"error, not its size (phases 0 and 2: {MILS_PER_RADIAN * abs(rolled[0]):.6g} and "
                    f"{MILS_PER_RADIAN * abs(rolled[1]):.6g} mils)"}
    out.update(_launch_speed_sweep(f, drift_ratio))
    if not all(math.isfinite(v["value"]) for v in out.values()):
        raise ArithmeticError("an example is not finite")
    return out


def _cross_flow_window(C, lam, K, tau1, report) -> dict:
    """The cross-flow example as the flow acts (rocket_sym.symbolic.forcing), beside (41) and (42)."""
    from rocket_sym.numeric.window import generated, window_response

    g = generated()

    def window(t):
        return float(g.cross_flow_window_length(C=C, lambda_=lam, tau1=t))

    r = window_response(K, 0.0, tau1, window, REFERENCE_LENGTH, slope=True)
    theta_F, dV = 0.1, 0.10
    dev = abs(float(g.cross_flow_deviation_window(theta_F=theta_F, tau1=tau1, y_over_x_w=r.y_over_x)))
    e_V = float(g.e_V_window(tau1=tau1, y_over_x_w=r.y_over_x, dy_over_x_w_dtau1=r.slope))
    m = abs(float(g.cross_flow_dispersion_window(theta_F=theta_F, tau1=tau1, y_over_x_w=r.y_over_x, e_V_w=e_V,
                                                 dV1_over_V1=dV)))
    inputs = {"C": C, "lambda_": lam, "theta_F": theta_F, "tau1": tau1, "K": K, "J": 0.0,
              "window_length": r.window_length, "y_over_x_w": r.y_over_x}
    out = {"cross_flow_deviation_window": {
        "value": dev, "unit": "mil", "report": None, "formula": g.FORMULA_TEXT["cross_flow_deviation_window"],
        "inputs": {**inputs, "report_mils": report["cross_flow_deviation"]["value"],
                   "difference_percent": 100 * (dev / report["cross_flow_deviation"]["value"] - 1)},
        "note": "the cross flow as it acts: w = θ_F V₁ in the angle of attack of lift and moment until the rocket "
                "has gained C on the aircraft (Δτ = (4πC/λ)^(1/2)), integrated by the generated integrator; "
                "(41) treats it as an impulse on θ̇ alone and leaves out the flow's own lift and the time in it"},
        "cross_flow_dispersion_window": {
        "value": m, "unit": "mil", "report": None, "formula": g.FORMULA_TEXT["cross_flow_dispersion_window"],
        "inputs": {**inputs, "dV1_over_V1": dV, "e_V_w": e_V, "report_mils": report["cross_flow_dispersion"]["value"],
                   "difference_percent": 100 * (m / report["cross_flow_dispersion"]["value"] - 1)},
        "note": f"the dispersion with e_V from the same windowed model ({e_V:.3g}; (42) assumes 1)"}}
    return out


SWEEP_TAU1 = (0.5, 1.0, 2.0, 3.0)
"""τ₁ of the launch-speed sweep (figure 7's range; V₁ = V_A ∝ τ₁ by (24))."""


def _launch_speed_sweep(f, drift_ratio) -> dict:
    """The report's weathercocking conclusion, with numbers: (31) at τ₁ = .5 ... 3 for the example's
    α_A = .04 at τ₁ = 1 and a 10 % change in W′, α_A following (32) (∝ 1/V_A², so ∝ τ₁⁻²) beside α_A held."""
    plane = {"W": 1.0, "S": 1.0, "C_N_alpha_A": 1.0, "delta": 0.0, "a": 0.0, "g": 9.80665, "rho_a": 1.0}
    reference = float(f.aircraft_angle_of_attack(V_A=1.0, **plane))
    K = 0.05
    ratios = drift_ratio(K, 0.0, 0.0, list(SWEEP_TAU1), theta1=1.0)
    out = {}
    for tau1, y_over_x in zip(SWEEP_TAU1, ratios):
        alpha_A = 0.04 * float(f.aircraft_angle_of_attack(V_A=tau1, **plane)) / reference
        held = float(f.eq34(alpha_A=0.04, dW_over_W=0.10, drho_over_rho=0.0, dV_A_over_V_A=0.0))
        entry = _entry(f, "eq31", {"y_over_x": float(y_over_x),
                                   "Delta_alpha_A": float(f.eq34(alpha_A=alpha_A, dW_over_W=0.10, drho_over_rho=0.0,
                                                                 dV_A_over_V_A=0.0))},
                       report="accuracy is enhanced by firing at the highest practicable flying speed",
                       note=f"weathercocking dispersion at τ₁ = {tau1} (V₁ = V_A = {tau1} × the speed of "
                            f"τ₁ = 1), K = .05, J = 0, 10 % in W′: α_A = {alpha_A:.4g} rad by (32) "
                            f"(.04 at τ₁ = 1, ∝ 1/V_A²); with α_A held at .04: "
                            f"{float(f.eq31(y_over_x=float(y_over_x), Delta_alpha_A=held)):.3g} mils; "
                            f"τ₁⁻²(1 − y/x) = {(1 - float(y_over_x)) / tau1**2:.4g}")
        entry["inputs"] = {**entry["inputs"], "tau1": tau1, "alpha_A": alpha_A,
                           "held_alpha_mils": float(f.eq31(y_over_x=float(y_over_x), Delta_alpha_A=held))}
        out[f"launch_speed_sweep_tau1_{str(tau1).replace('.', '_')}"] = entry
    return out


def render_markdown(examples: dict) -> str:
    """A person's view of :func:`compute_examples`.

    Parameters
    ----------
    examples : dict
        From :func:`compute_examples`.
    """
    lines = ["# The report's worked examples", "", "| id | computed | unit | report | note |",
             "|---|---|---|---|---|"]
    for key, e in examples.items():
        lines.append(f"| `{key}` | {e['value']:.4g} | {e['unit']} | {e['report'] or '—'} | {e['note']} |")
    lines += ["", "Formulas:", ""]
    for key, e in examples.items():
        lines.append(f"- `{key}`: ${e['formula']}$")
    return "\n".join(lines) + "\n"
