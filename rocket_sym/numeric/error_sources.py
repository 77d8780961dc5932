"""The error sources ``assess`` evaluates, one record each: what it needs, its inputs, formula, size, warnings.

:data:`SOURCES` is the table :func:`rocket_sym.numeric.assessment.assess` walks: for each
:class:`ErrorSource` whose :attr:`~ErrorSource.needs` the rocket satisfies, it evaluates the record's
``inputs`` and ``size`` on the :class:`Situation` (the rocket, its parameters, the unit cases'
drift ratios, the roll effect) and adds its ``warnings``.  :data:`DISTURBANCES` is the companion table
of the angle-of-attack check: how large each disturbance is in its unit case.  A new source is one
record in each table that concerns it, no new branch.

==============================  ==============================  ==========================================
source                          formula                         needs
==============================  ==============================  ==========================================
off-axis thrust (36, 2π)        ``off_axis_thrust_error``       ``thrust_offset`` (≠ 0)
off-axis thrust, rolled         two-plane model (``rolling_22``) ``thrust_offset``, ``roll_rate`` (≠ 0)
trim (resonance warning)        two-plane model (``rolling_16``) ``trim_angle`` (≠ 0)
weathercocking deviation        (31)                            α_A
weathercocking dispersion       (35), each variation alone,     α_A and a variation of W', ρ_a or V_A
                                in quadrature
cross flow deviation            (41)                            θ_F, C
cross flow dispersion           (42); general (slope of fig.    θ_F, C, ΔV₁/V₁
                                13)
gust                            (43)                            v, G
yaw rate at firing              ``yaw_rate_deviation``          (dθ/dt)₁
cross flow as it acts           ``cross_flow_deviation_window``  θ_F, C
                                ``cross_flow_dispersion_window`` θ_F, C, ΔV₁/V₁ (e_V from the same model)
gust as it acts                 ``gust_dispersion_window``      v, G
==============================  ==============================  ==========================================

Examples
--------
>>> [s.id for s in SOURCES][:3]
['off_axis_thrust', 'off_axis_thrust_one_cycle', 'off_axis_thrust_rolled']
>>> SOURCES[2].needs
('thrust_offset != 0', 'disturbances.roll_rate != 0')
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from rocket_sym.codegen.formula_modules import burnout_module
from rocket_sym.numeric.dispersion import REFERENCE_LENGTH, elasticity, formulas

__all__ = ["field_value", "satisfied", "Situation", "ErrorSource", "Disturbance", "SOURCES", "DISTURBANCES"]


def field_value(rocket, field: str):
    """The value of a dotted field of the rocket (``"disturbances.gust_speed"``); None when omitted.

    Parameters
    ----------
    rocket : Rocket
        From :func:`~rocket_sym.numeric.rocket.load_rocket`.
    field : str
        Attribute names joined by dots.

    Returns
    -------
    float or None
    """
    value = rocket
    for part in field.split("."):
        value = getattr(value, part)
    return value


def satisfied(needs, rocket) -> bool:
    """Whether ``rocket`` meets every need.

    A need is a dotted field of the rocket, met when the field is given (not None); ``"field != 0"``
    is met when it is given and not zero (a thrust offset or roll rate of 0 means none);
    ``"a | b | c"`` is met when one of the alternatives is.

    Parameters
    ----------
    needs : iterable of str
        The needs of a source.
    rocket : Rocket
        The rocket.

    Returns
    -------
    bool

    Examples
    --------
    >>> from types import SimpleNamespace as NS
    >>> rocket = NS(thrust_offset=0.0, disturbances=NS(gust_speed=3.0, gust_length=None))
    >>> satisfied(["disturbances.gust_speed"], rocket), satisfied(["thrust_offset != 0"], rocket)
    (True, False)
    >>> satisfied(["disturbances.gust_length | disturbances.gust_speed"], rocket)
    True
    """
    def met(need: str) -> bool:
        field, _, zero = need.partition("!=")
        value = field_value(rocket, field.strip())
        return value is not None and not (zero and value == 0)

    return all(any(met(alternative) for alternative in need.split("|")) for need in needs)


@dataclass(frozen=True)
class Situation:
    """What a source's inputs and size are computed from.

    Parameters
    ----------
    rocket : Rocket
        The rocket file, in SI.
    parameters : rocket_sym.numeric.parameters.Parameters
        λ, k, K, J, B, τ₁, ...
    drift : rocket_sym.numeric.assessment.DriftRatios
        y/x of the unit cases at the rocket's K, J, τ₁ (and the slope d(y/x)/dτ₁).
    roll : rocket_sym.numeric.dispersion.RollEffect or None
        The report's roll heuristic (R_Ω = Ω t_r) when a roll rate is given, kept for comparison.
    rolled : rocket_sym.numeric.roll_error.RolledError or None
        The two-plane model at the rocket's ω̂ (0 without a roll rate), when a roll rate or a trim angle
        is given.
    burnout : rocket_sym.numeric.budget.Burnout or None
        Where the motor stops, when a burn time is given.
    at : str or None
        Where the sources are evaluated: None at x − x₁ = 36 (the report's point); ``"y_over_x"`` or
        ``"flight_path_angle"`` at burnout (``drift`` then holds the unit cases' values there).
    """

    rocket: object
    parameters: object
    drift: object
    roll: object
    rolled: object = None
    burnout: object = None
    at: str | None = None

    def formula(self, name: str, inputs: dict) -> float:
        """Evaluate the generated formula ``name`` (:func:`rocket_sym.numeric.dispersion.formulas`).

        Parameters
        ----------
        name : str
            Its function name (``"eq31"``, ``"off_axis_thrust_error"``).
        inputs : dict
            Its arguments by name.

        Returns
        -------
        float
        """
        return float(getattr(formulas(), name)(**inputs))


@dataclass(frozen=True)
class ErrorSource:
    """One error source of ``assess``.

    Parameters
    ----------
    id : str
        Key in ``assess --format json``'s ``errors``.
    title : str or callable
        Its title, or ``title(situation) -> str``.
    kind : str
        ``"deviation"`` (systematic: a sight correction) or ``"dispersion"`` (random from round to round).
    formula : str
        Id of the derived formula evaluated (``"35"``, ``"off_axis_thrust_error"``).
    needs : tuple of str
        What it needs from the rocket file (fields, see :func:`satisfied`).
    inputs : callable
        ``inputs(situation) -> dict``: the values the formula is evaluated with (reported in the JSON).
    size : callable
        ``size(situation, inputs) -> float``: the error in mils.
    warnings : callable or None
        ``warnings(situation, inputs) -> list of str``, added to the assessment's warnings; None for none.
    """

    id: str
    title: str | Callable
    kind: str
    formula: str
    needs: tuple
    inputs: Callable
    size: Callable
    warnings: Callable | None


@dataclass(frozen=True)
class Disturbance:
    """A disturbance's size in its unit case, for the peak angle of attack along the flight.

    Parameters
    ----------
    label : str
        Key in ``peak_angle_of_attack`` (``"cross flow"``).
    needs : tuple of str
        When its size in the unit case is known (see :func:`satisfied`).
    case : str
        The unit case it scales: ``"yaw_angle"``, ``"yaw_rate"`` or ``"off_axis_thrust"``.
    size : callable
        ``size(situation) -> float``: θ₁, θ̇₁ or B of the disturbance (its sign is dropped).
    own_angle_needs : tuple of str
        When the disturbance has an inclination of its own (θ_F of a cross flow, v/V₁ of a gust).
    own_angle : callable or None
        ``own_angle(situation) -> float`` (rad): the peak is at least this.
    """

    label: str
    needs: tuple
    case: str
    size: Callable
    own_angle_needs: tuple
    own_angle: Callable | None


def _formula(name: str, absolute: bool):
    def size(s: Situation, inputs: dict) -> float:
        value = s.formula(name, inputs)
        return abs(value) if absolute else value
    return size


def _off_axis(ratio: str):
    return lambda s: {"B": s.parameters.B, "y_over_x": getattr(s.drift, ratio)}


def _rolled_title(s: Situation) -> str:
    return (f"off-axis thrust with roll, computed by the two-plane model at ω̂ = {s.rolled.omega_hat:.3g} "
            "(the roll phase turns it, not its size)")


def _rolled_inputs(s: Situation) -> dict:
    r, p = s.rolled, s.parameters
    heuristic = s.formula("off_axis_thrust_rolled", {"B": p.B, "y_over_x": s.drift.off_axis_thrust,
                                                     "roll_reduction": s.roll.reduction})
    return {"K": p.K, "J": p.J, "B": p.B, "tau1": p.tau1, "omega_hat": r.omega_hat,
            "inertia_ratio": r.inertia_ratio, "roll_phase_size_spread": r.phase_size_spread,
            "asymptote_mils": r.asymptote_mils, "report_heuristic_roll_reduction": s.roll.reduction,
            "report_heuristic_mils": abs(heuristic)}


def _trim_inputs(s: Situation) -> dict:
    r = s.rolled
    return {"trim_angle": r.trim_angle, "omega_hat": r.omega_hat, "trim_mils_unrolled": r.trim_mils_unrolled,
            "trim_peak_alpha": r.trim_peak_alpha, "trim_peak_alpha_unrolled": r.trim_peak_alpha_unrolled,
            "trim_amplification": r.trim_amplification}


def _resonance_warning(s: Situation, inputs: dict) -> list:
    from rocket_sym.numeric.roll_error import RESONANCE_AMPLIFICATION

    r = s.rolled
    if not r.resonance:
        return []
    return [f"roll-yaw resonance (computed): rolling at ω̂ = {r.omega_hat:.3g} multiplies the trim's peak angle "
            f"of attack by {r.trim_amplification:.3g} (> {RESONANCE_AMPLIFICATION:g}), to "
            f"{r.trim_peak_alpha:.3g} rad against {r.trim_peak_alpha_unrolled:.3g} rad unrolled: the roll meets "
            "the yaw frequency (τ, growing along the flight); the trim's drift is then "
            f"{r.trim_mils:.3g} mils"]


_VARIATIONS = {"dW_over_W": "weight_factor_variation", "drho_over_rho": "air_density_variation",
               "dV_A_over_V_A": "aircraft_speed_variation"}
"""Arguments of (35) -> the rocket file's field (under ``[disturbances]``)."""


def _weathercocking_dispersion_inputs(s: Situation) -> dict:
    # The file gives the size of each variation, not its sign: (35) is evaluated for each one alone and
    # independent variations combine in quadrature (their signed sum could cancel).
    d, alpha = s.rocket.disturbances, s.rocket.disturbances.aircraft_angle_of_attack
    given_ = {k: getattr(d, f) for k, f in _VARIATIONS.items() if getattr(d, f) is not None}
    each = {}
    for name, size in given_.items():
        alone = {k: (size if k == name else 0.0) for k in _VARIATIONS}
        each[name] = abs(s.formula("eq35", {"alpha_A": alpha, "y_over_x": s.drift.yaw_angle, **alone}))
    return {"alpha_A": alpha, "y_over_x": s.drift.yaw_angle, **given_,
            **{f"mils_from_{k}": v for k, v in each.items()}}


def _quadrature(s: Situation, inputs: dict) -> float:
    return math.sqrt(sum(v**2 for k, v in inputs.items() if k.startswith("mils_from_")))


def _cross_flow(s: Situation) -> dict:
    d, p = s.rocket.disturbances, s.parameters
    return {"C": d.cross_flow_distance, "lambda_": p.lambda_m, "theta_F": d.cross_flow_angle, "tau1": p.tau1,
            "y_over_x": s.drift.yaw_rate}


def _cross_flow_dispersion(s: Situation) -> dict:
    return {**_cross_flow(s), "dV1_over_V1": s.rocket.disturbances.launch_speed_variation}


def _cross_flow_slope(s: Situation) -> dict:
    inputs = _cross_flow_dispersion(s)
    return {**inputs, "e_V": elasticity(s.parameters.tau1, s.drift.yaw_rate, s.drift.yaw_rate_slope)}


def _gust_base(s: Situation) -> dict:
    d, r = s.rocket.disturbances, s.rocket
    return {"G": d.gust_length, "M": r.mass, "T": r.thrust, "lambda_": s.parameters.lambda_m, "v": d.gust_speed}


def _yaw_rate_at_firing(s: Situation) -> dict:
    r = s.rocket
    return {"M": r.mass, "T": r.thrust, "lambda_": s.parameters.lambda_m,
            "thetadot_t1": r.disturbances.initial_yaw_rate, "y_over_x": s.drift.yaw_rate}


_THRUST = ("thrust_offset != 0",)
_ALPHA_A = ("disturbances.aircraft_angle_of_attack",)
_CROSS_FLOW = ("disturbances.cross_flow_angle", "disturbances.cross_flow_distance")
_GUST = ("disturbances.gust_speed", "disturbances.gust_length")

# --- the cross flow and the gust as they act (rocket_sym.symbolic.forcing, issue 11) ---------------------

def _window_pick(s: Situation, r) -> tuple[float, float | None]:
    """(y/x)_w and its slope at the situation's point: x − x₁ = 36, or burnout (y/x or flight-path angle)."""
    if s.at is None:
        return r.y_over_x, r.slope
    return r.at_burnout[s.at], r.at_burnout[f"{s.at}_slope"]


def _burnout_of_tau1(s: Situation):
    if s.burnout is None:
        return None
    rise = s.burnout.tau_b - s.parameters.tau1  # k^(1/4) t_b: fixed when V₁ (so τ₁) varies

    def ell_b(tau1):
        return burnout_module().burnout_distance(tau1=tau1, tau_b=tau1 + rise)
    return ell_b


def _difference(window: float, report: float) -> float:
    return 100.0 * (window / report - 1.0) if report else float("nan")


def _cross_flow_window(s: Situation) -> dict:
    from rocket_sym.numeric.window import generated, window_response

    d, p, g = s.rocket.disturbances, s.parameters, generated()

    def ell(tau1):
        return float(g.cross_flow_window_length(C=d.cross_flow_distance, lambda_=p.lambda_m, tau1=tau1))

    r = window_response(p.K, p.J, p.tau1, ell, REFERENCE_LENGTH, _burnout_of_tau1(s), slope=True)
    y, slope = _window_pick(s, r)
    dev = float(g.cross_flow_deviation_window(theta_F=d.cross_flow_angle, tau1=p.tau1, y_over_x_w=y))
    report = abs(s.formula("eq41", _cross_flow(s)))
    return {"theta_F": d.cross_flow_angle, "C": d.cross_flow_distance, "lambda_": p.lambda_m, "tau1": p.tau1,
            "w_hat": float(g.cross_flow_w_hat(theta_F=d.cross_flow_angle, tau1=p.tau1)),
            "window_length": r.window_length, "y_over_x_w": y, "dy_over_x_w_dtau1": slope,
            "direction": "against the flow" if dev < 0 else "with the flow",
            "report_mils": report, "difference_percent": _difference(abs(dev), report)}


def _cross_flow_window_size(s: Situation, inputs: dict) -> float:
    from rocket_sym.numeric.window import generated

    return abs(float(generated().cross_flow_deviation_window(theta_F=inputs["theta_F"], tau1=inputs["tau1"],
                                                             y_over_x_w=inputs["y_over_x_w"])))


def _cross_flow_window_dispersion(s: Situation) -> dict:
    from rocket_sym.numeric.window import generated

    inputs = _cross_flow_window(s)
    dV = s.rocket.disturbances.launch_speed_variation
    e_V = float(generated().e_V_window(tau1=inputs["tau1"], y_over_x_w=inputs["y_over_x_w"],
                                       dy_over_x_w_dtau1=inputs["dy_over_x_w_dtau1"]))
    m = abs(float(generated().cross_flow_dispersion_window(theta_F=inputs["theta_F"], tau1=inputs["tau1"],
                                                           y_over_x_w=inputs["y_over_x_w"], e_V_w=e_V,
                                                           dV1_over_V1=dV)))
    report = abs(s.formula("eq42", _cross_flow_dispersion(s)))
    return {**inputs, "dV1_over_V1": dV, "e_V_w": e_V, "report_e_V": 1.0, "report_mils": report,
            "difference_percent": _difference(m, report), "report_under_estimates": e_V > 1}


def _cross_flow_window_dispersion_size(s: Situation, inputs: dict) -> float:
    from rocket_sym.numeric.window import generated

    return abs(float(generated().cross_flow_dispersion_window(
        theta_F=inputs["theta_F"], tau1=inputs["tau1"], y_over_x_w=inputs["y_over_x_w"], e_V_w=inputs["e_V_w"],
        dV1_over_V1=inputs["dV1_over_V1"])))


def _e_V_title(s: Situation) -> str:
    title = "cross flow dispersion as it acts (e_V from the same model), beside (42)"
    e_V = _cross_flow_window_dispersion(s)["e_V_w"]
    return title + (f" — (42)'s e_V = 1 UNDER-ESTIMATES: e_V = {e_V:.3g}" if e_V > 1 else "")


def _e_V_warning(s: Situation, inputs: dict) -> list:
    e_V = inputs["e_V_w"]
    if not e_V > 1:
        return []
    return [f"cross flow: the dispersion slope from the windowed model is e_V = {e_V:.3g} > 1, so the report's "
            f"'safer assumption' e_V = 1 in (42) under-estimates the dispersion by a factor {e_V:.3g}"]


def _gust_window(s: Situation) -> dict:
    from rocket_sym.numeric.window import generated, window_response

    p, g, base = s.parameters, generated(), _gust_base(s)
    ell = float(g.gust_window_length(G=base["G"], lambda_=p.lambda_m))
    r = window_response(p.K, p.J, p.tau1, lambda tau1: ell, REFERENCE_LENGTH, _burnout_of_tau1(s))
    y = r.y_over_x if s.at is None else r.at_burnout[s.at]
    args = {k: base[k] for k in ("M", "T", "lambda_", "v")}
    m = float(g.gust_dispersion_window(y_over_x_w=y, **args))
    report = abs(s.formula("eq43", {**base, "y_over_x": s.drift.yaw_rate}))
    return {**args, "G": base["G"], "w_hat": float(g.gust_w_hat(**args)), "window_length": ell, "y_over_x_w": y,
            "direction": "against the gust" if m < 0 else "with the gust", "report_mils": report,
            "difference_percent": _difference(abs(m), report)}


def _gust_window_size(s: Situation, inputs: dict) -> float:
    from rocket_sym.numeric.window import generated

    return abs(float(generated().gust_dispersion_window(
        y_over_x_w=inputs["y_over_x_w"], **{k: inputs[k] for k in ("M", "T", "lambda_", "v")})))


SOURCES: tuple[ErrorSource, ...] = (
    ErrorSource("off_axis_thrust", "off-axis thrust without roll, after 5.73 yaw cycles", "dispersion",
                "off_axis_thrust_error", _THRUST, _off_axis("off_axis_thrust"),
                _formula("off_axis_thrust_error", absolute=True), None),
    ErrorSource("off_axis_thrust_one_cycle", "off-axis thrust without roll, after one yaw cycle", "dispersion",
                "off_axis_thrust_error", _THRUST, _off_axis("off_axis_thrust_one_cycle"),
                _formula("off_axis_thrust_error", absolute=True), None),
    ErrorSource("off_axis_thrust_rolled", _rolled_title, "dispersion", "rolling_22",
                (*_THRUST, "disturbances.roll_rate != 0"), _rolled_inputs, lambda s, inputs: s.rolled.mils,
                None),
    ErrorSource("trim", lambda s: (f"trim asymmetry (body-fixed), rolled at ω̂ = {s.rolled.omega_hat:.3g}"
                                   if s.rolled.omega_hat else "trim asymmetry (body-fixed), without roll"),
                "dispersion", "rolling_16", ("trim_angle != 0",), _trim_inputs,
                lambda s, inputs: s.rolled.trim_mils, _resonance_warning),
    ErrorSource("weathercocking_deviation", "weathercocking by α_A (sight correction)", "deviation", "31",
                _ALPHA_A,
                lambda s: {"y_over_x": s.drift.yaw_angle,
                           "Delta_alpha_A": s.rocket.disturbances.aircraft_angle_of_attack},
                _formula("eq31", absolute=False), None),
    ErrorSource("weathercocking_dispersion", "weathercocking dispersion (each variation by (35), in quadrature)",
                "dispersion", "35",
                (*_ALPHA_A, " | ".join(f"disturbances.{f}" for f in _VARIATIONS.values())),
                _weathercocking_dispersion_inputs, _quadrature, None),
    ErrorSource("cross_flow_deviation", "cross flow (sight correction)", "deviation", "41", _CROSS_FLOW,
                _cross_flow, _formula("eq41", absolute=False), None),
    ErrorSource("cross_flow_dispersion", "cross flow dispersion (report's e_V = 1)", "dispersion", "42",
                (*_CROSS_FLOW, "disturbances.launch_speed_variation"), _cross_flow_dispersion,
                _formula("eq42", absolute=False), None),
    ErrorSource("cross_flow_dispersion_slope", "cross flow dispersion from the computed slope of figure 13",
                "dispersion", "cross_flow_dispersion_general",
                (*_CROSS_FLOW, "disturbances.launch_speed_variation"), _cross_flow_slope,
                _formula("cross_flow_dispersion_general", absolute=True), None),
    ErrorSource("gust_dispersion", "atmospheric gust", "dispersion", "43", _GUST,
                lambda s: {**_gust_base(s), "y_over_x": s.drift.yaw_rate}, _formula("eq43", absolute=False), None),
    ErrorSource("yaw_rate_deviation", "yaw rate at firing", "deviation", "yaw_rate_deviation",
                ("disturbances.initial_yaw_rate",), _yaw_rate_at_firing,
                _formula("yaw_rate_deviation", absolute=False), None),
    # the cross flow and the gust as they act (rocket_sym.symbolic.forcing), beside (41)-(43)
    ErrorSource("cross_flow_deviation_window", "cross flow as it acts (sight correction), beside (41)",
                "deviation", "cross_flow_deviation_window", _CROSS_FLOW, _cross_flow_window,
                _cross_flow_window_size, None),
    ErrorSource("cross_flow_dispersion_window", _e_V_title, "dispersion", "cross_flow_dispersion_window",
                (*_CROSS_FLOW, "disturbances.launch_speed_variation"), _cross_flow_window_dispersion,
                _cross_flow_window_dispersion_size, _e_V_warning),
    ErrorSource("gust_dispersion_window", "atmospheric gust as it acts, beside (43)", "dispersion",
                "gust_dispersion_window", _GUST, _gust_window, _gust_window_size, None),
)
"""Every error source, in the order ``assess`` reports them."""


DISTURBANCES: tuple[Disturbance, ...] = (
    Disturbance("weathercocking", _ALPHA_A, "yaw_angle",
                lambda s: s.rocket.disturbances.aircraft_angle_of_attack, (), None),
    Disturbance("cross flow", _CROSS_FLOW, "yaw_rate",
                lambda s: float(formulas().eq40(**{k: v for k, v in _cross_flow(s).items() if k != "y_over_x"})),
                ("disturbances.cross_flow_angle",), lambda s: s.rocket.disturbances.cross_flow_angle),
    Disturbance("gust", _GUST, "yaw_rate", lambda s: float(formulas().gust_yaw_rate(**_gust_base(s))),
                ("disturbances.gust_speed",),
                lambda s: s.rocket.disturbances.gust_speed / s.rocket.launch.speed),
    Disturbance("yaw rate at firing", ("disturbances.initial_yaw_rate",), "yaw_rate",
                lambda s: s.parameters.thetadot_factor_s * s.rocket.disturbances.initial_yaw_rate, (), None),
    Disturbance("off-axis thrust", _THRUST, "off_axis_thrust", lambda s: s.parameters.B, (), None),
)
"""The disturbances whose peak angle of attack ``assess`` checks, in the order it reports them."""
