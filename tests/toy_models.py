"""Small first-order systems registered by the generator's tests (tests/test_codegen_generator.py)."""

from __future__ import annotations


def oscillator():
    """Three states, two parameters: u'' = -a u (u, v = u'), c' = -b c; x = tau**2 / 2.

    Exact solution from tau_s: u = u0 cos(sqrt(a) s) + v0 sin(sqrt(a) s) / sqrt(a),
    c = c0 exp(-b s), s = tau - tau_s.
    """
    import sympy as sp

    from rocket_sym.symbolic.system import FirstOrderSystem

    tau, u, v, c, a, b = sp.symbols("tau u v c a b", real=True)
    return FirstOrderSystem("toy_oscillator", tau, (u, v, c), (a, b), (v, -a * u, -b * c), tau**2 / 2)


def misnamed():
    """A factory whose system's name is not its registration name."""
    import sympy as sp

    from rocket_sym.symbolic.system import FirstOrderSystem

    tau, u = sp.symbols("tau u")
    return FirstOrderSystem("something_else", tau, (u,), (), (u,), tau**2 / 2)
