"""Evaluation of the dispersion formulas (31)-(43) and the roll argument through generated NumPy code.

Every formula of :func:`rocket_sym.symbolic.formulas.dispersion_formulas` is printed once to NumPy source
(cached on disk, see :mod:`rocket_sym.codegen.formula_modules`) as a function named ``eq31`` ... ``eq43``
or by its descriptive id (``roll_reduction``, ``flight_time``, ...), with its arguments named after the
report's symbols.  The drift ratios y/x come from the integrator at the rocket's exact K, J, τ₁
(:func:`rocket_sym.drift_ratio`), and the slope d(y/x)/dτ₁ the report reads off its figure 13 from the
integrator's sensitivities (:func:`rocket_sym.sensitivities`).

**Roll and its time scale.**  Without roll the thrust moment acts in one direction for as long as it
matters; rolled, its angular impulse is at most 2/Ω and most probably 1/Ω times the moment
(``roll_angular_impulse``), so the error is divided by R_Ω = Ω t_r (``roll_reduction``).  The report's
"factor of 50 to 100 at 50 to 100 rad/s" takes t_r = 1 s.  The model's own time is the time of the first
yaw cycle (x − x₁ = 2π): the report notes that at least half of the off-axis-thrust error occurs within it
and that y/x hardly changes after it, so that is the time the unrolled moment has to build the error;
:func:`roll_effect` uses it, and gives the 1 s and the whole-flight (x − x₁ = 36) reductions beside it.

**Roll-yaw resonance.**  The yaw angular frequency along the flight is ω = k^(1/2) t
(``yaw_frequency_in_flight``; in units of k^(1/4) it is τ).  The report's rule of thumb puts a roll rate at
risk when it lies between half and twice ω at some time from launch to x − x₁ = 36, i.e. when
ω₁/2 ≤ Ω ≤ 2 ω_end (``resonance_band``).  This heuristic and R_Ω are kept for comparison only: ``assess``
takes the rolled error and the resonance from the two-plane model (:mod:`rocket_sym.numeric.roll_error`),
in which a body-fixed thrust moment shows no resonance and a trim is amplified where the roll meets the yaw
frequency.

Examples
--------
>>> round(float(formulas().eq42(C=12.0, lambda_=1200.0, theta_F=0.1, tau1=2.0, y_over_x=0.105,
...                             dV1_over_V1=0.1)), 2)
1.49
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from rocket_sym.codegen.formula_modules import dispersion_module
from rocket_sym.codegen.names import function_name
from rocket_sym.numeric.records import FieldsToDict

__all__ = [
    "formulas",
    "function_name",
    "REFERENCE_LENGTH",
    "ONE_YAW_CYCLE",
    "metres",
    "REPORT_ROLL_TIME_S",
    "RollEffect",
    "roll_effect",
    "elasticity",
]

REFERENCE_LENGTH = 36.0
"""x − x₁ of the report's tables (5.73 yaw cycles), units of λ/2π."""

ONE_YAW_CYCLE = 2 * math.pi
"""x − x₁ of one yaw cycle (λ, in units of λ/2π)."""



def metres(lambda_m, x=REFERENCE_LENGTH):
    """A distance x − x₁ in the units of (20), λ/2π, in metres.

    Parameters
    ----------
    lambda_m : float or array_like
        The yaw wavelength λ (5), m.
    x : float or array_like
        Units of λ/2π; the default is the report's end of flight, :data:`REFERENCE_LENGTH`.

    Returns
    -------
    float or numpy.ndarray
        m.

    Examples
    --------
    >>> round(metres(2 * math.pi), 12), metres(100.0, ONE_YAW_CYCLE)
    (36.0, 100.0)
    """
    return x * lambda_m / ONE_YAW_CYCLE


REPORT_ROLL_TIME_S = 1.0
"""The time implied by the report's "factor of 50 to 100 at 50 to 100 rad/s": R_Ω = Ω × 1 s."""


formulas = dispersion_module
"""``formulas()``: the generated NumPy module of the dispersion formulas
(:func:`rocket_sym.codegen.formula_modules.dispersion_module`)."""


def elasticity(tau1: float, y_over_x: float, slope: float) -> float:
    """e_V = d ln(τ₁² y/x)/d ln τ₁ from y/x and d(y/x)/dτ₁ (the report assumes e_V ≈ 1 in (42)).

    Parameters
    ----------
    tau1 : float
        Launch time τ₁ (24).
    y_over_x : float
        y/(x − x₁) of the θ̇₁ = 1 unit case at τ₁.
    slope : float
        Its d(y/x)/dτ₁ (:attr:`~rocket_sym.numeric.assessment.DriftRatios.yaw_rate_slope`).

    Returns
    -------
    float
        e_V, dimensionless (the generated ``e_V`` of the derivation of (42)).
    """
    return float(formulas().e_V(tau1=tau1, y_over_x=y_over_x, dy_over_x_dtau1=slope))


@dataclass(frozen=True)
class RollEffect(FieldsToDict):
    """What a roll rate Ω does to the off-axis-thrust error, and whether it meets the yaw resonance.

    Attributes
    ----------
    roll_rate : float
        Ω, rad/s.
    t_launch : float
        t₁ = τ₁ k^(-1/4), s (time from the instant of zero speed of (1)).
    first_cycle_time : float
        Time to fly one yaw cycle (x − x₁ = 2π), s: the reference time t_r used.
    flight_time : float
        Time to fly x − x₁ = 36, s.
    reduction : float
        R_Ω = Ω t_r with t_r = ``first_cycle_time`` (most probable; guaranteed at least R_Ω/2).
    reduction_report : float
        R_Ω with the report's t_r = 1 s.
    reduction_flight : float
        R_Ω with t_r = ``flight_time``.
    yaw_frequency_launch, yaw_frequency_end : float
        ω at launch and at x − x₁ = 36, rad/s.
    resonance_band : bool
        True when ω/2 ≤ Ω ≤ 2ω at some time of the flight: the report's rule of thumb ("a roll rate either
        less than half or at least twice the resonance value"), not a computation; ``assess`` warns from
        the two-plane model instead (:mod:`rocket_sym.numeric.roll_error`).
    """

    roll_rate: float
    t_launch: float
    first_cycle_time: float
    flight_time: float
    reduction: float
    reduction_report: float
    reduction_flight: float
    yaw_frequency_launch: float
    yaw_frequency_end: float
    resonance_band: bool


def roll_effect(roll_rate: float, k: float, tau1: float, length: float = REFERENCE_LENGTH) -> RollEffect:
    """The roll reduction of the off-axis-thrust error and the roll-yaw resonance check.

    Parameters
    ----------
    roll_rate : float
        Ω, rad/s (> 0).
    k : float
        k of (8), s⁻⁴.
    tau1 : float
        τ₁.
    length : float
        Flight x − x₁ for the resonance check and ``flight_time`` (units of λ/2π).

    Returns
    -------
    RollEffect

    Examples
    --------
    >>> r = roll_effect(2 * math.pi * 12, k=386.6, tau1=1.49)
    >>> round(r.reduction_report, 1), round(r.reduction, 1), r.resonance_band  # ω reaches 38 rad/s by x = 36
    (75.4, 40.0, True)
    """
    f = formulas()
    first = float(f.flight_time(ell=ONE_YAW_CYCLE, k=k, tau1=tau1))
    flight = float(f.flight_time(ell=length, k=k, tau1=tau1))
    t1 = float(f.time_of_tau(tau=tau1, k=k))
    w1 = float(f.yaw_frequency_in_flight(k=k, t=t1))
    w_end = float(f.yaw_frequency_in_flight(k=k, t=t1 + flight))
    band = w1 / 2 <= roll_rate <= 2 * w_end
    return RollEffect(
        roll_rate=roll_rate, t_launch=t1, first_cycle_time=first, flight_time=flight,
        reduction=float(f.roll_reduction(Omega=roll_rate, t_ref=first)),
        reduction_report=float(f.roll_reduction(Omega=roll_rate, t_ref=REPORT_ROLL_TIME_S)),
        reduction_flight=float(f.roll_reduction(Omega=roll_rate, t_ref=flight)),
        yaw_frequency_launch=w1, yaw_frequency_end=w_end, resonance_band=band)
