"""Evaluating a one-case CasADi function on a batch of cases: NumPy buffers, chunks and threads.

The generated functions (:mod:`rocket_sym.numeric.integrator`) take one case of scalars.  A batch is
evaluated by CasADi's ``Function.map`` over ``1 x n`` rows, with the NumPy arrays handed to CasADi
as buffers (``Function.buffer``: no conversion to ``casadi.DM`` and back, which costs about 0.1 s per
row of 1e6 values).

* Up to ``CHUNKED_MIN_CASES`` cases: one call of the function mapped over the whole batch (over
  :func:`threads` threads from ``THREAD_MIN_CASES`` cases up, CasADi's thread map), cached per size.
* Beyond: chunks of ``BATCH`` cases (the last one shorter), each one call of a serial map, shared out
  among :func:`threads` Python threads (CasADi releases the GIL while a buffer is evaluated).  One
  cached mapped function serves every batch size, instead of building a map of ``n`` cases for each
  new ``n`` (about 0.5 s at 1e6); threads taking the next chunk when free balance the load better
  than the thread map's fixed halves on a shared machine.

Each case is evaluated by the same compiled function whatever the batch, so the results do not depend
on how the batch is cut (bit-identical).

Examples
--------
>>> import casadi, numpy as np
>>> x = casadi.SX.sym("x")
>>> square = casadi.Function("square", [x], [x * x])
>>> evaluate(square, [np.arange(4.0)])
array([[0., 1., 4., 9.]])
"""

from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor
from functools import lru_cache

import casadi
import numpy as np

__all__ = ["BATCH", "CHUNKED_MIN_CASES", "THREAD_MIN_CASES", "threads", "mapped", "evaluate"]

BATCH = 2**12
"""Cases per call of the mapped function in chunked batches."""

CHUNKED_MIN_CASES = 4 * BATCH
"""Batches larger than this are evaluated in chunks of ``BATCH`` over Python threads."""

THREAD_MIN_CASES = 64
"""Below this batch size one thread is faster than starting threads."""


def threads() -> int:
    """Number of threads for batch evaluation: the CPUs this process may use.

    The environment variable ``ROCKET_SYM_THREADS`` (a positive integer) sets it instead: a Monte Carlo
    worker process of a Dask cluster runs with 1 (:mod:`rocket_sym.numeric.cluster`), so that N workers
    use N cores.

    Returns
    -------
    int
        At least 1.

    Examples
    --------
    >>> threads() >= 1
    True
    """
    wanted = os.environ.get("ROCKET_SYM_THREADS", "")
    if wanted.isdigit() and int(wanted) > 0:
        return int(wanted)
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:
        return max(1, os.cpu_count() or 1)


@lru_cache(maxsize=64)
def mapped(function: casadi.Function, n_cases: int, threaded: bool = True) -> casadi.Function:
    """``function`` mapped over ``n_cases`` cases (itself for one case).

    Parameters
    ----------
    function : casadi.Function
        A function of scalars.
    n_cases : int
        Batch size, >= 1.
    threaded : bool
        Use CasADi's thread map over :func:`threads` threads (from ``THREAD_MIN_CASES`` cases up).

    Returns
    -------
    casadi.Function
        Inputs and outputs ``1 x n_cases``.

    Examples
    --------
    >>> x = casadi.SX.sym("x")
    >>> mapped(casadi.Function("f", [x], [2 * x]), 3).size_in(0)
    (1, 3)
    """
    if n_cases == 1:
        return function
    if threaded and n_cases >= THREAD_MIN_CASES and threads() > 1:
        return function.map(n_cases, "thread", threads())
    return function.map(n_cases)


def evaluate(function: casadi.Function, inputs, threaded: bool = True) -> np.ndarray:
    """Evaluate a function of scalars on each case of a batch.

    Parameters
    ----------
    function : casadi.Function
        Scalar inputs and outputs (one case).
    inputs : sequence of array_like
        One 1-D array of ``n`` values per input of ``function``, in its order.
    threaded : bool
        Use :func:`threads` threads (from ``THREAD_MIN_CASES`` cases up); False for functions so cheap
        per case that CasADi's per-call bookkeeping, shared between threads, costs more than they save.

    Returns
    -------
    numpy.ndarray
        ``(function.n_out(), n)``: output ``i`` of case ``j`` at ``[i, j]``.

    Raises
    ------
    ValueError
        When the number of inputs or their lengths do not match, or the evaluation fails.

    Examples
    --------
    >>> x, y = casadi.SX.sym("x"), casadi.SX.sym("y")
    >>> evaluate(casadi.Function("f", [x, y], [x + y, x * y]), [[1.0, 2.0], [3.0, 4.0]])
    array([[4., 6.],
           [3., 8.]])
    """
    columns = [np.ascontiguousarray(a, dtype=np.float64).reshape(-1) for a in inputs]
    if len(columns) != function.n_in():
        raise ValueError(f"{function.name()} takes {function.n_in()} inputs, got {len(columns)}")
    n = columns[0].size if columns else 1
    if any(c.size != n for c in columns):
        raise ValueError(f"inputs of different lengths: {[c.size for c in columns]}")
    out = np.empty((function.n_out(), n))
    if n == 0:
        return out
    if n <= CHUNKED_MIN_CASES:
        _call(mapped(function, n, threaded), columns, out, 0, n)
        return out
    bounds = [(start, min(start + BATCH, n)) for start in range(0, n, BATCH)]
    # Built here, not in the workers: each map once, whichever thread asks first.
    maps = {stop - start: mapped(function, stop - start, False) for start, stop in bounds}
    if not threaded or threads() == 1:
        for start, stop in bounds:
            _call(maps[stop - start], columns, out, start, stop)
        return out
    with ThreadPoolExecutor(max_workers=threads()) as pool:
        for _ in pool.map(lambda b: _call(maps[b[1] - b[0]], columns, out, *b), bounds):
            pass
    return out


def _call(f: casadi.Function, columns, out: np.ndarray, start: int, stop: int) -> None:
    """Evaluate ``f`` (mapped over ``stop - start`` cases) on that slice, writing into ``out``."""
    buffer, run = f.buffer()
    # The slices are views of arrays the caller keeps alive: CasADi keeps only their addresses.
    for i, column in enumerate(columns):
        buffer.set_arg(i, memoryview(column[start:stop]))
    for i, row in enumerate(out):
        buffer.set_res(i, memoryview(row[start:stop]))
    run()
    if buffer.ret():
        raise ValueError(f"evaluating {f.name()} failed (status {buffer.ret()})")
