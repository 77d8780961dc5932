"""Compare each printed equation with the one rocket_sym derives; a disagreement is an erratum.

For every printed equation (a chain ``m0 = m1 = ...``) and its derived counterpart (a
:class:`~rocket_sym.symbolic.derived.Derived`, solved for its ``solve_for``):

1. the member that contains the derived target is the *subject*; each other member is equated with it and
   solved for the target (a matrix equation is taken element by element);
2. both solutions are brought to one canonical form with the derivation's own substitutions: printed-only
   functions by their definitions ((9), (13)); launch values "|₁" through the change of variables and
   (14); V from (1); k from (8); λ from (5); R_e from r_e² = R_e² − R_B²;
3. if the difference does not simplify to zero, the forms are split into terms (the coefficients of the
   unknown functions and their derivatives) and compared term by term.  The reason is generated from
   that comparison: a symbol found only in the printed text, replaced by the quantity it is declared to
   denote (kind ``notation`` or ``transcription``, as :mod:`derivation.printed_symbols` classes it; the
   rest of the comparison is made with that meaning, so an error of substance is still reported); a
   term with the opposite sign (``sign``); a symbol in place of another (``symbol``); a missing or extra
   term (``term``); a wrong factor, printed/derived (``factor``);
4. the printed form is checked for dimensions (:mod:`rocket_sym.symbolic.dimensions`); an inconsistent
   one is an erratum of kind ``dimension`` whose reason names the offending terms.

Nothing here lists the expected errata: they come out of the comparison.

Examples
--------
>>> from derivation.sections import check_all
>>> checks = check_all()
>>> {c.printed.id: c.status for c in checks}["15"]
'ok'
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from functools import lru_cache

import sympy as sp
from sympy.core.function import AppliedUndef

from derivation.printed import PrintedEquation, Section
from derivation.printed_symbols import (
    PRINTED_SYMBOLS,
    bindings,
    function_definitions,
    printed_dimensions,
    printed_function_dimensions,
    printed_latex,
)
from rocket_sym.symbolic.derived import Derived, solve_unique
from rocket_sym.symbolic.dimensions import DimensionCheck, check_equation, dimension_name
from rocket_sym.symbolic.model import derive_all
from rocket_sym.symbolic.quantities import S, t, tau, theta_t, theta_tau, x_t, y_t, y_tau
from rocket_sym.symbolic.scaling import to_dimensionless

__all__ = ["Discrepancy", "Erratum", "EquationCheck", "check_printed", "check_numerical", "check_section",
           "canonical", "compare_forms"]


@dataclass(frozen=True)
class Discrepancy:
    """One way a printed form differs from the derived one.

    Found by :func:`compare_forms` and :func:`check_printed`, or by a section's own ``numerical_check``
    (which :func:`check_numerical` runs, adding its dimension check); an :class:`EquationCheck` without any
    has the status ``"ok"``.

    Attributes
    ----------
    kind : str
        ``"dimension"``, ``"sign"``, ``"notation"``, ``"transcription"``, ``"symbol"``, ``"term"``,
        ``"factor"`` or ``"derivation"`` (the derived equation itself evaluates to False); from a numerical check (:func:`check_numerical`) also ``"label"`` (the text says
        the formula is for one case, computation says another) or ``"accuracy"`` (a claimed accuracy
        the computed values refute).
    reason : str
        One line, generated from the comparison (inline LaTeX between ``$``).
    """

    kind: str
    reason: str


@dataclass(frozen=True)
class Erratum:
    """A printed equation that disagrees with the derivation.

    One per :class:`Discrepancy` (:attr:`EquationCheck.errata`), so a printed equation that differs in
    two ways gives two errata with the same ``id``; they are the rows of the errata table of
    ``rocket-sym derive`` and the ``"errata"`` list of its JSON (:meth:`as_dict`).

    Attributes
    ----------
    id : str
        The printed equation's id: the report's equation number ("19") or a descriptive id for an
        unnumbered expression.
    kind : str
        The discrepancy's kind (see :class:`Discrepancy`).
    reason : str
        The discrepancy's reason, one line (inline LaTeX between ``$``).
    printed : str
        The printed LaTeX.
    derived : str
        LaTeX of the derived equation.
    """

    id: str
    kind: str
    reason: str
    printed: str
    derived: str

    def as_dict(self) -> dict:
        """The erratum as a JSON-ready dict."""
        return asdict(self)


@dataclass(frozen=True)
class EquationCheck:
    """The comparison of one printed equation with its derived form.

    Built by :func:`check_printed` or :func:`check_numerical`; :func:`check_section` gives one per
    printed equation, and each is one entry of ``"equations"`` in the JSON of ``rocket-sym derive``
    (:meth:`derivation.report.DerivationReport.as_json`).

    Attributes
    ----------
    printed : PrintedEquation
        The printed equation (or chain) as transcribed.
    derived : Derived
        What it is compared with: the derived equation, or for the fitted formulas (28)-(30) the computed
        counterpart (:func:`check_numerical`).
    section : str
        Title of the section module holding the printed form.
    dimensions : DimensionCheck
        Dimension check of the printed form (all members of the chain).
    derived_dimensions : DimensionCheck
        Dimension check of the derived equation.
    discrepancies : tuple of Discrepancy
        Every way the printed form differs; empty when it agrees (status ``"ok"``).
    remark : str
        What a numerical check found when it found no discrepancy (see :func:`check_numerical`); shown
        as the note instead of "agrees with the derivation".
    """

    printed: PrintedEquation
    derived: Derived
    section: str
    dimensions: DimensionCheck
    derived_dimensions: DimensionCheck
    discrepancies: tuple[Discrepancy, ...]
    remark: str = ""

    @property
    def status(self) -> str:
        """``"ok"`` or ``"erratum"``."""
        return "erratum" if self.discrepancies else "ok"

    @property
    def note(self) -> str:
        """The reasons, joined; or what agreed."""
        if self.discrepancies:
            return "; ".join(d.reason for d in self.discrepancies)
        if self.remark:
            return self.remark
        members = len(self.printed.members)
        if members > 2:
            return f"all {members} members of the chain agree with the derivation"
        return "agrees with the derivation"

    @property
    def errata(self) -> tuple[Erratum, ...]:
        """One :class:`Erratum` per discrepancy."""
        derived = printed_latex(self.derived.equation)
        return tuple(Erratum(self.printed.id, d.kind, d.reason, self.printed.latex, derived)
                     for d in self.discrepancies)


# --- canonical form -------------------------------------------------------------------------------

@lru_cache(maxsize=None)
def _substitutions() -> dict:
    derived = derive_all()
    relations = []
    for d in derived.values():
        target = d.solve_for
        if isinstance(target, (sp.Derivative, AppliedUndef)) and target.free_symbols == {tau}:
            solution = _derived_solution(d)
            if not solution.atoms(sp.Derivative, AppliedUndef):
                relations.append((target, solution))
    # Highest derivatives first, so that a function is never replaced inside its own derivative.
    relations.sort(key=lambda pair: -_order(pair[0]))
    launch_tau = [(sp.Derivative(theta_tau, tau), S.thetadot1), (sp.Derivative(y_tau, tau), S.ydot1),
                  (theta_tau, S.theta1), (y_tau, S.y1)]
    # The physical launch quantities are values at t = t₁ (their declared descriptions).
    launch_physical = [(S.V_1, sp.Subs(sp.Derivative(x_t, t), t, S.t_1)),
                       (S.thetadot_t1, sp.Subs(sp.Derivative(theta_t, t), t, S.t_1)),
                       (S.ydot_t1, sp.Subs(sp.Derivative(y_t, t), t, S.t_1))]
    return {
        "functions": function_definitions(),
        "relations": relations,
        "launch_tau": launch_tau,
        "launch_physical": launch_physical,
        "V": _derived_solution(derived["1"]),
        "k": _derived_solution(derived["8"]),
        "lambda": _derived_solution(derived["5"]),
        # List of symbols: r_e² = R_e² − R_B².
        "R_e": sp.sqrt(S.r_e**2 + S.R_B**2),
    }


def _solve_for(lhs, rhs, target: sp.Basic) -> sp.Expr:
    """``lhs = rhs`` solved for ``target``; linear equations directly, others by :func:`solve_unique`.

    The sides are passed separately so that SymPy never evaluates a wrong printed equation to ``False``
    (λ = −2π(...) with λ positive); the target is replaced by exact node (``xreplace``), so solving for
    dθ/dt never touches d²θ/dt².
    """
    x = sp.Dummy("target")
    expr = (sp.sympify(lhs, strict=True) - sp.sympify(rhs, strict=True)).xreplace({target: x})
    if not expr.has(x):
        raise ValueError(f"{target} does not occur in {lhs} = {rhs}")
    slope = sp.diff(expr, x)
    if not slope.has(x):
        return -expr.xreplace({x: 0}) / slope
    return solve_unique(sp.Eq(expr, 0, evaluate=False), x)


@lru_cache(maxsize=None)
def _derived_solution(derived: Derived) -> sp.Expr:
    return _solve_for(derived.equation.lhs, derived.equation.rhs, derived.solve_for)


def _order(expr) -> int:
    return sum(n for _, n in expr.variable_count) if isinstance(expr, sp.Derivative) else 0


def _at_launch(node: sp.Subs) -> sp.Expr:
    sub = _substitutions()
    inner = node.expr
    if t in node.variables:
        inner = to_dimensionless(inner)
    inner = inner.subs(sub["relations"]).doit()
    inner = inner.subs(sub["launch_tau"])
    return inner.subs(tau, S.tau1)


def canonical(expr: sp.Basic) -> sp.Basic:
    """Bring an expression to the form in which printed and derived results are compared.

    Printed-only functions are replaced by their definitions, the physical launch quantities
    (V₁, (dθ/dt)₁, (dy/dt)₁) and every value at launch ("|₁") are carried into τ through the change of
    variables and (14), V is replaced by (1), k by (8), λ by (5) and R_e by r_e² = R_e² − R_B².

    Parameters
    ----------
    expr : sympy.Basic
        A printed or derived form, in the declared symbols of :mod:`rocket_sym.symbolic.quantities` and
        the printed-only ones of :mod:`derivation.printed_symbols`.

    Returns
    -------
    sympy.Basic
        The expression in the primary quantities, t or τ, the unknown functions and the launch values
        θ₁, θ̇₁, ẏ₁, y₁, τ₁.

    Examples
    --------
    >>> from rocket_sym.symbolic.quantities import S
    >>> canonical(S.ydot_t1 / S.V_1)
    ydot1/tau1
    """
    sub = _substitutions()
    e = sp.sympify(expr, strict=True).subs(sub["functions"])
    e = e.subs(sub["launch_physical"])
    e = e.replace(lambda n: isinstance(n, sp.Subs), _at_launch)
    e = e.subs(S.V, sub["V"]).subs(S.k, sub["k"]).subs(S.lambda_, sub["lambda"]).subs(S.R_e, sub["R_e"])
    return e


def _same(a, b) -> bool:
    difference = sp.sympify(a, strict=True) - sp.sympify(b, strict=True)
    if difference == 0 or sp.expand(difference) == 0:
        return True
    return sp.simplify(difference) == 0


# --- term-by-term comparison ----------------------------------------------------------------------

def _basis(*exprs) -> list[tuple[sp.Basic, sp.Dummy]]:
    atoms = set()
    for e in exprs:
        atoms |= e.atoms(sp.Derivative)
        atoms |= {f for f in e.atoms(AppliedUndef)}
    ordered = sorted(atoms, key=lambda a: (-_order(a), str(a)))
    return [(a, sp.Dummy(f"b{i}")) for i, a in enumerate(ordered)]


def _terms(expr, basis) -> dict:
    e = sp.expand(expr.subs(basis))
    if not basis:
        return {sp.S.One: e}
    collected = sp.collect(e, [d for _, d in basis], evaluate=False)
    back = {d: a for a, d in basis}
    return {key.subs(back): coeff for key, coeff in collected.items()}


def _tex(expr) -> str:
    return f"${printed_latex(expr)}$"


def compare_forms(printed_value: sp.Expr, derived_value: sp.Expr) -> tuple[Discrepancy, ...]:
    """The discrepancies between a printed and a derived solution for the same target.

    Parameters
    ----------
    printed_value, derived_value : sympy.Expr
        The two forms, solved for the same quantity (not yet canonical).

    Returns
    -------
    tuple of Discrepancy
        Empty when they agree.

    Examples
    --------
    >>> from rocket_sym.symbolic.quantities import S
    >>> compare_forms(-S.T / S.M, S.T / S.M)[0].kind
    'sign'
    """
    pc, dc = canonical(printed_value), canonical(derived_value)
    if _same(pc, dc):
        return ()
    found: list[Discrepancy] = []
    basis = _basis(pc, dc)
    p_terms, d_terms = _terms(pc, basis), _terms(dc, basis)

    # Printed-only symbols are bound to what they denote (C_N ≡ C_Nα, T_e ≡ Tε), never solved for: a
    # solved-for symbol would absorb a genuine error in the terms holding it.
    meaning = {symbol: value for symbol, value in bindings().items() if pc.has(symbol)}
    bound_terms = {key: coeff.xreplace(meaning) for key, coeff in p_terms.items()}
    for symbol in sorted(meaning, key=str):
        info = PRINTED_SYMBOLS[symbol]
        holding = [key for key, coeff in p_terms.items() if coeff.has(symbol)]
        if all(_same(bound_terms[key], d_terms.get(key, 0)) for key in holding):
            reason = (f"printed {_tex(symbol)} is not a declared quantity; the forms agree in the terms "
                      f"holding it if {_tex(sp.Eq(symbol, meaning[symbol]))}")
        else:
            reason = (f"printed {_tex(symbol)} is not a declared quantity; it stands for "
                      f"{_tex(meaning[symbol])} ({info.note}), and with it the forms still differ")
        found.append(Discrepancy(info.kind, reason))
    if meaning:
        pc = pc.xreplace(meaning)
        if _same(pc, dc):
            return tuple(found)
        p_terms = _terms(pc, basis)

    swap = _symbol_swap(printed_value.xreplace(meaning), derived_value, dc)
    if swap is not None:
        found.append(Discrepancy("symbol", f"the printed form has {_tex(swap[0])} where the derivation "
                                           f"has {_tex(swap[1])}"))
        return tuple(found)

    keys = list(d_terms) + [k for k in p_terms if k not in d_terms]
    for key in keys:
        a, b = p_terms.get(key, sp.S.Zero), d_terms.get(key, sp.S.Zero)
        if _same(a, b):
            continue
        if b == 0:
            found.append(Discrepancy("term", f"printed term {_tex(a * key)} is not in the derived form"))
        elif a == 0:
            found.append(Discrepancy("term", f"derived term {_tex(b * key)} is missing from the printed form"))
        else:
            found += _coefficient_discrepancies(a, b, key)
    return tuple(found)


def _monomials(expr) -> dict:
    out: dict = {}
    for term in sp.Add.make_args(sp.expand(expr)):
        number, rest = term.as_coeff_Mul()
        out[rest] = out.get(rest, 0) + number
    return out


def _coefficient_discrepancies(a, b, key) -> list[Discrepancy]:
    """How the printed coefficient ``a`` of ``key`` differs from the derived ``b``."""
    if _same(a, -b):
        return [Discrepancy("sign", f"term {_tex(b * key)} has the opposite sign in the printed form")]
    ma, mb = _monomials(a), _monomials(b)
    if set(ma) == set(mb):
        found = []
        for monomial in mb:
            if ma[monomial] == mb[monomial]:
                continue
            term = mb[monomial] * monomial * key
            if ma[monomial] == -mb[monomial]:
                found.append(Discrepancy("sign", f"term {_tex(term)} has the opposite sign in the printed form"))
            else:
                found.append(Discrepancy("factor", f"term {_tex(term)} differs by the factor printed/derived "
                                                   f"= {_tex(ma[monomial] / mb[monomial])}"))
        return found
    ratio = sp.simplify(a / b)
    return [Discrepancy("factor", f"term {_tex(b * key)} differs by the factor printed/derived = {_tex(ratio)}")]


def _symbol_swap(printed_value, derived_value, derived_canonical):
    """(printed symbol, derived symbol) when swapping one symbol makes the forms agree, else None."""
    only_printed = sorted(printed_value.free_symbols - derived_value.free_symbols, key=str)
    # Candidates also from the canonical forms: R_B, say, enters only through R_e² = r_e² + R_B².
    reachable = (derived_value.free_symbols | derived_canonical.free_symbols
                 | canonical(printed_value).free_symbols)
    only_derived = sorted(reachable - printed_value.free_symbols, key=str)
    for old in only_printed:
        for new in only_derived:
            if _same(canonical(printed_value.subs(old, new)), derived_canonical):
                return old, new
    return None


# --- one printed equation -------------------------------------------------------------------------

def _printed_dimensions(printed: PrintedEquation) -> DimensionCheck:
    checks = [check_equation(eq, printed_dimensions(), printed_function_dimensions())
              for eq in printed.equations()]
    bad = [_dimension_reason(eq, c) for eq, c in zip(printed.equations(), checks) if not c.consistent]
    first = checks[0]
    return DimensionCheck(not bad, first.lhs, first.rhs, "; ".join(bad))


def _dimension_reason(equation, result: DimensionCheck) -> str:
    """The failed check in the report's notation: both sides with their dimensions, or the bad terms."""
    if result.lhs is None or result.rhs is None:
        return result.message
    return (f"{_tex(equation.lhs)} has dimension `{dimension_name(result.lhs)}` but {_tex(equation.rhs)} "
            f"has `{dimension_name(result.rhs)}`")


_TERM_KINDS = ("sign", "factor", "term")


def _scalar_discrepancies(members, target, derived_solution, label_members: bool) -> list[Discrepancy]:
    # Values at launch are evaluated first: solve() would otherwise rewrite the Subs nodes.
    printed_members = members
    members = [sp.sympify(m, strict=True).replace(lambda n: isinstance(n, sp.Subs), _at_launch) for m in members]
    subjects = [i for i, m in enumerate(members) if sp.sympify(m, strict=True).has(target)]
    if not subjects:
        return [Discrepancy("transcription", f"no member of the printed form contains {_tex(target)}")]
    subject = subjects[0]
    found = []
    for i, member in enumerate(members):
        if i == subject or member == members[subject]:
            continue
        try:
            value = _solve_for(members[subject], member, target)
        except (ValueError, NotImplementedError):
            found.append(Discrepancy("transcription", f"member {i + 1} cannot be solved for {_tex(target)}"))
            continue
        for d in compare_forms(value, derived_solution):
            prefix = f"member {i + 1} ({_tex(printed_members[i])}): " if label_members else ""
            if d.kind in _TERM_KINDS and _order(target):
                # Terms are those of the equation solved for its highest derivative: say so.
                prefix += f"solved for {_tex(target)}, "
            found.append(Discrepancy(d.kind, prefix + d.reason))
    return found


def check_printed(printed: PrintedEquation, derived: Derived, section: str = "") -> EquationCheck:
    """Compare one printed equation with its derived form.

    Parameters
    ----------
    printed : PrintedEquation
        The printed equation (or chain); every member is compared.
    derived : Derived
        Its derived counterpart, solved for ``derived.solve_for``.
    section : str, optional
        Title of the section the printed form stands in.

    Returns
    -------
    EquationCheck
        With the discrepancies found; when the printed form is dimensionally inconsistent, one
        discrepancy of kind ``dimension`` whose reason also quotes the others; when SymPy proves the derived
        equation false (the model contradicts its symbols' declared signs), one of kind ``derivation``.
    """
    target = derived.solve_for
    found: list[Discrepancy] = []
    if not isinstance(derived.equation, sp.Equality):
        return _contradiction(printed, derived, section)
    if isinstance(target, sp.MatrixBase):
        for i, element in enumerate(target):
            solution = _solve_for(derived.equation.lhs[i], derived.equation.rhs[i], element)
            members = [m[i] for m in printed.members]
            for d in _scalar_discrepancies(members, element, solution, False):
                found.append(Discrepancy(d.kind, f"{_tex(element)}: {d.reason}"))
    else:
        found = _scalar_discrepancies(printed.members, target, _derived_solution(derived),
                                      len(printed.members) > 2)

    dimensions = _printed_dimensions(printed)
    if not dimensions.consistent:
        reason = f"the printed form is dimensionally inconsistent: {dimensions.message}"
        if found:
            reason += "; " + "; ".join(d.reason for d in found)
        found = [Discrepancy("dimension", reason)]
    return EquationCheck(printed, derived, section, dimensions, check_equation(derived.equation),
                         tuple(found))


def _contradiction(printed: PrintedEquation, derived: Derived, section: str) -> EquationCheck:
    """The derivation gave ``False`` (SymPy proved the two sides of the derived equation unequal).

    That happens when the model contradicts the declared assumptions on its symbols, e.g. a moment of
    the wrong sign makes J, declared positive, equal to a negative expression.  It is reported as a
    discrepancy of kind ``derivation`` rather than compared.
    """
    reason = (f"the derivation of ({derived.id}) gives {derived.equation}: SymPy proves the two sides of "
              f"the derived equation unequal under the declared signs of its symbols (e.g. a quantity "
              f"declared positive set equal to a negative expression), so the model contradicts its "
              f"assumptions; the printed form cannot be compared with it")
    dimensions = _printed_dimensions(printed)
    unusable = DimensionCheck(False, None, None, "the derived equation is not an equation")
    return EquationCheck(printed, derived, section, dimensions, unusable,
                         (Discrepancy("derivation", reason),))


def check_numerical(printed: PrintedEquation, derived: Derived, section: str,
                    discrepancies: tuple[Discrepancy, ...], remark: str = "") -> EquationCheck:
    """The check of a printed equation that is fitted to computed values rather than derived.

    The empirical formulas (28)-(30) have no symbolic derivation to compare with: the section module
    computes their discrepancies numerically (``numerical_check``, see :mod:`derivation`) and ``derived``
    shows the computed counterpart (e.g. the refitted formula).  The printed form is still checked for
    dimensions.

    Parameters
    ----------
    printed : PrintedEquation
        The printed formula.
    derived : Derived
        Its computed counterpart, shown beside it.
    section : str
        Title of the section the printed form stands in.
    discrepancies : tuple of Discrepancy
        Found by the numerical check.
    remark : str, optional
        What the numerical check found, for the note when there is no discrepancy.

    Returns
    -------
    EquationCheck
        ``discrepancies``, preceded by one of kind ``dimension`` when the printed form is dimensionally
        inconsistent.
    """
    found = list(discrepancies)
    dimensions = _printed_dimensions(printed)
    if not dimensions.consistent:
        found.insert(0, Discrepancy("dimension", f"the printed form is dimensionally inconsistent: "
                                                 f"{dimensions.message}"))
    return EquationCheck(printed, derived, section, dimensions, check_equation(derived.equation),
                         tuple(found), remark)


def _derived_for(section: Section) -> dict[str, Derived]:
    return section.derived() if section.derived is not None else derive_all()


def check_section(section: Section) -> tuple[EquationCheck, ...]:
    """Check every printed equation of one section.

    Parameters
    ----------
    section : Section
        A section module's ``SECTION`` (see :mod:`derivation`).

    Returns
    -------
    tuple of EquationCheck
        One per printed equation, in the report's order.

    Raises
    ------
    LookupError
        When a printed equation has no derived counterpart.
    """
    derived = _derived_for(section)
    checks = []
    for printed in section.printed():
        if printed.compare_with not in derived:
            raise LookupError(f"{section.name}: printed equation {printed.id!r} has no derived form "
                              f"{printed.compare_with!r}")
        if section.numerical_check is None:
            checks.append(check_printed(printed, derived[printed.compare_with], section.title))
        else:
            discrepancies, remark = section.numerical_check(printed)
            checks.append(check_numerical(printed, derived[printed.compare_with], section.title,
                                          tuple(discrepancies), remark))
    return tuple(checks)
