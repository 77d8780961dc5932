"""The derived dispersion formulas (31)-(43) and the roll argument: units, structure, independent checks."""

import pytest
import sympy as sp

from rocket_sym.symbolic.dimensions import check_equation
from rocket_sym.symbolic.dispersion import DISPERSION_ORDER, derive_dispersion
from rocket_sym.symbolic.initial import derive_initial
from rocket_sym.symbolic.model import REPORT_ORDER, derive_all
from rocket_sym.symbolic.quantities import S, t, tau
from rocket_sym.symbolic.scaling import k_definition

D = derive_dispersion()


@pytest.mark.parametrize("eq_id", DISPERSION_ORDER)
def test_every_dispersion_formula_is_dimensionally_consistent(eq_id):
    check = check_equation(D[eq_id].equation)
    assert check.consistent, f"({eq_id}): {check.message}"


@pytest.mark.parametrize("eq_id", [i for i in DISPERSION_ORDER if i[0].isdigit() and i != "33"])
def test_numbered_formulas_are_dimensionless_results(eq_id):
    """Every numbered result of (31)-(43) but (33) (a force) and (36)-(39) (rates) is a pure number."""
    expected = {"36": "time**-2", "37": "time**-2", "38": "time", "39": "time**-1"}.get(eq_id, "1")
    assert check_equation(D[eq_id].equation).dimension == expected


def test_ids_join_the_model_in_the_report_order():
    from rocket_sym.symbolic.burnout import BURNOUT_ORDER
    from rocket_sym.symbolic.forcing import FORCING_ORDER
    from rocket_sym.symbolic.inputs import INPUT_ORDER

    ids = list(derive_all())
    start = ids.index(DISPERSION_ORDER[0])  # the rolling rocket's records follow (rocket_sym.symbolic.rolling)
    assert ids[start:start + len(DISPERSION_ORDER)] == list(DISPERSION_ORDER)
    assert tuple(REPORT_ORDER[start:start + len(DISPERSION_ORDER)]) == DISPERSION_ORDER
    numbered = [i for i in DISPERSION_ORDER if i.isdigit()]
    assert numbered == [str(n) for n in range(31, 44)]


def test_roll_impulse_extremes_and_mean():
    H = D["roll_angular_impulse"].equation.rhs
    assert sp.simplify(H.subs(t, sp.pi / S.Omega) - 2 * S.M_T / S.Omega) == 0
    assert H.subs(t, 2 * sp.pi / S.Omega) == 0
    assert D["roll_reduction"].equation.rhs == S.Omega * S.t_ref


def test_yaw_frequency_in_flight_is_tau_in_dimensionless_units():
    omega = D["yaw_frequency_in_flight"].equation.rhs
    assert sp.simplify(omega.subs(t, tau / S.k ** sp.Rational(1, 4)) / S.k ** sp.Rational(1, 4) - tau) == 0


def test_flight_time_inverts_x_equals_tau_squared_over_two():
    flight = D["flight_time"].equation.rhs
    tau_end = S.tau1 + flight * S.k ** sp.Rational(1, 4)
    assert sp.simplify(tau_end**2 / 2 - S.tau1**2 / 2 - S.ell) == 0


def test_34_agrees_with_a_finite_difference_of_32():
    alpha = D["32"].equation.rhs
    values = {S.W_prime: 9000.0, S.rho_a: 1.1, S.V_A: 200.0, S.C_N_alpha_A: 4.5, S.S: 30.0}
    h = sp.Rational(1, 10**6)
    derived = sp.solve(D["34"].equation, S.Delta_alpha_A)[0] / S.alpha_A
    for q, rel in ((S.W_prime, S.dW_over_W), (S.rho_a, S.drho_over_rho), (S.V_A, S.dV_A_over_V_A)):
        moved = dict(values)
        moved[q] = values[q] * (1 + h)
        numeric = (alpha.subs(moved) - alpha.subs(values)) / alpha.subs(values) / h
        coefficient = derived.subs({S.dW_over_W: 0, S.drho_over_rho: 0, S.dV_A_over_V_A: 0, rel: 1})
        assert float(numeric) == pytest.approx(float(coefficient), rel=1e-5)


def test_43_is_41_for_a_gust_through_the_cross_flow_chain():
    """(43) computed independently: (41) with θ_F = v/V₁ and C such that (38) gives Δt = G/V₁."""
    tau1_of_V1 = derive_initial()["tau1"].equation.rhs
    C_for_gust = sp.solve(sp.Eq(D["38"].equation.rhs, S.G / S.V_1), S.C)[0]
    via_41 = D["41"].equation.rhs.subs({S.theta_F: S.v / S.V_1, S.C: C_for_gust, S.tau1: tau1_of_V1})
    assert sp.simplify(via_41 - D["43"].equation.rhs) == 0


def test_40_is_25_applied_to_39():
    factor = sp.diff(derive_initial()["25"].equation.rhs, S.thetadot_t1)
    tau1_of_V1 = derive_initial()["tau1"].equation.rhs
    assert sp.simplify(D["40"].equation.rhs.subs(S.tau1, tau1_of_V1) - factor * D["39"].equation.rhs) == 0


def test_42_is_the_general_dispersion_with_unit_elasticity():
    general = D["cross_flow_dispersion_general"].equation.rhs
    assert sp.simplify(general.subs(S.e_V, 1) - D["42"].equation.rhs) == 0
    assert sp.simplify(general / D["41"].equation.rhs - S.e_V * S.dV1_over_V1) == 0


def test_37_is_36_with_the_yaw_wavelength():
    lam = sp.sqrt(8 * sp.pi**2 * S.I / (S.C_M_alpha * S.rho_a * S.A * S.D))  # (5) squared, by hand
    assert sp.simplify(D["37"].equation.rhs.subs(S.lambda_, lam) + D["36"].equation.rhs) == 0


def test_31_weathercocking_is_zero_when_the_rocket_follows_its_axis():
    m = D["31"].equation.rhs
    assert m.subs(S.y_over_x, 1) == 0
    assert m.subs(S.y_over_x, 0) == 1000 * S.Delta_alpha_A


def test_yaw_frequency_uses_k_of_the_model():
    omega = D["yaw_frequency_in_flight"].equation.rhs.subs(S.k, k_definition())
    assert check_equation(sp.Eq(S.omega, omega)).consistent
