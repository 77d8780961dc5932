"""The yaw wavelength: the simplified yaw equation (4) and λ, equation (5).

(4) is (3) without the jet-damping term, the dy/dt term and TεL.  With its coefficients frozen it is a
harmonic oscillator; SymPy solves it, reads the angular frequency off the solution, and λ is the
distance flown at speed V in one period.  V cancels: λ is a property of the rocket and the air.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from rocket_sym.errors import DerivationError
from rocket_sym.symbolic.derived import Derived, Step
from rocket_sym.symbolic.motion import derive_motion
from rocket_sym.symbolic.quantities import S, t, theta_t, y_t

__all__ = ["derive_yaw", "yaw_wavelength", "yaw_angular_frequency"]

SECTION = "The yaw wavelength"


def _angular_frequency(solution: sp.Expr) -> sp.Expr:
    """The ω of a solution C1 sin(ωt) + C2 cos(ωt)."""
    arguments = {f.args[0] for f in solution.atoms(sp.sin, sp.cos)}
    if len(arguments) != 1:
        raise DerivationError(f"expected one oscillation argument in {solution}")
    (argument,) = arguments
    return sp.simplify(argument / t)


@lru_cache(maxsize=None)
def _derive() -> tuple[dict[str, Derived], sp.Expr]:
    eq3 = derive_motion()["3"].equation
    dropped = {sp.diff(y_t, t): 0, S.mu: 0, S.epsilon: 0}
    eq4 = sp.Eq(eq3.lhs.subs(dropped), eq3.rhs.subs(dropped))
    d4 = Derived(
        "4", "Simplified yaw equation", eq4, sp.diff(theta_t, t, 2),
        (Step("(3) without jet damping, the dy/dt term and TεL", eq4),), SECTION)

    # Coefficients taken as constants (V frozen): a harmonic oscillator.
    solution = sp.dsolve(eq4, theta_t).rhs
    omega = _angular_frequency(solution)
    period = 2 * sp.pi / omega
    flown = sp.Mul(S.V, period, evaluate=False)
    wavelength = sp.simplify(flown)
    d5 = Derived(
        "5", "Yaw wavelength", sp.Eq(S.lambda_, wavelength), S.lambda_,
        (Step("solve (4) with constant coefficients", sp.Eq(theta_t, solution)),
         Step("angular frequency of the oscillation", sp.Eq(S.omega, omega)),
         Step("distance flown in one period 2π/ω", sp.Eq(S.lambda_, flown)),
         Step("V cancels", sp.Eq(S.lambda_, wavelength))),
        SECTION)
    return {"4": d4, "5": d5}, omega


def derive_yaw() -> dict[str, Derived]:
    """Equations (4) and (5) as :class:`Derived` records.

    Examples
    --------
    >>> from rocket_sym.symbolic.yaw import yaw_wavelength
    >>> yaw_wavelength()
    2*sqrt(2)*pi*sqrt(I)/(sqrt(A)*sqrt(C_M_alpha)*sqrt(D)*sqrt(rho_a))
    """
    return dict(_derive()[0])


def yaw_wavelength() -> sp.Expr:
    """λ of equation (5) in terms of I, C_Mα, ρ_a, A, D."""
    return _derive()[0]["5"].equation.rhs


def yaw_angular_frequency() -> sp.Expr:
    """The yaw angular frequency [C_Mα ρ_a V² A D / (2I)]^(1/2) of the frozen-coefficient equation (4)."""
    return _derive()[1]
