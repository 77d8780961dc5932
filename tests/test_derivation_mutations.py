"""Mutation test of the derivation checker (issue 16): deliberate errors injected into the printed forms
and into the force model (the derived side), every one caught and classified right; printed-only
symbols never absorb an error of substance; a derivation that turns False is reported, not crashed on."""

import dataclasses

import pytest
import sympy as sp

from derivation.check import _derived_for, check_printed
from derivation.printed_symbols import P, bindings
from derivation.sections import SECTIONS
from rocket_sym.symbolic.quantities import S, theta_t, y_t

t = sp.Symbol("t", positive=True)


def _records():
    out = {}
    for section in SECTIONS:
        if section.numerical_check is not None:
            continue
        derived = _derived_for(section)
        for printed in section.printed():
            out[printed.id] = (printed, derived[printed.compare_with], section.title)
    return out


RECORDS = _records()


def _on_term(expr, marker, change):
    """Apply ``change`` to the terms of ``expr`` holding ``marker`` (to ``expr`` if it is one term)."""
    if isinstance(expr, sp.Add):
        return sp.Add(*[change(a) if a.has(marker) else a for a in expr.args])
    return change(expr)


def factor(marker, by=2):
    return lambda e: _on_term(e, marker, lambda a: by * a)


def negate(marker):
    return lambda e: _on_term(e, marker, lambda a: -a)


def power(symbol, n):
    return lambda e: _on_term(e, symbol, lambda a: a.xreplace({symbol: symbol**n}))


def swap(old, new):
    return lambda e: e.xreplace({old: new})


thetadot = sp.Derivative(theta_t, t)
ydot = sp.Derivative(y_t, t)

# (equation id, where, member index (printed) or side (derived), mutation, expected kind)
MUTATIONS = [
    # printed forms: factors
    ("3", "printed", 1, factor(P.T_e), "factor"),            # the case: 2 T_e L, not "T_e = 2Tε"
    ("19", "printed", 1, factor(P.T_e), "factor"),
    ("thrust_offset_moment", "printed", 1, factor(P.e), "factor"),
    ("6", "printed", 1, factor(P.C_N), "factor"),
    ("7", "printed", 0, factor(P.C_M, 3), "factor"),
    ("2", "printed", 1, factor(S.T * theta_t), "factor"),
    ("lift", "printed", 1, factor(S.C_N_alpha, sp.Rational(1, 2)), "factor"),
    ("5", "printed", 1, factor(S.I, 2), "factor"),
    ("17", "printed", 1, factor(S.A, 4), "factor"),
    ("24", "printed", 1, factor(S.T, 2), "factor"),
    # printed forms: signs
    ("3", "printed", 0, negate(S.mu), "sign"),                # jet damping flipped in (3)
    ("2", "printed", 1, negate(S.T * theta_t), "sign"),
    ("static_moment", "printed", 1, negate(S.C_M_alpha), "sign"),
    ("angle_of_attack", "printed", 1, negate(ydot), "sign"),
    ("15", "printed", 1, negate(S.K), "sign"),
    ("16", "printed", 1, negate(S.B), "sign"),
    ("6", "printed", 1, negate(P.C_N), "sign"),
    ("jet_damping_moment", "printed", 2, negate(S.mu), "sign"),
    # printed forms: exponents (they break the dimensions)
    ("thrust_y", "printed", 1, power(S.T, 2), "dimension"),
    ("lift", "printed", 1, power(S.V, 3), "dimension"),
    ("8", "printed", 1, power(S.lambda_, 3), "dimension"),
    ("3", "printed", 1, power(S.L, 2), "dimension"),
    ("17", "printed", 1, power(S.M, 2), "dimension"),
    # printed forms: swapped symbols (same dimension: a symbol error; other dimension: a dimension error)
    ("static_moment", "printed", 1, swap(S.D, S.L), "symbol"),
    ("lift", "printed", 1, swap(S.C_N_alpha, S.C_M_alpha), "symbol"),
    ("jet_damping_moment", "printed", 1, swap(S.R_B, S.L), "symbol"),
    ("1", "printed", 2, swap(S.M, S.I), "dimension"),
    ("38", "printed", 1, swap(S.C, S.L), "symbol"),
    # the force model (the derived side): factors, signs, exponents, swaps
    ("2", "derived", "rhs", factor(S.T * theta_t), "factor"),
    ("3", "derived", "rhs", factor(S.epsilon), "factor"),
    ("3", "derived", "lhs", negate(S.mu), "sign"),            # jet damping flipped in the model
    ("lift", "derived", "rhs", power(S.V, 3), "factor"),
    ("static_moment", "derived", "rhs", swap(S.D, S.L), "symbol"),
    ("thrust_offset_moment", "derived", "rhs", factor(S.epsilon, 2), "factor"),
    ("jet_damping_moment", "derived", "rhs", negate(S.mu), "sign"),
    ("6", "derived", "rhs", negate(S.C_N_alpha), "sign"),
    ("7", "derived", "lhs", factor(S.C_M_alpha, 2), "factor"),
]


def _mutated(record, where, place, change):
    printed, derived, title = record
    if where == "printed":
        members = list(printed.members)
        members[place] = change(members[place])
        return dataclasses.replace(printed, members=tuple(members)), derived, title
    lhs, rhs = derived.equation.lhs, derived.equation.rhs
    lhs, rhs = (change(lhs), rhs) if place == "lhs" else (lhs, change(rhs))
    return printed, dataclasses.replace(derived, equation=sp.Eq(lhs, rhs, evaluate=False)), title


def test_at_least_thirty_mutations_of_every_kind():
    kinds = {m[-1] for m in MUTATIONS}
    assert len(MUTATIONS) >= 30 and {"factor", "sign", "dimension", "symbol"} <= kinds
    assert {m[1] for m in MUTATIONS} == {"printed", "derived"}


@pytest.mark.parametrize("eq_id, where, place, change, kind", MUTATIONS,
                         ids=[f"{m[0]}-{m[1]}-{m[-1]}-{i}" for i, m in enumerate(MUTATIONS)])
def test_mutation_is_caught_and_classified(eq_id, where, place, change, kind):
    record = RECORDS[eq_id]
    baseline = set(check_printed(*record).discrepancies)
    printed, derived, title = _mutated(record, where, place, change)
    assert printed.members != record[0].members or derived.equation != record[1].equation, "no mutation"
    found = check_printed(printed, derived, title).discrepancies
    new = [d for d in found if d not in baseline]
    assert new, f"not caught: {found}"
    assert kind in {d.kind for d in new}, f"classified {[d.kind for d in new]}, expected {kind}: {new}"
    for d in found:  # a printed-only symbol is read as what it denotes, never solved into the error
        if d.kind in ("notation", "transcription") and "agree in the terms holding it if" in d.reason:
            assert d in baseline, f"an error absorbed as a slip: {d.reason}"


def test_factor_two_on_the_right_of_3_is_an_error_of_substance():
    printed, derived, title = _mutated(RECORDS["3"], "printed", 1, factor(P.T_e))
    found = check_printed(printed, derived, title).discrepancies
    reasons = " | ".join(d.reason for d in found)
    assert "T_e = 2" not in reasons and "stands for $T \\epsilon$" in reasons
    assert any(d.kind == "factor" and "= $2$" in d.reason for d in found), reasons


def test_a_derivation_that_turns_false_is_reported_not_crashed_on():
    printed, derived, title = RECORDS["18"]
    broken = dataclasses.replace(derived, equation=sp.false)  # what J = -(...) with J > 0 evaluates to
    check = check_printed(printed, broken, title)
    assert check.status == "erratum" and [d.kind for d in check.discrepancies] == ["derivation"]
    assert "gives False" in check.note


def test_bindings_are_declared_quantities():
    declared = {v for v in vars(S).values() if isinstance(v, sp.Symbol)}
    for symbol, meaning in bindings().items():
        assert meaning.free_symbols <= declared, symbol
