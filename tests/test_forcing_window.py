"""The cross flow and the gust as forcing terms of (21)-(22) (rocket_sym.symbolic.forcing), checked by an
independent SciPy integration whose equations are written out by hand here, against the report's cross-flow
example, and against (41)/(43) in the limit of a short window (where the report's impulse picture holds).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

from rocket_sym.symbolic.forcing import derive_forcing, window_formulas, window_system
from rocket_sym.symbolic.dimensionless import first_order_system
from rocket_sym.symbolic.quantities import S

FT = 0.3048
LENGTH = 36.0


def hand_written(K, J, tau1, w_hat, tau_w, length=LENGTH):
    """y/(x − x₁) at x − x₁ = length, ŵ on from τ₁ to τ_w, zero initial state (B = 0).

    Written from the physics, not from the package: α = θ − (ẏ − ŵ)/τ enters the lift (K) and the moment.
    """
    def f(tau, z, w):
        y, yd, th, thd = z
        alpha_tau = tau * th - (yd - w)          # τ α
        return [yd, th + K * tau * alpha_tau, thd, -J * thd - tau * alpha_tau]

    opts = dict(rtol=1e-12, atol=1e-14, method="DOP853")
    inside = solve_ivp(f, (tau1, tau_w), [0, 0, 0, 0], args=(w_hat,), **opts)
    tau_end = math.sqrt(tau1**2 + 2 * length)
    outside = solve_ivp(f, (tau_w, tau_end), inside.y[:, -1], args=(0.0,), **opts)
    return outside.y[0, -1] / length


def from_model(K, J, tau1, w_hat, tau_w, length=LENGTH):
    """The same from the package's SymPy system (its rhs lambdified), integrated by SciPy."""
    system = window_system()
    rhs = sp.lambdify((system.independent, system.states, system.parameters), list(system.rhs), "numpy")
    opts = dict(rtol=1e-12, atol=1e-14, method="DOP853")
    inside = solve_ivp(lambda t, z: rhs(t, z, (K, J, 0.0, w_hat)), (tau1, tau_w), [0, 0, 0, 0], **opts)
    tau_end = math.sqrt(tau1**2 + 2 * length)
    outside = solve_ivp(lambda t, z: rhs(t, z, (K, J, 0.0, 0.0)), (tau_w, tau_end), inside.y[:, -1], **opts)
    return outside.y[0, -1] / length


def planar_unit(K, J, tau1, ydot1=0.0, thetadot1=0.0, length=LENGTH):
    """y/x of the report's model (hand-written (21)-(22)) from the initial ẏ₁, θ̇₁."""
    def f(tau, z):
        y, yd, th, thd = z
        return [yd, th + K * (tau**2 * th - tau * yd), thd, -J * thd - tau**2 * th + tau * yd]

    sol = solve_ivp(f, (tau1, math.sqrt(tau1**2 + 2 * length)), [0, ydot1, 0, thetadot1], rtol=1e-12,
                    atol=1e-14, method="DOP853")
    return sol.y[0, -1] / length


def planar_yaw_rate(K, J, tau1, length=LENGTH):
    """y/x of the report's θ̇₁ = 1 case."""
    return planar_unit(K, J, tau1, thetadot1=1.0, length=length)


def _eval(name, **values):
    expr = window_formulas()[name]
    return float(expr.subs({getattr(S, k): v for k, v in values.items()}))


def test_window_model_is_the_planar_model_without_air():
    system, planar = window_system(), first_order_system()
    assert system.parameters[:3] == planar.parameters and str(system.parameters[3]) == "w_hat"
    for a, b in zip(system.rhs, planar.rhs):
        assert sp.expand(a.subs(S.w_hat, 0) - b) == 0


def test_forcing_terms_are_the_air_relative_angle_of_attack():
    d = derive_forcing()
    assert d["cross_flow_air_velocity"].equation.rhs == S.theta_F * S.tau1
    # (22) is unchanged by the air; (21) gains −τŵ
    rhs = window_system().rhs
    assert sp.expand(sp.diff(rhs[3], S.w_hat)) == -sp.Symbol("tau", positive=True)


def test_symbolic_model_agrees_with_hand_written_equations():
    for K, J, tau1, w_hat, dtau in ((0.05, 0.0, 2.0, 0.2, 0.35), (0.2, 0.18, 0.5, 1.0, 1.3)):
        a = hand_written(K, J, tau1, w_hat, tau1 + dtau)
        b = from_model(K, J, tau1, w_hat, tau1 + dtau)
        assert abs(a - b) <= 1e-9 * abs(a), (a, b)


def test_report_cross_flow_example_window_against_41():
    """C = 12 ft, λ = 1200 ft, θ_F = .1, τ₁ = 2, K = .05, J = 0: about 10.5 mils, not (41)'s 14.9."""
    C, lam, theta_F, tau1, K = 12 * FT, 1200 * FT, 0.1, 2.0, 0.05
    w_hat = _eval("cross_flow_w_hat", theta_F=theta_F, tau1=tau1)
    ell = _eval("cross_flow_window_length", C=C, lambda_=lam, tau1=tau1)
    tau_w = math.sqrt(tau1**2 + 2 * ell)
    assert tau_w - tau1 == pytest.approx(math.sqrt(4 * math.pi * C / lam), rel=1e-12)
    y_over_x_w = hand_written(K, 0.0, tau1, 1.0, tau_w)
    window = abs(_eval("cross_flow_deviation_window", theta_F=theta_F, tau1=tau1, y_over_x_w=y_over_x_w))
    impulse = 1000 * planar_yaw_rate(K, 0.0, tau1) * math.sqrt(4 * math.pi * C / lam) * theta_F * tau1**2
    assert round(impulse, 1) == 14.9
    assert round(window, 1) == 10.5, window
    assert 0.69 < window / impulse < 0.72


@pytest.mark.parametrize("K, J, tau1", [(0.05, 0.0, 2.0), (0.2, 0.18, 0.5), (0.0, 0.0, 1.0)])
def test_short_window_is_two_impulses_and_41_without_the_lift(K, J, tau1):
    """As C → 0 the window deviation tends to the impulses of ``short_window_impulses``: θ̇₁ of (40) and
    ẏ₁ = −K θ̇₁ (the flow's lift).  (41) keeps the first only: it is the limit exactly when K = 0."""
    lam, theta_F = 1200 * FT, 0.1
    impulses = derive_forcing()["short_window_impulses"].equation.rhs
    gaps = []
    for C in (1e-2 * FT, 1e-4 * FT):
        ell = _eval("cross_flow_window_length", C=C, lambda_=lam, tau1=tau1)
        tau_w = math.sqrt(tau1**2 + 2 * ell)
        window = 1000 * theta_F * tau1 * hand_written(K, J, tau1, 1.0, tau_w)
        values = {S.C: C, S.lambda_: lam, S.K: K, S.tau1: tau1, S.w_hat: theta_F * tau1}
        ydot1, thetadot1 = (float(e.subs(values)) for e in impulses)
        assert ydot1 == pytest.approx(-K * thetadot1, abs=1e-15)
        limit = 1000 * planar_unit(K, J, tau1, ydot1=ydot1, thetadot1=thetadot1)
        report_41 = 1000 * planar_yaw_rate(K, J, tau1) * math.sqrt(4 * math.pi * C / lam) * theta_F * tau1**2
        assert thetadot1 == pytest.approx(-math.sqrt(4 * math.pi * C / lam) * theta_F * tau1**2, rel=1e-12)
        gaps.append(abs(window / limit - 1))
        if K == 0:
            assert limit == pytest.approx(-report_41, rel=1e-9)
        else:
            assert abs(limit / report_41) < 0.95  # the lift's impulse works against the moment's
    assert gaps[1] < 2e-3 and gaps[1] < gaps[0], gaps


@pytest.mark.parametrize("K, J, tau1", [(0.066, 0.173, 1.49), (0.1, 0.0, 3.0), (0.0, 0.1, 1.0)])
def test_short_gust_is_two_impulses_and_43_without_the_lift(K, J, tau1):
    lam, M, T, v = 300.0, 8.39, 5783.0, 3.0
    gaps = []
    for G in (1e-2, 1e-4):
        ell = _eval("gust_window_length", G=G, lambda_=lam)
        tau_w = math.sqrt(tau1**2 + 2 * ell)
        y_over_x_w = hand_written(K, J, tau1, 1.0, tau_w)
        window = _eval("gust_dispersion_window", M=M, T=T, lambda_=lam, v=v, y_over_x_w=y_over_x_w)
        w_hat = _eval("gust_w_hat", M=M, T=T, lambda_=lam, v=v)
        dtau = tau_w - tau1
        limit = 1000 * planar_unit(K, J, tau1, ydot1=K * tau1 * w_hat * dtau, thetadot1=-tau1 * w_hat * dtau)
        report_43 = 1000 * planar_yaw_rate(K, J, tau1) * (2 * math.pi / lam) ** 1.5 * math.sqrt(M / T) * v * G
        gaps.append(abs(window / limit - 1))
        if K == 0:
            assert abs(limit / report_43 + 1) < 2e-3
    assert gaps[1] < 2e-3 and gaps[1] < gaps[0], gaps


def test_window_elasticity_against_finite_differences():
    """e_V,w = 1 + τ₁ Y_w′/Y_w at a fixed Δτ, against the deviation itself at τ₁(1 ± h)."""
    K, dtau, tau1, h = 0.05, math.sqrt(4 * math.pi * 0.01), 2.0, 1e-4

    def deviation(t1):
        return t1 * hand_written(K, 0.0, t1, 1.0, t1 + dtau)

    direct = (math.log(abs(deviation(tau1 * (1 + h)))) - math.log(abs(deviation(tau1 * (1 - h))))) / (
        math.log(1 + h) - math.log(1 - h))
    Y = hand_written(K, 0.0, tau1, 1.0, tau1 + dtau)
    slope = (hand_written(K, 0.0, tau1 + 1e-5, 1.0, tau1 + 1e-5 + dtau)
             - hand_written(K, 0.0, tau1 - 1e-5, 1.0, tau1 - 1e-5 + dtau)) / 2e-5
    e_V = derive_forcing()["e_V_window"].equation.rhs.subs(
        {S.tau1: tau1, S.y_over_x_w: Y, S.dy_over_x_w_dtau1: slope})
    assert float(e_V) == pytest.approx(direct, abs=1e-5)
    assert np.isfinite(direct)
