"""Exceptions that rocket-sym raises for bad input.

:class:`InputError` is a :class:`ValueError`, so library users can catch either; the command line maps
it to exit status 2 and prints its message without a traceback.
"""

__all__ = ["InputError"]


class InputError(ValueError):
    """Bad input from a user: the message names the argument or field, the value and what was expected.

    Examples
    --------
    >>> raise InputError("tau1 must be > 0, got -1.0")
    Traceback (most recent call last):
    ...
    rocket_sym.errors.InputError: tau1 must be > 0, got -1.0
    """
