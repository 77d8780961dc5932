"""C99 code for one SymPy expression: the target-independent core of the C generator.

A :class:`CRoutine` describes one C function (name, ordered arguments with their units, result,
SymPy expression, the report's equation); :func:`emit_definition` and :meth:`CRoutine.prototype`
print it with :class:`RocketC99Printer`, a small subclass of SymPy's ``C99CodePrinter`` that prints the
constants π and e as numeric literals (``M_PI`` is hidden by ``-std=c99``) and never uses the
``M_SQRT2``-style macros, so the code compiles with any C99 compiler and only ``<math.h>``.
Common subexpressions are hoisted into ``const double`` locals with :func:`sympy.cse`.

Examples
--------
>>> import sympy as sp
>>> x = sp.Symbol("x", positive=True)
>>> r = CRoutine("twice_pi", (CArgument("x", "m", "a length"),), CResult("y", "m", "the result"),
...              2 * sp.pi * x, "(none)", "example")
>>> print(r.prototype("rs_"))
double rs_twice_pi(double x);
>>> RocketC99Printer().doprint(sp.sqrt(2) * sp.pi)
'sqrt(2)*3.141592653589793'
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import sympy as sp
from sympy.printing.c import C99CodePrinter

from rocket_sym.symbolic.dimensions import SI_UNITS, dimension_text

__all__ = [
    "RocketC99Printer",
    "CArgument",
    "CResult",
    "CValue",
    "CRoutine",
    "emit_definition",
    "emit_comment",
    "si_unit",
    "check_prefix",
    "C_IDENTIFIER",
]

C_IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")


class RocketC99Printer(C99CodePrinter):
    """SymPy's C99 printer, printing number symbols as literals and using no math macros.

    ``pi`` becomes ``3.141592653589793`` (the double nearest π, as ``repr`` prints it, which reads
    back exactly), so no ``M_PI`` declaration is needed under ``-std=c99``.

    Examples
    --------
    >>> import sympy as sp
    >>> RocketC99Printer().doprint(sp.E * sp.Symbol("x"))
    '2.718281828459045*x'
    """

    def __init__(self, settings=None):
        super().__init__({"math_macros": {}, **(settings or {})})

    def _print_NumberSymbol(self, expr):
        return repr(float(expr))

    _print_Pi = _print_NumberSymbol
    _print_Exp1 = _print_NumberSymbol


@dataclass(frozen=True)
class CValue:
    """A value a generated C function takes or returns.

    The one record behind :data:`CArgument` and :data:`CResult`; the function's doc comment
    (:func:`describe`) prints each as ``name [unit]: description``.

    Parameters
    ----------
    name : str
        The C name (the quantity's name in :mod:`rocket_sym.symbolic.quantities`).
    unit : str
        SI unit of the value (``"1"`` for a pure number, angles in radians).
    description : str
        What the value is.
    """

    name: str
    unit: str
    description: str


CArgument = CValue
"""An argument of a generated C function."""

CResult = CValue
"""What a generated C function returns."""


@dataclass(frozen=True)
class CRoutine:
    """A C function ``double <prefix><name>(double arg, ...)`` returning one SymPy expression.

    Built by :func:`rocket_sym.codegen.c_formulas.formula_routine` from a declared formula; construction
    refuses (``ValueError``) an expression in a symbol that is not an argument and a name that is not a C
    identifier, so the printed body reads only its arguments (and its own ``const`` locals).

    Parameters
    ----------
    name : str
        Function name without the prefix.
    arguments : tuple of CArgument
        In the order of the C signature; their names are the expression's free symbols.
    result : CResult
        The value returned.
    expr : sympy.Expr
        The expression, in the symbols named by ``arguments``.
    equation : str
        Where it comes from in the report (``"eq. (17)"``).
    title : str
        One line on what the function computes.
    """

    name: str
    arguments: tuple[CArgument, ...]
    result: CResult
    expr: sp.Expr
    equation: str
    title: str

    def __post_init__(self):
        names = [a.name for a in self.arguments]
        free = {s.name for s in self.expr.free_symbols}
        if free - set(names):
            raise ValueError(f"{self.name}: the expression depends on {sorted(free - set(names))}, "
                             f"which are not arguments {names}")
        for name in [self.name, *names]:
            if not C_IDENTIFIER.match(name):
                raise ValueError(f"{name!r} is not a C identifier")

    def signature(self, prefix: str) -> str:
        """The C declarator, e.g. ``double rs_K(double A, double C_N_alpha)``."""
        args = ", ".join(f"double {a.name}" for a in self.arguments) or "void"
        return f"double {prefix}{self.name}({args})"

    def prototype(self, prefix: str) -> str:
        """The declaration for the header: :meth:`signature` and ``;`` (``double p_one(void);``)."""
        return self.signature(prefix) + ";"


def emit_comment(lines, indent: str = "") -> str:
    """A C block comment of the given lines (``*/`` inside a line is defused).

    Parameters
    ----------
    lines : iterable of str
        The comment's lines.
    indent : str
        Prefix of every line (the enclosing code's indentation).
    """
    body = "\n".join(f"{indent} * {line}".rstrip() for line in lines)
    return f"{indent}/*\n{body.replace('*/', '* /')}\n{indent} */"


def emit_definition(routine: CRoutine, prefix: str) -> str:
    """The C definition of ``routine``, its doc comment and its body.

    Parameters
    ----------
    routine : CRoutine
        The function.
    prefix : str
        The symbol prefix.

    Returns
    -------
    str
        C99 source text.

    Examples
    --------
    >>> import sympy as sp
    >>> x = sp.Symbol("x")
    >>> r = CRoutine("sq", (CArgument("x", "1", "x"),), CResult("y", "1", "x^2"), (x + 1)**2 * (x + 1),
    ...              "-", "cube")
    >>> print(emit_definition(r, "p_").splitlines()[-2].strip())
    return pow(x + 1, 3);
    """
    printer = RocketC99Printer()
    symbols = sp.numbered_symbols("t_")
    replacements, (reduced,) = sp.cse([routine.expr], symbols=symbols, optimizations=None)
    body = [f"    const double {printer.doprint(s)} = {printer.doprint(e)};" for s, e in replacements]
    body.append(f"    return {printer.doprint(reduced)};")
    return "\n".join([
        emit_comment(describe(routine, prefix)),
        routine.signature(prefix),
        "{",
        *body,
        "}",
    ])


def describe(routine: CRoutine, prefix: str) -> list[str]:
    """Lines documenting ``routine``: title, source equation, arguments in order with units, result."""
    lines = [f"{prefix}{routine.name}: {routine.title} ({routine.equation}).", ""]
    for i, a in enumerate(routine.arguments, 1):
        lines.append(f"  {i}. {a.name} [{a.unit}]: {a.description}")
    lines.append(f"Returns {routine.result.name} [{routine.result.unit}]: {routine.result.description}")
    return lines


def si_unit(dimension) -> str:
    """The SI unit of a ``sympy.physics.units`` dimension, e.g. ``"kg m^2"``, ``"1"``.

    Parameters
    ----------
    dimension : sympy.physics.units.Dimension
        A dimension in SI's base dimensions.

    Returns
    -------
    str
        Base units with integer or rational powers; ``"1"`` for a dimensionless quantity
        (:func:`rocket_sym.symbolic.dimensions.dimension_text`).

    Examples
    --------
    >>> from sympy.physics.units import length, mass, time
    >>> si_unit(mass * length / time**2), si_unit(length / length)
    ('kg m s^-2', '1')
    """
    return dimension_text(dimension, SI_UNITS)


def check_prefix(prefix: str) -> str:
    """Return ``prefix`` if it can start C identifiers, else raise ``InputError``.

    Parameters
    ----------
    prefix : str
        The symbol prefix (a letter, then letters, digits or ``_``; at most 32 characters).

    Returns
    -------
    str
        The same prefix.

    Examples
    --------
    >>> check_prefix("rs_")
    'rs_'
    """
    from rocket_sym.errors import InputError

    if not isinstance(prefix, str) or not re.fullmatch(r"[A-Za-z][A-Za-z0-9_]{0,31}", prefix):
        raise InputError(f"prefix (--prefix): {prefix!r} cannot start C identifiers; expected a letter followed by "
                         "letters, digits or '_' (at most 32 characters), e.g. 'rs_'")
    return prefix
