"""SymPy -> NumPy: a vectorised function of named arguments from a SymPy expression.

A thin, documented front to :func:`sympy.lambdify` with the ``numpy`` module, for code that wants
NumPy arrays in and out (the dispersion formulas, reference integrators in the tests).  It does the
one thing ``lambdify`` leaves to the caller: a constant expression still broadcasts against its
arguments, so ``f(array)`` always has the arguments' shape.

Examples
--------
>>> import numpy as np, sympy as sp
>>> x, y = sp.symbols("x y")
>>> f = numpy_function(x * sp.sqrt(y), (x, y))
>>> f(np.array([1.0, 2.0]), 4.0)
array([2., 4.])
>>> numpy_function(sp.Integer(3), (x,))(np.zeros(2))
array([3., 3.])
"""

from __future__ import annotations

import numpy as np
import sympy as sp

__all__ = ["numpy_function"]


def numpy_function(expr, args):
    """Return a NumPy function of ``args`` evaluating ``expr``.

    Parameters
    ----------
    expr : sympy.Basic or sympy.Matrix
        The expression (a Matrix gives an array of its shape per evaluation point).
    args : sequence of sympy.Symbol
        The arguments, in call order.

    Returns
    -------
    callable
        ``f(*values)``; ``values`` are array_like (converted to float arrays) and broadcast together.  Its ``__doc__`` names the
        argument order.

    Examples
    --------
    >>> import sympy as sp
    >>> a = sp.Symbol("a")
    >>> float(numpy_function(sp.exp(a), [a])(0.0))
    1.0
    """
    args = tuple(args)
    raw = sp.lambdify(args, expr, modules="numpy", cse=True)
    scalar = not isinstance(expr, sp.MatrixBase)

    def function(*values):
        values = [np.asarray(v, dtype=float) for v in values]
        result = raw(*values)
        if scalar:
            shape = np.broadcast_shapes(*(np.shape(v) for v in values)) if values else ()
            return np.broadcast_to(np.asarray(result, float), shape) + 0.0
        return np.asarray(result, float)

    function.__doc__ = f"{expr}\n\nArguments, in order: {', '.join(str(s) for s in args)}."
    function.__name__ = "numpy_function"
    return function
