"""The errata of (1)-(27) found by comparing the printed forms with the derivation, and the check
failing both ways: planted misprints are caught, correct forms pass."""

from __future__ import annotations

import dataclasses

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
import sympy as sp

from derivation import computations, equations_of_motion, forces, transformations, yaw_wavelength
from derivation.check import check_printed, check_section, compare_forms
from derivation.printed import PrintedEquation, Section
from derivation.printed_symbols import P
from derivation.sections import SECTIONS
from rocket_sym.symbolic.model import derive_all
from rocket_sym.symbolic.quantities import S, t, tau, theta_tau


# The sections of (1)-(27); later sections have their own tests.
EQUATION_SECTIONS = tuple(m.SECTION for m in (forces, equations_of_motion, yaw_wavelength, transformations,
                                               computations))


@pytest.fixture(scope="module")
def checks():
    return {c.printed.id: c for section in EQUATION_SECTIONS for c in check_section(section)}


@pytest.fixture(scope="module")
def printed():
    return {p.id: p for section in EQUATION_SECTIONS for p in section.printed()}


def test_sections_registered_in_order():
    assert SECTIONS[:len(EQUATION_SECTIONS)] == EQUATION_SECTIONS


def _kinds(check):
    return {d.kind for d in check.discrepancies}


def test_every_equation_1_to_27_is_printed_and_checked(checks):
    for number in range(1, 28):
        assert str(number) in checks
    for key in ("angle_of_attack", "lift", "static_moment", "thrust_y", "jet_damping_moment",
                "thrust_offset_moment", "tau1", "lateral_velocity", "standard_input"):
        assert key in checks


def test_errata_of_the_transcription_found(checks):
    """The disagreements the comparison finds in (1)-(27) of the transcription (validation)."""
    erratum_ids = {i for i, c in checks.items() if c.status == "erratum"}
    assert erratum_ids == {"thrust_offset_moment", "3", "6", "7", "19", "standard_input"}
    assert _kinds(checks["7"]) == {"sign", "notation"}
    sign = next(d for d in checks["7"].discrepancies if d.kind == "sign")
    assert r"\mu r_e^{2}" in sign.reason and "opposite sign" in sign.reason
    assert _kinds(checks["3"]) == {"transcription"} and r"T_e = T \epsilon" in checks["3"].note
    assert r"C_N = C_{N_\alpha}" in checks["6"].note
    assert r"T_e = T \epsilon" in checks["19"].note and "member 2" in checks["19"].note
    standard = checks["standard_input"]
    assert _kinds(standard) == {"dimension"}
    assert not standard.dimensions.consistent
    assert "has $I$ where the derivation has $T$" in standard.note


def test_correct_forms_pass(checks):
    for key in ("1", "2", "4", "5", "8", "15", "16", "17", "18", "21", "22", "23", "24", "25", "26", "27"):
        assert checks[key].status == "ok", (key, checks[key].note)
        assert checks[key].dimensions.consistent


def test_derived_forms_are_homogeneous(checks):
    for key, c in checks.items():
        assert c.derived_dimensions.consistent, (key, c.derived_dimensions.message)


def _planted(p: PrintedEquation, *members) -> PrintedEquation:
    return dataclasses.replace(p, members=tuple(members))


def test_planted_sign_flip_in_15(printed):
    p = printed["15"]
    lhs, rhs = p.members
    wrong = _planted(p, lhs, rhs.xreplace({S.K: -S.K}))
    result = check_printed(wrong, derive_all()["15"])
    assert result.status == "erratum"
    assert _kinds(result) == {"sign"}
    assert result.dimensions.consistent
    assert check_printed(p, derive_all()["15"]).status == "ok"


def test_planted_V_for_V_squared_in_2(printed):
    p = printed["2"]
    lhs, rhs = p.members
    wrong = _planted(p, lhs, rhs.xreplace({S.V**2: S.V}))
    result = check_printed(wrong, derive_all()["2"])
    assert result.status == "erratum"
    assert _kinds(result) == {"dimension"}
    assert "mass*time**-1" in result.note  # the offending lift term and its dimension are named
    assert check_printed(p, derive_all()["2"]).status == "ok"


def test_planted_wrong_exponent_in_a_chain_member_of_18(printed):
    p = printed["18"]
    J, first, second = p.members
    wrong = _planted(p, J, first.xreplace({S.k ** sp.Rational(-1, 4): S.k ** sp.Rational(-1, 2)}), second)
    assert wrong.members[1] != first
    result = check_printed(wrong, derive_all()["18"])
    assert result.status == "erratum"
    assert "dimension" in _kinds(result)
    assert "member 2" in result.note or "time" in result.note


def test_planted_wrong_numeric_factor_is_a_factor(printed):
    p = printed["21"]
    lhs, rhs = p.members
    wrong = _planted(p, lhs, rhs.xreplace({tau**2: 2 * tau**2}))
    result = check_printed(wrong, derive_all()["21"])
    assert _kinds(result) == {"factor"}
    assert "= $2$" in result.note


def test_planted_misprint_in_a_launch_value_of_23(printed):
    p = printed["23"]
    members = list(p.members)
    members[3] = members[3].xreplace({S.k ** sp.Rational(1, 4): S.k ** sp.Rational(1, 2)})
    result = check_printed(_planted(p, *members), derive_all()["23"])
    assert result.status == "erratum"
    assert check_printed(p, derive_all()["23"]).status == "ok"


def test_planted_missing_term_in_16(printed):
    p = printed["16"]
    lhs, rhs = p.members
    wrong = _planted(p, lhs, rhs - S.B)
    result = check_printed(wrong, derive_all()["16"])
    assert _kinds(result) == {"term"}
    assert "missing" in result.note


def test_planted_set_of_values(printed):
    p = printed["26"]
    wrong = _planted(p, p.members[0], sp.Matrix([0, 1, 0, 0]))
    result = check_printed(wrong, derive_all()["26"])
    assert result.status == "erratum"
    assert r"\theta_1" in result.note


def test_compare_forms_both_ways():
    assert compare_forms(S.T / S.M, S.T / S.M) == ()
    assert compare_forms(P.C_N * S.T, S.C_N_alpha * S.T)[0].kind == "notation"
    swapped = compare_forms(S.I / S.M, S.T / S.M)
    assert swapped and swapped[0].kind == "symbol"


def test_section_registry_accepts_a_new_module():
    section = Section("derivation.planted_section", "A planted section", lambda: (
        PrintedEquation("21", "θ-equation, planted", r"\ddot\theta = B", (sp.Derivative(theta_tau, (tau, 2)), S.B)),))
    (result,) = check_section(section)
    assert result.section == "A planted section" and result.status == "erratum"

    section = dataclasses.replace(section, printed=lambda: (PrintedEquation("999", "nothing", "x", (S.K, S.J)),))
    with pytest.raises(LookupError, match="planted_section: printed equation '999'"):
        check_section(section)


def test_section_module_may_supply_its_own_derived_forms():
    from rocket_sym.symbolic.derived import Derived

    section = Section("derivation.planted_empirical", "Planted empirical",
                      lambda: (PrintedEquation("e1", "speed", "V = Tt/M", (S.V, S.T * t / S.M)),),
                      derived=lambda: {"e1": Derived("e1", "speed", sp.Eq(S.V, S.T * t / S.M), S.V)})
    (result,) = check_section(section)
    assert result.status == "ok"


_TERM_EQUATIONS = ("2", "5", "8", "15", "16", "21", "22", "17", "24")


@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(key=st.sampled_from(_TERM_EQUATIONS), index=st.integers(0, 10),
       change=st.sampled_from(["sign", "double", "drop"]))
def test_any_planted_term_change_is_caught(printed, key, index, change):
    """Flip, double or drop any one term of the right side of a correct printed form: always an erratum."""
    p = printed[key]
    lhs, rhs = p.members
    terms = sp.Add.make_args(sp.expand(rhs))
    term = terms[index % len(terms)]
    replacement = {"sign": -term, "double": 2 * term, "drop": 0}[change]
    if change == "drop" and len(terms) == 1:
        replacement = 2 * term
    wrong_rhs = sp.Add(*[t_ for t_ in terms if t_ is not term]) + replacement
    result = check_printed(_planted(p, lhs, wrong_rhs), derive_all()[key])
    assert result.status == "erratum", (key, term, change)
    assert check_printed(p, derive_all()[key]).status == "ok"
