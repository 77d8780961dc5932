"""Initial conditions, equations (23)-(27) ("Computations performed").

* (23) V₁ = dx/dt at launch, through the change of variables and (14);
* (24) the same with k from (8), and its inverse τ₁ = (2πM/(λT))^(1/2) V₁;
* (25) θ̇₁ = dθ/dτ|₁ = k^(-1/4) dθ/dt|₁, and the report's "standard input" θ̇₁ = 1 in physical terms;
* the lateral-launch-velocity condition θ₁ = −(dy/dt)₁ / V₁ (the angle of attack is the same physical
  angle whichever axes describe it);
* (26), (27) the unit initial-value sets, sufficient by linearity of (21)-(22) when B = 0.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from rocket_sym.errors import DerivationError
from rocket_sym.symbolic.derived import Derived, Step, derivation_records, solve_unique
from rocket_sym.symbolic.dimensionless import first_order_system
from rocket_sym.symbolic.forces import forces
from rocket_sym.symbolic.quantities import S, t, tau, theta_t, theta_tau, x_t, x_tau, y_t
from rocket_sym.symbolic.scaling import derive_scaling, to_dimensionless

__all__ = ["derive_initial", "initial_condition_sets", "is_linear_homogeneous"]

SECTION = "Computations performed"


def is_linear_homogeneous(rhs, states) -> bool:
    """True when ``rhs`` is linear in ``states`` with no state-free term (superposition holds).

    Parameters
    ----------
    rhs : sequence of sympy.Expr
    states : sequence of sympy.Symbol

    Returns
    -------
    bool
    """
    zero = {s: 0 for s in states}
    for expr in rhs:
        if sp.simplify(expr.subs(zero)) != 0:
            return False
        if any(sp.diff(expr, a, b) != 0 for a in states for b in states):
            return False
    return True


def initial_condition_sets() -> dict[str, dict[str, int]]:
    """The initial-value sets (26), (27) and the off-axis-thrust set, derived from the superposition argument.

    With B = 0, (21)-(22) are linear and homogeneous (checked here), so every solution is a combination of
    the solutions from unit initial values; y₁ = ẏ₁ = 0 by the choice of axes, which leaves θ₁ and θ̇₁.
    With B ≠ 0 one particular solution from zero initial values suffices.

    Returns
    -------
    dict
        ``{"26": {"theta": 1, "thetadot": 0, "ydot": 0, "y": 0}, "27": {...}, "off_axis_thrust": {...}}``.
    """
    return {key: dict(values) for key, values in _sets().items()}


@lru_cache(maxsize=None)
def _sets() -> dict[str, dict[str, int]]:
    system = first_order_system()
    homogeneous = [e.subs(S.B, 0) for e in system.rhs]
    if not is_linear_homogeneous(homogeneous, system.states):
        raise DerivationError("(21)-(22) with B = 0 are not linear homogeneous: superposition fails")
    names = [str(s) for s in system.states]
    fixed_by_axes = {"y", "ydot"}
    free = [n for n in names if n not in fixed_by_axes]
    sets = {}
    for number, unit in zip(("26", "27"), free):
        sets[number] = {n: int(n == unit) for n in names}
    sets["off_axis_thrust"] = {n: 0 for n in names}
    return sets


@derivation_records
def derive_initial() -> dict[str, Derived]:
    """Equations (23)-(27) and the unnumbered initial-condition results.

    Examples
    --------
    >>> from rocket_sym.symbolic.initial import derive_initial
    >>> derive_initial()["lateral_velocity"].equation
    Eq(theta1, -ydot_t1/V_1)
    """
    scaling = derive_scaling()
    k_lambda = scaling["8"].equation.rhs
    out: dict[str, Derived] = {}

    # (23): dx/dt at launch, with dx'/dτ = τ from (14).
    dxdt = to_dimensionless(sp.diff(x_t, t))
    at_launch = dxdt.subs(sp.diff(x_tau, tau), scaling["14"].equation.rhs).subs(tau, S.tau1)
    eq23 = sp.Eq(S.V_1, at_launch)
    out["23"] = Derived("23", "Launching speed and τ₁", eq23, S.V_1,
                        (Step("dx/dt by the change of variables", sp.Eq(sp.diff(x_t, t), dxdt)),
                         Step("dx′/dτ = τ (14), at τ = τ₁", eq23)),
                        SECTION)
    eq24 = sp.Eq(S.V_1, sp.simplify(at_launch.subs(S.k, k_lambda)))
    out["24"] = Derived("24", "Launching speed from τ₁", eq24, S.V_1,
                        (Step("substitute k (8) in (23)", eq24),), SECTION)
    tau1 = solve_unique(eq24, S.tau1)
    out["tau1"] = Derived("tau1", "τ₁ from the launching speed", sp.Eq(S.tau1, tau1), S.tau1,
                          (Step("solve (24) for τ₁", sp.Eq(S.tau1, tau1)),), SECTION)

    # (25): the chain rule (10) read backwards at launch.
    chain = scaling["10"].equation
    chain_rate = sp.Eq(S.thetadot_t1, chain.rhs.subs(sp.diff(theta_tau, tau), S.thetadot1))
    thetadot1 = solve_unique(chain_rate, S.thetadot1)
    eq25 = sp.Eq(S.thetadot1, sp.simplify(thetadot1.subs(S.k, k_lambda)))
    out["25"] = Derived("25", "Initial yaw rate, dimensionless", eq25, S.thetadot1,
                        (Step("(10) at launch", chain_rate),
                         Step("solve for θ̇₁", sp.Eq(S.thetadot1, thetadot1)),
                         Step("substitute k (8)", eq25)),
                        SECTION)
    standard = sp.Eq(eq25.rhs, 1)
    out["standard_input"] = Derived(
        "standard_input", "The standard input yaw rate θ̇₁ = 1 in physical terms", standard,
        S.thetadot_t1, (Step("(25) with θ̇₁ = 1", standard),), "Results of computations")

    # Lateral launch velocity: the same angle of attack in launcher axes (θ = 0, dy/dt = (dy/dt)₁) and in
    # the report's axes (x along the velocity: dy/dt = 0, θ = θ₁).
    alpha = forces().alpha.subs(S.V, S.V_1)
    launcher_axes = alpha.subs({theta_t: 0, sp.diff(y_t, t): S.ydot_t1})
    velocity_axes = alpha.subs({sp.diff(y_t, t): 0, theta_t: S.theta1})
    same_angle = sp.Eq(velocity_axes, launcher_axes)
    lateral = sp.Eq(S.theta1, solve_unique(same_angle, S.theta1))
    out["lateral_velocity"] = Derived(
        "lateral_velocity", "Lateral launch velocity as an initial yaw angle", lateral, S.theta1,
        (Step("angle of attack at launch", sp.Eq(S.alpha, alpha)),
         Step("in launcher axes: the rocket along x (θ = 0), moving sideways at (dy/dt)₁",
              sp.Eq(S.alpha, launcher_axes)),
         Step("in the report's axes: x along the velocity (dy/dt = 0), θ = θ₁",
              sp.Eq(S.alpha, velocity_axes)),
         Step("the same physical angle: solve for θ₁", lateral)),
        SECTION)

    sets = initial_condition_sets()
    # In the report's order: θ₁, θ̇₁, ẏ₁, y₁.
    values = {"theta": S.theta1, "thetadot": S.thetadot1, "ydot": S.ydot1, "y": S.y1}
    unknowns = sp.Matrix(list(values.values()))
    for number in ("26", "27"):
        eq = sp.Eq(unknowns, sp.Matrix([sets[number][n] for n in values]))
        out[number] = Derived(
            number, f"Initial-condition set ({number})", eq, unknowns,
            (Step("(21)-(22) with B = 0 are linear and homogeneous; y₁ = ẏ₁ = 0 by the axes", eq),),
            SECTION)
    return out
