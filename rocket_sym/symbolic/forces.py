"""The forces and moments on the rocket (report section "The forces acting").

All are linearised in the small angles θ and (1/V) dy/dt (assumption 3, "the deviations from the x-axis
are assumed small").  Sign conventions follow the report: positive α and positive θ rotate the nose
toward positive y; the static moment and the jet-damping moment oppose the motion.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from rocket_sym.errors import DerivationError
from rocket_sym.symbolic.derived import Derived, Step
from rocket_sym.symbolic.linearise import linearise
from rocket_sym.symbolic.quantities import S, t, theta_t, y_t

__all__ = ["Forces", "forces", "derive_forces"]

SECTION = "The forces acting"


@dataclass(frozen=True)
class Forces:
    """The linearised forces (y-components) and moments about the centre of mass.

    Attributes
    ----------
    alpha : sympy.Expr
        Angle of attack α = θ − (1/V) dy/dt.
    lift : sympy.Expr
        Aerodynamic normal force, C_Nα ρ_a V² A α / 2 (its y-component to first order).
    thrust_y : sympy.Expr
        y-component of the thrust, Tθ.
    thrust_x : sympy.Expr
        x-component of the thrust, T.
    static_moment : sympy.Expr
        Aerodynamic restoring moment, −C_Mα ρ_a V² A D α / 2.
    jet_damping_moment : sympy.Expr
        −μ r_e² dθ/dt.
    thrust_offset_moment : sympy.Expr
        T ε L.
    """

    alpha: sp.Expr
    lift: sp.Expr
    thrust_y: sp.Expr
    thrust_x: sp.Expr
    static_moment: sp.Expr
    jet_damping_moment: sp.Expr
    thrust_offset_moment: sp.Expr


def _check_same(derived, arranged, what):
    """Refuse a hand arrangement that is not the expression SymPy derived."""
    if sp.expand(derived - arranged) != 0:
        raise DerivationError(f"{what}: arranged form {arranged} differs from derived {derived}")


@lru_cache(maxsize=None)
def _derive() -> tuple[Forces, dict[str, Derived]]:
    V, T = S.V, S.T
    ydot = sp.diff(y_t, t)
    thetadot = sp.diff(theta_t, t)
    small = [theta_t, ydot, thetadot]

    # Angle of attack: axis angle minus the flight-path angle atan(ẏ/ẋ), with ẋ = V to first order.
    path_angle = sp.atan(ydot / V)
    alpha_structured = theta_t - ydot / V
    _check_same(linearise(theta_t - path_angle, small), alpha_structured, "angle of attack")
    eq_alpha = Derived(
        "angle_of_attack", "Angle of attack", sp.Eq(S.alpha, alpha_structured), S.alpha,
        (Step("axis angle minus flight-path angle", sp.Eq(S.alpha, theta_t - path_angle)),
         Step("first order in the small angles", sp.Eq(S.alpha, alpha_structured))),
        SECTION)

    dynamic_pressure_area = S.rho_a * V**2 * S.A / 2
    lift_magnitude = S.C_N_alpha * dynamic_pressure_area * S.alpha
    # The normal force is perpendicular to the flight path: its y-component is N cos(path angle).
    lift_y_exact = lift_magnitude.subs(S.alpha, alpha_structured) * sp.cos(path_angle)
    lift_structured = S.C_N_alpha * dynamic_pressure_area * alpha_structured
    _check_same(linearise(lift_y_exact, small), lift_structured, "lift")
    lift_symbol = S.N
    eq_lift = Derived(
        "lift", "Aerodynamic lift (normal force)", sp.Eq(lift_symbol, lift_structured), lift_symbol,
        (Step("linear in α, proportional to V² (assumption 3)", sp.Eq(lift_symbol, lift_magnitude)),
         Step("y-component N cos(ẏ/V), first order", sp.Eq(lift_symbol, lift_structured))),
        SECTION)

    thrust_vector = (T * sp.cos(theta_t), T * sp.sin(theta_t))
    thrust_x = linearise(thrust_vector[0], small)
    thrust_y = linearise(thrust_vector[1], small)
    thrust_y_symbol = S.T_y
    eq_thrust_y = Derived(
        "thrust_y", "y-component of the thrust", sp.Eq(thrust_y_symbol, thrust_y), thrust_y_symbol,
        (Step("thrust along the body axis", sp.Eq(thrust_y_symbol, thrust_vector[1])),
         Step("first order in θ", sp.Eq(thrust_y_symbol, thrust_y))),
        SECTION)

    moment_magnitude = S.C_M_alpha * dynamic_pressure_area * S.D * S.alpha
    static_moment = -moment_magnitude.subs(S.alpha, alpha_structured)
    moment_symbol = S.M_alpha
    eq_static = Derived(
        "static_moment", "Static aerodynamic moment",
        sp.Eq(moment_symbol, moment_magnitude), moment_symbol,
        (Step("linear in α, proportional to V², arm D; it turns the axis toward the velocity",
              sp.Eq(moment_symbol, moment_magnitude)),),
        SECTION)

    # Jet damping: propellant of mass dm at the burning surface (radius of gyration R_B) turns with the
    # rocket, angular momentum dm R_B² θ̇; it leaves the nozzle at R_e with dm R_e² θ̇.  The flow μ carries
    # away μ (R_e² − R_B²) θ̇ per unit time, a moment opposing θ̇.
    R = S.R
    element_momentum = R**2 * thetadot
    carried = S.mu * (element_momentum.subs(R, S.R_e) - element_momentum.subs(R, S.R_B))
    jet = sp.simplify(carried.subs(S.R_e, sp.sqrt(S.r_e**2 + S.R_B**2)))
    jet_damping_moment = -jet
    jet_symbol = S.M_J
    eq_jet = Derived(
        "jet_damping_moment", "Jet-damping moment", sp.Eq(jet_symbol, jet), jet_symbol,
        (Step("an element dm at radius R has moment of momentum dm R² dθ/dt: the flow μ carries "
              "μ R² dθ/dt per unit time", sp.Eq(jet_symbol, S.mu * element_momentum)),
         Step("flow μ enters at R_B and leaves at R_e", sp.Eq(jet_symbol, carried)),
         Step("r_e² = R_e² − R_B²", sp.Eq(jet_symbol, jet))),
        SECTION)

    thrust_offset_moment = T * S.epsilon * S.L
    offset_symbol = S.M_T
    eq_offset = Derived(
        "thrust_offset_moment", "Thrust-offset moment", sp.Eq(offset_symbol, thrust_offset_moment),
        offset_symbol,
        (Step("thrust T shifted laterally by εL from the centre of mass",
              sp.Eq(offset_symbol, thrust_offset_moment)),),
        SECTION)

    result = Forces(alpha_structured, lift_structured, thrust_y, thrust_x, static_moment,
                    jet_damping_moment, thrust_offset_moment)
    equations = {d.id: d for d in (eq_alpha, eq_static, eq_lift, eq_thrust_y, eq_jet, eq_offset)}
    return result, equations


def forces() -> Forces:
    """The linearised forces and moments.

    Returns
    -------
    Forces
        In θ(t), y(t), their derivatives and the symbols of ``S``; built once per process and shared by
        every model that needs the forces ((1)-(3), the rolling and fuller equations, the dispersion).

    Examples
    --------
    >>> from rocket_sym.symbolic.forces import forces
    >>> forces().thrust_y
    T*theta(t)
    """
    return _derive()[0]


def derive_forces() -> dict[str, Derived]:
    """The force and moment expressions as :class:`Derived` records, in the report's order."""
    return dict(_derive()[1])
