"""``validate``: every error source of ``assess`` with the linear theory, the fuller model, and each assumption.

For each error source of :func:`rocket_sym.numeric.assessment.assess` the same disturbance is flown in the
fuller model (:mod:`rocket_sym.numeric.full`) and measured the same way: the change of the lateral
position it causes at the source's range, X = 36 λ/2π (one yaw wavelength λ for the one-cycle source),
against the undisturbed flight of the same rocket (so the gravity drop, which the sight corrects, cancels),
1000 Δy/X mils; the weathercocking deviation is measured from the pointing direction, 1000 (θ₁ − Δy/X).
The disturbances are those ``assess`` uses: the thrust offset ε; θ₁ = α_A and its variations; the initial
yaw rates of the cross flow (40), the gust and the yaw rate at firing, as physical rates; the cross-flow
dispersion from the derivative with respect to V₁ (the slope row).

Then each of the report's assumptions (:data:`rocket_sym.numeric.full_rocket.ASSUMPTIONS`) is restored
alone; its effect on a source is the fuller value minus the value with it restored.  With all of them
restored the fuller model must give the linear value (to the nonlinearity of the disturbance's size);
the difference is reported as ``restored_minus_linear``.

Examples
--------
>>> from importlib.resources import files
>>> from rocket_sym.numeric.rocket import load_rocket
>>> v = validate(load_rocket(files("rocket_sym.data") / "hvar.toml"))
>>> sorted(v.sources)[:2]
['off_axis_thrust', 'off_axis_thrust_one_cycle']
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from rocket_sym.numeric.dispersion import metres
from rocket_sym.numeric.full import PARAMETER_NAMES, integrate
from rocket_sym.numeric.full_rocket import ASSUMPTIONS, full_model_of, mach_coverage, restore

__all__ = ["Validation", "SourceValidation", "validate", "SLOPE_STEP", "NO_DATA", "ANGLE_OF_ATTACK_BASIS",
           "fly_to_range"]

SLOPE_STEP = 1e-3
"""Relative change of V₁ for the derivative of the cross-flow deviation (the slope row)."""

_NOT_PLANAR = {"off_axis_thrust_rolled": "roll is outside the planar model (assumption 1)",
               "cross_flow_dispersion": "(42) takes the report's e_V = 1, a formula's assumption, not the model's: "
                                        "see cross_flow_dispersion_slope"}


# --- assumptions the rocket file gives no data to question -------------------------------------------
NO_DATA = {
    "2_drag": "give drag_coefficient",
    "2_damping": "give pitch_damping",
    "3_coefficients": "give Mach tables of C_Nα, C_Mα, C_D",
    "4_constant_thrust": "give thrust_curve (a .eng or .rse file)",
    "5_constant_mass": "give burn_time or propellant_mass",
    "7_thrust_throughout": "give burn_time or thrust_curve",
    "gravity": "the file sets gravity = 0, the report's",
}
"""Per assumption: what ``[full_model]`` must give for the fuller model to question it.  When restoring an
assumption leaves the rocket's fuller model unchanged, its effect is not modelled (``mils`` None, never 0)."""


def not_modelled(key: str) -> dict:
    """The effect entry of an assumption the rocket file gives no data to question.

    Parameters
    ----------
    key : str
        A key of :data:`~rocket_sym.numeric.full_rocket.ASSUMPTIONS`.

    Returns
    -------
    dict
        ``{"mils": None, "percent": None, "modelled": False, "reason": "no data: give ... in [full_model]"}``.

    Examples
    --------
    >>> not_modelled("4_constant_thrust")["reason"]
    'no data: give thrust_curve (a .eng or .rse file) in [full_model]'
    """
    what = NO_DATA.get(key, "give the data it needs")
    reason = what if what.startswith("the file") else f"no data: {what} in [full_model]"
    return {"mils": None, "percent": None, "modelled": False, "reason": reason}


ANGLE_OF_ATTACK_BASIS = (
    "the largest |θ − atan(ẏ/ẋ)| of the fuller flight, the angle between the body and the rocket's own path "
    "(the air at rest); the cross flow and the gust are flown as their equivalent initial yaw rates (40) and "
    "(43), the impulse limit of the flow, so their angle is that of the yaw the impulse starts, not the angle "
    "to the moving air while the rocket is in the flow (the fuller model has no wind; the windowed linear model "
    "of assess has the flow as it acts)")
"""What ``largest_angle_of_attack_rad`` measures."""


@dataclass(frozen=True)
class SourceValidation:
    """One error source: linear, fuller, restored, and each assumption's effect (mils)."""

    id: str
    title: str
    linear: float
    fuller: float | None
    restored: float | None
    effects: dict = field(default_factory=dict)
    alpha_max: float | None = None
    note: str = ""

    def to_dict(self) -> dict:
        """JSON: ``linear``, ``fuller``, ``effects`` ({assumption: {"mils", "percent"}}), ..."""
        out = {"title": self.title, "linear_mils": self.linear, "fuller_mils": self.fuller,
               "restored_mils": self.restored,
               "restored_minus_linear": None if self.restored is None else self.restored - self.linear,
               "fuller_minus_linear_percent": None if self.fuller is None or not self.linear
               else 100 * (self.fuller - self.linear) / self.linear,
               "effects": self.effects, "largest_angle_of_attack_rad": self.alpha_max,
               "modelled_assumptions": [k for k, e in self.effects.items() if e.get("modelled", True)]}
        if self.note:
            out["note"] = self.note
        return out


@dataclass(frozen=True)
class Validation:
    """Everything ``rocket-sym validate`` reports."""

    rocket: str
    sources: dict
    notes: list
    verdict: str
    largest_angle_of_attack: float

    def to_dict(self) -> dict:
        return {"rocket": self.rocket, "assumptions": dict(ASSUMPTIONS),
                "sources": {k: s.to_dict() for k, s in self.sources.items()}, "verdict": self.verdict,
                "largest_angle_of_attack_rad": self.largest_angle_of_attack,
                "angle_of_attack_basis": ANGLE_OF_ATTACK_BASIS,
                "not_modelled": {k: e["reason"] for s in self.sources.values() for k, e in s.effects.items()
                                 if not e.get("modelled", True)},
                "notes": self.notes}


def _cases(rocket, assessment):
    """The disturbed flights of each source: {source: [(label, range, speed, theta1, rate, epsilon)]}."""
    p = assessment.parameters
    V1 = rocket.launch.speed
    X36, Xl = metres(p.lambda_m), p.lambda_m
    by_id = {e.id: e for e in assessment.errors}
    cases = {}
    eps = rocket.thrust_offset
    if "off_axis_thrust" in by_id:
        cases["off_axis_thrust"] = [("d", X36, V1, 0.0, 0.0, eps)]
        cases["off_axis_thrust_one_cycle"] = [("d", Xl, V1, 0.0, 0.0, eps)]
    if "weathercocking_deviation" in by_id:
        cases["weathercocking_deviation"] = [("d", X36, V1, by_id["weathercocking_deviation"].inputs["Delta_alpha_A"],
                                              0.0, 0.0)]
    if "weathercocking_dispersion" in by_id:
        inputs = by_id["weathercocking_dispersion"].inputs
        alpha = inputs["alpha_A"]
        flights = [("base", X36, V1, alpha, 0.0, 0.0)]
        for name, factor in (("dW_over_W", 1.0), ("drho_over_rho", 1.0), ("dV_A_over_V_A", 2.0)):
            if name in inputs:
                flights.append((name, X36, V1, alpha * (1 + factor * inputs[name]), 0.0, 0.0))
        cases["weathercocking_dispersion"] = flights
    rate = {}
    if "cross_flow_deviation" in by_id:
        from rocket_sym.numeric.dispersion import formulas

        i = by_id["cross_flow_deviation"].inputs
        rate["cross_flow_deviation"] = float(formulas().eq40(C=i["C"], lambda_=i["lambda_"], tau1=i["tau1"],
                                                              theta_F=i["theta_F"])) / p.thetadot_factor_s
    if "gust_dispersion" in by_id:
        from rocket_sym.numeric.dispersion import formulas

        i = {k: v for k, v in by_id["gust_dispersion"].inputs.items() if k != "y_over_x"}
        rate["gust_dispersion"] = float(formulas().gust_yaw_rate(**i)) / p.thetadot_factor_s
    if "yaw_rate_deviation" in by_id:
        rate["yaw_rate_deviation"] = rocket.disturbances.initial_yaw_rate
    for key, value in rate.items():
        cases[key] = [("d", X36, V1, 0.0, value, 0.0)]
    if "cross_flow_dispersion_slope" in by_id:
        # θ̇₁ of (40) grows as τ₁², τ₁ as V₁: the physical rate as (1 + step)²; λ and the θ̇₁ factor stay.
        faster = V1 * (1 + SLOPE_STEP)
        cases["cross_flow_dispersion_slope"] = [
            ("d", X36, V1, 0.0, rate["cross_flow_deviation"], 0.0),
            ("fast_nominal", X36, faster, 0.0, 0.0, 0.0),
            ("fast", X36, faster, 0.0, rate["cross_flow_deviation"] * (1 + SLOPE_STEP) ** 2, 0.0)]
    return cases


def fly_to_range(model, speed, theta1, thetadot1, X, parameters=None, record=False):
    """:func:`~rocket_sym.numeric.full.integrate` to the range X, with a thrust throughout cut after X.

    A thrust that never stops (or burns long after the rocket has passed X) makes the integrator's last
    piece open-ended (or long), and its bound of the yaw frequency (for the step rule) then takes the speed
    reached after a minute of thrust (or the whole burn): far more steps than a flight to X needs.  The
    same flight with the thrust stopping at a time t_c after every case has passed X is the same flight up
    to X.  t_c is 1.5 times the time to X of the slowest
    case without drag or gravity, (√(V₁² + 2aX) − V₁)/a with a = T/M (a bound for the step rule only, not
    a model equation), doubled until every case ends before it (checked, so the cut never shows); after six
    doublings the flight is flown uncut (its own time limit then refuses it if it never reaches X).

    Parameters
    ----------
    model : FullModel
    speed, theta1, thetadot1 : array_like
        As for :func:`~rocket_sym.numeric.full.integrate`.
    X : float
        The range, m.
    parameters : numpy.ndarray, optional
    record : bool

    Returns
    -------
    FullFlight
    """
    curve = model.thrust_curve
    i_tb = PARAMETER_NAMES.index("t_b")
    p = np.tile(model.vector(), (np.size(speed), 1)) if parameters is None else np.array(parameters, float)
    v = float(np.min(speed))
    a = float(np.min(p[:, PARAMETER_NAMES.index("T")] / p[:, PARAMETER_NAMES.index("M")]))
    cut = 1.5 * ((math.sqrt(v * v + 2 * a * X) - v) / a if a > 0 else X / v)
    t_b = p[:, i_tb].copy()
    for _ in range(6):
        if curve is not None:
            # A curve that runs on past X (the thrust throughout of assumption 7 continues it for ever) is cut
            # at t_c the same way: the flight up to X does not change.
            times, thrusts = (tuple(float(c) for c in column) for column in curve)
            if cut >= times[-1]:
                break
            keep = [k for k, t in enumerate(times) if t < cut]
            cut_curve = (times[:len(keep)] + (cut,), thrusts[:len(keep)] + (float(np.interp(cut, times, thrusts)),))
            flight = integrate(model.with_changes(thrust_curve=cut_curve), speed, theta1, thetadot1,
                               end=("range", X), parameters=parameters, record=record)
        else:
            # A constant thrust burning past t_c (or throughout) is cut there.
            if np.all(t_b <= cut):
                break
            p[:, i_tb] = np.minimum(t_b, cut)
            flight = integrate(model.with_changes(t_b=min(model.t_b, cut)), speed, theta1, thetadot1,
                               end=("range", X), parameters=p, record=record)
        if np.all(flight.t < cut):
            return flight
        cut *= 2
    # Uncut: the same flight; integrate's own time limit refuses one that does not reach X, saying why.
    p[:, i_tb] = t_b
    return integrate(model, speed, theta1, thetadot1, end=("range", X), parameters=None if parameters is None else p,
                     record=record)


def _fly(model, cases, angles=False):
    """Fly every case and the nominal flights: {(source, label): (y, alpha_max or None, X)} and nominal y."""
    flights = [(src, *c) for src, group in cases.items() for c in group]
    base = model.vector()
    results, nominal = {}, {}
    i_eps = PARAMETER_NAMES.index("epsilon")
    for X in sorted({c[2] for c in flights}):
        here = [f for f in flights if f[2] == X]
        speeds = np.array([f[3] for f in here] + [flights[0][3]])
        theta = np.array([f[4] for f in here] + [0.0])
        rate = np.array([f[5] for f in here] + [0.0])
        params = np.tile(base, (len(here) + 1, 1))
        params[:, i_eps] = [f[6] for f in here] + [0.0]
        out = fly_to_range(model, speeds, theta, rate, X, parameters=params)
        nominal[X] = float(out.y[-1])
        for j, f in enumerate(here):
            alpha = None
            if angles:  # the flight sampled along, for its largest angle of attack
                alpha = float(fly_to_range(model, speeds[j:j + 1], theta[j], rate[j], X, parameters=params[j:j + 1],
                                           record=True).alpha_max[0])
            results[(f[0], f[1])] = (float(out.y[j]), alpha, X)
    return results, nominal


def _mils(source, cases, results, nominal, launch_speed_variation):
    group = cases[source]
    if source == "weathercocking_deviation":
        _, X, _, theta1, _, _ = group[0]
        y, a, _ = results[(source, "d")]
        return 1000 * (theta1 - (y - nominal[X]) / X), a
    if source == "weathercocking_dispersion":
        y0, a, X = results[(source, "base")]
        squares = 0.0
        alpha = group[0][3]
        for label, _, _, theta1, _, _ in group[1:]:
            y, a_i, _ = results[(source, label)]
            squares += (1000 * ((theta1 - alpha) - (y - y0) / X)) ** 2
            a = None if a is None else max(a, a_i)
        return math.sqrt(squares), a
    if source == "cross_flow_dispersion_slope":
        y, a, X = results[(source, "d")]
        deviation = (y - nominal[X]) / X
        fast_y, a_f, _ = results[(source, "fast")]
        fast_nom, _, _ = results[(source, "fast_nominal")]
        slope = ((fast_y - fast_nom) / X - deviation) / SLOPE_STEP
        return abs(1000 * slope * launch_speed_variation), None if a is None else max(a, a_f)
    y, a, X = results[(source, "d")]
    return abs(1000 * (y - nominal[X]) / X), a


def validate(rocket) -> Validation:
    """Linear, fuller and one-assumption-restored values of every error source of ``assess``.

    Parameters
    ----------
    rocket : Rocket
        From :func:`~rocket_sym.numeric.rocket.load_rocket`; its fuller model is :func:`full_model_of`'s.

    Returns
    -------
    Validation
        For each error source of ``assess``: its linear value, the fuller model's, the value with all
        the assumptions restored and the effect of each assumption alone (mils).
    """
    from rocket_sym.numeric.assessment import assess

    assessment = assess(rocket)
    dv = rocket.disturbances.launch_speed_variation or 0.0
    model, notes = full_model_of(rocket)
    cases = _cases(rocket, assessment)
    coverage = []
    configs = {"fuller": model, "restored": restore(model, "all")}
    # Assumption 3 with Mach tables: the coefficients frozen at the launch Mach (full_rocket.freeze_tables).
    configs.update({k: restore(model, k, speed=rocket.launch.speed) for k in ASSUMPTIONS})
    if cases:  # does the flight stay within the tables (or, without them, out of the transonic range)?
        longest = max(c[1] for group in cases.values() for c in group)
        coverage = mach_coverage(model, integrate(model, rocket.launch.speed, end=("range", longest)))
        notes = notes + coverage
    values = {}
    for name, m in configs.items():
        if name in ASSUMPTIONS and m == model:
            continue  # not modelled for this rocket: nothing to fly
        results, nominal = _fly(m, cases, angles=name == "fuller")
        values[name] = {s: _mils(s, cases, results, nominal, dv) for s in cases}
    sources = {}
    for e in assessment.errors:
        if e.id not in cases:
            sources[e.id] = SourceValidation(e.id, e.title, e.mils, None, None, {}, None,
                                             _NOT_PLANAR.get(e.id, "not computed by the fuller model"))
            continue
        fuller, alpha = values["fuller"][e.id]
        effects = {}
        for key in ASSUMPTIONS:
            if configs[key] == model:
                effects[key] = not_modelled(key)
                continue
            effect = fuller - values[key][e.id][0]
            effects[key] = {"mils": effect, "percent": 100 * effect / fuller if fuller else None, "modelled": True}
        sources[e.id] = SourceValidation(e.id, e.title, e.mils, fuller, values["restored"][e.id][0], effects, alpha)
    largest = max((s.alpha_max for s in sources.values() if s.alpha_max is not None), default=0.0)
    unknown = [key for key in ASSUMPTIONS if configs[key] == model]
    return Validation(rocket.name, sources, notes, _verdict(sources, unknown, coverage), largest)


def _verdict(sources, unknown=(), coverage=()) -> str:
    """The verdict in words: how many sources are within 5 %, the largest causes, and what the comparison
    leaves out (the assumptions not modelled for want of data, a flight outside the coefficients' data)."""
    compared = [s for s in sources.values() if s.fuller is not None and s.linear]
    if not compared:
        return "no error source could be flown in the fuller model"
    worst = max(compared, key=lambda s: abs(s.fuller / s.linear - 1))
    off = 100 * (worst.fuller / worst.linear - 1)
    lines = []
    within = [s for s in compared if abs(s.fuller / s.linear - 1) <= 0.05]
    lines.append(f"the linear theory is within 5 % of the fuller model on {len(within)} of {len(compared)} "
                 f"error sources; the largest difference is {off:+.1f} % ({worst.id})")
    for s in compared:
        modelled = {k: e for k, e in s.effects.items() if e["mils"] is not None}
        if abs(s.fuller / s.linear - 1) > 0.05 and modelled:
            key, effect = max(modelled.items(), key=lambda kv: abs(kv[1]["mils"]))
            lines.append(f"{s.id}: linear {s.linear:.3g} mils, fuller {s.fuller:.3g} mils; the largest single "
                         f"cause is {ASSUMPTIONS[key]} ({effect['mils']:+.3g} mils)")
    if unknown:
        lines.append("this leaves out, for want of data, " + ", ".join(ASSUMPTIONS[k] for k in unknown))
    if coverage:
        lines.append("the fuller flight goes where its coefficients have no data (its Mach range: see the notes)")
    return "; ".join(lines)

