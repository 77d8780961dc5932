"""The cross flow and the gust as they act: forcing terms of (21)-(22), derived from the same forces.

The report treats the cross flow (36)-(42) and the gust (43) as instantaneous yaw-rate impulses at launch.
Within the same linear theory they are a lateral air velocity w where the rocket is.  The forces of
"The forces acting" depend on the rocket's velocity *relative to the air*, so w enters the angle of attack
of both the lift and the moment:

* ``air_angle_of_attack``: α = θ − (dy/dt − w)/V (linearised like the report's α);
* ``air_y_equation``, ``air_theta_equation``: (2) and (3) with that α;
* ``air_velocity_dimensionless``: w = ŵ (λ/2π) k^(1/4), the unit of speed of (12)-(13) with (9), so that
  (w/V) = ŵ/τ, and the transformation of (6)-(16) gives
* ``air_15``, ``air_16``: (15) and (16) with τ dy/dτ replaced by τ (dy/dτ − ŵ) (checked term by term
  against the report's (15), (16): the difference is +Kτŵ and −τŵ);
* ``air_21``, ``air_22``: (21) with −τŵ; (22) unchanged (lift and moment share α, so the forcing reaches
  the y-equation only through θ̈).

The two flows (the report's words, made equations):

* cross flow: w = θ_F V₁ in the aircraft's flow field, which moves with the aircraft at V₁; felt until the
  rocket has gained the distance C on the aircraft.  ``cross_flow_air_velocity``: ŵ = θ_F τ₁ (by (23));
  ``cross_flow_window``: τ_w = τ₁ + (4πC/λ)^(1/2) (the aircraft's dimensionless speed is τ₁, and the
  gap (τ − τ₁)²/2 reaches 2πC/λ; the same as k^(1/4) times the escape time (38));
  ``cross_flow_window_length``: the distance x − x₁ flown meanwhile;
* gust: w = v over a length G of the path, fixed in the air, from launch.  ``gust_air_velocity``:
  ŵ = (M/T)^(1/2) (2π/λ)^(1/2) v = τ₁ v/V₁; ``gust_window_length``: ℓ_w = 2πG/λ; ``gust_window``:
  τ_w = (τ₁² + 4πG/λ)^(1/2) by (20).

Outcomes (linearity in ŵ: with B = 0 and zero initial state the system is linear and homogeneous in
(state, ŵ)): ``cross_flow_deviation_window`` = 1000 θ_F τ₁ (y/x)_w, ``gust_dispersion_window`` = 1000 ŵ
(y/x)_w, where (y/x)_w is y/(x − x₁) at 36 for ŵ = 1 over the window; ``e_V_window`` the elasticity of
the former with the launching speed (C, λ, T/M fixed: the window in τ does not move) and
``cross_flow_dispersion_window`` = deviation × e_V,w × ΔV₁/V₁.

In the limit of a short window (``short_window_impulses``) the forcing is the impulse −τ₁ŵΔτ on θ̇ —
exactly (40) for the cross flow and the θ̇₁ of (43) for the gust (checked here, symbolically) — together with
the impulse +Kτ₁ŵΔτ on ẏ, the lateral lift of the flow itself (Kτŵ in (15)), which (41)-(43) leave out.
The report's formulas are this model's short-window limit without the lift; what they also leave out is the
time spent in the flow; :func:`window_system` is what the generated integrator advances inside the window (the report's
planar model, ŵ = 0, outside).
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from rocket_sym.symbolic.derived import Derived, Step, solve_unique
from rocket_sym.symbolic.dimensionless import derive_dimensionless, first_order_system
from rocket_sym.symbolic.dispersion import MILS_PER_RADIAN, derive_dispersion
from rocket_sym.symbolic.forces import forces
from rocket_sym.symbolic.initial import derive_initial
from rocket_sym.symbolic.linearise import linearise
from rocket_sym.symbolic.motion import speed
from rocket_sym.symbolic.quantities import S, t, tau, theta_t, theta_tau, y_t, y_tau
from rocket_sym.symbolic.scaling import derive_scaling, eliminate_C_M_alpha, to_dimensionless
from rocket_sym.symbolic.system import FirstOrderSystem

__all__ = ["derive_forcing", "window_system", "FORCING_ORDER", "window_formulas", "MODEL_NAME"]

MODEL_NAME = "window"
"""Registration name of the windowed model in :data:`rocket_sym.codegen.models.MODELS`."""

SECTION = "Beyond the report: cross flow and gust as forcing terms"

FORCING_ORDER = (
    "air_angle_of_attack", "air_y_equation", "air_theta_equation", "air_velocity_dimensionless",
    "air_15", "air_16", "air_21", "air_22",
    "cross_flow_air_velocity", "cross_flow_window", "cross_flow_window_length",
    "gust_air_velocity", "gust_window_length", "gust_window", "short_window_impulses",
    "cross_flow_deviation_window", "e_V_window", "cross_flow_dispersion_window", "gust_dispersion_window",
)
"""Ids of :func:`derive_forcing`, in order."""


def _positive_root_above(equation: sp.Eq, symbol, lower) -> sp.Expr:
    """The root of ``equation`` for ``symbol`` that exceeds ``lower`` (checked at sample values)."""
    roots = sp.solve(equation, symbol)
    sample = {s: sp.Rational(7, 5 + i) for i, s in enumerate(sorted(equation.free_symbols - {symbol}, key=str))}
    above = [r for r in roots if sp.N((r - lower).subs(sample)) > 0]
    if len(above) != 1:
        raise ArithmeticError(f"expected one root of {equation} above {lower}, got {roots}")
    return sp.simplify(above[0])


@lru_cache(maxsize=None)
def _derive() -> tuple[dict[str, Derived], FirstOrderSystem]:
    f = forces()
    M, I, V = S.M, S.I, S.V
    ydot_t = sp.diff(y_t, t)
    relative = ydot_t - S.w
    out: dict[str, Derived] = {}

    # The angle of attack is measured from the velocity relative to the air: (V, dy/dt − w).
    path_in_air = sp.atan(relative / V)
    alpha_w = linearise(theta_t - path_in_air, [theta_t, ydot_t, S.w])
    if sp.expand(alpha_w - f.alpha.xreplace({ydot_t: relative})) != 0:
        raise ArithmeticError(f"air angle of attack {alpha_w} is not the report's α with dy/dt − w")
    out["air_angle_of_attack"] = Derived(
        "air_angle_of_attack", "Angle of attack in a lateral air velocity w", sp.Eq(S.alpha, alpha_w),
        S.alpha,
        (Step("axis angle minus the angle of the velocity relative to the air", sp.Eq(S.alpha, theta_t - path_in_air)),
         Step("first order in θ, dy/dt/V and w/V", sp.Eq(S.alpha, alpha_w))),
        SECTION)

    lift_w = f.lift.xreplace({ydot_t: relative})
    static_w = f.static_moment.xreplace({ydot_t: relative})
    eq2 = sp.Eq(M * sp.diff(y_t, t, 2), f.thrust_y + lift_w)
    out["air_y_equation"] = Derived(
        "air_y_equation", "y-equation (2) in a lateral air velocity", eq2, sp.diff(y_t, t, 2),
        (Step("Newton's law along y: thrust, and the lift at the air-relative α", eq2),), SECTION)
    moments = static_w + f.jet_damping_moment + f.thrust_offset_moment
    eq3 = sp.Eq(I * sp.diff(theta_t, t, 2) - static_w - f.jet_damping_moment, f.thrust_offset_moment)
    out["air_theta_equation"] = Derived(
        "air_theta_equation", "θ-equation (3) in a lateral air velocity", eq3, sp.diff(theta_t, t, 2),
        (Step("I d²θ/dt² = the moments, the static one at the air-relative α",
              sp.Eq(I * sp.diff(theta_t, t, 2), moments)),
         Step("arranged as (3)", eq3)),
        SECTION)

    scaling = derive_scaling()
    k_lambda = scaling["8"].equation.rhs
    unit_speed = S.lambda_ / (2 * sp.pi) * S.k ** sp.Rational(1, 4)
    w_def = sp.Eq(S.w, S.w_hat * unit_speed)
    out["air_velocity_dimensionless"] = Derived(
        "air_velocity_dimensionless", "Dimensionless air velocity ŵ", w_def, S.w,
        (Step("the speed unit of (12)-(13) with (9): lengths in λ/2π, times in k^(-1/4)", w_def),
         Step("with V = Tt/M and τ = k^(1/4)t, w/V = ŵ/τ (as (dy/dt)/V = ẏ/τ)",
              sp.Eq(S.w / speed(), sp.simplify((w_def.rhs / speed()).subs(t, tau / S.k ** sp.Rational(1, 4))
                                               .subs(S.k, k_lambda)))),),
        SECTION)

    # (6)-(16) again, with the air velocity: the same transformation as rocket_sym.symbolic.scaling.
    ydot, yddot = sp.diff(y_tau, tau), sp.diff(y_tau, tau, 2)
    thdot, thddot = sp.diff(theta_tau, tau), sp.diff(theta_tau, tau, 2)

    def dimensionless(eq, divisor, target):
        e = sp.Eq(eq.lhs / divisor, sp.expand(eq.rhs.subs(V, speed()) / divisor))
        e = to_dimensionless(e).subs(S.w, w_def.rhs)
        solved = sp.expand(solve_unique(e, target).subs(S.k, k_lambda))
        return sp.expand(eliminate_C_M_alpha(solved))

    y_acc = dimensionless(eq2, M, yddot)
    theta_acc = dimensionless(sp.Eq(I * sp.diff(theta_t, t, 2), moments), I, thddot)
    K_of_15 = next(s.expr.rhs for s in scaling["15"].steps if isinstance(s.expr, sp.Eq) and s.expr.lhs == S.K)
    planar15 = solve_unique(scaling["15"].equation, yddot).subs(S.K, K_of_15)
    planar16 = solve_unique(scaling["16"].equation, thddot).subs(
        {S.J: scaling["18"].equation.rhs, S.B: scaling["19"].equation.rhs})
    extra15 = sp.simplify(y_acc - planar15)
    extra16 = sp.simplify(theta_acc - planar16)
    if sp.simplify(extra15 - K_of_15 * tau * S.w_hat) != 0 or sp.simplify(extra16 + tau * S.w_hat) != 0:
        raise ArithmeticError(f"air forcing terms {extra15}, {extra16} are not +Kτŵ and −τŵ")
    eq15 = sp.Eq(yddot, theta_tau + S.K * (tau**2 * theta_tau - tau * (ydot - S.w_hat)))
    eq16 = sp.Eq(thddot + S.J * thdot, -tau**2 * theta_tau + tau * (ydot - S.w_hat) + S.B)
    for key, eq, target, change, extra, meaning in (
            ("15", eq15, yddot, "(6) with the air, changed to τ, y′, k (8) and C_Mα (5)", extra15,
             "= K τ ŵ: the lateral lift of the flow itself"),
            ("16", eq16, thddot, "(7) with the air, changed the same way", extra16, "= −τ ŵ: the moment of the flow")):
        out[f"air_{key}"] = Derived(
            f"air_{key}", f"({key}) in a lateral air velocity", eq, target,
            (Step(f"{change}: minus the report's ({key})", sp.Eq(sp.Symbol("difference"), extra)),
             Step(meaning, eq)),
            SECTION)
    d21 = sp.Eq(eq16.lhs, eq16.rhs)
    tau_ydot = solve_unique(eq16, ydot) * tau
    substituted = sp.expand(eq15.rhs).subs(tau * ydot, sp.expand(tau_ydot))
    arranged = theta_tau - S.K * (thddot + S.J * thdot - S.B)
    if sp.expand(substituted - arranged) != 0:
        raise ArithmeticError(f"(22) with the air is not unchanged: {substituted}")
    out["air_21"] = Derived("air_21", "(21) in a lateral air velocity", d21, thddot,
                            (Step("(16) with the air, primes dropped", d21),), SECTION)
    out["air_22"] = Derived(
        "air_22", "(22) in a lateral air velocity (unchanged)", sp.Eq(yddot, arranged), yddot,
        (Step("τ(dy/dτ − ŵ) from (21) with the air, substituted in (15) with the air",
              sp.Eq(yddot, substituted)),
         Step("the ŵ terms cancel: (22) as printed", sp.Eq(yddot, arranged))),
        SECTION)

    # The flows.  Cross flow: w = θ_F V₁; V₁ from (23).
    initial = derive_initial()
    V1_k = initial["23"].equation.rhs
    w_hat_of = solve_unique(w_def, S.w_hat)
    cross = sp.simplify(w_hat_of.subs(S.w, S.theta_F * S.V_1).subs(S.V_1, V1_k))
    out["cross_flow_air_velocity"] = Derived(
        "cross_flow_air_velocity", "Cross flow as a dimensionless air velocity", sp.Eq(S.w_hat, cross),
        S.w_hat,
        (Step("w = θ_F V₁ (the flow inclination θ_F at the aircraft's speed V₁)",
              sp.Eq(S.w_hat, w_hat_of.subs(S.w, S.theta_F * S.V_1))),
         Step("V₁ from (23)", sp.Eq(S.w_hat, cross))),
        SECTION)

    x_of = derive_dimensionless()["20"].equation.rhs
    aircraft_speed = sp.simplify(sp.Rational(1) * (2 * sp.pi / S.lambda_) * S.k ** sp.Rational(-1, 4) * V1_k)
    if aircraft_speed != S.tau1:
        raise ArithmeticError(f"the aircraft's dimensionless speed is {aircraft_speed}, not τ₁")
    gap = x_of - x_of.subs(tau, S.tau1) - aircraft_speed * (tau - S.tau1)
    escape = sp.Eq(gap, 2 * sp.pi * S.C / S.lambda_)
    tau_C = _positive_root_above(escape, tau, S.tau1)
    dt38 = derive_dispersion()["38"].equation.rhs
    from_38 = sp.simplify((S.k ** sp.Rational(1, 4) * dt38).subs(S.k, k_lambda))
    if sp.simplify(tau_C - S.tau1 - from_38) != 0:
        raise ArithmeticError(f"cross-flow window {tau_C} disagrees with (38): Δτ = {from_38}")
    out["cross_flow_window"] = Derived(
        "cross_flow_window", "End of the cross flow", sp.Eq(S.tau_w, tau_C), S.tau_w,
        (Step("the aircraft flies at V₁: dimensionless speed (2π/λ)k^(-1/4)V₁ = τ₁ by (23)",
              sp.Eq(sp.Symbol("u_A"), aircraft_speed)),
         Step("the rocket's gain on the aircraft, x(τ) − x₁ − τ₁(τ − τ₁), reaches 2πC/λ", escape),
         Step("solve (τ > τ₁); Δτ = k^(1/4) Δt of (38)", sp.Eq(S.tau_w, tau_C))),
        SECTION)
    ell_C = sp.simplify(sp.expand(x_of.subs(tau, tau_C) - x_of.subs(tau, S.tau1)))
    out["cross_flow_window_length"] = Derived(
        "cross_flow_window_length", "Distance flown in the cross flow", sp.Eq(S.ell_w, ell_C), S.ell_w,
        (Step("x(τ_w) − x₁ by (20)", sp.Eq(S.ell_w, ell_C)),), SECTION)

    tau1_of_V1 = initial["tau1"].equation.rhs
    gust = sp.simplify(w_hat_of.subs(S.w, S.v).subs(S.k, k_lambda))
    if sp.simplify(gust - tau1_of_V1 * S.v / S.V_1) != 0:
        raise ArithmeticError(f"gust ŵ {gust} is not τ₁ v/V₁")
    out["gust_air_velocity"] = Derived(
        "gust_air_velocity", "Gust as a dimensionless air velocity", sp.Eq(S.w_hat, gust), S.w_hat,
        (Step("w = v, k from (8)", sp.Eq(S.w_hat, gust)),
         Step("= τ₁ v/V₁ by (24)", sp.Eq(S.w_hat, S.tau1 * S.v / S.V_1))),
        SECTION)
    ell_G = 2 * sp.pi * S.G / S.lambda_
    out["gust_window_length"] = Derived(
        "gust_window_length", "Distance flown in the gust", sp.Eq(S.ell_w, ell_G), S.ell_w,
        (Step("the gust is fixed in the air (the axes move with the air): G in units of λ/2π, (13)",
              sp.Eq(S.ell_w, ell_G)),), SECTION)
    tau_G = _positive_root_above(sp.Eq(x_of - x_of.subs(tau, S.tau1), ell_G), tau, S.tau1)
    out["gust_window"] = Derived(
        "gust_window", "End of the gust", sp.Eq(S.tau_w, tau_G), S.tau_w,
        (Step("x(τ) − x₁ = 2πG/λ by (20)", sp.Eq(S.tau_w, tau_G)),), SECTION)

    # Short windows: integrated over Δτ → 0 from a state at rest, the forcing gives θ̇ the impulse −τ₁ŵΔτ
    # — (40) and (43)'s θ̇₁ — and ẏ the impulse +Kτ₁ŵΔτ (the lift of the flow), which (41)/(43) leave out.
    planar = first_order_system()
    rest = {**{s_: 0 for s_ in planar.states}, S.B: 0}
    dtau, s_ = sp.Symbol("Delta_tau", positive=True), sp.Symbol("s", positive=True)
    forcing_rhs = _rhs(out, planar)
    jumps = [sp.series(sp.integrate(forcing_rhs[i].subs(rest).subs(tau, S.tau1 + s_), (s_, 0, dtau)), dtau, 0, 2)
             .removeO() for i in (1, 3)]
    impulses = sp.Eq(sp.Matrix([S.ydot1, S.thetadot1]), sp.Matrix(jumps).subs(dtau, tau_C - S.tau1))
    out["short_window_impulses"] = Derived(
        "short_window_impulses", "A short window as impulses on ẏ and θ̇", impulses,
        sp.Matrix([S.ydot1, S.thetadot1]),
        (Step("(21)-(22) with the air from rest, integrated over a window Δτ → 0 (first order)",
              sp.Eq(sp.Matrix([S.ydot1, S.thetadot1]), sp.Matrix(jumps))),
         Step("the cross flow's Δτ = (4πC/λ)^(1/2): θ̇₁ is (40) (with the sign), ẏ₁ = −Kθ̇₁ is the lateral "
              "lift of the flow, left out of (41)-(43)", impulses)),
        SECTION)
    dispersion = derive_dispersion()
    impulse_C = -sp.simplify(impulses.rhs[1].subs(S.w_hat, cross))
    if sp.simplify(impulse_C - dispersion["40"].equation.rhs) != 0:
        raise ArithmeticError(f"short-window cross-flow impulse {impulse_C} is not (40)")
    dtau_G = sp.series(tau_G.subs(S.G, sp.Symbol("eps", positive=True) * S.G), sp.Symbol("eps", positive=True),
                       0, 2).removeO().subs(sp.Symbol("eps", positive=True), 1) - S.tau1
    impulse_G = sp.simplify((S.tau1 * gust * dtau_G).subs(S.tau1, tau1_of_V1))
    if sp.simplify(impulse_G - dispersion["gust_yaw_rate"].equation.rhs) != 0:
        raise ArithmeticError(f"short-window gust impulse {impulse_G} is not (43)'s θ̇₁")

    unit = S.y_over_x_w
    dev = sp.Eq(S.deviation_mils, MILS_PER_RADIAN * cross * unit)
    out["cross_flow_deviation_window"] = Derived(
        "cross_flow_deviation_window", "Deviation due to cross flow, as it acts", dev, S.deviation_mils,
        (Step("the short-window limit: −τ₁ŵΔτ on θ̇ is (40), so (41) is this model's first term",
              sp.Eq(S.thetadot1, impulse_C)),
         Step("linear in ŵ (B = 0, zero initial state): (y/x)_w of ŵ = 1 over the window, times ŵ", dev)),
        SECTION)
    Y = sp.Function("Y_w", positive=True)(S.tau1)
    deviation_of_tau1 = dev.rhs.subs(unit, Y)
    elasticity = sp.simplify(sp.diff(sp.log(deviation_of_tau1), S.tau1) * S.tau1)
    in_symbols = elasticity.subs(sp.Derivative(Y, S.tau1), S.dy_over_x_w_dtau1).subs(Y, unit)
    e_V = sp.Eq(S.e_V_w, in_symbols)
    out["e_V_window"] = Derived(
        "e_V_window", "Slope of the windowed cross-flow deviation with the launching speed", e_V, S.e_V_w,
        (Step("τ₁ ∝ V₁ (24); with C, λ, T/M fixed the window Δτ = (4πC/λ)^(1/2) does not move",
              sp.Eq(S.tau_w - S.tau1, tau_C - S.tau1)),
         Step("e_V,w = d ln(deviation)/d ln τ₁ with (y/x)_w = Y_w(τ₁)", sp.Eq(S.e_V_w, elasticity)),
         Step("in the slope of (y/x)_w", e_V)),
        SECTION)
    m = sp.Eq(S.m_mils, dev.rhs * S.e_V_w * S.dV1_over_V1)
    out["cross_flow_dispersion_window"] = Derived(
        "cross_flow_dispersion_window", "Dispersion due to cross flow, as it acts", m, S.m_mils,
        (Step("the variation of the deviation with V₁, as cross_flow_dispersion_general", m),), SECTION)
    gust_m = sp.Eq(S.m_mils, MILS_PER_RADIAN * gust * unit)
    out["gust_dispersion_window"] = Derived(
        "gust_dispersion_window", "Dispersion due to a gust, as it acts", gust_m, S.m_mils,
        (Step("the short-window limit −τ₁ŵΔτ is (43)'s θ̇₁", sp.Eq(S.thetadot1, impulse_G)),
         Step("linear in ŵ", gust_m)),
        SECTION)

    rhs = forcing_rhs
    if any(sp.expand(a.subs(S.w_hat, 0) - b) != 0 for a, b in zip(rhs, planar.rhs)):
        raise ArithmeticError("the windowed model with ŵ = 0 is not the planar model")
    system = FirstOrderSystem(MODEL_NAME, tau, planar.states, (*planar.parameters, S.w_hat), rhs, planar.x)
    return {key: out[key] for key in FORCING_ORDER}, system


def _rhs(out: dict[str, Derived], planar: FirstOrderSystem) -> tuple[sp.Expr, ...]:
    """d/dτ (y, ẏ, θ, θ̇) from (21) and (22) with the air, in the planar model's state symbols."""
    ydot, yddot = sp.diff(y_tau, tau), sp.diff(y_tau, tau, 2)
    thdot, thddot = sp.diff(theta_tau, tau), sp.diff(theta_tau, tau, 2)
    y, yd, th, thd = planar.states
    as_states = {thddot: sp.Symbol("_thddot"), yddot: sp.Symbol("_yddot"), thdot: thd, ydot: yd,
                 theta_tau: th, y_tau: y}
    theta_rhs = solve_unique(out["air_21"].equation, thddot)
    y_rhs = solve_unique(out["air_22"].equation, yddot).subs(thddot, theta_rhs)
    return tuple(sp.expand(e.subs(as_states)) for e in (yd, y_rhs, thd, theta_rhs))


def derive_forcing() -> dict[str, Derived]:
    """The air-velocity forcing of (21)-(22) and the cross-flow and gust windows, as :class:`Derived`.

    Returns
    -------
    dict of str to Derived
        Keys :data:`FORCING_ORDER`.

    Examples
    --------
    >>> from rocket_sym.symbolic.forcing import derive_forcing
    >>> derive_forcing()["cross_flow_air_velocity"].equation
    Eq(w_hat, tau1*theta_F)
    """
    return dict(_derive()[0])


def window_system() -> FirstOrderSystem:
    """The first-order system (20)-(22) with the air velocity ŵ as a fourth parameter.

    Inside a cross flow or a gust ŵ is its dimensionless air velocity; outside ŵ = 0 and the system is the
    report's planar model (checked).

    Returns
    -------
    FirstOrderSystem
        States ``y, ydot, theta, thetadot``; parameters ``K, J, B, w_hat``.

    Examples
    --------
    >>> from rocket_sym.symbolic.forcing import window_system
    >>> window_system().rhs[3]
    B - J*thetadot - tau**2*theta - tau*w_hat + tau*ydot
    """
    return _derive()[1]


def window_formulas() -> dict[str, sp.Expr]:
    """The closed-form pieces the numeric side evaluates: ŵ and ℓ_w of each flow, the outcomes.

    Returns
    -------
    dict of str to sympy.Expr
        ``cross_flow_w_hat`` (θ_F, τ₁), ``cross_flow_window_length`` (C, λ, τ₁), ``gust_w_hat`` (M, T, λ, v),
        ``gust_window_length`` (G, λ), ``cross_flow_deviation_window``, ``cross_flow_dispersion_window``,
        ``gust_dispersion_window`` (mils, of ``y_over_x_w`` and the rest).
    """
    d = derive_forcing()
    return {
        "cross_flow_w_hat": d["cross_flow_air_velocity"].equation.rhs,
        "cross_flow_window_length": d["cross_flow_window_length"].equation.rhs,
        "gust_w_hat": d["gust_air_velocity"].equation.rhs,
        "gust_window_length": d["gust_window_length"].equation.rhs,
        "cross_flow_deviation_window": d["cross_flow_deviation_window"].equation.rhs,
        "cross_flow_dispersion_window": d["cross_flow_dispersion_window"].equation.rhs,
        "gust_dispersion_window": d["gust_dispersion_window"].equation.rhs,
    }
