"""Two independent ways: the dimensional equations (1)-(3), integrated in SI with SciPy for a physical
rocket, against the dimensionless integrator through (12)-(13), (17)-(19), (24)-(25).

Both sides come from the symbolic model (derive_all() for (1)-(3), parameter_definitions() for the
parameters); nothing is typed twice.  The dimensional side never sees tau, K, J or B.
"""

import math

import pytest
import sympy as sp
from scipy.integrate import solve_ivp

from rocket_sym.numeric.api import drift_ratio
from rocket_sym.symbolic.model import derive_all
from rocket_sym.symbolic.parameters import parameter_definitions
from rocket_sym.symbolic.quantities import S, t, theta_t, y_t

# A physical rocket in SI (order of magnitude of a 2.75-inch air-launched rocket).
ROCKET = {
    S.M: 8.4, S.I: 0.75, S.T: 5800.0, S.A: 0.00383, S.D: 0.0699, S.L: 1.3,
    S.C_N_alpha: 8.0, S.C_M_alpha: 6.0, S.rho_a: 1.05, S.mu: 2.4, S.r_e: 0.03, S.epsilon: 0.0004,
    S.V_1: 120.0,
}


def _dimensional_ratio(rocket, theta1, thetadot1_si, distance_si):
    eqs = derive_all()
    v_of_t = eqs["1"].equation.rhs                      # (1): V = dx/dt = T t / M
    Y, Yd, Th, Thd = sp.symbols("Y Yd Th Thd")
    states = {sp.Derivative(y_t, (t, 2)): sp.Symbol("Ydd"), sp.Derivative(theta_t, (t, 2)): sp.Symbol("Thdd")}
    first = {sp.Derivative(y_t, t): Yd, sp.Derivative(theta_t, t): Thd}
    rhs = []
    for eq_id, second in (("2", sp.Symbol("Ydd")), ("3", sp.Symbol("Thdd"))):
        eq = eqs[eq_id].equation.subs(S.V, v_of_t).subs(states).subs(first).subs({y_t: Y, theta_t: Th})
        (solution,) = sp.solve(eq, second)
        rhs.append(solution.subs(rocket))
    f = sp.lambdify((t, (Y, Yd, Th, Thd)), [Yd, rhs[0], Thd, rhs[1]], "math")
    (t1,) = sp.solve(sp.Eq(v_of_t.subs(rocket), rocket[S.V_1]), t)   # launch: V(t1) = V1
    t_end = sp.Symbol("t_end", positive=True)
    flown = sp.integrate(v_of_t.subs(rocket), (t, t1, t_end))         # x - x1 from (1)
    (t_end_value,) = sp.solve(sp.Eq(flown, distance_si), t_end)
    solution = solve_ivp(lambda tt, z: f(tt, z), (float(t1), float(t_end_value)),
                         [0.0, 0.0, theta1, thetadot1_si], method="DOP853", rtol=1e-12, atol=1e-15)
    assert solution.success
    return solution.y[0, -1] / distance_si


@pytest.mark.parametrize("theta1, thetadot1_si, epsilon", [
    (0.02, 0.0, 0.0), (0.0, 0.5, 0.0), (0.0, 0.0, 0.0004), (0.01, -0.3, 0.0004)])
def test_dimensional_equations_agree_with_dimensionless_integrator(theta1, thetadot1_si, epsilon):
    rocket = {**ROCKET, S.epsilon: epsilon}
    definitions = parameter_definitions()
    value = {name: float(expr.subs(rocket)) for name, expr in definitions.items()
             if name in ("lambda_", "K", "J", "B", "tau1", "thetadot_factor")}
    length = 36.0
    distance_si = length * value["lambda_"] / (2 * math.pi)      # (13): x' = 2 pi x / lambda
    dimensional = _dimensional_ratio(rocket, theta1, thetadot1_si, distance_si)
    dimensionless = drift_ratio(K=value["K"], J=value["J"], B=value["B"], tau1=value["tau1"],
                                theta1=theta1, thetadot1=value["thetadot_factor"] * thetadot1_si,
                                length=length)
    # (12)-(13): y'/(x' - x1') = y/(x - x1), the ratio is the same in both scalings.
    assert 0.05 < value["K"] < 0.5 and 0.2 < value["tau1"] < 5 and value["J"] > 0
    assert dimensionless == pytest.approx(dimensional, rel=1e-8), value
