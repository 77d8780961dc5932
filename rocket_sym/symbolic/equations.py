"""The derived equations as one object for a person at a prompt or in a notebook: :func:`derive`.

:func:`derive` returns the records of :func:`rocket_sym.symbolic.model.derive_all` (one
:class:`~rocket_sym.symbolic.derived.Derived` per equation, with its steps), as an :class:`Equations`
mapping that shows itself as a short list (``repr``) or a table with the equations in LaTeX (Jupyter).
The comparison with the forms the report prints (the errata) is ``rocket-sym derive``.

Examples
--------
>>> from rocket_sym.symbolic.equations import derive
>>> derive("17").title
'Coupling parameter K'
>>> len(derive()) > 43
True
"""

from __future__ import annotations

from collections.abc import Mapping

import sympy as sp

from rocket_sym.errors import InputError
from rocket_sym.symbolic.derived import Derived

__all__ = ["Equations", "derive"]


class Equations(Mapping):
    """Derived equations keyed by id (``"1"`` to ``"43"`` and descriptive ids), in the report's order.

    Parameters
    ----------
    derived : dict of str to Derived
    """

    def __init__(self, derived: dict[str, Derived]):
        self._derived = dict(derived)

    def __getitem__(self, key) -> Derived:
        return self._derived[str(key)]

    def __iter__(self):
        return iter(self._derived)

    def __len__(self) -> int:
        return len(self._derived)

    def __repr__(self) -> str:
        ids = list(self._derived)
        shown = ", ".join(ids[:8]) + (", ..." if len(ids) > 8 else "")
        return f"Equations({len(ids)} derived: {shown}; derive('17') for one)"

    def records(self) -> list[dict]:
        """One dict per equation: ``id, title, section, equation`` (SymPy's text form), ``steps``."""
        return [{"id": d.id, "title": d.title, "section": d.section, "equation": sp.sstr(d.equation),
                 "steps": len(d.steps)} for d in self._derived.values()]

    def _repr_markdown_(self) -> str:
        from rocket_sym.markdown import table

        return table(["id", "title", "equation"],
                     [[d.id, d.title, f"${sp.latex(d.equation)}$"] for d in self._derived.values()])


def derive(equation=None):
    """The equations of the report rebuilt by SymPy, or one of them.

    Parameters
    ----------
    equation : str or int, optional
        An id: the report's equation number (``17`` or ``"17"``) or a descriptive id such as
        ``"angle_of_attack"``. All equations when omitted.

    Returns
    -------
    Equations or Derived
        All records, or the one asked for (its ``equation`` a :class:`sympy.Eq`, its ``steps`` the
        derivation).

    Raises
    ------
    InputError
        For an id that is not derived, naming the valid ones.

    Examples
    --------
    >>> derive(20).equation
    Eq(xp(tau), tau**2/2)
    """
    from rocket_sym.symbolic.model import derive_all

    found = Equations(derive_all())
    if equation is None:
        return found
    key = str(equation)
    if key not in found:
        raise InputError(f"equation: {equation!r} is not derived; expected one of {', '.join(found)}")
    return found[key]
