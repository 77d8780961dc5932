"""The dimensionless equations (20)-(22) and the first-order system every backend integrates.

(20) integrates (14) from x = 0 at τ = 0 (the instant of zero speed, as in (1)).  (21) is (16); (22) comes
from (15) by substituting τ dy/dτ from (16).  :func:`first_order_system` solves (21)-(22) for the second
derivatives and writes them as d/dτ of the state (y, ẏ, θ, θ̇): this is the one right-hand side from
which the CasADi integrator, the C code and the SciPy reference are generated.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from rocket_sym.errors import DerivationError
from rocket_sym.symbolic.derived import Derived, Step, solve_unique
from rocket_sym.symbolic.quantities import S, tau, theta_tau, x_tau, y_tau
from rocket_sym.symbolic.scaling import derive_scaling
from rocket_sym.symbolic.system import FirstOrderSystem

__all__ = ["derive_dimensionless", "first_order_system", "FirstOrderSystem"]

SECTION = "Transformations"

MODEL_NAME = "planar"
"""The registration name of the planar linear model (20)-(22) (:data:`rocket_sym.codegen.models.MODELS`)."""


@lru_cache(maxsize=None)
def _derive() -> tuple[dict[str, Derived], FirstOrderSystem]:
    scaling = derive_scaling()
    ydot, yddot = sp.diff(y_tau, tau), sp.diff(y_tau, tau, 2)
    thdot, thddot = sp.diff(theta_tau, tau), sp.diff(theta_tau, tau, 2)

    x_solution = sp.dsolve(scaling["14"].equation, x_tau, ics={x_tau.subs(tau, 0): 0})
    d20 = Derived("20", "x as a function of τ", x_solution, x_tau,
                  (Step("integrate (14) with x = 0 at τ = 0", x_solution),), SECTION)

    eq16 = scaling["16"].equation
    d21 = Derived("21", "θ-equation", sp.Eq(eq16.lhs, eq16.rhs), thddot,
                  (Step("(16), primes dropped", eq16),), SECTION)

    tau_ydot = solve_unique(eq16, ydot) * tau
    eq15 = scaling["15"].equation
    substituted = sp.expand(eq15.rhs).subs(tau * ydot, tau_ydot)
    arranged = theta_tau - S.K * (thddot + S.J * thdot - S.B)
    if sp.expand(substituted - arranged) != 0:
        raise DerivationError("(22): substitution of (16) in (15) did not give θ − K(θ̈ + Jθ̇ − B)")
    d22 = Derived("22", "y-equation", sp.Eq(yddot, arranged), yddot,
                  (Step("τ dy/dτ from (16)", sp.Eq(tau * ydot, tau_ydot)),
                   Step("substitute in (15)", sp.Eq(yddot, substituted)),
                   Step("collect", sp.Eq(yddot, arranged))),
                  SECTION)

    y, yd, th, thd = sp.symbols("y ydot theta thetadot", real=True)
    as_states = {thddot: sp.Symbol("_thddot"), yddot: sp.Symbol("_yddot"), thdot: thd, ydot: yd,
                 theta_tau: th, y_tau: y}
    theta_acc = solve_unique(d21.equation, thddot)
    y_acc = solve_unique(d22.equation, yddot).subs(thddot, theta_acc)
    rhs = tuple(sp.expand(e.subs(as_states)) for e in (yd, y_acc, thd, theta_acc))
    system = FirstOrderSystem(MODEL_NAME, tau, (y, yd, th, thd), (S.K, S.J, S.B), rhs, x_solution.rhs)
    return {"20": d20, "21": d21, "22": d22}, system


def derive_dimensionless() -> dict[str, Derived]:
    """Equations (20), (21), (22) as :class:`Derived` records.

    Examples
    --------
    >>> from rocket_sym.symbolic.dimensionless import derive_dimensionless
    >>> derive_dimensionless()["20"].equation
    Eq(xp(tau), tau**2/2)
    """
    return dict(_derive()[0])


def first_order_system() -> FirstOrderSystem:
    """The first-order system of (20)-(22) that all numeric backends integrate.

    d/dτ (y, ẏ, θ, θ̇) = rhs(τ, state; K, J, B), with x = τ²/2 along the flight (20); y and x in units
    of λ/2π, θ in radians, dots are d/dτ.

    Returns
    -------
    FirstOrderSystem
        Named ``"planar"``: states ``y, ydot, theta, thetadot``, parameters ``K, J, B``.

    Examples
    --------
    >>> from rocket_sym.symbolic.dimensionless import first_order_system
    >>> system = first_order_system()
    >>> [str(s) for s in system.states]
    ['y', 'ydot', 'theta', 'thetadot']
    >>> system.rhs[3]
    B - J*thetadot - tau**2*theta + tau*ydot
    """
    return _derive()[1]
