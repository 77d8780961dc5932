"""Symbols that appear only in the printed report, not in rocket_sym's declarations.

The transcription writes some quantities with a different or garbled notation: (6) prints ``C_N``
and (7) ``C_M`` where the list of symbols has C_Nα and C_Mα; the OCR turned "Tε" into ``T_e`` in (3)
and (19) and "εL" into ``eL`` in "The forces acting".  Each is declared here as its own symbol with the
dimension it would need for the printed equation to be homogeneous, and bound to the declared quantity
it denotes (C_N ≡ C_Nα, T_e ≡ Tε, ...).  :mod:`derivation.check` substitutes that meaning before the
comparison: solving the comparison for the printed-only symbol instead would absorb any genuine error in
the terms holding it (a factor 2 on the right of (3) would read as "T_e = 2Tε", a transcription slip).

Two printed expressions need functions of t that the derivation writes otherwise: τ(t) in the chain
rule (10) and x′(t) in (23).  They are definitions, not readings: τ(t) is the right side of (9) and
x′(t) the right side of (13), both taken from the derivation.

Examples
--------
>>> from derivation.printed_symbols import PRINTED_SYMBOLS, P
>>> PRINTED_SYMBOLS[P.C_N].kind
'notation'
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from types import SimpleNamespace

import sympy as sp
from sympy.physics.units import Dimension, length, mass, time

from rocket_sym.symbolic.quantities import DIMENSIONLESS, S, latex, t, tau, x_tau

__all__ = ["PrintedSymbol", "PrintedFunction", "PRINTED_SYMBOLS", "PRINTED_FUNCTIONS", "P", "printed_latex",
           "bindings", "printed_dimensions", "printed_function_dimensions", "function_definitions"]


@dataclass(frozen=True)
class PrintedSymbol:
    """A symbol used only by the printed text.

    Attributes
    ----------
    symbol : sympy.Symbol
        The SymPy symbol of the printed transcription (:data:`P` gives it by name).
    printed : str
        How the transcription writes it.
    dimension : Dimension
        The dimension it needs for the printed equation to be homogeneous.
    kind : str
        ``"notation"`` (the report's own variant notation) or ``"transcription"`` (an OCR slip).
    note : str
        Where the printed text uses it and why it must stand for :attr:`denotes`; quoted in the
        discrepancy's reason when the forms still differ with that meaning.
    latex : str
        LaTeX as the transcription writes it.
    denotes : sympy.Expr
        The declared quantity it stands for, in :data:`rocket_sym.symbolic.quantities.S`.
    """

    symbol: sp.Symbol
    printed: str
    dimension: Dimension
    kind: str
    note: str
    latex: str
    denotes: sp.Expr


@dataclass(frozen=True)
class PrintedFunction:
    """A function of t written by the printed text, defined by a derived equation.

    The printed chain rule (10) and (23) write τ and x′ as functions of t; before printed and derived
    forms are compared, :func:`function_definitions` replaces each by its definition.

    Attributes
    ----------
    function : sympy.Expr
        The applied function, e.g. τ(t).
    dimension : Dimension
        Its dimension, for the dimension check of the printed forms (both are dimensionless).
    defined_by : str
        Id of the derived equation whose solution defines it.
    solve_for : sympy.Basic
        What to solve that equation for.
    note : str
        Where the printed text writes it and its definition, e.g. "τ(t) = k^(1/4) t, eq. (9)" (for the
        reader of :data:`PRINTED_FUNCTIONS`; the check uses ``defined_by``).
    """

    function: sp.Expr
    dimension: Dimension
    defined_by: str
    solve_for: sp.Basic
    note: str


force = mass * length / time**2

_SYMBOLS = [
    PrintedSymbol(sp.Symbol("C_N", positive=True), "C_N", DIMENSIONLESS, "notation",
                  "lift coefficient as (6) prints it (the list of symbols writes C_Nα)", "C_N", S.C_N_alpha),
    PrintedSymbol(sp.Symbol("C_M", positive=True), "C_M", DIMENSIONLESS, "notation",
                  "moment coefficient as (7) prints it (the list of symbols writes C_Mα)", "C_M", S.C_M_alpha),
    PrintedSymbol(sp.Symbol("T_e", real=True), "T_e", force, "transcription",
                  "the OCR's T_e in (3) and (19); T_e L must be a moment, so T_e is a force", "T_e",
                  S.T * S.epsilon),
    PrintedSymbol(sp.Symbol("e", real=True), "e", DIMENSIONLESS, "transcription",
                  "the OCR's e in the thrust offset eL of 'The forces acting'; eL is a length", "e", S.epsilon),
    # (34)-(36), "Interpretation of results" (derivation/interpretation.py)
    PrintedSymbol(sp.Symbol("dV_over_V", real=True), "ΔV/V", DIMENSIONLESS, "notation",
                  "(34) writes the airplane's speed V (the list of symbols: V is the flight speed of the "
                  "rocket, or of the aircraft)", r"\Delta V/V", S.dV_A_over_V_A),
    PrintedSymbol(sp.Symbol("drho_alpha_over_rho_alpha", real=True), "Δρα/ρα", DIMENSIONLESS,
                  "transcription", "the OCR's Δρα/ρα in (35); a ratio of like quantities",
                  r"\Delta\rho\alpha/\rho\alpha", S.drho_over_rho),
    PrintedSymbol(sp.Symbol("rho_alpha", positive=True), "ρ_α", mass / length**3, "transcription",
                  "the OCR's ρ_α in (36); it multiplies V₁² A D like a density", r"\rho_\alpha", S.rho_a),
]

PRINTED_SYMBOLS: dict[sp.Symbol, PrintedSymbol] = {p.symbol: p for p in _SYMBOLS}
"""Printed-only symbols by symbol."""

P = SimpleNamespace(**{str(p.symbol): p.symbol for p in _SYMBOLS},
                    tau_t=sp.Function("tau", positive=True)(t),
                    xp_t=x_tau.func(t))
"""Attribute access: ``P.C_N``, ``P.C_M``, ``P.T_e``, ``P.e``, ``P.tau_t`` (τ(t)), ``P.xp_t`` (x′(t))."""

PRINTED_FUNCTIONS: tuple[PrintedFunction, ...] = (
    PrintedFunction(P.tau_t, DIMENSIONLESS, "9", tau,
                    "τ as a function of t in the chain rule (10): τ(t) = k^(1/4) t, eq. (9)"),
    PrintedFunction(P.xp_t, DIMENSIONLESS, "13", x_tau,
                    "x′ as a function of t in (23): x′ = 2πx/λ, eq. (13)"),
)


def printed_latex(expr) -> str:
    """LaTeX of ``expr`` in the report's notation, printed-only symbols as the transcription writes them.

    Examples
    --------
    >>> printed_latex(P.dV_over_V)
    '\\\\Delta V/V'
    """
    return latex(expr, {p.symbol: p.latex for p in _SYMBOLS})


def bindings() -> dict[sp.Symbol, sp.Expr]:
    """``{printed-only symbol: the declared quantity it denotes}``.

    Examples
    --------
    >>> bindings()[P.T_e]
    T*epsilon
    """
    return {p.symbol: p.denotes for p in _SYMBOLS}


def printed_dimensions() -> dict[sp.Symbol, Dimension]:
    """``{symbol: dimension}`` of the printed-only symbols, for the dimension checker."""
    return {p.symbol: p.dimension for p in _SYMBOLS}


def printed_function_dimensions() -> dict[sp.Expr, Dimension]:
    """``{applied function: dimension}`` of the printed-only functions."""
    return {f.function: f.dimension for f in PRINTED_FUNCTIONS}


@lru_cache(maxsize=None)
def function_definitions() -> dict[sp.Expr, sp.Expr]:
    """Each printed-only function's definition, solved from the derived equation that defines it.

    Returns
    -------
    dict
        ``{τ(t): k**(1/4)*t, x′(t): 2*pi*x(t)/lambda_}``.

    Examples
    --------
    >>> function_definitions()[P.tau_t]
    k**(1/4)*t
    """
    from rocket_sym.symbolic.derived import solve_unique
    from rocket_sym.symbolic.model import derive_all

    derived = derive_all()
    return {f.function: solve_unique(derived[f.defined_by].equation, f.solve_for) for f in PRINTED_FUNCTIONS}
