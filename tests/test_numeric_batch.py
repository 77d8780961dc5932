"""Batch evaluation (rocket_sym.numeric.batch): the same values however a batch is cut and threaded."""

import casadi
import numpy as np
import pytest

from rocket_sym.numeric import batch
from rocket_sym.numeric import integrator as rk


def _polynomial():
    x, y = casadi.SX.sym("x"), casadi.SX.sym("y")
    return casadi.Function("poly", [x, y], [x * x + y, casadi.sqrt(x) * y])


@pytest.mark.parametrize("n", [1, 2, 63, 64, 300, batch.CHUNKED_MIN_CASES, batch.CHUNKED_MIN_CASES + 1,
                               3 * batch.CHUNKED_MIN_CASES + 17])
@pytest.mark.parametrize("threaded", [True, False])
def test_evaluate_equals_numpy_and_casadi_dm_call(n, threaded):
    rng = np.random.default_rng(n)
    x, y = rng.uniform(0, 2, n), rng.uniform(-1, 1, n)
    out = batch.evaluate(_polynomial(), [x, y], threaded)
    assert out.shape == (2, n)
    np.testing.assert_array_equal(out[0], x * x + y)  # one rounding each way: exact
    np.testing.assert_array_equal(out[1], np.sqrt(x) * y)
    reference = _polynomial().map(n)(x.reshape(1, -1), y.reshape(1, -1))
    np.testing.assert_array_equal(out, np.vstack([np.asarray(r).ravel() for r in reference]))


def test_chunked_drift_ratio_is_bit_identical_to_one_call():
    """The compiled kernel over chunks on threads gives exactly what one DM call of its map gives."""
    n = batch.CHUNKED_MIN_CASES + 1000
    rng = np.random.default_rng(7)
    columns = [rng.uniform(0, 0.3, n), rng.uniform(0, 0.6, n), rng.uniform(-1, 1, n), rng.uniform(0.3, 4, n),
               rng.uniform(-1, 1, n), rng.uniform(-1, 1, n), np.full(n, 36.0)]
    f = rk.compiled_drift_ratio(64).function
    chunked = batch.evaluate(f, columns)[0]
    whole = np.asarray(f.map(n)(*[c.reshape(1, -1) for c in columns])).ravel()
    np.testing.assert_array_equal(chunked, whole)


def test_evaluate_accepts_strided_and_integer_inputs():
    x = np.arange(20.0)[::2]
    out = batch.evaluate(_polynomial(), [x, np.arange(10)])
    np.testing.assert_array_equal(out[0], x * x + np.arange(10))


def test_evaluate_empty_batch():
    assert batch.evaluate(_polynomial(), [[], []]).shape == (2, 0)


def test_evaluate_refuses_mismatched_inputs():
    with pytest.raises(ValueError, match="takes 2 inputs, got 1"):
        batch.evaluate(_polynomial(), [[1.0]])
    with pytest.raises(ValueError, match="different lengths"):
        batch.evaluate(_polynomial(), [[1.0, 2.0], [1.0]])


def test_mapped_is_cached_and_one_case_is_the_function_itself():
    f = _polynomial()
    assert batch.mapped(f, 1) is f
    assert batch.mapped(f, 500) is batch.mapped(f, 500)
    assert batch.mapped(f, 500).size_in(0) == (1, 500)
