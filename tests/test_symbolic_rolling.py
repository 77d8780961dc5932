"""The rolling rocket's two-plane equations (rocket_sym.symbolic.rolling), checked without the integrator.

* at Ω = 0 (any inertia ratio), no trim, roll phase 0, the system is (21)-(22) exactly (symbolically);
* every derived step is dimensionally homogeneous and the new groups ω̂, â, σ are dimensionless;
* the right side agrees at random points with the complex equations written out by hand here (complex
  arithmetic, not generated from the module), and so do whole trajectories integrated by SciPy;
* the trim's lift term (the aerodynamic axis tilted, not a pure couple) vanishes with K and only then.
"""

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

from rocket_sym.symbolic.dimensionless import first_order_system
from rocket_sym.symbolic.dimensions import check_equation, defined_dimensions, dimension_name, dimension_of
from rocket_sym.symbolic.quantities import S, tau
from rocket_sym.symbolic.rolling import derive_rolling, rolling_system


@pytest.fixture(scope="module")
def system():
    return rolling_system()


@pytest.fixture(scope="module")
def rhs(system):
    return sp.lambdify((system.independent, system.states, system.parameters), system.rhs, "numpy")


def hand_written(tau_, state, K, J, B, a, sigma, trim, couple_only=False):
    """d/dτ of (ζ, ζ', θ̃, θ̃', φ, ω̂) from the complex equations, typed here from the physics."""
    zeta, dzeta, th, dth, phi, omega = state
    body = np.exp(1j * phi)
    # θ̃'' = −(J − iσω̂) θ̃' − τ²(θ̃ − δ̃ e^{iφ}) + τ ζ' + B e^{iφ}
    ddth = -(J - 1j * sigma * omega) * dth - tau_**2 * (th - trim * body) + tau_ * dzeta + B * body
    # ζ'' = θ̃ + K (τ² (θ̃ − δ̃ e^{iφ}) − τ ζ')   (thrust along the body axis, lift of α − δ̃ e^{iφ})
    lift_angle = th if couple_only else th - trim * body
    ddzeta = th + K * (tau_**2 * lift_angle - tau_ * dzeta)
    return np.array([dzeta, ddzeta, dth, ddth, omega, a], dtype=complex)


def to_real(c):
    zeta, dzeta, th, dth, phi, omega = c
    return np.array([zeta.real, dzeta.real, th.real, dth.real, zeta.imag, dzeta.imag, th.imag, dth.imag,
                     phi.real, omega.real])


def test_no_roll_is_21_22_exactly(system):
    planar = first_order_system()
    no_roll = {S.a_Omega: 0, S.delta_t: 0, S.delta_q: 0, S.omega_hat: 0, S.phi: 0}
    for mine, report in zip(system.rhs[:4], planar.rhs):
        assert sp.expand(mine.subs(no_roll) - report) == 0
    assert system.states[:4] == planar.states
    # The inertia ratio drops out with the roll rate; the z plane is then homogeneous.
    assert all(not e.subs(no_roll).has(S.sigma) for e in system.rhs)
    record = derive_rolling()["rolling_reduction"].equation
    from rocket_sym.symbolic.dimensionless import derive_dimensionless
    d = derive_dimensionless()
    assert list(record.lhs) == [d["21"].equation.lhs, d["22"].equation.lhs]
    assert list(record.rhs) == [d["21"].equation.rhs, d["22"].equation.rhs]


def test_every_rolling_step_is_homogeneous():
    for key, d in derive_rolling().items():
        result = check_equation(d.equation)
        assert result.consistent, (key, result.message)
    dims = defined_dimensions()
    for name in ("omega_hat", "a_Omega", "sigma"):
        assert dims[name].agrees and dimension_name(dims[name].computed) == "1", name


def test_wrong_roll_group_is_refused():
    # Ω k^(-1/2) (the wrong power) is not dimensionless: the checker must say so.
    assert dimension_name(dimension_of(S.Omega * S.k ** sp.Rational(-1, 2))) == "time"
    assert not check_equation(sp.Eq(S.omega_hat, S.Omega * S.k ** sp.Rational(-1, 2))).consistent


def test_groups_in_physical_terms():
    d = derive_rolling()
    lam, M, T = S.lambda_, S.M, S.T
    assert sp.simplify(d["roll_rate_dimensionless"].equation.rhs - S.Omega * sp.sqrt(lam * M / (2 * sp.pi * T))) == 0
    assert sp.simplify(d["roll_acceleration_dimensionless"].equation.rhs - S.Omega_dot * lam * M / (2 * sp.pi * T)) == 0
    phi = d["roll_angle"].equation.rhs
    assert sp.diff(phi, tau, 2) == S.a_Omega and phi.subs(tau, S.tau1) == S.phi1


def test_rhs_against_the_hand_written_complex_equations(system, rhs):
    rng = np.random.default_rng(10)
    for _ in range(200):
        K, J, B, a, sigma, dt, dq = rng.uniform([0, 0, -2, -1, 0, -1, -1], [2, 2, 2, 1, 1, 1, 1])
        tau_ = rng.uniform(0.1, 10)
        c = rng.normal(size=4) + 1j * rng.normal(size=4)
        phi, omega = rng.uniform(-10, 10), rng.uniform(-20, 20)
        state = np.array([*c, phi, omega], dtype=complex)
        expected = to_real(hand_written(tau_, state, K, J, B, a, sigma, dt + 1j * dq))
        got = np.array(rhs(tau_, to_real(state), (K, J, B, a, sigma, dt, dq)), dtype=float)
        np.testing.assert_allclose(got, expected, rtol=1e-13, atol=1e-12)


def _integrate_complex(K, J, B, tau1, omega1, a=0.0, sigma=0.0, trim=0.0, phase=0.0, length=36.0,
                       couple_only=False):
    tau_end = np.sqrt(tau1**2 + 2 * length)

    def f(t, u):
        c = u[:6] + 1j * u[6:]
        d = hand_written(t, c, K, J, B, a, sigma, trim, couple_only)
        return np.concatenate([d.real, d.imag])

    u0 = np.zeros(12)
    u0[4], u0[5] = phase, omega1
    sol = solve_ivp(f, (tau1, tau_end), u0, method="DOP853", rtol=1e-12, atol=1e-14)
    c = sol.y[:6, -1] + 1j * sol.y[6:, -1]
    return c[0] / length


def _integrate_generated(rhs, K, J, B, tau1, omega1, a=0.0, sigma=0.0, trim=0.0, phase=0.0, length=36.0):
    tau_end = np.sqrt(tau1**2 + 2 * length)
    p = (K, J, B, a, sigma, float(np.real(trim)), float(np.imag(trim)))
    u0 = np.zeros(10)
    u0[8], u0[9] = phase, omega1
    sol = solve_ivp(lambda t, u: np.array(rhs(t, u, p), dtype=float), (tau1, tau_end), u0, method="DOP853",
                    rtol=1e-12, atol=1e-14)
    return (sol.y[0, -1] + 1j * sol.y[4, -1]) / length


def test_trajectories_agree_with_the_hand_written_integration(rhs):
    rng = np.random.default_rng(11)
    for _ in range(6):
        K, J, tau1, omega1 = rng.uniform(0, 0.2), rng.uniform(0, 0.5), rng.uniform(0.5, 3), rng.uniform(0, 5)
        args = dict(a=rng.uniform(-0.2, 0.2), sigma=rng.uniform(0, 0.1), trim=0.01 * (rng.normal() + 1j * rng.normal()),
                    phase=rng.uniform(0, 2 * np.pi))
        a = _integrate_complex(K, J, 1.0, tau1, omega1, **args)
        b = _integrate_generated(rhs, K, J, 1.0, tau1, omega1, **args)
        assert abs(a - b) <= 1e-9 * max(1.0, abs(a)), (K, J, tau1, omega1, a, b)


def test_trim_lift_matters_only_with_lift():
    # The trim's lift (tilted aerodynamic axis) against a pure couple: identical at K = 0 (no lift), and
    # at K = .05 without roll a large part of the trim's drift (y/x = 1.17 δ̃ against 2.04 δ̃).
    kw = dict(J=0.0, B=0.0, tau1=1.0, omega1=0.0, trim=0.01)
    assert _integrate_complex(0.0, **kw) == _integrate_complex(0.0, couple_only=True, **kw)
    tilted = _integrate_complex(0.05, **kw)
    couple = _integrate_complex(0.05, couple_only=True, **kw)
    assert abs(tilted) / 0.01 == pytest.approx(1.1672, abs=1e-4)
    assert abs(couple) / 0.01 == pytest.approx(2.0374, abs=1e-4)
