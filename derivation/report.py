"""The derivation report as data: every equation's steps, status, unit check, and the errata.

:func:`derivation_report` runs the check of every registered section (:mod:`derivation.sections`) and
returns a :class:`DerivationReport`; :meth:`DerivationReport.as_json` gives the document of the
``rocket-sym derive --format json`` contract (docs/contracts.md).  The renderers in
:mod:`derivation.render` read the same object, so the three formats always say the same thing.

Examples
--------
>>> report = derivation_report()
>>> report.as_json()["dimensions"]["k"]
'time**-4'
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from derivation.check import EquationCheck, Erratum
from derivation.sections import check_all
from derivation.printed_symbols import printed_latex
from rocket_sym.symbolic.dimensions import DefinedDimension, defined_dimensions, dimension_name
from rocket_sym.symbolic.model import derive_all

__all__ = ["DerivationReport", "derivation_report", "step_latex"]


def step_latex(expr: sp.Basic) -> str:
    """LaTeX of a derivation step in the report's notation."""
    return printed_latex(expr)


@dataclass(frozen=True)
class DerivationReport:
    """Everything ``rocket-sym derive`` shows.

    Attributes
    ----------
    checks : tuple of EquationCheck
        One per printed equation, in the report's order.
    dimensions : dict of str to DefinedDimension
        λ, k, K, J, B, τ, τ₁, x′, y′ with the dimension computed from their definitions.
    unprinted : tuple of str
        Ids of derived equations that no section module prints (shown for completeness).
    """

    checks: tuple[EquationCheck, ...]
    dimensions: dict[str, DefinedDimension]
    unprinted: tuple[str, ...]

    @property
    def errata(self) -> tuple[Erratum, ...]:
        """All errata, in the report's order."""
        return tuple(e for c in self.checks for e in c.errata)

    @property
    def sections(self) -> list[tuple[str, list[EquationCheck]]]:
        """The checks grouped by section title, in order."""
        groups: list[tuple[str, list[EquationCheck]]] = []
        for check in self.checks:
            if not groups or groups[-1][0] != check.section:
                groups.append((check.section, []))
            groups[-1][1].append(check)
        return groups

    @property
    def all_derived_consistent(self) -> bool:
        """True when every derived equation is dimensionally homogeneous."""
        return all(c.derived_dimensions.consistent for c in self.checks)

    def as_json(self) -> dict:
        """The JSON document of the ``derive`` contract.

        Returns
        -------
        dict
            ``{"equations": [...], "dimensions": {...}, "dimension_checks": {...}, "errata": [...]}``.
        """
        equations = []
        for c in self.checks:
            kinds = sorted({d.kind for d in c.discrepancies})
            equations.append({
                "id": c.printed.id,
                "title": c.printed.title,
                "section": c.section,
                "status": c.status,
                "dimensionally_consistent": c.dimensions.consistent,
                "derived_dimensionally_consistent": c.derived_dimensions.consistent,
                "dimension": c.derived_dimensions.dimension,
                "printed": c.printed.latex,
                "printed_sympy": printed_latex(sp.Eq(c.printed.members[0], c.printed.members[-1], evaluate=False)),
                "derived": printed_latex(c.derived.equation),
                "derived_id": c.derived.id,
                "note": c.note,
                "kind": kinds[0] if len(kinds) == 1 else ", ".join(kinds),
                "dimension_message": c.dimensions.message,
                "steps": [{"description": s.description, "latex": step_latex(s.expr)} for s in c.derived.steps],
            })
        return {
            "equations": equations,
            "dimensions": {name: dimension_name(d.computed) for name, d in self.dimensions.items()},
            "dimension_checks": {
                name: {"computed": dimension_name(d.computed), "declared": dimension_name(d.declared),
                       "agrees_with_declaration": d.agrees, "from": d.source, "expression": printed_latex(d.expression)}
                for name, d in self.dimensions.items()},
            "errata": [e.as_dict() for e in self.errata],
        }


@lru_cache(maxsize=None)
def derivation_report() -> DerivationReport:
    """Check every printed equation and compute the parameters' dimensions.

    Returns
    -------
    DerivationReport
    """
    checks = check_all()
    compared = {c.derived.id for c in checks}
    unprinted = tuple(i for i in derive_all() if i not in compared)
    return DerivationReport(checks, defined_dimensions(), unprinted)
