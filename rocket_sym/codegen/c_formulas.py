"""Emit a library of scalar C functions from SymPy formulas (shared by the formula targets).

Each formula becomes ``double <prefix><name>(double ..., ...)``, its arguments being the formula's
free symbols in a stated order, with their SI units taken from the quantity declarations in
:mod:`rocket_sym.symbolic.quantities`.

Examples
--------
>>> import sympy as sp
>>> from rocket_sym.codegen.c_target import CContext
>>> from rocket_sym.symbolic.quantities import S
>>> r = formula_routine("mass_twice", 2 * S.M, ("M",), "M", "twice the mass", "-")
>>> [a.unit for a in r.arguments], r.result.unit
(['kg'], 'kg')
>>> code = formula_target("demo", (r,), CContext("rs_", "0" * 64, "0"), "Demo")
>>> sorted(code.sources)
['rs_demo.c']
"""

from __future__ import annotations

from rocket_sym.codegen.c_printer import CArgument, CResult, CRoutine, describe, emit_definition, si_unit
from rocket_sym.codegen.c_target import CContext, TargetCode

__all__ = ["formula_routine", "formula_target", "formula_emitter", "quantity_argument"]


def quantity_argument(name: str) -> CArgument:
    """The C argument for a declared quantity: its name, SI unit and description.

    Parameters
    ----------
    name : str
        A name in :data:`rocket_sym.symbolic.quantities.QUANTITIES` (another raises ``KeyError``: the
        callers pass the symbols of derived formulas, all declared).

    Returns
    -------
    CArgument
        Angles are stated in radians (they are declared dimensionless).

    Examples
    --------
    >>> quantity_argument("rho_a").unit
    'kg m^-3'
    """
    from rocket_sym.symbolic.quantities import QUANTITIES

    q = QUANTITIES[name]
    unit = si_unit(q.dimension)
    description = q.description
    return CArgument(name, unit, f"{q.notation}, {description}")


def formula_routine(name, expr, argument_order, result, title, equation) -> CRoutine:
    """Build the :class:`CRoutine` of one formula whose symbols are declared quantities.

    Parameters
    ----------
    name : str
        C function name without the prefix.
    expr : sympy.Expr
        The formula.
    argument_order : sequence of str
        Quantity names in the order wanted; only those the formula depends on become arguments.
    result : str or CResult
        Name of the quantity computed (in ``QUANTITIES``), for its unit and description; or a
        :class:`CResult` for a value that is not a declared quantity.
    title : str
        What the function computes.
    equation : str
        The report's equation, e.g. ``"eq. (17)"``.

    Returns
    -------
    CRoutine
        Arguments in ``argument_order`` filtered to the free symbols of ``expr``.

    Examples
    --------
    >>> from rocket_sym.symbolic.quantities import S
    >>> [a.name for a in formula_routine("f", S.T / S.M, ("M", "I", "T"), "M", "-", "-").arguments]
    ['M', 'T']
    """
    from rocket_sym.symbolic.quantities import QUANTITIES

    free = {s.name for s in expr.free_symbols}
    missing = free - set(argument_order)
    if missing:
        raise ValueError(f"{name}: no argument order given for {sorted(missing)}")
    arguments = tuple(quantity_argument(n) for n in argument_order if n in free)
    if not isinstance(result, CResult):
        q = QUANTITIES[result]
        result = CResult(result, si_unit(q.dimension), f"{q.notation}, {q.description}")
    return CRoutine(name, arguments, result, expr, equation, title)


def formula_target(target: str, routines, context: CContext, heading: str, intro: str = "") -> TargetCode:
    """One C source file, header declarations and README section for a list of formula routines.

    Parameters
    ----------
    target : str
        Target name; the source is ``<prefix><target>.c``.
    routines : sequence of CRoutine
        The functions.
    context : CContext
        Prefix and provenance.
    heading : str
        Title of the README section.
    intro : str
        A paragraph for the README section.

    Returns
    -------
    TargetCode
        Sources, header text, README text and the routines.
    """
    prefix = context.prefix
    source = "\n\n".join([
        context.banner(),
        "#include <math.h>\n" f'#include "{context.header_name}"',
        *(emit_definition(r, prefix) for r in routines),
    ]) + "\n"
    header = "\n\n".join(
        "\n".join(["/* " + describe(r, prefix)[0], *(f" * {line}" for line in describe(r, prefix)[2:]),
                   " */", r.prototype(prefix)])
        for r in routines
    )
    readme = [f"## {heading}", ""]
    if intro:
        readme += [intro, ""]
    for r in routines:
        readme += [f"### `{r.signature(prefix)}`", "", f"{r.title} ({r.equation}).", "",
                   "| # | argument | unit | meaning |", "|---|---|---|---|"]
        readme += [f"| {i} | `{a.name}` | {a.unit} | {a.description} |" for i, a in enumerate(r.arguments, 1)]
        readme += ["", f"Returns `{r.result.name}` [{r.result.unit}]: {r.result.description}.", ""]
    return TargetCode(
        name=target,
        sources={f"{prefix}{target}.c": source},
        header=header,
        readme="\n".join(readme),
        routines=tuple(routines),
    )


def formula_emitter(target: str, routines, heading: str, intro: str = ""):
    """The emitter of a formula target (rule 1 of :mod:`rocket_sym.codegen.c_target`).

    Parameters
    ----------
    target, heading, intro : str
        As for :func:`formula_target`.
    routines : callable
        ``routines() -> sequence of CRoutine``, called by each ``emit`` (the SymPy work is done only
        for a target that is chosen).

    Returns
    -------
    callable
        ``emit(context: CContext) -> TargetCode``: :func:`formula_target` of ``routines()``.

    Examples
    --------
    >>> from rocket_sym.symbolic.quantities import S
    >>> emit = formula_emitter("demo", lambda: (formula_routine("m2", 2 * S.M, ("M",), "M", "2 M", "-"),),
    ...                        "Demo")
    >>> sorted(emit(CContext("rs_", "0" * 64, "0")).sources)
    ['rs_demo.c']
    """

    def emit(context: CContext) -> TargetCode:
        return formula_target(target, routines(), context, heading, intro)

    emit.__doc__ = (f"Generate the C functions of the target ``{target}``: {heading}.\n\n"
                    "``context`` (a :class:`~rocket_sym.codegen.c_target.CContext`) gives the prefix and the "
                    f"provenance; returns the :class:`~rocket_sym.codegen.c_target.TargetCode` of "
                    f"``<prefix>{target}.c``, its declarations and README section.")
    return emit
