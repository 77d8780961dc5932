"""How a rolling moment's angular impulse is distributed over a random time: the arcsine law.

The report ("Off-axis thrust"): the angular impulse of a thrust moment M_T rolling at Ω "can range from
zero to [2M_T/Ω], with a most probable value, if the length of the time interval is random, of 1/Ω times
the thrust moment".  With X = ΩH/M_T and the roll phase u = Ωt uniform over a period:

* ``roll_impulse_distribution`` (the report's planar reading, the moment starting in the yaw plane):
  X = 1 − cos u has the arcsine density p(X) = 1/(π√(X(2 − X))) on [0, 2].  Its mean and its median are 1
  (the report's 1/Ω), but that is where the density is *smallest*: the most probable values are the ends,
  0 and 2 (2M_T/Ω);
* ``roll_impulse_magnitude`` (two planes, the impulse as a vector, which is what moves the rocket off
  target): |X| = 2|sin(u/2)| has p(X) = 2/(π√(4 − X²)): mean 4/π, median √2, most probable 2;
* ``roll_impulse_mode``: the most probable value, 2M_T/Ω, beside the report's M_T/Ω (an erratum of
  interpretation: 1/Ω is the mean, not the most probable value).
"""

from __future__ import annotations

import sympy as sp

from rocket_sym.symbolic.derived import Derived, Step, derivation_records
from rocket_sym.symbolic.dispersion import derive_dispersion
from rocket_sym.symbolic.quantities import S, t

__all__ = ["derive_roll_impulse", "ROLL_IMPULSE_ORDER"]

SECTION = "Interpretation of results: off-axis thrust"

ROLL_IMPULSE_ORDER = ("roll_impulse_distribution", "roll_impulse_magnitude", "roll_impulse_mode")
"""Ids of :func:`derive_roll_impulse`, in order."""


def _moments(density, X, low, high):
    total = sp.simplify(sp.integrate(density, (X, low, high)))
    mean = sp.simplify(sp.integrate(X * density, (X, low, high)))
    return total, mean


@derivation_records
def derive_roll_impulse() -> dict[str, Derived]:
    """The distribution of a rolling moment's impulse as :class:`Derived` records.

    Examples
    --------
    >>> from rocket_sym.symbolic.roll_impulse import derive_roll_impulse
    >>> derive_roll_impulse()["roll_impulse_distribution"].equation.rhs
    1/(pi*sqrt(X_roll)*sqrt(2 - X_roll))
    """
    X, p, P = S.X_roll, S.p_X, S.P_X
    u = sp.Symbol("u", positive=True)
    out = {}

    # Planar: H = M_T (1 − cos Ωt)/Ω from the derivation of the roll argument.
    impulse = derive_dispersion()["roll_angular_impulse"].equation.rhs
    planar = sp.simplify(impulse * S.Omega / S.M_T).subs(S.Omega * t, u)
    if sp.simplify(planar - (1 - sp.cos(u))) != 0:
        raise ArithmeticError(f"planar impulse {planar} is not 1 − cos u")
    # u uniform on [0, 2π); by symmetry u on [0, π], where X increases: P(X) = u(X)/π.
    u_of_X = sp.acos(1 - X)
    if sp.simplify(planar.subs(u, u_of_X) - X) != 0:
        raise ArithmeticError("inverse of 1 − cos u")
    cdf = u_of_X / sp.pi
    density = sp.simplify(sp.diff(cdf, X))
    arranged = 1 / (sp.pi * sp.sqrt(X * (2 - X)))
    if sp.simplify(density - arranged) != 0:
        raise ArithmeticError(f"arcsine density {density}")
    total, mean = _moments(arranged, X, 0, 2)
    median = cdf.subs(X, 1)
    slope = sp.simplify(sp.diff(arranged, X))
    stationary = sp.solve(sp.Eq(sp.numer(sp.together(slope)), 0), X)
    eps = sp.Symbol("epsilon_0", positive=True)
    ends = [sp.limit(arranged.subs(X, eps), eps, 0, "+"), sp.limit(arranged.subs(X, 2 - eps), eps, 0, "+")]
    if (total, mean, median, stationary, ends) != (1, 1, sp.Rational(1, 2), [1], [sp.oo, sp.oo]):
        raise ArithmeticError(f"arcsine law: {total}, {mean}, {median}, {stationary}, {ends}")
    smallest = arranged.subs(X, 1)
    out["roll_impulse_distribution"] = Derived(
        "roll_impulse_distribution", "Planar impulse of a rolling moment over a random time (arcsine law)",
        sp.Eq(p, arranged), p,
        (Step("X = ΩH/M_T with the roll phase u = Ωt uniform over a period", sp.Eq(X, planar)),
         Step("P(X) = u(X)/π (u on [0, π] by symmetry)", sp.Eq(P, cdf)),
         Step("density dP/dX: the arcsine law on [0, 2]", sp.Eq(p, arranged)),
         Step("mean ∫X p dX: the report's 1/Ω", sp.Eq(sp.Symbol("E[X]"), mean)),
         Step("median: P(1) = 1/2", sp.Eq(sp.Symbol("P(1)"), median)),
         Step("dp/dX = 0 only at X = 1, where p is smallest: the mean is the least probable value",
              sp.Eq(sp.Symbol("p(1)"), smallest)),
         Step("p → ∞ at X = 0 and X = 2: the most probable values are 0 and 2M_T/Ω",
              sp.Eq(sp.Symbol("p(0^+)"), ends[0]))),
        SECTION)

    # Two planes: the impulse vector M_T ∫ e^{iΩs} ds, magnitude 2|sin(u/2)| M_T/Ω.
    s = sp.Symbol("s", positive=True)
    vector = sp.integrate(sp.exp(sp.I * s), (s, 0, u))
    magnitude = sp.simplify(sp.sqrt(sp.expand_complex(vector * sp.conjugate(vector))))
    if sp.simplify(sp.expand_trig(magnitude**2 - (2 * sp.sin(u / 2))**2)) != 0:
        raise ArithmeticError(f"impulse magnitude {magnitude}")
    # |X| = 2 sin(u/2) increases on [0, π] and is symmetric about π: P(X) = u(X)/π.
    cdf2 = 2 * sp.asin(X / 2) / sp.pi
    density2 = sp.simplify(sp.diff(cdf2, X))
    total2, mean2 = _moments(density2, X, 0, 2)
    median2 = sp.solve(sp.Eq(cdf2, sp.Rational(1, 2)), X)
    slope2 = sp.simplify(sp.diff(density2, X))
    if total2 != 1 or mean2 != 4 / sp.pi or median2 != [sp.sqrt(2)] or \
            not sp.ask(sp.Q.positive(slope2.subs(X, 1))) or sp.limit(density2.subs(X, 2 - eps), eps, 0, "+") != sp.oo:
        raise ArithmeticError(f"magnitude law: {total2}, {mean2}, {median2}, {slope2}")
    out["roll_impulse_magnitude"] = Derived(
        "roll_impulse_magnitude", "Magnitude of a rolling moment's impulse in two planes",
        sp.Eq(p, density2), p,
        (Step("impulse vector M_T ∫₀ᵗ e^{iΩs} ds in units of M_T/Ω", sp.Eq(X, vector)),
         Step("its magnitude 2|sin(u/2)|", sp.Eq(X, 2 * sp.sin(u / 2))),
         Step("P(X) = u(X)/π", sp.Eq(P, cdf2)),
         Step("density", sp.Eq(p, density2)),
         Step("mean 4/π", sp.Eq(sp.Symbol("E[X]"), mean2)),
         Step("median √2", sp.Eq(sp.Symbol("X_{1/2}"), median2[0])),
         Step("p increases to ∞ at X = 2: the most probable magnitude is the largest, 2M_T/Ω",
              sp.Eq(sp.Symbol("p(2^-)"), sp.oo))),
        SECTION)
    mode = sp.Eq(S.H_T, 2 * S.M_T / S.Omega)
    out["roll_impulse_mode"] = Derived(
        "roll_impulse_mode", "Most probable angular impulse of a rolling moment", mode, S.H_T,
        (Step("planar: p(X) is infinite at X = 0 and X = 2, smallest at the mean X = 1",
              sp.Eq(p, arranged)),
         Step("two planes: p(X) is infinite only at X = 2", sp.Eq(p, density2)),
         Step("the most probable (non-zero) impulse; M_T/Ω is the mean", mode)),
        SECTION)
    return out
