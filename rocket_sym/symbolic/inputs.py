"""Alternative inputs of a rocket file, derived from the report's own force and moment definitions.

* ``thrust_misalignment``: a thrust T whose line makes the small angle δ_T with the axis and acts at the nozzle
  exit, a distance l_N behind the centre of mass, has the moment l_N T sin δ_T about the centre of mass;
  to first order it is the report's TεL, so ε = l_N δ_T / L.
* ``static_margin``: the normal force C_Nα (ρ_a V²A/2) α acting at the centre of pressure, h calibres (h D)
  behind the centre of mass, has the moment −h D C_Nα (ρ_a V²A/2) α; equal to the report's static moment
  −C_Mα (ρ_a V²A D/2) α, so C_Mα = h C_Nα.  (The report's C_Mα is positive for a stable rocket and is
  referred to the centre of mass with the arm D; the aerospace C_mα of the same rocket is negative.)
"""

from __future__ import annotations


import sympy as sp

from rocket_sym.symbolic.derived import Derived, Step, derivation_records, solve_unique
from rocket_sym.symbolic.forces import forces
from rocket_sym.symbolic.linearise import linearise
from rocket_sym.symbolic.quantities import S

__all__ = ["derive_inputs", "INPUT_ORDER"]

SECTION = "Rocket file: alternative inputs"

INPUT_ORDER = ("thrust_misalignment", "static_margin")
"""Ids of :func:`derive_inputs`."""


@derivation_records
def derive_inputs() -> dict[str, Derived]:
    """ε from a thrust misalignment angle, C_Mα from a static margin, as :class:`Derived` records keyed by
    :data:`INPUT_ORDER`.

    Examples
    --------
    >>> from rocket_sym.symbolic.inputs import derive_inputs
    >>> derive_inputs()["static_margin"].equation
    Eq(C_M_alpha, C_N_alpha*h_s)
    >>> derive_inputs()["thrust_misalignment"].equation
    Eq(epsilon, delta_T*l_N/L)
    """
    f = forces()
    T = S.T
    # Thrust vector at δ_T to the axis, applied at (−l_N, 0) in body axes: moment r × F about the c.m.
    r = sp.Matrix([-S.l_N, 0, 0])
    F = sp.Matrix([T * sp.cos(S.delta_T), -T * sp.sin(S.delta_T), 0])
    moment = r.cross(F)[2]
    first = linearise(moment, [S.delta_T])
    balance = sp.Eq(first, f.thrust_offset_moment)
    epsilon = sp.Eq(S.epsilon, solve_unique(balance, S.epsilon))
    misalignment = Derived(
        "thrust_misalignment", "Thrust offset ε from an angular misalignment", epsilon, S.epsilon,
        (Step("moment about the centre of mass of T at δ_T, applied l_N behind it", sp.Eq(S.M_T, moment)),
         Step("first order in δ_T, equal to the report's TεL", balance),
         Step("solve for ε", epsilon)),
        SECTION)

    alpha_coefficient = sp.simplify(f.lift / f.alpha)
    arm = S.h_s * S.D
    margin_moment = -arm * alpha_coefficient * S.alpha
    static_per_alpha = sp.simplify(f.static_moment / f.alpha)  # −C_Mα ρ_a V² A D / 2
    if static_per_alpha.has(S.alpha) or not static_per_alpha.has(S.C_M_alpha):
        raise ArithmeticError(f"static moment per α is {static_per_alpha}")
    balance_M = sp.Eq(margin_moment, static_per_alpha * S.alpha)
    C_M = sp.Eq(S.C_M_alpha, solve_unique(balance_M, S.C_M_alpha))
    margin = Derived(
        "static_margin", "C_Mα from the static margin", C_M, S.C_M_alpha,
        (Step("the normal force at the centre of pressure, h D behind the centre of mass: its moment",
              sp.Eq(S.M_alpha, margin_moment)),
         Step("equal to the report's static moment −C_Mα ρ_a V² A D α/2", balance_M),
         Step("solve for C_Mα (> 0 when the centre of pressure is behind the centre of mass)", C_M)),
        SECTION)
    return {"thrust_misalignment": misalignment, "static_margin": margin}
