"""The dispersion formulas of "Interpretation of results", equations (31)-(43), derived.

Off-axis thrust and roll (unnumbered in the report):

* ``roll_angular_impulse``: a thrust moment M_T rolling at Ω acts in the yaw plane as M_T sin Ωt; its
  angular impulse H = M_T (1 − cos Ωt)/Ω lies between 0 and 2 M_T/Ω, with mean M_T/Ω over a random time
  (the report's "most probable value"; the arcsine law makes 0 and 2M_T/Ω the most probable,
  :mod:`rocket_sym.symbolic.roll_impulse`);
* ``roll_reduction``: the unrolled impulse M_T t_r over the most probable rolled one, R_Ω = Ω t_r (the
  report's "factor of 50 to 100 at 50 to 100 rad/s" is t_r = 1 s);
* ``yaw_frequency_in_flight``: the yaw angular frequency of (4) with V = Tt/M (1) is ω = k^(1/2) t, that is
  ω/k^(1/4) = τ (the resonance to avoid is Ω ≈ ω);
* ``flight_time``: the physical time to fly x − x₁ = ℓ (units of λ/2π), from (20) and (9).

Weathercocking: (31) from the weighted-average reading of y/x; (32) from lift = W′; (33) from the balance of
forces normal to the airplane's path; ``aircraft_angle_of_attack`` (32) with (33) substituted; (34) by logarithmic differentiation of (32); (35) by substituting
(34) in (31).

Initial yaw rate: (36) from (4) with the cross-flow angle θ_F as the angle of attack at launch; (37) with
(5); (38) from C = ½ (T/M) Δt²; (39) (unnumbered in this copy, between (38) and (40)) = (37) × Δt;
(40) with (24) and (25); (41) by linearity in θ̇₁ (27); ``cross_flow_dispersion_general`` the variation
of (41) with the launching speed (the slope of figure 13 as an elasticity e_V); (42) with the report's
"safer assumption" e_V = 1; (43) the same argument for a gust of length G and lateral speed v
(θ_F = v/V₁ for a time G/V₁).

Angles are in radians; mils are 1000 × radians, as in the report.
"""

from __future__ import annotations


import sympy as sp

from rocket_sym.errors import DerivationError
from rocket_sym.symbolic.derived import Derived, Step, derivation_records, solve_unique
from rocket_sym.symbolic.dimensionless import derive_dimensionless
from rocket_sym.symbolic.forces import forces
from rocket_sym.symbolic.initial import derive_initial
from rocket_sym.symbolic.motion import derive_motion
from rocket_sym.symbolic.quantities import S, t, tau, theta_t
from rocket_sym.symbolic.scaling import eliminate_C_M_alpha, k_definition
from rocket_sym.symbolic.yaw import derive_yaw, yaw_angular_frequency

__all__ = ["derive_dispersion", "DISPERSION_ORDER", "MILS_PER_RADIAN"]

MILS_PER_RADIAN = 1000
"""The report's mil: a thousandth of a radian (m = 1,000 × angle in (31), (35), (41)-(43))."""

DISPERSION_ORDER = (
    "off_axis_thrust_error", "roll_angular_impulse", "roll_reduction", "off_axis_thrust_rolled", "yaw_frequency_in_flight", "flight_time",
    "31", "32", "33", "aircraft_angle_of_attack", "34", "35",
    "36", "37", "38", "39", "40", "41", "cross_flow_dispersion_general", "42", "gust_yaw_rate", "43",
    "yaw_rate_deviation",
)
"""Ids of :func:`derive_dispersion`, in the report's order."""

OFF_AXIS = "Interpretation of results: off-axis thrust"
WEATHERCOCKING = "Weathercocking errors"
YAW_RATE = "Errors arising from initial yaw rate"


def _positive_root(equation: sp.Eq, symbol: sp.Symbol) -> sp.Expr:
    """The one root of ``equation`` for a ``positive=True`` symbol (solve keeps only positive roots)."""
    roots = sp.solve(equation, symbol)
    if len(roots) != 1:
        raise DerivationError(f"expected one positive root for {symbol}, got {roots}")
    return roots[0]


def _roll() -> dict[str, Derived]:
    out = {}
    unit_case = sp.Eq(S.deviation_mils, MILS_PER_RADIAN * S.y_over_x)
    scaled = sp.Eq(S.deviation_mils, MILS_PER_RADIAN * S.y_over_x * S.B)
    out["off_axis_thrust_error"] = Derived(
        "off_axis_thrust_error", "Error from off-axis thrust without roll", scaled, S.deviation_mils,
        (Step("the case B = 1 of the tables, y/x in mils", unit_case),
         Step("(21)-(22) are linear in B: y for B is B times y for B = 1", scaled)),
        OFF_AXIS)
    s = sp.Symbol("s", positive=True)
    moment = S.M_T * sp.sin(S.Omega * s)
    impulse = sp.integrate(moment, (s, 0, t))
    impulse = sp.simplify(impulse)
    period = 2 * sp.pi / S.Omega
    # 1 − cos Ωt ranges over [0, 2]: the extremes of the impulse are at cos Ωt = 1 and cos Ωt = −1.
    c = sp.Symbol("c", real=True)
    bounded = impulse.subs(sp.cos(S.Omega * t), c)
    smallest, largest = sp.simplify(bounded.subs(c, 1)), sp.simplify(bounded.subs(c, -1))
    mean = sp.simplify(sp.integrate(impulse, (t, 0, period)) / period)
    if mean != S.M_T / S.Omega or largest != 2 * S.M_T / S.Omega or smallest != 0:
        raise DerivationError(f"roll impulse: mean {mean}, extremes {smallest}, {largest}")
    eq = sp.Eq(S.H_T, impulse)
    out["roll_angular_impulse"] = Derived(
        "roll_angular_impulse", "Angular impulse of a rolling thrust moment", eq, S.H_T,
        (Step("the thrust moment, rolling at Ω, acts in the yaw plane as M_T sin Ωt",
              moment.subs(s, t)),
         Step("angular impulse: the time integral from the start of roll", eq),
         Step("1 − cos Ωt ∈ [0, 2]: the impulse ranges from 0 to 2M_T/Ω",
              largest),
         Step("smallest value", smallest),
         Step("mean over a random time (one roll period): M_T/Ω (the report's \"most probable\" value; "
              "it is the mean, see roll_impulse_distribution)",
              mean)),
        OFF_AXIS)

    unrolled = sp.integrate(S.M_T, (s, 0, S.t_ref))
    reduction = sp.simplify(unrolled / mean)
    eq = sp.Eq(S.roll_reduction, reduction)
    out["roll_reduction"] = Derived(
        "roll_reduction", "Reduction of the off-axis-thrust error by roll", eq, S.roll_reduction,
        (Step("without roll the moment acts in one direction for the time t_r",
              unrolled),
         Step("ratio to the most probable rolled impulse M_T/Ω", eq),
         Step("at least (against the largest rolled impulse 2M_T/Ω)",
              sp.simplify(unrolled / largest))),
        OFF_AXIS)

    # The error is the drift the thrust moment's angular impulse produces, linear in that impulse.
    scaled_by_impulse = scaled.rhs * mean / unrolled
    if sp.simplify(scaled_by_impulse - scaled.rhs / reduction) != 0:
        raise DerivationError("rolled off-axis error is not the unrolled one over R_Ω")
    rolled = sp.Eq(S.deviation_mils, scaled.rhs / S.roll_reduction)
    out["off_axis_thrust_rolled"] = Derived(
        "off_axis_thrust_rolled", "Error from off-axis thrust with roll (most probable)", rolled,
        S.deviation_mils,
        (Step("the drift is linear in the angular impulse: scale by rolled/unrolled impulse",
              sp.Eq(S.deviation_mils, scaled_by_impulse)),
         Step("= the unrolled error over R_Ω", rolled)),
        OFF_AXIS)

    omega = yaw_angular_frequency()
    speed = derive_motion()["1"].equation.rhs
    in_flight = sp.simplify(omega.subs(S.V, speed))
    k_form = sp.simplify(sp.sqrt(S.k) * t)
    if sp.simplify(in_flight - k_form.subs(S.k, k_definition())) != 0:
        raise DerivationError(f"yaw frequency in flight {in_flight} is not k^(1/2) t")
    tau_form = sp.simplify((k_form / S.k ** sp.Rational(1, 4)).subs(t, tau / S.k ** sp.Rational(1, 4)))
    eq = sp.Eq(S.omega, k_form)
    out["yaw_frequency_in_flight"] = Derived(
        "yaw_frequency_in_flight", "Yaw angular frequency along the flight", eq, S.omega,
        (Step("frequency of (4) with frozen coefficients", sp.Eq(S.omega, omega)),
         Step("V = Tt/M (1)", sp.Eq(S.omega, in_flight)),
         Step("= k^(1/2) t with k from (8)", eq),
         Step("in units of k^(1/4): the dimensionless yaw frequency is τ",
              sp.Eq(S.omega / S.k ** sp.Rational(1, 4), tau_form))),
        OFF_AXIS)

    x_of_tau = derive_dimensionless()["20"].equation.rhs
    end = _positive_root(sp.Eq(x_of_tau - x_of_tau.subs(tau, S.tau1), S.ell), tau)
    flight = sp.simplify((end - S.tau1) / S.k ** sp.Rational(1, 4))
    eq = sp.Eq(S.t_flight, flight)
    out["flight_time"] = Derived(
        "flight_time", "Time to fly x − x₁ = ℓ", eq, S.t_flight,
        (Step("x = τ²/2 (20): τ at x − x₁ = ℓ", sp.Eq(tau, end)),
         Step("t = τ k^(-1/4) (9)", eq)),
        OFF_AXIS)
    return out


def _weathercocking() -> dict[str, Derived]:
    out = {}
    # (31): angles from the pointing direction.  The velocity is α_A below it, so θ₁ = α_A, and the
    # impact point lies the fraction y/x of θ₁ from the velocity (the weighted-average reading of y/x).
    psi = -S.alpha_A + S.y_over_x * S.alpha_A
    variation = sp.diff(psi, S.alpha_A) * S.Delta_alpha_A
    m31 = sp.Mul(MILS_PER_RADIAN, 1 - S.y_over_x, S.Delta_alpha_A, evaluate=False)  # as printed
    if sp.expand(m31 + MILS_PER_RADIAN * variation) != 0:
        raise DerivationError(f"(31): {m31} is not the derived -1000 × {variation}")
    eq31 = sp.Eq(S.m_mils, m31)
    out["31"] = Derived(
        "31", "Weathercocking dispersion", eq31, S.m_mils,
        (Step("impact direction from the pointing direction: velocity at −α_A, θ₁ = α_A, impact at "
              "(y/x)θ₁ from the velocity", sp.Eq(S.psi, psi)),
         Step("the systematic part is taken out by the sight; a variation Δα_A moves the impact by",
              variation),
         Step("in mils (1000 × radians), as a magnitude (0 ≤ y/x ≤ 1)", eq31)),
        WEATHERCOCKING)

    # (32): the airplane's lift, linear in its angle of attack like the rocket's, balances W′.
    f = forces()
    per_alpha = sp.simplify(f.lift / f.alpha)
    lift_A = per_alpha.subs({S.C_N_alpha: S.C_N_alpha_A, S.A: S.S, S.V: S.V_A}) * S.alpha_A
    balance = sp.Eq(lift_A, S.W_prime)
    eq32 = sp.Eq(S.alpha_A, solve_unique(balance, S.alpha_A))
    out["32"] = Derived(
        "32", "Angle of attack of the airplane", eq32, S.alpha_A,
        (Step("airplane lift, as the rocket's: C_Nα_A ρ_a V_A² S α_A / 2", sp.Eq(S.L_A, lift_A)),
         Step("balanced flight: lift = W′", balance),
         Step("solve for α_A", eq32)),
        WEATHERCOCKING)

    # (33): normal to the flight path, lift − W cos δ = (W/g) a (a: normal acceleration, pull-out > 0).
    newton = sp.Eq(S.L_A - S.W * sp.cos(S.delta), S.W / S.g * S.a)
    lift_needed = solve_unique(newton, S.L_A)
    eq33 = sp.Eq(S.W_prime, sp.factor(lift_needed, S.W))
    out["33"] = Derived(
        "33", "Effective weight", eq33, S.W_prime,
        (Step("Newton normal to the path in a dive at δ with normal acceleration a", newton),
         Step("the lift that W′ stands for", sp.Eq(S.L_A, lift_needed)),
         Step("W′ = W(cos δ + a/g)", eq33)),
        WEATHERCOCKING)

    # (32) with (33): α_A from the airplane's data, the form a rocket file's [aircraft] table is evaluated by.
    from_data = eq32.rhs.subs(S.W_prime, eq33.rhs)
    eq_data = sp.Eq(S.alpha_A, from_data)
    out["aircraft_angle_of_attack"] = Derived(
        "aircraft_angle_of_attack", "Angle of attack of the airplane from its data", eq_data, S.alpha_A,
        (Step("(32)", eq32), Step("W′ from (33)", eq_data)),
        WEATHERCOCKING)

    # (34): logarithmic differentiation of (32) in W′, ρ_a and V_A.
    log_alpha = sp.expand_log(sp.log(eq32.rhs), force=True)
    relative = {S.W_prime: S.dW_over_W, S.rho_a: S.drho_over_rho, S.V_A: S.dV_A_over_V_A}
    differential = sp.Add(*[sp.diff(log_alpha, q) * q * rel for q, rel in relative.items()])
    eq34 = sp.Eq(S.Delta_alpha_A / S.alpha_A, sp.collect(sp.expand(differential), list(relative.values())))
    out["34"] = Derived(
        "34", "Variation of the airplane's angle of attack", eq34, S.Delta_alpha_A,
        (Step("ln α_A from (32)", sp.Eq(sp.log(S.alpha_A), log_alpha)),
         Step("Δα_A/α_A = Σ ∂ln α_A/∂ln q · Δq/q for q = W′, ρ_a, V_A", eq34)),
        WEATHERCOCKING)

    delta = solve_unique(eq34, S.Delta_alpha_A)
    eq35 = sp.Eq(S.m_mils, eq31.rhs.subs(S.Delta_alpha_A, delta))
    out["35"] = Derived(
        "35", "Weathercocking dispersion from the flight conditions", eq35, S.m_mils,
        (Step("Δα_A from (34)", sp.Eq(S.Delta_alpha_A, delta)),
         Step("substitute in (31)", eq35)),
        WEATHERCOCKING)
    return out


def _yaw_rate() -> dict[str, Derived]:
    out = {}
    eq4 = derive_yaw()["4"].equation
    acceleration = solve_unique(eq4, sp.diff(theta_t, t, 2))
    at_launch = acceleration.subs({theta_t: S.theta_F, S.V: S.V_1})
    eq36 = sp.Eq(S.thetaddot_t1, at_launch)
    out["36"] = Derived(
        "36", "Initial yaw acceleration in a cross flow", eq36, S.thetaddot_t1,
        (Step("(4) solved for d²θ/dt²", sp.Eq(sp.diff(theta_t, t, 2), acceleration)),
         Step("at launch (V = V₁) with the cross-flow angle θ_F as angle of attack", eq36)),
        YAW_RATE)

    signed = eliminate_C_M_alpha(at_launch)
    eq37 = sp.Eq(S.thetaddot_t1, sp.factor(-signed))
    out["37"] = Derived(
        "37", "Initial yaw acceleration with λ", eq37, S.thetaddot_t1,
        (Step("C_Mα from (5)", sp.Eq(S.thetaddot_t1, signed)),
         Step("without regard to sign", eq37)),
        YAW_RATE)

    # (38): launched at the airplane's speed, the rocket gains on it at T/M (1): C = ½ (T/M) Δt².
    s = sp.Symbol("s", positive=True)
    relative_speed = (derive_motion()["1"].equation.rhs).subs(t, s)
    gained = sp.integrate(relative_speed, (s, 0, S.Delta_t))
    escape = sp.Eq(S.C, gained)
    eq38 = sp.Eq(S.Delta_t, _positive_root(escape, S.Delta_t))
    out["38"] = Derived(
        "38", "Time to escape the cross flow", eq38, S.Delta_t,
        (Step("speed gained on the airplane s seconds after firing, at the acceleration T/M of (1)",
              relative_speed),
         Step("distance C gained in Δt", escape),
         Step("solve for Δt", eq38)),
        YAW_RATE)

    rate = sp.simplify(eq37.rhs * eq38.rhs)
    eq39 = sp.Eq(S.thetadot_t1, rate)
    out["39"] = Derived(
        "39", "Initial yaw rate from a cross flow (unnumbered in this copy)", eq39, S.thetadot_t1,
        (Step("the acceleration (37) acts for the escape time (38)", eq39),), YAW_RATE)

    initial = derive_initial()
    factor = sp.diff(initial["25"].equation.rhs, S.thetadot_t1)
    V1 = initial["24"].equation.rhs
    dimensionless = factor * rate
    eq40 = sp.Eq(S.thetadot1, sp.simplify(dimensionless.subs(S.V_1, V1)))
    out["40"] = Derived(
        "40", "Dimensionless initial yaw rate from a cross flow", eq40, S.thetadot1,
        (Step("(25): θ̇₁ = (λM/(2πT))^(1/2) dθ/dt|₁", sp.Eq(S.thetadot1, dimensionless)),
         Step("V₁ from (24)", eq40)),
        YAW_RATE)

    linear = sp.Eq(S.deviation_mils, MILS_PER_RADIAN * S.y_over_x * S.thetadot1)
    eq41 = sp.Eq(S.deviation_mils, linear.rhs.subs(S.thetadot1, eq40.rhs))
    out["41"] = Derived(
        "41", "Deviation due to cross flow", eq41, S.deviation_mils,
        (Step("linearity in θ̇₁ (27): y/x of the case θ̇₁ = 1 times θ̇₁, in mils", linear),
         Step("θ̇₁ from (40)", eq41)),
        YAW_RATE)

    # Dispersion: the variation of (41) with the launching speed.  τ₁ ∝ V₁ (from (24)), so
    # Δτ₁/τ₁ = ΔV₁/V₁, and y/x = Y(τ₁) varies along figure 13's curve.
    Y = sp.Function("Y", positive=True)(S.tau1)
    deviation = eq41.rhs.subs(S.y_over_x, Y)
    tau1_of_V1 = initial["tau1"].equation.rhs
    proportional = sp.simplify(sp.diff(tau1_of_V1, S.V_1) * S.V_1 / tau1_of_V1)
    if proportional != 1:
        raise DerivationError(f"τ₁ is not proportional to V₁: elasticity {proportional}")
    variation = sp.diff(deviation, S.tau1) * S.tau1 * S.dV1_over_V1
    elasticity = sp.simplify(sp.diff(sp.log(S.tau1**2 * Y), S.tau1) * S.tau1)
    if sp.simplify(variation / (deviation * elasticity) - S.dV1_over_V1) != 0:
        raise DerivationError("the variation of (41) is not deviation × e_V × ΔV₁/V₁")
    general = deviation * S.e_V * S.dV1_over_V1
    general = general.subs(Y, S.y_over_x)
    eq_general = sp.Eq(S.m_mils, general)
    out["cross_flow_dispersion_general"] = Derived(
        "cross_flow_dispersion_general", "Cross-flow dispersion from the slope of figure 13",
        eq_general, S.m_mils,
        (Step("d ln τ₁/d ln V₁ from (24)", proportional),
         Step("variation of (41) with τ₁ along y/x = Y(τ₁)", sp.Eq(S.m_mils, variation)),
         Step("e_V = d ln(τ₁² Y)/d ln τ₁", sp.Eq(S.e_V, elasticity)),
         Step("m = deviation × e_V × ΔV₁/V₁", eq_general)),
        YAW_RATE)
    eq42 = sp.Eq(S.m_mils, general.subs(S.e_V, 1))
    out["42"] = Derived(
        "42", "Cross-flow dispersion (the report's safer assumption)", eq42, S.m_mils,
        (Step("steepest slopes of figure 13: e_V ≈ 1 (the dispersion is the same fraction of the "
              "deviation as ΔV₁/V₁)", eq42),),
        YAW_RATE)

    gust = {S.theta_F: S.v / S.V_1, S.Delta_t: S.G / S.V_1}
    gust_rate = sp.simplify(eq37.rhs.subs(gust) * gust[S.Delta_t])
    gust_theta = sp.simplify(factor * gust_rate)
    out["gust_yaw_rate"] = Derived(
        "gust_yaw_rate", "Initial yaw rate from an atmospheric gust", sp.Eq(S.thetadot1, gust_theta),
        S.thetadot1,
        (Step("flow inclination θ_F = v/V₁ for the crossing time G/V₁: (37) × G/V₁ (V₁ cancels)",
              sp.Eq(S.thetadot_t1, gust_rate)),
         Step("(25)", sp.Eq(S.thetadot1, gust_theta))),
        YAW_RATE)
    eq43 = sp.Eq(S.m_mils, MILS_PER_RADIAN * S.y_over_x * gust_theta)
    out["43"] = Derived(
        "43", "Dispersion due to an atmospheric gust", eq43, S.m_mils,
        (Step("flow inclination θ_F = v/V₁ for the crossing time G/V₁: (37) × G/V₁ (V₁ cancels)",
              sp.Eq(S.thetadot_t1, gust_rate)),
         Step("(25)", sp.Eq(S.thetadot1, gust_theta)),
         Step("linearity in θ̇₁ (27), in mils", eq43)),
        YAW_RATE)

    physical = sp.Eq(S.deviation_mils, linear.rhs.subs(S.thetadot1, factor * S.thetadot_t1))
    out["yaw_rate_deviation"] = Derived(
        "yaw_rate_deviation", "Deviation from a yaw rate at firing (e.g. a yawing airplane)", physical,
        S.deviation_mils,
        (Step("linearity in θ̇₁ (27)", linear),
         Step("θ̇₁ from the physical rate (25)", physical)),
        YAW_RATE)
    return out


@derivation_records
def derive_dispersion() -> dict[str, Derived]:
    """The roll argument and equations (31)-(43) as :class:`Derived` records keyed by :data:`DISPERSION_ORDER`
    (the report's order).

    Examples
    --------
    >>> from rocket_sym.symbolic.dispersion import derive_dispersion
    >>> derive_dispersion()["38"].equation
    Eq(Delta_t, sqrt(2)*sqrt(C)*sqrt(M)/sqrt(T))
    """
    found = {**_roll(), **_weathercocking(), **_yaw_rate()}
    return {key: found[key] for key in DISPERSION_ORDER}
