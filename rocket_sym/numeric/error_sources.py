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
off-axis thrust, rolled         ``off_axis_thrust_rolled``      ``thrust_offset``, ``roll_rate`` (≠ 0)
weathercocking deviation        (31)                            α_A
weathercocking dispersion       (35), each variation alone,     α_A and a variation of W', ρ_a or V_A
                                in quadrature
cross flow deviation            (41)                            θ_F, C
cross flow dispersion           (42); general (slope of fig.    θ_F, C, ΔV₁/V₁
                                13)
gust                            (43)                            v, G
yaw rate at firing              ``yaw_rate_deviation``          (dθ/dt)₁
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

from rocket_sym.numeric.dispersion import formulas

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
        The roll effect when a roll rate is given.
    """

    rocket: object
    parameters: object
    drift: object
    roll: object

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
    label = "off-axis thrust with roll (most probable; t_r = first yaw cycle)"
    if s.roll.resonance:
        label += " — NOT VALID: the roll rate is in roll-yaw resonance (see the warnings)"
    return label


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
    e_V = float(formulas().e_V(tau1=s.parameters.tau1, y_over_x=s.drift.yaw_rate,
                               dy_over_x_dtau1=s.drift.yaw_rate_slope))
    return {**inputs, "e_V": e_V}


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

SOURCES: tuple[ErrorSource, ...] = (
    ErrorSource("off_axis_thrust", "off-axis thrust without roll, after 5.73 yaw cycles", "dispersion",
                "off_axis_thrust_error", _THRUST, _off_axis("off_axis_thrust"),
                _formula("off_axis_thrust_error", absolute=True), None),
    ErrorSource("off_axis_thrust_one_cycle", "off-axis thrust without roll, after one yaw cycle", "dispersion",
                "off_axis_thrust_error", _THRUST, _off_axis("off_axis_thrust_one_cycle"),
                _formula("off_axis_thrust_error", absolute=True), None),
    ErrorSource("off_axis_thrust_rolled", _rolled_title, "dispersion", "off_axis_thrust_rolled",
                (*_THRUST, "disturbances.roll_rate != 0"),
                lambda s: {**_off_axis("off_axis_thrust")(s), "roll_reduction": s.roll.reduction},
                _formula("off_axis_thrust_rolled", absolute=True), None),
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
