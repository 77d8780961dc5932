"""Evaluation of the dispersion formulas (31)-(43) and the roll argument through generated NumPy code.

Every formula of :func:`rocket_sym.symbolic.dispersion.derive_dispersion` is printed once to NumPy source
(cached on disk, see :mod:`rocket_sym.codegen.numpy_module`) as a function named ``eq31`` ... ``eq43``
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
(``yaw_frequency_in_flight``; in units of k^(1/4) it is τ).  The roll rate is at risk when it lies between
half and twice ω at some time from launch to x − x₁ = 36, i.e. when ω₁/2 ≤ Ω ≤ 2 ω_end.

Examples
--------
>>> round(float(formulas().eq42(C=12.0, lambda_=1200.0, theta_F=0.1, tau1=2.0, y_over_x=0.105,
...                             dV1_over_V1=0.1)), 2)
1.49
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from rocket_sym.codegen.names import function_name
from rocket_sym.codegen.numpy_module import Formula, cached_numpy_module

__all__ = [
    "formulas",
    "function_name",
    "REFERENCE_LENGTH",
    "ONE_YAW_CYCLE",
    "REPORT_ROLL_TIME_S",
    "RollEffect",
    "roll_effect",
    "elasticity",
]

REFERENCE_LENGTH = 36.0
"""x − x₁ of the report's tables (5.73 yaw cycles), units of λ/2π."""

ONE_YAW_CYCLE = 2 * math.pi
"""x − x₁ of one yaw cycle (λ, in units of λ/2π)."""

REPORT_ROLL_TIME_S = 1.0
"""The time implied by the report's "factor of 50 to 100 at 50 to 100 rad/s": R_Ω = Ω × 1 s."""


def _build():
    import sympy as sp

    from rocket_sym.symbolic.derived import solve_unique
    from rocket_sym.symbolic.dispersion import DISPERSION_ORDER, derive_dispersion
    from rocket_sym.symbolic.quantities import S, latex, t, tau
    from rocket_sym.symbolic.scaling import derive_scaling

    out = []
    for eq_id, d in derive_dispersion().items():
        eq = d.equation
        rhs = eq.rhs if eq.lhs == d.solve_for else solve_unique(eq, d.solve_for)
        args = tuple(sorted(rhs.free_symbols, key=str))
        out.append(Formula(function_name(eq_id), args, rhs, f"{d.title} ({eq_id}): {d.solve_for}.",
                           latex(eq)))
    # e_V = d ln(τ₁² Y)/d ln τ₁ as a function of y/x and its slope, from the derivation's own step.
    general = derive_dispersion()["cross_flow_dispersion_general"]
    (step,) = [s for s in general.steps if isinstance(s.expr, sp.Eq) and s.expr.lhs == S.e_V]
    Y = next(iter(step.expr.rhs.atoms(sp.core.function.AppliedUndef)))
    slope = sp.Symbol("dy_over_x_dtau1", real=True)
    e_V = step.expr.rhs.subs(sp.Derivative(Y, S.tau1), slope).subs(Y, S.y_over_x)
    out.append(Formula("e_V", (S.tau1, S.y_over_x, slope), e_V,
                       "Elasticity of the cross-flow deviation with the launching speed (slope of fig. 13).",
                       latex(sp.Eq(S.e_V, e_V.subs(slope, sp.Symbol(r"\frac{d(y/x)}{d\tau_1}"))))))
    # The angle of attack α = θ − (1/V) dy/dt of "The forces acting", in the dimensionless variables.
    from rocket_sym.symbolic.dimensionless import first_order_system
    from rocket_sym.symbolic.forces import forces
    from rocket_sym.symbolic.motion import speed
    from rocket_sym.symbolic.quantities import theta_tau, y_tau
    from rocket_sym.symbolic.scaling import to_dimensionless

    states = {str(s): s for s in first_order_system().states}
    alpha = to_dimensionless(forces().alpha.subs(S.V, speed())).subs(S.k, derive_scaling()["8"].equation.rhs)
    alpha = sp.simplify(alpha.subs({sp.Derivative(y_tau, tau): states["ydot"], theta_tau: states["theta"]}))
    out.append(Formula("angle_of_attack", (states["theta"], states["ydot"], tau), alpha,
                       "Angle of attack α = θ − ẏ/τ in the dimensionless variables (forces, (9)-(13)).",
                       latex(sp.Eq(S.alpha, alpha))))
    nine = derive_scaling()["9"].equation
    out.append(Formula("time_of_tau", (tau, S.k), solve_unique(nine, t), "Physical time t from τ (9)."))
    out.extend(_window_formulas())
    if len(out) != len(DISPERSION_ORDER) + 3 + len(WINDOW_FORMULAS):
        raise ArithmeticError("dispersion formulas out of step")
    return out


WINDOW_FORMULAS = ("cross_flow_w_hat", "cross_flow_window_length", "gust_w_hat", "gust_window_length",
                   "cross_flow_deviation_window", "cross_flow_dispersion_window", "gust_dispersion_window",
                   "e_V_window")
"""The cross flow and the gust as they act (:mod:`rocket_sym.symbolic.forcing`): ŵ and ℓ_w of each flow,
the deviations in mils and e_V,w, generated with the report's formulas."""


def _window_formulas():
    from rocket_sym.symbolic.forcing import derive_forcing, window_formulas
    from rocket_sym.symbolic.quantities import latex

    pieces = dict(window_formulas())
    e_V = derive_forcing()["e_V_window"].equation
    pieces["e_V_window"] = e_V.rhs
    if tuple(pieces) != WINDOW_FORMULAS:
        raise ArithmeticError(f"window formulas out of step: {tuple(pieces)}")
    return [Formula(name, tuple(sorted(rhs.free_symbols, key=str)), rhs,
                    f"{name} (rocket_sym.symbolic.forcing): the flow as it acts.", latex(rhs))
            for name, rhs in pieces.items()]


def formulas():
    """The generated NumPy module of the dispersion formulas (from the disk cache when valid).

    Returns
    -------
    types.ModuleType
        One function per id of :data:`rocket_sym.symbolic.dispersion.DISPERSION_ORDER` (named by
        :func:`function_name`), plus ``e_V(tau1, y_over_x, dy_over_x_dtau1)``, ``time_of_tau(tau, k)`` and
        ``angle_of_attack(theta, ydot, tau)``.
        Each takes keyword arguments named after the report's symbols (SI, angles in radians, results in
        mils where the formula gives mils).
    """
    return cached_numpy_module("dispersion", _build, extra_files=[__file__],
                               expected=("eq31", "eq43", "roll_reduction", "e_V", "time_of_tau",
                                         "angle_of_attack", *WINDOW_FORMULAS))


def elasticity(tau1: float, y_over_x: float, slope: float) -> float:
    """e_V = d ln(τ₁² y/x)/d ln τ₁ from y/x and d(y/x)/dτ₁ (the report assumes e_V ≈ 1 in (42)).

    Parameters
    ----------
    tau1, y_over_x, slope : float

    Returns
    -------
    float
    """
    return float(formulas().e_V(tau1=tau1, y_over_x=y_over_x, dy_over_x_dtau1=slope))


@dataclass(frozen=True)
class RollEffect:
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
    resonance : bool
        True when ω/2 ≤ Ω ≤ 2ω at some time of the flight.
    notes : list of str
        Remarks (spin-up through resonance).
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
    resonance: bool
    notes: list = field(default_factory=list)

    def to_dict(self) -> dict:
        """Plain dict for JSON."""
        return {k: getattr(self, k) for k in self.__dataclass_fields__}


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
    >>> round(r.reduction_report, 1), round(r.reduction, 1), r.resonance  # ω reaches 38 rad/s by x = 36
    (75.4, 40.0, True)
    """
    f = formulas()
    first = float(f.flight_time(ell=ONE_YAW_CYCLE, k=k, tau1=tau1))
    flight = float(f.flight_time(ell=length, k=k, tau1=tau1))
    t1 = float(f.time_of_tau(tau=tau1, k=k))
    w1 = float(f.yaw_frequency_in_flight(k=k, t=t1))
    w_end = float(f.yaw_frequency_in_flight(k=k, t=t1 + flight))
    resonance = w1 / 2 <= roll_rate <= 2 * w_end
    notes = []
    if not resonance and roll_rate > w1 / 2:
        notes.append("a roll rate reached by spinning up after launch passes through resonance: "
                     "the rocket should leave the launcher already rolling")
    return RollEffect(
        roll_rate=roll_rate, t_launch=t1, first_cycle_time=first, flight_time=flight,
        reduction=float(f.roll_reduction(Omega=roll_rate, t_ref=first)),
        reduction_report=float(f.roll_reduction(Omega=roll_rate, t_ref=REPORT_ROLL_TIME_S)),
        reduction_flight=float(f.roll_reduction(Omega=roll_rate, t_ref=flight)),
        yaw_frequency_launch=w1, yaw_frequency_end=w_end, resonance=resonance, notes=notes)
