"""The equations of motion (1)-(3), assembled from the forces.

* (1) the x-equation M d²x/dt² = T, integrated to V = dx/dt = Tt/M (t counted from zero speed);
* (2) the y-equation M d²y/dt² = Tθ + lift;
* (3) the θ-equation I d²θ/dt² = static moment + jet-damping moment + thrust-offset moment, arranged
  as the report prints it, I θ̈ + μ r_e² θ̇ + (static) = TεL.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from rocket_sym.errors import DerivationError
from rocket_sym.symbolic.derived import Derived, Step
from rocket_sym.symbolic.forces import forces
from rocket_sym.symbolic.quantities import S, t, theta_t, x_t, y_t

__all__ = ["derive_motion", "speed"]

SECTION = "The equations of motion"

@lru_cache(maxsize=None)
def _derive() -> dict[str, Derived]:
    f = forces()
    M, I = S.M, S.I

    # (1): Newton along x with the thrust's x-component (drag ignored, assumption 2), V(0) = 0.
    newton_x = sp.Eq(M * sp.diff(x_t, t, 2), f.thrust_x)
    speed_function = sp.Function("V")
    velocity_eq = sp.Eq(M * sp.diff(speed_function(t), t), f.thrust_x)
    solution = sp.dsolve(velocity_eq, speed_function(t), ics={speed_function(0): 0})
    eq1 = Derived(
        "1", "x-equation, integrated", sp.Eq(sp.diff(x_t, t), solution.rhs), sp.diff(x_t, t),
        (Step("Newton's law along x: the thrust's x-component, first order in θ", newton_x),
         Step("V = dx/dt; integrate with V = 0 at t = 0", solution),
         Step("V = dx/dt = Tt/M", sp.Eq(sp.diff(x_t, t), solution.rhs))),
        SECTION)

    # (2): Newton along y.
    newton_y = sp.Eq(M * sp.diff(y_t, t, 2), S.T_y + S.N)
    eq2_rhs = f.thrust_y + f.lift
    eq2 = Derived(
        "2", "y-equation", sp.Eq(M * sp.diff(y_t, t, 2), eq2_rhs), sp.diff(y_t, t, 2),
        (Step("Newton's law along y: thrust and lift y-components", newton_y),
         Step("substitute the forces", sp.Eq(M * sp.diff(y_t, t, 2), eq2_rhs))),
        SECTION)

    # (3): angular momentum about the centre of mass (constant I, assumption 5).
    moments = f.static_moment + f.jet_damping_moment + f.thrust_offset_moment
    euler = sp.Eq(I * sp.diff(theta_t, t, 2), moments)
    arranged = sp.Eq(I * sp.diff(theta_t, t, 2) - f.static_moment - f.jet_damping_moment,
                     f.thrust_offset_moment)
    if sp.expand((arranged.lhs - arranged.rhs) - (euler.lhs - euler.rhs)) != 0:
        raise DerivationError("equation (3) rearrangement changed the equation")
    eq3 = Derived(
        "3", "θ-equation", arranged, sp.diff(theta_t, t, 2),
        (Step("I d²θ/dt² = sum of the moments about the centre of mass",
              sp.Eq(I * sp.diff(theta_t, t, 2), -S.M_alpha - S.M_J + S.M_T)),
         Step("substitute the moments", euler),
         Step("collect the motion terms on the left", arranged)),
        SECTION)
    return {"1": eq1, "2": eq2, "3": eq3}

def derive_motion() -> dict[str, Derived]:
    """Equations (1), (2), (3) as :class:`Derived` records.

    Returns
    -------
    dict
        ``{"1": ..., "2": ..., "3": ...}``.

    Examples
    --------
    >>> from rocket_sym.symbolic.motion import derive_motion
    >>> derive_motion()["1"].equation.rhs
    T*t/M
    """
    return dict(_derive())

def speed() -> sp.Expr:
    """The flight speed V(t) = Tt/M of equation (1)."""
    return _derive()["1"].equation.rhs

