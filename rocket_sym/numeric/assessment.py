"""A rocket's predicted errors in mils, from each source the report treats.

:func:`assess` converts the rocket to K, J, B, τ₁ (:mod:`rocket_sym.numeric.parameters`), integrates the
three unit cases at those exact values (θ₁ = 1, θ̇₁ = 1 with its τ₁-sensitivity, B = 1 at x − x₁ = 36 and
at one yaw cycle), and evaluates each error source of the table
:data:`rocket_sym.numeric.error_sources.SOURCES` whose needs the rocket file meets (one record per
source: what it needs, its inputs, its formula of :mod:`rocket_sym.numeric.dispersion`, its size, its
warnings).

Warnings: parameters outside the report's grid (computed all the same), roll-yaw resonance, and a peak
angle of attack along the flight beyond :data:`LARGE_ANGLE` where the linearised model is at risk (each
disturbance's size times the largest |α| of its unit case, from the integrator's trajectories; the cross
flow's and the gust's own inclinations θ_F and v/V₁ count too).
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields

import numpy as np

from rocket_sym.notation import UNIT_CASES
from rocket_sym.numeric.dispersion import ONE_YAW_CYCLE, REFERENCE_LENGTH, roll_effect
from rocket_sym.numeric.error_sources import DISTURBANCES, SOURCES, Situation, satisfied
from rocket_sym.numeric.parameters import Parameters, rocket_parameters

__all__ = ["GRID", "LARGE_ANGLE", "ErrorEstimate", "Assessment", "DriftRatios", "drift_ratios", "PeakAngles",
           "peak_angles", "assess"]

GRID = {"K": (0.0, 0.2), "J": (0.0, 0.5), "tau1": (0.5, 3.0)}
"""The report's grid: K ∈ {0, .05, .10, .20}, J ∈ {0, ..., .50}, τ₁ ∈ {.5, 1, 2, 3}."""

LARGE_ANGLE = 0.1
"""Angle (rad) beyond which the small-angle linearisation is at risk (the report's forces are linear)."""


@dataclass(frozen=True)
class DriftRatios:
    """y/(x − x₁) of the unit cases at the rocket's K, J, τ₁.

    Attributes
    ----------
    yaw_angle : float
        θ₁ = 1 at x − x₁ = 36.
    yaw_rate : float
        θ̇₁ = 1 at x − x₁ = 36.
    yaw_rate_slope : float
        d(y/x)/dτ₁ of the θ̇₁ = 1 case (the slope read off figure 13), from the integrator's sensitivities.
    off_axis_thrust : float
        B = 1 at x − x₁ = 36.
    off_axis_thrust_one_cycle : float
        B = 1 at x − x₁ = 2π.
    """

    yaw_angle: float
    yaw_rate: float
    yaw_rate_slope: float
    off_axis_thrust: float
    off_axis_thrust_one_cycle: float


def drift_ratios(K: float, J: float, tau1: float) -> DriftRatios:
    """Integrate the unit cases at exact K, J, τ₁.

    Parameters
    ----------
    K, J, tau1 : float

    Returns
    -------
    DriftRatios
    """
    from rocket_sym.numeric.api import drift_ratio, sensitivities

    # The three unit cases at x - x1 = 36, and the off-axis thrust at one yaw cycle.
    cases = [UNIT_CASES[n] for n in ("yaw_angle", "yaw_rate", "off_axis_thrust", "off_axis_thrust")]
    inputs = {k: np.array([c.inputs[k] for c in cases]) for k in ("B", "theta1", "thetadot1")}
    length = np.array([REFERENCE_LENGTH, REFERENCE_LENGTH, REFERENCE_LENGTH, ONE_YAW_CYCLE])
    values = drift_ratio(K, J, inputs["B"], tau1, theta1=inputs["theta1"], thetadot1=inputs["thetadot1"],
                         length=length)
    yaw_rate = UNIT_CASES["yaw_rate"].inputs
    slope = sensitivities(K, J, yaw_rate["B"], tau1, theta1=yaw_rate["theta1"], thetadot1=yaw_rate["thetadot1"],
                          length=REFERENCE_LENGTH)
    return DriftRatios(float(values[0]), float(values[1]), float(slope.d_tau1), float(values[2]),
                       float(values[3]))


@dataclass(frozen=True)
class PeakAngles:
    """Largest |α| from launch to x − x₁ = 36 of each unit case (radians per unit input).

    Attributes
    ----------
    yaw_angle, yaw_rate, off_axis_thrust : float
        max |α| for θ₁ = 1, θ̇₁ = 1 and B = 1; a disturbance's peak is its size times this (linearity).
    """

    yaw_angle: float
    yaw_rate: float
    off_axis_thrust: float


PEAK_SAMPLES = 1441
"""Samples of the trajectories scanned for the peak angle of attack (θ and ẏ are integrated states)."""


def peak_angles(K: float, J: float, tau1: float) -> PeakAngles:
    """The largest angle of attack α = θ − ẏ/τ along each unit case, from the integrator's trajectories.

    Parameters
    ----------
    K, J, tau1 : float

    Returns
    -------
    PeakAngles
    """
    from rocket_sym.numeric.api import trajectory

    peaks = []
    for field_ in fields(PeakAngles):  # the unit cases, by name
        case = UNIT_CASES[field_.name].inputs
        t = trajectory(K, J, case["B"], tau1, theta1=case["theta1"], thetadot1=case["thetadot1"],
                       length=REFERENCE_LENGTH, points=PEAK_SAMPLES)
        peaks.append(float(np.max(np.abs(t.alpha))))  # the generated angle_of_attack of the integrated θ, ẏ
    return PeakAngles(*peaks)


@dataclass(frozen=True)
class ErrorEstimate:
    """One predicted error.

    Attributes
    ----------
    id : str
        ``"off_axis_thrust"``, ``"weathercocking_dispersion"``, ``"cross_flow_deviation"``, ...
    title : str
    kind : str
        ``"deviation"`` (systematic: a sight correction) or ``"dispersion"`` (random from round to round).
    mils : float
    formula : str
        Id of the derived formula evaluated (``"35"``, ``"off_axis_thrust_error"``).
    inputs : dict
        The values it was evaluated with.
    """

    id: str
    title: str
    kind: str
    mils: float
    formula: str
    inputs: dict

    def to_dict(self) -> dict:
        """Plain dict for JSON."""
        return {"id": self.id, "title": self.title, "kind": self.kind, "mils": self.mils,
                "formula": self.formula, "inputs": self.inputs}


@dataclass(frozen=True)
class Assessment:
    """Everything ``rocket-sym assess`` reports.

    Attributes
    ----------
    parameters : Parameters
    drift : DriftRatios
    errors : list of ErrorEstimate
    roll : RollEffect or None
    grid : dict
        ``{"K": "inside"|"outside", ...}`` against :data:`GRID`.
    warnings : list of str
    peak_angle_of_attack : dict
        ``{source: largest |α| in rad}`` for each disturbance given (linear scaling of :class:`PeakAngles`).
    """

    parameters: Parameters
    drift: DriftRatios
    errors: list
    roll: object
    grid: dict
    warnings: list = field(default_factory=list)
    peak_angle_of_attack: dict = field(default_factory=dict)

    def __repr__(self) -> str:
        p = self.parameters
        errors = "; ".join(f"{e.id} {e.mils:.3g} mil" for e in self.errors) or "no error source given"
        return (f"Assessment(K = {p.K:.4g}, J = {p.J:.4g}, B = {p.B:.4g}, τ₁ = {p.tau1:.4g}: {errors}; "
                f"{len(self.warnings)} warning(s))")

    def records(self) -> list[dict]:
        """One dict per error source (``id, title, kind, mils, formula``), for ``pandas.DataFrame``."""
        return [{k: v for k, v in e.to_dict().items() if k != "inputs"} for e in self.errors]

    def _repr_markdown_(self) -> str:
        from rocket_sym.markdown import table

        p = self.parameters
        lines = [f"K = {p.K:.4g}, J = {p.J:.4g}, B = {p.B:.4g}, τ₁ = {p.tau1:.4g}, λ = {p.lambda_m:.4g} m",
                 "", table(["error source", "kind", "mils", "formula"],
                           [[e.title, e.kind, f"{e.mils:.3g}", e.formula] for e in self.errors]
                           or [["(no disturbance given and no thrust offset)", "", "", ""]])]
        if self.peak_angle_of_attack:
            lines += ["", "Largest angle of attack along the flight: " + ", ".join(
                f"{k} {v:.3g} rad" for k, v in self.peak_angle_of_attack.items())]
        if self.warnings:
            lines += ["", "**Warnings**", ""] + [f"- {w}" for w in self.warnings]
        return "\n".join(lines)


def assess(rocket) -> Assessment:
    """Predicted deviations and dispersions of a rocket, in mils.

    Walks the table of error sources (:data:`rocket_sym.numeric.error_sources.SOURCES`): each source
    whose needs the rocket meets is evaluated on the rocket's situation (parameters, unit-case drift
    ratios, roll effect); then the peak angle of attack of each disturbance
    (:data:`~rocket_sym.numeric.error_sources.DISTURBANCES`).

    Parameters
    ----------
    rocket : Rocket
        From :func:`~rocket_sym.numeric.rocket.load_rocket`.

    Returns
    -------
    Assessment
    """
    p = rocket_parameters(rocket)
    drift = drift_ratios(p.K, p.J, p.tau1)
    d = rocket.disturbances
    errors, warnings = [], []
    grid = {}
    for name, (low, high) in GRID.items():
        value = getattr(p, name)
        inside = low <= value <= high
        grid[name] = "inside" if inside else "outside"
        if not inside:
            warnings.append(f"{name} = {value:.4g} is outside the report's grid [{low}, {high}]: computed "
                            "all the same (the equations hold; the report's tables and fits do not cover it)")

    roll = None
    if d.roll_rate:
        roll = roll_effect(d.roll_rate, p.k_per_s4, p.tau1)
        if roll.resonance:
            warnings.append(
                f"roll-yaw resonance: the roll rate {d.roll_rate:.4g} rad/s lies between half and twice the "
                f"yaw frequency, which grows from {roll.yaw_frequency_launch:.4g} to "
                f"{roll.yaw_frequency_end:.4g} rad/s from launch to x - x1 = 36; choose a roll rate below "
                f"{roll.yaw_frequency_launch / 2:.4g} or above {2 * roll.yaw_frequency_end:.4g} rad/s")
        warnings.extend(roll.notes)

    situation = Situation(rocket, p, drift, roll)
    for source in SOURCES:
        if not satisfied(source.needs, rocket):
            continue
        inputs = source.inputs(situation)
        title = source.title(situation) if callable(source.title) else source.title
        errors.append(ErrorEstimate(source.id, title, source.kind, float(source.size(situation, inputs)),
                                    source.formula, inputs))
        if source.warnings is not None:
            warnings.extend(source.warnings(situation, inputs))
    peaks = _peak_angles(situation)
    for label, angle in peaks.items():
        if angle > LARGE_ANGLE:
            warnings.append(f"{label}: the angle of attack reaches {angle:.3g} rad (> {LARGE_ANGLE} rad); the "
                            "linearised forces (small angles) are at risk and the error is an estimate")
    return Assessment(p, drift, errors, roll, grid, warnings, peaks)


def _peak_angles(situation: Situation) -> dict:
    """Largest |α| of each disturbance given: its size (θ₁, θ̇₁ or B) times the unit case's peak, and at
    least the disturbance's own inclination."""
    rocket, p = situation.rocket, situation.parameters
    sized = [(d, abs(d.size(situation))) for d in DISTURBANCES if satisfied(d.needs, rocket)]
    if not sized:
        return {}
    unit = peak_angles(p.K, p.J, p.tau1)
    peaks = {d.label: size * getattr(unit, d.case) for d, size in sized}
    for d in DISTURBANCES:
        if d.own_angle is not None and satisfied(d.own_angle_needs, rocket):
            peaks[d.label] = max(peaks.get(d.label, 0.0), d.own_angle(situation))
    return peaks
