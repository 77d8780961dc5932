"""rocket-sym: NOL Ballistics Research Report 103 (1965) as living, checked, executable mathematics.

The public API is loaded lazily so that numeric work never imports SymPy:

>>> import rocket_sym
>>> round(float(rocket_sym.drift_ratio(K=0.05, J=0.0, B=0.0, tau1=1.0, theta1=1.0)), 3)
0.332
"""

from __future__ import annotations

import importlib

__version__ = "0.1.0"

_LAZY = {
    "drift_ratio": "rocket_sym.numeric.api",
    "trajectory": "rocket_sym.numeric.api",
    "sensitivities": "rocket_sym.numeric.api",
    "load_rocket": "rocket_sym.numeric.rocket",
    "rolling_drift": "rocket_sym.numeric.rolling",
    "rolling_trajectory": "rocket_sym.numeric.rolling",
    "full_trajectory": "rocket_sym.numeric.full_rocket",
    "validate": "rocket_sym.numeric.validation",
    "InputError": "rocket_sym.errors",
}

__all__ = sorted(_LAZY)


def __getattr__(name):
    try:
        module = _LAZY[name]
    except KeyError:
        raise AttributeError(f"module 'rocket_sym' has no attribute {name!r}") from None
    return getattr(importlib.import_module(module), name)


def __dir__():
    return sorted(set(globals()) | set(_LAZY))
