"""The SymPy -> CasADi walker against NumPy evaluation (sympy.lambdify) of the same expressions."""

import casadi
import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from rocket_sym.codegen.casadi_walker import UnsupportedExpression, to_casadi
from rocket_sym.codegen.numpy_backend import numpy_function

a, b, c = sp.symbols("a b c", real=True)
p = sp.Symbol("p", positive=True)

EXPRESSIONS = [
    a + b * c,
    a * b - sp.Rational(3, 7) * c,
    a**2 + b**3 - c**-2,
    sp.sqrt(p) + p ** sp.Rational(3, 2) + p ** sp.Rational(-1, 2) + p ** sp.Rational(1, 3),
    sp.exp(-a**2) * sp.log(p) + sp.sin(b) * sp.cos(c),
    sp.Abs(a - b) + sp.pi * c + sp.E,
    sp.Float("1.25e-3") * a + 2 ** sp.Rational(1, 4) * b,
    sp.Piecewise((a, a > b), (b, True)) + sp.Min(a, c) - sp.Max(b, c),
    sp.Piecewise((a**2, sp.And(a > 0, b < 0)), (c, sp.Or(a < -1, b > 1)), (a * b, True)),
    sp.tan(a / 3) + sp.atan(b) + sp.tanh(c),
    p**a,
    sp.sqrt(2) * sp.pi / (1 + p) ** 2,
    (a + b) ** 5 - (a + b) ** 4,
]


def _casadi_eval(expr, values):
    names = ("a", "b", "c", "p")
    syms = {n: casadi.SX.sym(n) for n in names}
    f = casadi.Function("f", [syms[n] for n in names], [to_casadi(expr, syms)])
    return float(f(*values))


@pytest.mark.parametrize("expr", EXPRESSIONS, ids=[f"expr{i}" for i in range(len(EXPRESSIONS))])
@settings(max_examples=40, deadline=None)
@given(
    values=st.tuples(
        st.floats(-3, 3), st.floats(-3, 3), st.floats(0.1, 3), st.floats(0.05, 5)
    )
)
def test_walker_matches_numpy(expr, values):
    expected = float(numpy_function(expr, (a, b, c, p))(*values))
    actual = _casadi_eval(expr, values)
    assert actual == pytest.approx(expected, rel=1e-13, abs=1e-13), (expr, values)


def test_model_right_hand_side_matches_numpy():
    from rocket_sym.codegen.rhs import model_system, rhs_function

    system = model_system()
    f = rhs_function(system)
    g = numpy_function(sp.Matrix(system.rhs), (system.independent, *system.states, *system.parameters))
    rng = np.random.default_rng(3)
    for _ in range(50):
        tau, *rest = rng.uniform(-2, 2, 8)
        z, pars = rest[:4], rest[4:]
        expected = np.asarray(g(tau, *z, *pars), float).ravel()
        actual = np.asarray(f(tau, z, pars), float).ravel()
        np.testing.assert_allclose(actual, expected, rtol=1e-14, atol=1e-14)


def test_symbols_matched_by_name_not_assumptions():
    x_positive = sp.Symbol("x", positive=True)
    sx = casadi.SX.sym("x")
    assert float(casadi.Function("f", [sx], [to_casadi(x_positive * 2, {"x": sx})])(3)) == 6.0


def test_missing_symbol_is_named():
    with pytest.raises(KeyError, match="'q'"):
        to_casadi(sp.Symbol("q") + 1, {})


def test_unsupported_node_is_named():
    with pytest.raises(UnsupportedExpression, match="gamma"):
        to_casadi(sp.gamma(a), {"a": casadi.SX.sym("a")})


def test_constant_expression_is_a_float():
    assert to_casadi(sp.Rational(1, 4) + sp.pi, {}) == pytest.approx(0.25 + np.pi, rel=1e-15)
