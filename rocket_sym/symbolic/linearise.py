"""First-order expansion in small quantities (the report's "linearization").

Examples
--------
>>> import sympy as sp
>>> a, b = sp.symbols("a b")
>>> linearise(sp.sin(a) * sp.cos(b) + a * b, [a, b])
a
"""

from __future__ import annotations

import sympy as sp

__all__ = ["linearise"]


def linearise(expr: sp.Expr, small) -> sp.Expr:
    """Keep the terms of ``expr`` of order zero and one in the quantities ``small``.

    Each small quantity q is replaced by ``s q``; the result is the Taylor polynomial of degree one in ``s``
    at ``s = 0``, with ``s = 1`` afterwards.

    Parameters
    ----------
    expr : sympy.Expr
        Expression to expand.
    small : iterable of sympy.Basic
        Small quantities: symbols, applied functions or derivatives.

    Returns
    -------
    sympy.Expr
        The first-order expression.
    """
    s = sp.Dummy("s")
    scaled = expr.subs({q: s * q for q in small}, simultaneous=True)
    first = scaled.subs(s, 0) + sp.diff(scaled, s).subs(s, 0) * s
    return sp.expand(first.subs(s, 1))
