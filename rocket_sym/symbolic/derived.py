"""The record of one derived equation: the result and the steps that produced it.

Every equation of the report that rocket-sym rebuilds is returned as a :class:`Derived`: its id (the
report's equation number as a string, or a descriptive id for an unnumbered expression), the final
:class:`sympy.Eq`, the quantity it is solved for when forms are compared, and the intermediate steps in
the order SymPy produced them, so a reader can follow the derivation.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

import sympy as sp

__all__ = ["Step", "Derived", "derivation_records"]


@dataclass(frozen=True)
class Step:
    """One step of a derivation.

    A :class:`Derived` keeps its steps in the order SymPy produced them; ``rocket-sym derive`` shows each
    as its description and the LaTeX of ``expr``.

    Parameters
    ----------
    description : str
        What was done ("substitute V = Tt/M (1)", "divide by M").
    expr : sympy.Basic
        The expression or equation after the step.
    """

    description: str
    expr: sp.Basic


@dataclass(frozen=True)
class Derived:
    """An equation rebuilt by SymPy.

    Parameters
    ----------
    id : str
        Report equation number ("1" to "43") or a descriptive id for an unnumbered expression.
    title : str
        Short title.
    equation : sympy.Eq
        The result, arranged as the report arranges it where SymPy allows.
    solve_for : sympy.Basic
        The symbol, function or derivative the equation is solved for when two forms are compared.
    steps : tuple of Step
        The derivation, in order; empty for a definition.
    section : str
        The report's section heading where the equation stands.
    """

    id: str
    title: str
    equation: sp.Eq
    solve_for: sp.Basic
    steps: tuple[Step, ...] = field(default_factory=tuple)
    section: str = ""

    def __repr__(self) -> str:
        return f"Derived({self.id!r}, {self.title!r}: {sp.sstr(self.equation)}; {len(self.steps)} steps)"

    def _repr_latex_(self) -> str:
        number = f"({self.id})" if self.id.isdigit() else self.id.replace("_", " ")
        return f"$$\\text{{{number} {self.title}:}}\\quad {sp.latex(self.equation)}$$"

    def solved(self) -> sp.Expr:
        """The equation solved for :attr:`solve_for`.

        Returns
        -------
        sympy.Expr
            The unique solution; raises ``ValueError`` if SymPy finds none or several.
        """
        return solve_unique(self.equation, self.solve_for)


def solve_unique(equation: sp.Eq, target: sp.Basic) -> sp.Expr:
    """Solve ``equation`` for ``target`` (a symbol, an applied function or a derivative).

    Derivatives and applied functions are replaced by a dummy symbol for the solve, which is what makes
    ``solve`` usable on differential equations solved for their highest derivative.

    Parameters
    ----------
    equation : sympy.Eq
    target : sympy.Basic

    Returns
    -------
    sympy.Expr
        The solution.

    Raises
    ------
    ValueError
        If there is not exactly one solution.
    """
    dummy = sp.Dummy("target")
    # xreplace, not subs: subs would also rewrite higher derivatives of target (d²θ/dt² becomes
    # d(dummy)/dt = 0 when solving for dθ/dt).
    eq = equation.xreplace({target: dummy})
    solutions = sp.solve(eq, dummy, dict=False)
    if len(solutions) != 1:
        raise ValueError(f"expected one solution for {target}, got {solutions}")
    return solutions[0]


def derivation_records(build):
    """Make ``build`` a module's public ``derive_*`` function: derived once, a fresh dict on every call.

    Parameters
    ----------
    build : callable
        ``build() -> dict of str to Derived``: the derivation (its name and docstring are kept).

    Returns
    -------
    callable
        ``() -> dict of str to Derived``; the records are frozen and shared, the dict is the caller's.

    Examples
    --------
    >>> @derivation_records
    ... def derive_demo():
    ...     return {"x": Derived("x", "x", sp.Eq(sp.Symbol("x"), 1), sp.Symbol("x"))}
    >>> d = derive_demo(); d.clear(); list(derive_demo())
    ['x']
    """
    cached = functools.lru_cache(maxsize=None)(build)

    @functools.wraps(build)
    def records() -> dict:
        return dict(cached())

    return records
