"""The record of one equation as the report prints it.

A :class:`PrintedEquation` holds the printed LaTeX copied from the transcription
(NOL Ballistics Research Report 103, 1965, as transcribed; misprints and OCR slips included) and a SymPy transcription
of that printed form, built from the declared symbols of :mod:`rocket_sym.symbolic.quantities` and,
for symbols that appear only in the printed text, from :mod:`derivation.printed_symbols`.

A printed line of the form ``a = b = c`` is a *chain*: ``members`` holds ``(a, b, c)`` and every member
is checked.  A plain equation has two members.  Matrix members stand for a set of values, such as
(26) "θ₁ = 1; θ̇₁, ẏ₁ and y₁ = 0".

A :class:`Section` is one section of the report as the check reads it: its heading, its printed
equations and, where the section needs them, its own derived counterparts and numerical check (the
interface is described in :mod:`derivation`).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import sympy as sp

__all__ = ["PrintedEquation", "Section", "HALF", "QUARTER"]

HALF = sp.Rational(1, 2)
"""The exponent 1/2 of the printed forms, exact."""

QUARTER = sp.Rational(1, 4)
"""The exponent 1/4 of the printed forms, exact."""


@dataclass(frozen=True)
class PrintedEquation:
    """One printed equation (or chain of equalities) of the report.

    Parameters
    ----------
    id : str
        The report's equation number ("7") or a descriptive id for an unnumbered expression
        ("standard_input").
    title : str
        Short title.
    latex : str
        The printed LaTeX, copied from the transcription.
    members : tuple of sympy.Basic
        The SymPy transcription of the printed form: the members of the chain ``m0 = m1 = ...``
        (at least two).
    note : str
        How the transcription was read (e.g. "(10) is an operator identity, applied to θ").
    derived_id : str or None
        Id of the derived equation to compare with; ``None`` means the same as ``id``.

    Examples
    --------
    >>> import sympy as sp
    >>> from rocket_sym.symbolic.quantities import S
    >>> p = PrintedEquation("9", "Dimensionless time", r"\\tau = k^{1/4}t", (S.tau1, S.k))
    >>> len(p.equations())
    1
    """

    id: str
    title: str
    latex: str
    members: tuple
    note: str = ""
    derived_id: str | None = None

    def __post_init__(self):
        if len(self.members) < 2:
            raise ValueError(f"printed equation {self.id}: a chain needs two members, got {self.members}")

    @property
    def compare_with(self) -> str:
        """Id of the derived equation this printed form is compared with."""
        return self.derived_id or self.id

    def equations(self) -> tuple[sp.Eq, ...]:
        """The chain as equations ``m0 = m1``, ``m1 = m2``, ... (unevaluated).

        Returns
        -------
        tuple of sympy.Eq
        """
        return tuple(sp.Eq(a, b, evaluate=False) for a, b in zip(self.members, self.members[1:]))


@dataclass(frozen=True)
class Section:
    """One section of the report: its heading, its printed equations and the optional hooks of the check.

    Parameters
    ----------
    name : str
        The section module's name (``__name__``), for messages.
    title : str
        The report's section heading, used as the heading of the derivation report.
    printed : callable
        ``printed() -> tuple of PrintedEquation``, the section's equations in the report's order.
    derived : callable or None
        ``derived() -> dict of str to Derived``, the derived counterparts when they are not in
        :func:`rocket_sym.symbolic.model.derive_all` (``None``, the default).
    numerical_check : callable or None
        ``numerical_check(printed) -> (tuple of Discrepancy, str)``, for equations fitted to computed
        values rather than derived (:func:`derivation.check.check_numerical`).

    Examples
    --------
    >>> from rocket_sym.symbolic.quantities import S
    >>> s = Section("planted", "A section", lambda: (PrintedEquation("9", "τ", "x", (S.tau1, S.k)),))
    >>> [p.id for p in s.printed()], s.derived is None
    (['9'], True)
    """

    name: str
    title: str
    printed: Callable[[], tuple[PrintedEquation, ...]]
    derived: Callable[[], dict] | None = None
    numerical_check: Callable | None = None
