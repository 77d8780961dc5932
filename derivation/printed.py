"""The record of one equation as the report prints it.

A :class:`PrintedEquation` holds the printed LaTeX copied from the transcription
(NOL Ballistics Research Report 103, 1965, as transcribed; misprints and OCR slips included) and a SymPy transcription
of that printed form, built from the declared symbols of :mod:`rocket_sym.symbolic.quantities` and,
for symbols that appear only in the printed text, from :mod:`derivation.printed_symbols`.

A printed line of the form ``a = b = c`` is a *chain*: ``members`` holds ``(a, b, c)`` and every member
is checked.  A plain equation has two members.  Matrix members stand for a set of values, such as
(26) "θ₁ = 1; θ̇₁, ẏ₁ and y₁ = 0".
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

__all__ = ["PrintedEquation"]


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
