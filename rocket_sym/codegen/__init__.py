"""SymPy -> CasADi, NumPy (and C, through CasADi) code generation, with an on-disk cache.

Modules, one job each:

* :mod:`~rocket_sym.codegen.casadi_walker` -- :func:`to_casadi`, the SymPy -> CasADi expression walker;
* :mod:`~rocket_sym.codegen.numpy_backend` -- :func:`numpy_function`, SymPy -> vectorised NumPy;
* :mod:`~rocket_sym.codegen.rhs` -- the model's right-hand side and change of variable as CasADi functions;
* :mod:`~rocket_sym.codegen.cache` -- the disk cache keyed by a hash of the model (imports no SymPy).

The names are loaded lazily so that ``import rocket_sym.codegen.cache`` does not import SymPy.

Examples
--------
>>> import sympy as sp
>>> from rocket_sym.codegen import numpy_function
>>> x = sp.Symbol("x")
>>> float(numpy_function(x**2, [x])(3.0))
9.0
"""

from __future__ import annotations

from rocket_sym.lazy import lazy_attributes

_LAZY = {
    "to_casadi": "rocket_sym.codegen.casadi_walker",
    "numpy_function": "rocket_sym.codegen.numpy_backend",
    "rhs_function": "rocket_sym.codegen.rhs",
    "kinematics_functions": "rocket_sym.codegen.rhs",
}

__all__ = sorted(_LAZY)

__getattr__, __dir__ = lazy_attributes(__name__, _LAZY, globals())
