"""The SymPy derivation of (1)-(27), checked against independent hand computations of the same
results (each test computes the expected form a second way, not by reading the derivation's output)."""

from __future__ import annotations

import pytest
import sympy as sp

from rocket_sym.symbolic.derived import solve_unique
from rocket_sym.symbolic.dimensionless import first_order_system
from rocket_sym.symbolic.initial import initial_condition_sets, is_linear_homogeneous
from rocket_sym.symbolic.model import REPORT_ORDER, derive_all
from rocket_sym.symbolic.parameters import parameter_definitions
from rocket_sym.symbolic.quantities import S, t, tau, theta_t, theta_tau, x_t, y_t, y_tau
from rocket_sym.symbolic.scaling import to_dimensionless


@pytest.fixture(scope="module")
def derived():
    return derive_all()


def _same(a, b):
    return sp.simplify(a - b) == 0


def _lam():
    # λ (5) written out independently: distance flown in one period 2π/ω at speed V.
    omega = sp.sqrt(S.C_M_alpha * S.rho_a * S.V**2 * S.A * S.D / (2 * S.I))
    return sp.simplify(S.V * 2 * sp.pi / omega)


def test_all_ids_present_in_report_order(derived):
    ids = list(derived)
    assert ids[:len(REPORT_ORDER)] == list(REPORT_ORDER)
    for number in range(1, 28):
        assert str(number) in derived


def test_5_is_the_printed_lambda(derived):
    printed = 2 * sp.pi * sp.sqrt(2 * S.I / (S.C_M_alpha * S.rho_a * S.A * S.D))
    assert _same(derived["5"].solved(), printed)
    assert _same(derived["5"].solved(), _lam())


def test_8_k_from_list_of_symbols_and_lambda(derived):
    k_list = S.C_M_alpha * S.rho_a * S.A * S.D / (2 * S.I) * S.T**2 / S.M**2
    assert _same(derived["8"].solved().subs(S.lambda_, _lam()), k_list)
    assert _same(parameter_definitions()["k"], k_list)


def test_15_16_coefficients_equal_K_J_B_definitions():
    K = S.C_N_alpha / S.M * sp.sqrt(S.rho_a * S.A * S.I / (2 * S.D * S.C_M_alpha))
    k = S.C_M_alpha * S.rho_a * S.A * S.D / (2 * S.I) * S.T**2 / S.M**2
    J = S.mu * S.r_e**2 * k ** sp.Rational(-1, 4) / S.I
    B = S.T * S.epsilon * S.L * k ** sp.Rational(-1, 2) / S.I
    definitions = parameter_definitions()
    assert _same(definitions["K"], K)
    assert _same(definitions["J"], J)
    assert _same(definitions["B"], B)


def test_15_from_changing_variables_in_6_by_hand(derived):
    # Independent chain rule: y = (λ/2π) y'(τ), t = τ k^(-1/4), d/dt = k^(1/4) d/dτ.
    c = S.k ** sp.Rational(1, 4)
    unit = S.lambda_ / (2 * sp.pi)
    yp1, yp2, th = sp.symbols("yp1 yp2 th")
    rhs6 = derived["6"].solved()
    lhs = unit * c**2 * yp2
    rhs = rhs6.subs({sp.Derivative(y_t, t): unit * c * yp1, theta_t: th}).subs(t, tau / c)
    yp2_value = solve_unique(sp.Eq(lhs, rhs), yp2)
    k_lambda = derived["8"].solved()
    yp2_value = sp.simplify(yp2_value.subs(S.k, k_lambda).subs(S.lambda_, _lam()))
    K = parameter_definitions()["K"]
    assert _same(yp2_value, th + K * (tau**2 * th - tau * yp1))


def test_22_is_15_with_16_substituted(derived):
    ddth, dth, dy = sp.symbols("ddth dth dy")
    th = sp.Symbol("th")
    # (16): τ dy/dτ = θ̈ + Jθ̇ + τ²θ − B, into (15).
    tau_dy = ddth + S.J * dth + tau**2 * th - S.B
    from15 = th + S.K * (tau**2 * th - tau_dy)
    rhs22 = derived["22"].solved().subs({sp.Derivative(theta_tau, (tau, 2)): ddth,
                                         sp.Derivative(theta_tau, tau): dth, theta_tau: th})
    assert sp.expand(rhs22 - from15) == 0


def test_first_order_system_rhs():
    system = first_order_system()
    y, yd, th, thd = system.states
    K, J, B = system.parameters
    assert [str(s) for s in system.states] == ["y", "ydot", "theta", "thetadot"]
    theta_acc = -J * thd - tau**2 * th + tau * yd + B
    expected = (yd, th + K * (tau**2 * th - tau * yd), thd, theta_acc)
    for got, want in zip(system.rhs, expected):
        assert sp.expand(got - want) == 0
    assert sp.expand(system.x - tau**2 / 2) == 0


def test_system_is_linear_and_superposes():
    system = first_order_system()
    homogeneous = [e.subs(S.B, 0) for e in system.rhs]
    assert is_linear_homogeneous(homogeneous, system.states)
    assert not is_linear_homogeneous(system.rhs, system.states)  # B ≠ 0 is not homogeneous
    # Linear in B: the forced part is B times the B = 1 forcing.
    for e in system.rhs:
        assert sp.expand(e - e.subs(S.B, 0) - S.B * sp.diff(e, S.B)) == 0
    sets = initial_condition_sets()
    assert sets["26"] == {"y": 0, "ydot": 0, "theta": 1, "thetadot": 0}
    assert sets["27"] == {"y": 0, "ydot": 0, "theta": 0, "thetadot": 1}


def test_to_dimensionless_chain_rule():
    c = S.k ** sp.Rational(1, 4)
    assert sp.simplify(to_dimensionless(sp.diff(theta_t, t)) - c * sp.Derivative(theta_tau, tau)) == 0
    assert sp.simplify(to_dimensionless(sp.diff(theta_t, t, 2)) - c**2 * sp.Derivative(theta_tau, (tau, 2))) == 0
    got = to_dimensionless(sp.diff(y_t, t, 2))
    assert sp.simplify(got - S.lambda_ / (2 * sp.pi) * c**2 * sp.Derivative(y_tau, (tau, 2))) == 0
    # Concrete functions: θ(t) = sin(t) must give the same value through τ.
    value = to_dimensionless(sp.diff(theta_t, t)).subs(theta_tau.func, sp.Lambda(tau, sp.sin(tau / c)))
    assert sp.simplify(value.doit() - sp.cos(tau / c)) == 0
    assert to_dimensionless(x_t).has(S.lambda_)


def test_lateral_velocity(derived):
    assert _same(derived["lateral_velocity"].solved(), -S.ydot_t1 / S.V_1)


def test_tau1_and_25(derived):
    tau1 = parameter_definitions()["tau1"]
    # V₁ = (λT/(2πM))^(1/2) τ₁ inverted by hand.
    assert _same(tau1, (S.V_1 * sp.sqrt(2 * sp.pi * S.M / (_lam() * S.T))))
    factor = parameter_definitions()["thetadot_factor"]
    k = S.C_M_alpha * S.rho_a * S.A * S.D / (2 * S.I) * S.T**2 / S.M**2
    assert _same(factor, k ** sp.Rational(-1, 4))
    assert _same(derived["standard_input"].solved().subs(S.lambda_, _lam()), 1 / factor)


def test_1_speed_and_20(derived):
    assert _same(derived["1"].solved(), S.T * t / S.M)
    assert sp.expand(derived["20"].solved() - tau**2 / 2) == 0


def test_claim_thrust_does_not_appear_in_B():
    """'It is noted from equation (19) that the thrust does not appear in the expression for B.'"""
    B = parameter_definitions()["B"]
    assert S.T not in B.free_symbols
    assert S.T in parameter_definitions()["J"].free_symbols  # J keeps it: the claim is specific to B


def test_claim_B_one_is_a_geometric_mean_of_arms():
    """'B = 1.0 ... equivalent to making the moment arm of the off-axis thrust the same fraction of the
    radius of gyration of the rocket as the radius of gyration is of the distance unit λ/2π.'"""
    radius_of_gyration = sp.sqrt(S.I / S.M)
    arm = S.epsilon * S.L
    B = derive_all()["19"].solved()
    claim = sp.Eq(arm / radius_of_gyration, radius_of_gyration / (S.lambda_ / (2 * sp.pi)))
    arm_for_B_one = sp.solve(sp.Eq(B, 1), S.epsilon)[0] * S.L
    assert sp.simplify(claim.lhs.subs(S.epsilon, arm_for_B_one / S.L) - claim.rhs) == 0


def test_no_derivation_step_repeats_the_one_before():
    from rocket_sym.symbolic.model import derive_all

    for key, derived in derive_all().items():
        for before, after in zip(derived.steps, derived.steps[1:]):
            assert before.expr != after.expr, (key, before.description, after.description)
