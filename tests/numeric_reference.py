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
