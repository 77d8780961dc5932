"""Exceptions that rocket-sym raises for bad input.

:class:`InputError` is a :class:`ValueError`, so library users can catch either; the command line maps
it to exit status 2 and prints its message without a traceback.  :class:`DerivationError` is a broken
invariant of a derivation (a bug in rocket-sym or its SymPy, never the user's input).
"""

__all__ = ["InputError", "DerivationError"]


class InputError(ValueError):
    """Bad input from a user: the message names the argument or field, the value and what was expected.

    Examples
    --------
    >>> raise InputError("tau1 must be > 0, got -1.0")
    Traceback (most recent call last):
    ...
    rocket_sym.errors.InputError: tau1 must be > 0, got -1.0
    """


class DerivationError(ArithmeticError):
    """A derivation's invariant does not hold (an equation without its unique root, steps out of step).

    Examples
    --------
    >>> raise DerivationError("V_1_for_tau1: expected one root, got []")
    Traceback (most recent call last):
    ...
    rocket_sym.errors.DerivationError: V_1_for_tau1: expected one root, got []
    """
