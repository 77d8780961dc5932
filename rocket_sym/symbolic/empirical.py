"""The form of the report's empirical formulas (28)-(30), built once: y/x = P(K) exp(R(K) τ₁).

P and R are polynomials in K (the report prints degree 2 for (28) and (29), degree 0 for (30)).
:func:`empirical_form` is the one SymPy expression: with coefficient symbols it is printed to NumPy
(:func:`rocket_sym.symbolic.formulas.empirical_formulas`, evaluated by :mod:`rocket_sym.report.empirical`
and the refits of :mod:`rocket_sym.report.fits`), with numbers it is the printed and refitted equation of
``derivation/empirical.py``, and :func:`text_template` prints it as the plain-text template the ``fits``
report fills with coefficients.

Examples
--------
>>> empirical_form([1.0], [-1.0])
exp(-tau1)
>>> text_template()
'({p0}{p1: K}{p2: K^2}) exp[({r0}{r1: K}{r2: K^2}) τ1]'
"""

from __future__ import annotations

import sympy as sp

from rocket_sym.symbolic.quantities import S

__all__ = ["DEGREE", "empirical_form", "coefficient_symbols", "text_template"]

DEGREE = 2
"""The largest degree of P and R in K that the generated evaluation takes (the report's)."""


def coefficient_symbols() -> tuple[tuple[sp.Symbol, ...], tuple[sp.Symbol, ...]]:
    """The coefficients of P and R as symbols ``p0 ... p2``, ``r0 ... r2`` (ascending powers of K).

    Returns
    -------
    (tuple of sympy.Symbol, tuple of sympy.Symbol)
    """
    return (sp.symbols(f"p0:{DEGREE + 1}", real=True), sp.symbols(f"r0:{DEGREE + 1}", real=True))


def empirical_form(prefactor=None, rate=None, digits: int | None = None, horner: bool = False) -> sp.Expr:
    """P(K) exp(R(K) τ₁) with the given coefficients (ascending powers of K).

    Parameters
    ----------
    prefactor, rate : sequence of float or sympy.Symbol, optional
        Coefficients of P and R; :func:`coefficient_symbols` when omitted.
    digits : int, optional
        Significant digits of the Floats (all when omitted); integral values become Integers.
    horner : bool
        P and R in Horner's scheme, p0 + K (p1 + K p2), the order of operations of
        ``numpy.polynomial.polynomial.polyval``: the generated evaluation gives the same last bits, which
        the minimax refits of ``rocket_sym.report.fits`` are sensitive to.

    Returns
    -------
    sympy.Expr

    Examples
    --------
    >>> empirical_form([1.0, 0.5], [-1.0])
    (0.5*K + 1)*exp(-tau1)
    """
    symbols = coefficient_symbols()
    prefactor = symbols[0] if prefactor is None else prefactor
    rate = symbols[1] if rate is None else rate

    def number(c):
        if isinstance(c, sp.Basic):
            return c
        if float(c).is_integer():
            return sp.Integer(int(c))
        return sp.Float(c, digits) if digits else sp.Float(c)

    def poly(coefficients):
        expanded = sum(number(c) * S.K**i for i, c in enumerate(coefficients))
        return sp.horner(expanded, wrt=S.K) if horner else expanded

    return poly(prefactor) * sp.exp(poly(rate) * S.tau1)


_TEXT_NAMES = {"tau1": "τ1"}


def text_template() -> str:
    """:func:`empirical_form` printed as a :meth:`str.format` template for plain text.

    Each coefficient is a field named after its symbol; the fields after the first of each polynomial
    carry their monomial as the format spec (``{p1: K}``), so a filler can write the sign before it
    and leave out the terms of a lower degree (``rocket_sym.report.fits``).

    Returns
    -------
    str
    """
    form = empirical_form()
    exponential = next(iter(form.atoms(sp.exp)))
    (prefactor,) = [f for f in sp.Mul.make_args(form) if f != exponential]
    rate = sp.cancel(exponential.args[0] / S.tau1)

    def polynomial(expr, coefficients):
        terms = sp.Poly(expr, *coefficients).as_dict()
        fields = []
        for powers, monomial in sorted(terms.items(), reverse=True):
            (name,) = [str(c) for c, power in zip(coefficients, powers) if power]
            text = sp.sstr(monomial).replace("**", "^")
            fields.append(f"{{{name}}}" if monomial == 1 else f"{{{name}: {text}}}")
        return "".join(fields)

    p, r = coefficient_symbols()
    variable = _TEXT_NAMES[str(S.tau1)]
    return f"({polynomial(prefactor, p)}) exp[({polynomial(rate, r)}) {variable}]"
