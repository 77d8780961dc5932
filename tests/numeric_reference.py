"""Independent reference for the integrator tests: SciPy's adaptive solve_ivp on the lambdified SymPy
right-hand side of the same model (same equations, a different integrator and variable)."""

from functools import cache

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp


@cache
def _rhs():
    from rocket_sym.symbolic.dimensionless import first_order_system

    s = first_order_system()
    f = sp.lambdify((s.independent, s.states, s.parameters), list(s.rhs), "numpy")
    x = sp.lambdify(s.independent, s.x, "numpy")
    # End of flight: x(tau_end) = x(tau1) + length, solved by SymPy (eq. (20)), positive root.
    X = sp.Symbol("X", positive=True)
    (tau_of_x,) = [r for r in sp.solve(sp.Eq(s.x, X), s.independent) if r.subs(X, 2).is_positive]
    return f, x, sp.lambdify(X, tau_of_x, "numpy")


def reference_drift_ratio(K, J, B, tau1, theta1=0.0, thetadot1=0.0, length=36.0, method="DOP853",
                          rtol=1e-12):
    """y/(x - x1) at x - x1 = length by solve_ivp in tau."""
    f, x, tau_of_x = _rhs()
    tau_end = float(tau_of_x(x(tau1) + length))
    solution = solve_ivp(lambda t, z: f(t, z, (K, J, B)), (tau1, tau_end), [0.0, 0.0, theta1, thetadot1],
                         method=method, rtol=rtol, atol=1e-14)
    assert solution.success
    return solution.y[0, -1] / length


def reference_batch(arrays, length=36.0, **options):
    names = ("K", "J", "B", "tau1", "theta1", "thetadot1")
    n = len(arrays["K"])
    return np.array([reference_drift_ratio(*(float(arrays[k][i]) for k in names), length, **options)
                     for i in range(n)])


@cache
def _rolling_rhs():
    from rocket_sym.symbolic.rolling import rolling_system

    s = rolling_system()
    return s, sp.lambdify((s.independent, s.states, s.parameters), list(s.rhs), "math")


def reference_rolling_drift(K, J, B, tau1, roll_rate, theta1=0.0, thetadot1=0.0, length=36.0, roll_phase=0.0,
                            roll_acceleration=0.0, inertia_ratio=0.0, trim=0.0, rtol=1e-13):
    """(y + i z)/(x - x1) of the rolling model by SciPy's DOP853 on the lambdified ``rolling_system()`` as
    derived (phi and omega_hat as states, sin and cos of phi: not the Taylor kernel's linear form)."""
    from scipy.integrate import ode

    s, f = _rolling_rhs()
    theta1, thetadot1, trim = complex(theta1), complex(thetadot1), complex(trim)
    p = (K, J, B, roll_acceleration, inertia_ratio, trim.real, trim.imag)
    start = dict.fromkeys(s.state_names, 0.0)
    start.update(theta=theta1.real, theta_im=theta1.imag, thetadot=thetadot1.real, thetadot_im=thetadot1.imag,
                 phi=roll_phase, omega_hat=roll_rate)
    solver = ode(lambda t, z: f(t, z, p)).set_integrator("dop853", rtol=rtol, atol=1e-16, nsteps=10**8)
    solver.set_initial_value([start[n] for n in s.state_names], tau1)
    z = solver.integrate(np.sqrt(tau1**2 + 2 * length))
    assert solver.successful()
    names = list(s.state_names)
    return complex(z[names.index("y")], z[names.index("y_im")]) / length
