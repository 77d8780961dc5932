"""A rocket's predicted errors in mils, from each source the report treats.

:func:`assess` converts the rocket to K, J, B, τ₁ (:mod:`rocket_sym.numeric.parameters`), integrates the
three unit cases at those exact values (θ₁ = 1, θ̇₁ = 1 with its τ₁-sensitivity, B = 1 at x − x₁ = 36 and
at one yaw cycle), and evaluates each error source of the table
:data:`rocket_sym.numeric.error_sources.SOURCES` whose needs the rocket file meets (one record per
source: what it needs, its inputs, its formula of :mod:`rocket_sym.numeric.dispersion`, its size, its
warnings).

Roll: with a roll rate the off-axis-thrust error is the two-plane model's at the rocket's ω̂ = Ω k^(−1/4)
(:mod:`rocket_sym.numeric.roll_error`; the report's R_Ω = Ω t_r is reported beside it), and with a trim angle
the trim's rolled drift and the amplification of its angle of attack by roll.

Warnings: parameters outside the report's grid (computed all the same), roll-yaw resonance where the model
computes a large amplification of the trim (:data:`~rocket_sym.numeric.roll_error.RESONANCE_AMPLIFICATION`),
and a peak
angle of attack along the flight beyond :data:`LARGE_ANGLE` where the linearised model is at risk (each
disturbance's size times the largest |α| of its unit case, from the integrator's trajectories; the cross
flow's and the gust's own inclinations θ_F and v/V₁ count too).
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields
from typing import TYPE_CHECKING

import numpy as np

from rocket_sym.errors import InputError
from rocket_sym.numeric.budget import ASSUMPTIONS, Burnout, Check, burnout, checks, generated, total
from rocket_sym.notation import UNIT_CASES
from rocket_sym.numeric.dispersion import ONE_YAW_CYCLE, REFERENCE_LENGTH, RollEffect, formulas, roll_effect
from rocket_sym.numeric.error_sources import DISTURBANCES, SOURCES, Situation, satisfied
from rocket_sym.numeric.input_limits import MAX_ANGLE_OF_ATTACK, SOFT_ANGLE_OF_ATTACK
from rocket_sym.numeric.parameters import Parameters, rocket_parameters
from rocket_sym.numeric.records import FieldsToDict

if TYPE_CHECKING:
    from rocket_sym.numeric.roll_error import RolledError

__all__ = ["GRID", "LARGE_ANGLE", "ErrorEstimate", "Assessment", "DriftRatios", "drift_ratios", "PeakAngles",
           "peak_angles", "assess", "situation_of", "evaluate_sources", "total_sources"]

GRID = {"K": (0.0, 0.2), "J": (0.0, 0.5), "tau1": (0.5, 3.0)}
"""The report's grid: K ∈ {0, .05, .10, .20}, J ∈ {0, ..., .50}, τ₁ ∈ {.5, 1, 2, 3}."""

LARGE_ANGLE = SOFT_ANGLE_OF_ATTACK
"""Angle (rad) beyond which the small-angle linearisation is at risk (the report's forces are linear): warned
about; beyond :data:`~rocket_sym.numeric.input_limits.MAX_ANGLE_OF_ATTACK` the rocket is refused."""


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
        The rocket's coupling (17), jet damping (18) and launch time (24), dimensionless
        (:func:`~rocket_sym.numeric.parameters.rocket_parameters`).

    Returns
    -------
    DriftRatios
        Of θ₁ = 1, θ̇₁ = 1 and B = 1 by :func:`~rocket_sym.numeric.api.drift_ratio`, the slope by
        :func:`~rocket_sym.numeric.api.sensitivities`.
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


BURNOUT_STEP = 1e-4
"""Relative step in τ₁ of the central difference for d(y/x)/dτ₁ at burnout (t_b fixed, so ℓ_b moves with
τ₁); with the integrator's 1e-9 the slope is good to about 1e-5."""


def drift_ratios_at_burnout(K: float, J: float, tau1: float, tau_b: float, one_cycle: float) -> dict:
    """The unit cases at burnout (x − x₁ = ℓ_b), for the same error formulas: their y/x and their
    flight-path angle γ = ẏ/τ there (the direction the rocket coasts in, the limit of y/x far beyond).

    Parameters
    ----------
    K, J, tau1 : float
        As for :func:`drift_ratios`.
    tau_b : float
        τ at burnout; τ_b − τ₁ = k^(1/4) t_b stays fixed when V₁ (so τ₁) varies.
    one_cycle : float
        The off-axis thrust's y/x after one yaw cycle (unchanged).

    Returns
    -------
    dict
        ``{"y_over_x": DriftRatios, "flight_path_angle": DriftRatios}``.
    """
    from rocket_sym.numeric.budget import generated as burnout_formulas
    from rocket_sym.numeric.window import planar_at

    h = BURNOUT_STEP * tau1
    t1 = np.array([tau1, tau1, tau1, tau1 - h, tau1 + h])
    ell = burnout_formulas().burnout_distance(tau1=t1, tau_b=t1 + (tau_b - tau1))  # the same burn time at each τ₁
    end = planar_at(K, J, np.array([0.0, 0.0, 1.0, 0.0, 0.0]), t1, np.array([1.0, 0.0, 0.0, 0.0, 0.0]),
                    np.array([0.0, 1.0, 0.0, 1.0, 1.0]), ell)
    out = {}
    for key, values in (("y_over_x", np.asarray(end["y"]) / ell),
                        ("flight_path_angle", np.asarray(burnout_formulas().flight_path_angle(
                            ydot=end["ydot"], tau=end["tau"]), float))):
        out[key] = DriftRatios(float(values[0]), float(values[1]), float((values[4] - values[3]) / (2 * h)),
                               float(values[2]), one_cycle)
    return out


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
        As for :func:`drift_ratios`.

    Returns
    -------
    PeakAngles
        The largest |α| over :data:`PEAK_SAMPLES` samples of each unit case's
        :func:`~rocket_sym.numeric.api.trajectory`, rad.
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
class ErrorEstimate(FieldsToDict):
    """One predicted error.

    One :class:`~rocket_sym.numeric.error_sources.ErrorSource` evaluated on a rocket by
    :func:`evaluate_sources`: its ``id``, ``kind`` and ``formula`` are the source's, ``mils`` its size.

    Attributes
    ----------
    id : str
        ``"off_axis_thrust"``, ``"weathercocking_dispersion"``, ``"cross_flow_deviation"``, ...
    title : str
        The source in words, as the row of the Markdown table names it.
    kind : str
        ``"deviation"`` (systematic: a sight correction) or ``"dispersion"`` (random from round to round).
    mils : float
        The error's size, mils (1 mil = 10⁻³ rad of the line of sight), from the source's ``size``.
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


@dataclass(frozen=True)
class Assessment:
    """Everything ``rocket-sym assess`` reports.

    Built by :func:`assess` from one rocket file; :func:`rocket_sym.commands.assess.assess_document` makes
    it the JSON document, :meth:`records` a table of the errors.  Errors in mils, angles in radians.

    Attributes
    ----------
    parameters : Parameters
        K, J, B, τ₁ and the scales of the rocket (:func:`~rocket_sym.numeric.parameters.rocket_parameters`).
    drift : DriftRatios
        The unit cases at those K, J, τ₁ (:func:`drift_ratios`).
    errors : list of ErrorEstimate
        One per error source whose needs the rocket file meets, in the order of
        :data:`~rocket_sym.numeric.error_sources.SOURCES`.
    roll : RollEffect or None
        The report's roll reduction R_Ω and the resonance check; None without ``disturbances.roll_rate``.
    grid : dict
        ``{"K": "inside"|"outside", ...}`` against :data:`GRID`.
    warnings : list of str
        Each with its numbers: the rocket file's notices, parameters outside :data:`GRID`, the sources'
        own warnings, a large angle of attack and the assumptions' checks that fail.
    peak_angle_of_attack : dict
        ``{source: largest |α| in rad}`` for each disturbance given (linear scaling of :class:`PeakAngles`).
    rolled : RolledError or None
        The two-plane model at the rocket's ω̂ (:mod:`rocket_sym.numeric.roll_error`).
    burnout : Burnout or None
        Where the motor stops (with a burn time).
    at_burnout : dict
        ``{error id: {"y_over_x": mils, "flight_path_angle": mils}}``: the same formulas with the unit cases'
        y/x and flight-path angle at burnout.
    checks : list of Check
        The checks of the report's assumptions (:mod:`rocket_sym.numeric.budget`).
    total : dict
        :func:`rocket_sym.numeric.budget.total` of the sources, with ``evaluated_at`` and ``why``.
    """

    parameters: Parameters
    drift: DriftRatios
    errors: list[ErrorEstimate]
    roll: RollEffect | None
    grid: dict
    warnings: list[str] = field(default_factory=list)
    peak_angle_of_attack: dict = field(default_factory=dict)
    rolled: RolledError | None = None
    burnout: Burnout | None = None
    at_burnout: dict = field(default_factory=dict)
    checks: list[Check] = field(default_factory=list)
    total: dict = field(default_factory=dict)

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
        From :func:`~rocket_sym.numeric.rocket.load_rocket`: its ``[rocket]`` and ``[launch]`` tables give
        K, J, B, τ₁; a source is evaluated when the fields it needs are given (a thrust offset, a trim
        angle, entries of ``[disturbances]``).

    Returns
    -------
    Assessment
        The errors in mils, with the warnings and the checks of the assumptions.
    """
    situation = situation_of(rocket)
    p, drift, roll, rolled, burn = (situation.parameters, situation.drift, situation.roll, situation.rolled,
                                    situation.burnout)
    warnings = list(rocket.notices)
    grid = {}
    for name, (low, high) in GRID.items():
        value = getattr(p, name)
        inside = low <= value <= high
        grid[name] = "inside" if inside else "outside"
        if not inside:
            warnings.append(f"{name} = {value:.4g} is outside the report's grid [{low}, {high}]: computed "
                            "all the same (the equations hold; the report's tables and fits do not cover it)")
    errors, source_warnings = evaluate_sources(situation)
    warnings.extend(source_warnings)
    at_burnout = {}
    if burn is not None:
        # The same table, with the unit cases taken at burnout: their y/x and their flight-path angle.
        at_b = drift_ratios_at_burnout(p.K, p.J, p.tau1, burn.tau_b, drift.off_axis_thrust_one_cycle)
        for key, drift_b in at_b.items():
            for e in evaluate_sources(Situation(rocket, p, drift_b, roll, rolled, burn, key))[0]:
                at_burnout.setdefault(e.id, {})[key] = e.mils
    peaks = _peak_angles(situation)
    _refuse_absurd_angles(peaks, rocket)
    end_speed = burn.speed if burn is not None else float(
        generated().burnout_speed(M=rocket.mass, T=rocket.thrust, V_1=rocket.launch.speed, t_b=float(
            formulas().flight_time(ell=REFERENCE_LENGTH, k=p.k_per_s4, tau1=p.tau1))))
    found = checks(rocket, p, burn, peaks, LARGE_ANGLE, end_speed,
                   "burnout" if burn is not None else "x − x₁ = 36 (thrust throughout)")
    for source, angle in peaks.items():
        if angle > LARGE_ANGLE:
            warnings.append(f"{source}: the angle of attack reaches {angle:.3g} rad (> {LARGE_ANGLE} rad); the "
                            "linearised forces (small angles) are at risk and the error is an estimate "
                            f"(assumption 3: \"{ASSUMPTIONS[3]}\")")
    warnings.extend(c.message for c in found if not c.ok and c.id != "peak_angle_of_attack")
    combined = _total(errors, at_burnout, roll, burn)
    return Assessment(p, drift, errors, roll, grid, warnings, peaks, rolled, burn, at_burnout, found, combined)


def situation_of(rocket) -> Situation:
    """What every error source of ``assess`` is evaluated on: parameters, unit cases, roll, burnout.

    The roll heuristic R_Ω (kept for comparison) is taken over the distance flown with thrust (to burnout
    when it comes before x − x₁ = 36); the two-plane model (:func:`rocket_sym.numeric.roll_error.rolled_error`)
    runs when the file gives a roll rate or a trim angle.  ``assess`` and the Monte Carlo's linear budget
    (:mod:`rocket_sym.numeric.linear_budget`) both start from it.

    Parameters
    ----------
    rocket : Rocket

    Returns
    -------
    Situation
        At x − x₁ = 36 (``at`` None).

    Examples
    --------
    >>> from importlib.resources import files
    >>> from rocket_sym.numeric.rocket import load_rocket
    >>> s = situation_of(load_rocket(files("rocket_sym.data") / "generic.toml"))
    >>> round(s.rolled.mils, 2), round(s.roll.reduction, 1)
    (1.86, 40.1)
    """
    p = rocket_parameters(rocket)
    drift = drift_ratios(p.K, p.J, p.tau1)
    d = rocket.disturbances
    roll = None
    burn = burnout(rocket, p)
    # With burnout before 36, the yaw frequency of (4) stops growing there: the resonance band ends there.
    flown = REFERENCE_LENGTH if burn is None else min(REFERENCE_LENGTH, burn.distance)
    if d.roll_rate:  # the report's heuristic R_Ω, kept for comparison (the error is the two-plane model's)
        roll = roll_effect(d.roll_rate, p.k_per_s4, p.tau1, length=flown)
    rolled = None
    if d.roll_rate or rocket.trim_angle:
        from rocket_sym.numeric.roll_error import rolled_error  # the two-plane model (CasADi) only when asked

        # ω̂ = Ω k^(-1/4): the factor of (25) (roll_rate_dimensionless); σ = I_x/I (0 without I_x).
        rolled = rolled_error(p.K, p.J, p.B, p.tau1, (d.roll_rate or 0.0) * p.thetadot_factor_s,
                              inertia_ratio=rocket.axial_inertia / rocket.transverse_inertia,
                              trim_angle=rocket.trim_angle)
    return Situation(rocket, p, drift, roll, rolled, burn)


def total_sources(ids) -> tuple[tuple, tuple]:
    """The sources the total combines, one per physical cause: (dispersion ids, deviation ids).

    With a roll rate the off-axis thrust is the two-plane model's; the cross flow and the gust as they act
    where ``assess`` computed them; a trim asymmetry is a cause of its own.

    Parameters
    ----------
    ids : collection of str
        The ids of the sources evaluated.

    Returns
    -------
    dispersion, deviation : tuple of str

    Examples
    --------
    >>> total_sources({"off_axis_thrust", "off_axis_thrust_rolled", "gust_dispersion"})[0]
    ('off_axis_thrust_rolled', 'weathercocking_dispersion', 'cross_flow_dispersion_slope', 'gust_dispersion')
    """
    off_axis = "off_axis_thrust_rolled" if "off_axis_thrust_rolled" in ids else "off_axis_thrust"
    dispersion = (off_axis, "weathercocking_dispersion",
                  "cross_flow_dispersion_window" if "cross_flow_dispersion_window" in ids else
                  "cross_flow_dispersion_slope",
                  "gust_dispersion_window" if "gust_dispersion_window" in ids else "gust_dispersion")
    if "trim" in ids:  # a body-fixed trim asymmetry (issue 10) is a cause of its own
        dispersion += ("trim",)
    deviation = ("weathercocking_deviation",
                 "cross_flow_deviation_window" if "cross_flow_deviation_window" in ids else "cross_flow_deviation",
                 "yaw_rate_deviation")
    return dispersion, deviation


def _total(errors, at_burnout: dict, roll, burn) -> dict:
    """The total of :func:`rocket_sym.numeric.budget.total`: one source per physical cause."""
    mils = {e.id: e.mils for e in errors}
    dispersion, deviation = total_sources(mils)
    if burn is None:
        out = total(mils, dispersion, deviation)
        out["evaluated_at"] = "x − x₁ = 36"
        out["why"] = ("no burn time given: the report's point, 5.73 yaw cycles with the thrust on (assumption 7)")
    else:
        out = total({k: v["flight_path_angle"] for k, v in at_burnout.items()}, dispersion, deviation)
        out["evaluated_at"] = "burnout (flight-path angle)"
        out["why"] = ("with a burn time the thrust stops at burnout: the report's x − x₁ = 36 with thrust "
                      "throughout is not this rocket's flight. After burnout the rocket coasts along its "
                      "velocity, so the direction of flight at burnout (the flight-path angle) is the error "
                      "that reaches the target, the limit of y/x far beyond burnout; y/x at burnout is "
                      "shown beside it (the coast itself, with drag, is the fuller model's); a rolled off-axis-thrust "
                      "error is the two-plane model's at x − x₁ = 36, not re-flown to burnout")
    return out


def evaluate_sources(situation: Situation, ids=None) -> tuple[list, list]:
    """Every source of :data:`~rocket_sym.numeric.error_sources.SOURCES` whose needs the rocket meets.

    Parameters
    ----------
    situation : Situation
        From :func:`situation_of` (or at burnout).
    ids : collection of str, optional
        Only these sources (default: all).

    Returns
    -------
    errors : list of ErrorEstimate
    warnings : list of str
    """
    errors, warnings = [], []
    for source in SOURCES:
        if not satisfied(source.needs, situation.rocket) or (ids is not None and source.id not in ids):
            continue
        inputs = source.inputs(situation)
        title = source.title(situation) if callable(source.title) else source.title
        errors.append(ErrorEstimate(source.id, title, source.kind, float(source.size(situation, inputs)),
                                    source.formula, inputs))
        if source.warnings is not None:
            warnings.extend(source.warnings(situation, inputs))
    return errors, warnings


def _refuse_absurd_angles(peaks: dict, rocket) -> None:
    """InputError when a disturbance drives the angle of attack beyond the hard limit, naming its fields."""
    needs = {d.label: d.needs for d in DISTURBANCES} | {"trim": ("trim_angle",)}
    for label, angle in peaks.items():
        if angle > MAX_ANGLE_OF_ATTACK:
            names = [n.split("!=")[0].strip() for need in needs.get(label, ()) for n in need.split("|")]
            names = [n if "." in n else f"rocket.{n}" for n in names]
            given = ", ".join(f"{n} = {rocket.given[n]!r}" if n in rocket.given else n for n in names)
            raise InputError(f"{given} drives the angle of attack to {angle:.3g} rad along the flight ({label}): "
                             f"beyond the hard limit of {MAX_ANGLE_OF_ATTACK:g} rad no model here holds (the "
                             "forces are linear in α only for small angles, assumption 3; assess warns from "
                             f"{SOFT_ANGLE_OF_ATTACK:g} rad); expected a disturbance that much smaller")


def _peak_angles(situation: Situation) -> dict:
    """Largest |α| of each disturbance given: its size (θ₁, θ̇₁ or B) times the unit case's peak, and at
    least the disturbance's own inclination."""
    rocket, p = situation.rocket, situation.parameters
    sized = [(d, abs(d.size(situation))) for d in DISTURBANCES if satisfied(d.needs, rocket)]
    peaks = {}
    if sized:
        unit = peak_angles(p.K, p.J, p.tau1)
        peaks = {d.label: size * getattr(unit, d.case) for d, size in sized}
    for d in DISTURBANCES:
        if d.own_angle is not None and satisfied(d.own_angle_needs, rocket):
            peaks[d.label] = max(peaks.get(d.label, 0.0), d.own_angle(situation))
    rolled = situation.rolled
    if rolled is not None and getattr(rolled, "trim_peak_alpha", None) is not None:
        peaks["trim"] = rolled.trim_peak_alpha  # the two-plane model's largest |α| of the trim, rolled
    return peaks
