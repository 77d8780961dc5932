"""The form P(K) exp(R(K) τ₁) of (28)-(30), built once in SymPy (rocket_sym.symbolic.empirical).

Its generated NumPy evaluation (rocket_sym.report.empirical.evaluate_form) against an independent
NumPy evaluation (numpy.polynomial, the former hand-written form: equal to the last bit, which the minimax
refits depend on) and against the SymPy expression itself; its generated text against the printed
coefficients; bad degrees refused.
"""

import numpy as np
import pytest
import sympy as sp

from rocket_sym.errors import InputError
from rocket_sym.report.empirical import PRINTED, evaluate_form, form_text
from rocket_sym.symbolic.empirical import empirical_form
from rocket_sym.symbolic.quantities import S


def _polyval_form(prefactor, rate, K, tau1):
    P = np.polynomial.polynomial.polyval(K, np.asarray(prefactor, float))
    return P * np.exp(np.polynomial.polynomial.polyval(K, np.asarray(rate, float)) * tau1)


def test_generated_evaluation_is_the_polynomial_one_to_the_last_bit():
    rng = np.random.default_rng(7)
    K, tau1 = rng.uniform(0, 0.3, (20, 1)), rng.uniform(0.3, 3.5, (1, 30))
    for _ in range(50):
        p, r = rng.normal(size=rng.integers(1, 4)), rng.normal(size=rng.integers(1, 4))
        assert np.array_equal(evaluate_form(p, r, K, tau1), _polyval_form(p, r, K, tau1))


@pytest.mark.parametrize("key", sorted(PRINTED))
def test_printed_formulas_agree_with_the_sympy_form(key):
    f = PRINTED[key]
    expression = sp.lambdify((S.K, S.tau1), empirical_form(f.prefactor, f.rate), "math")
    for K, tau1 in ((0.0, 0.5), (0.05, 1.0), (0.2, 3.0)):
        assert float(f(K, tau1)) == pytest.approx(expression(K, tau1), rel=1e-15)


def test_form_text_shows_the_printed_coefficients_with_their_signs():
    assert form_text(PRINTED["29"].prefactor, PRINTED["29"].rate) == \
        "(0.795 - 0.24 K + 1.86 K^2) exp[(-1.082 + 2.7 K - 5.02 K^2) τ1]"
    assert form_text([2.0, 0.5], [-1.0], digits=2) == "(2 + 0.5 K) exp[(-1) τ1]"


def test_a_degree_beyond_the_generated_form_is_refused():
    with pytest.raises(InputError, match="coefficients: 4 given"):
        evaluate_form([1, 2, 3, 4], [-1], 0.1, 1.0)
    with pytest.raises(InputError, match="coefficients: 0 given"):
        evaluate_form([], [-1], 0.1, 1.0)
