"""Public names of a package imported on first use (``rocket_sym``, ``rocket_sym.codegen``).

A package lists its names and the modules defining them, and takes its module-level ``__getattr__`` and
``__dir__`` from :func:`lazy_attributes`: ``import rocket_sym`` then imports neither SymPy nor CasADi, and
each name brings in what it needs when first used.  Imports nothing of rocket-sym.

Examples
--------
>>> getattr_, dir_ = lazy_attributes("demo", {"sqrt": "math"}, {})
>>> getattr_("sqrt")(9.0), dir_()
(3.0, ['sqrt'])
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Mapping

__all__ = ["lazy_attributes"]


def lazy_attributes(package: str, names: Mapping[str, str], namespace: Mapping) -> tuple[Callable, Callable]:
    """The module-level ``__getattr__`` and ``__dir__`` of a package whose public names load lazily.

    Parameters
    ----------
    package : str
        The package's name, for the message of an unknown attribute.
    names : mapping of str to str
        Public name -> module defining it.
    namespace : mapping
        The package's ``globals()`` (its own names, listed by ``__dir__`` beside the lazy ones).

    Returns
    -------
    (callable, callable)
        ``__getattr__(name)``, which imports the defining module on first use (``AttributeError`` for a name
        not listed), and ``__dir__()``.
    """
    def __getattr__(name):
        try:
            module = names[name]
        except KeyError:
            raise AttributeError(f"module {package!r} has no attribute {name!r}") from None
        return getattr(importlib.import_module(module), name)

    def __dir__():
        return sorted(set(namespace) | set(names))

    return __getattr__, __dir__
