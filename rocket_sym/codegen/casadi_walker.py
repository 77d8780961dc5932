"""Translate a SymPy expression into a CasADi expression, node by node.

One small walker instead of ``sympy.lambdify(..., modules=casadi)``: lambdify cannot take matrix
arguments, ``Piecewise`` or ``Min``, and hides which node types are supported.  Here every supported
node type has one entry in :data:`_FUNCTIONS` or one branch in :func:`to_casadi`; anything else raises
:class:`UnsupportedExpression` naming the node, so a new construct in the model fails loudly at
generation time, never silently at run time.

Symbols are matched **by name** to the CasADi symbols the caller supplies, so the SymPy assumptions
(``positive=True``, ``real=True``) of the model's symbols do not have to be reproduced.

Examples
--------
>>> import casadi, sympy
>>> a, b = sympy.symbols("a b")
>>> expr = sympy.sqrt(a) * sympy.exp(-b) + a**2 / 3
>>> sa, sb = casadi.SX.sym("a"), casadi.SX.sym("b")
>>> f = casadi.Function("f", [sa, sb], [to_casadi(expr, {"a": sa, "b": sb})])
>>> round(float(f(4.0, 0.0)), 12)
7.333333333333
"""

from __future__ import annotations

from collections.abc import Mapping

import casadi
import sympy as sp

__all__ = ["to_casadi", "UnsupportedExpression"]


class UnsupportedExpression(TypeError):
    """A SymPy node type the walker does not translate (the message names it)."""


_FUNCTIONS = {
    sp.exp: casadi.exp,
    sp.log: casadi.log,
    sp.sin: casadi.sin,
    sp.cos: casadi.cos,
    sp.tan: casadi.tan,
    sp.asin: casadi.asin,
    sp.acos: casadi.acos,
    sp.atan: casadi.atan,
    sp.sinh: casadi.sinh,
    sp.cosh: casadi.cosh,
    sp.tanh: casadi.tanh,
    sp.Abs: casadi.fabs,
    sp.sign: casadi.sign,
    sp.floor: casadi.floor,
    sp.ceiling: casadi.ceil,
}
"""SymPy function class -> CasADi function of one argument."""

_RELATIONS = {
    sp.StrictLessThan: lambda a, b: a < b,
    sp.LessThan: lambda a, b: a <= b,
    sp.StrictGreaterThan: lambda a, b: a > b,
    sp.GreaterThan: lambda a, b: a >= b,
    sp.Equality: lambda a, b: a == b,
    sp.Unequality: lambda a, b: a != b,
}


def to_casadi(expr, symbols: Mapping[str, object], late=()):
    """Translate ``expr`` into a CasADi expression.

    Parameters
    ----------
    expr : sympy.Basic or number
        The expression. Supported nodes: ``Add``, ``Mul``, ``Pow`` (any exponent; integer powers become
        products via CasADi's ``constpow``, ``1/2`` becomes ``sqrt``), ``Symbol``, ``Integer``,
        ``Rational``, ``Float``, ``pi``, ``E``, the functions of :data:`_FUNCTIONS`, ``Min``, ``Max``,
        ``Piecewise`` (with relational and boolean conditions), relations and ``And``/``Or``/``Not``.
    symbols : mapping of str to casadi.SX or casadi.MX
        CasADi expression for each SymPy symbol name appearing in ``expr``.
    late : iterable of str, optional
        Names of symbols whose values arrive last (the states of an integrator).  Sums and products
        combine the terms free of them first, then the rest in a balanced tree, which shortens the
        chain of dependent operations through those symbols (the same value up to rounding).

    Returns
    -------
    casadi.SX or casadi.MX or float
        The translated expression (a float for a constant expression).

    Raises
    ------
    UnsupportedExpression
        For a node type not listed above.
    KeyError
        For a symbol whose name is not in ``symbols`` (the message names it).

    Examples
    --------
    >>> import casadi, sympy
    >>> x = sympy.Symbol("x")
    >>> sx = casadi.SX.sym("x")
    >>> f = casadi.Function("f", [sx], [to_casadi(x**2 + sympy.Rational(1, 2), {"x": sx})])
    >>> float(f(3.0))
    9.5
    """
    return _Walker(symbols, frozenset(late)).walk(sp.sympify(expr, strict=True))


class _Walker:
    def __init__(self, symbols, late=frozenset()):
        self.symbols = symbols
        self.late = late
        self.memo = {}

    def _combine(self, args, operation):
        early = [a for a in args if not self._is_late(a)]
        late = [a for a in args if self._is_late(a)]
        values = []
        if early:
            values.append(_fold(operation, [self.walk(a) for a in early]))
        values += [self.walk(a) for a in late]
        return _balanced(operation, values)

    def _is_late(self, node):
        return bool(self.late) and any(s.name in self.late for s in node.free_symbols)

    def walk(self, node):
        # Shared subexpressions of a SymPy tree are the same object: translate them once.
        if node in self.memo:
            return self.memo[node]
        result = self._translate(node)
        self.memo[node] = result
        return result

    def _translate(self, node):  # noqa: C901 - one branch per node type is the point
        if node.is_Symbol:
            try:
                return self.symbols[node.name]
            except KeyError:
                raise KeyError(f"no CasADi symbol given for SymPy symbol {node.name!r}") from None
        if node is sp.S.Pi:
            return float(sp.pi.evalf(20))
        if node is sp.S.Exp1:
            return float(sp.E.evalf(20))
        if node.is_Integer:
            return float(int(node))
        if node.is_Rational:
            return int(node.p) / int(node.q)
        if node.is_Float:
            return float(node)
        if node is sp.S.true:
            return 1.0
        if node is sp.S.false:
            return 0.0
        if node.is_Add:
            return self._combine(node.args, lambda a, b: a + b)
        if node.is_Mul:
            return self._combine(node.args, lambda a, b: a * b)
        if node.is_Pow:
            return self._power(node)
        if isinstance(node, sp.Piecewise):
            return self._piecewise(node)
        if isinstance(node, (sp.Min, sp.Max)):
            combine = casadi.fmin if isinstance(node, sp.Min) else casadi.fmax
            values = [self.walk(a) for a in node.args]
            result = values[0]
            for value in values[1:]:
                result = combine(result, value)
            return result
        if type(node) in _RELATIONS:
            return _RELATIONS[type(node)](self.walk(node.lhs), self.walk(node.rhs))
        if isinstance(node, sp.And):
            return _fold(casadi.logic_and, [self.walk(a) for a in node.args])
        if isinstance(node, sp.Or):
            return _fold(casadi.logic_or, [self.walk(a) for a in node.args])
        if isinstance(node, sp.Not):
            return casadi.logic_not(self.walk(node.args[0]))
        function = _FUNCTIONS.get(node.func)
        if function is not None and len(node.args) == 1:
            return function(self.walk(node.args[0]))
        raise UnsupportedExpression(
            f"cannot translate SymPy node {type(node).__name__} ({node}) to CasADi; "
            "supported: Add, Mul, Pow, Symbol, numbers, pi, E, Min, Max, Piecewise, relations, "
            + ", ".join(f.__name__ for f in _FUNCTIONS)
        )

    def _power(self, node):
        base, exponent = node.args
        b = self.walk(base)
        if exponent.is_Integer:
            n = int(exponent)
            if n == -1:
                return 1.0 / b
            if n < 0:
                return 1.0 / casadi.constpow(b, float(-n))
            return casadi.constpow(b, float(n))
        if exponent == sp.S.Half:
            return casadi.sqrt(b)
        if exponent == -sp.S.Half:
            return 1.0 / casadi.sqrt(b)
        if exponent.is_Rational and exponent.q == 2:
            # b**(p/2) = sqrt(b)**p: one sqrt and an integer power, exact for negative p too.
            return casadi.constpow(casadi.sqrt(b), float(exponent.p))
        if exponent.is_number:
            return casadi.constpow(b, float(exponent))
        return casadi.power(b, self.walk(exponent))

    def _piecewise(self, node):
        # Piecewise((e1, c1), (e2, c2), ...): the first true condition wins, so fold from the end.
        pieces = list(node.args)
        result = None
        for value, condition in reversed(pieces):
            v = self.walk(value)
            if condition is sp.S.true:
                result = v
                continue
            if result is None:
                # No otherwise-branch: SymPy leaves the value undefined (nan) when no condition holds.
                result = float("nan")
            result = casadi.if_else(self.walk(condition), v, result)
        return result


def _balanced(function, values):
    while len(values) > 1:
        pairs = [function(values[i], values[i + 1]) for i in range(0, len(values) - 1, 2)]
        values = pairs + ([values[-1]] if len(values) % 2 else [])
    return values[0]


def _fold(function, values):
    result = values[0]
    for value in values[1:]:
        result = function(result, value)
    return result
