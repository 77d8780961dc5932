"""derivation/empirical.py: (28)-(30) as printed, in `rocket-sym derive`, with the numerical check's errata."""

import re

import pytest

from derivation import empirical
from derivation.check import check_section
from derivation.report import derivation_report
from derivation.sections import SECTIONS
from rocket_sym.report.empirical import PRINTED
from rocket_sym.symbolic.quantities import S


@pytest.fixture(scope="module")
def checks():
    return {c.printed.id: c for c in check_section(empirical.SECTION)}


def test_section_is_registered_after_the_computations():
    assert empirical.SECTION in SECTIONS
    assert SECTIONS.index(empirical.SECTION) > [s.title for s in SECTIONS].index("Computations performed")


@pytest.mark.parametrize("key", ["28", "29", "30"])
def test_printed_latex_carries_the_coefficients_held_in_rocket_sym(key):
    """The transcription's text and the numbers in rocket_sym.report.empirical are the same formula."""
    numbers = [float(n) for n in re.findall(r"\d*\.\d+", empirical.PRINTED_LATEX[key])]
    f = PRINTED[key]
    if key == "30":
        assert f.prefactor == (1.0,) and f.rate == (-1.0,)
        return
    expected = [abs(c) for c in f.prefactor] + [abs(c) for c in f.rate]
    assert numbers == expected


@pytest.mark.parametrize("key", ["28", "29", "30"])
def test_printed_members_evaluate_like_the_printed_formula(key):
    printed = {p.id: p for p in empirical.printed_equations()}[key]
    lhs, rhs = printed.members
    assert lhs == S.y_over_x
    value = float(rhs.subs({S.K: 0.1, S.tau1: 2.0}))
    assert value == pytest.approx(float(PRINTED[key](0.1, 2.0)), rel=1e-12)


def test_29_label_is_an_erratum_found_by_computation(checks):
    c = checks["29"]
    assert c.status == "erratum"
    assert [d.kind for d in c.discrepancies] == ["label"]
    assert "fits the initial yaw rate" in c.note and "figure 9" in c.note


def test_28_accuracy_claim_is_an_erratum_and_its_label_is_consistent(checks):
    c = checks["28"]
    assert [d.kind for d in c.discrepancies] == ["accuracy"]
    assert "within a few percent" in c.note


def test_30_is_consistent_and_its_note_says_how_coarse_it_is(checks):
    c = checks["30"]
    assert c.status == "ok"
    from rocket_sym.report.fits import check_all

    assert f"off by up to {check_all()['30'].printed.table_max_rel_error:.1%}" in c.note
    assert c.dimensions.consistent and c.derived_dimensions.consistent


def test_derived_counterpart_is_the_refit(checks):
    from rocket_sym.report.fits import check_all

    refit = check_all()["29"].refit
    derived = checks["29"].derived.equation.rhs
    assert float(derived.subs({S.K: 0.0, S.tau1: 0.0})) == pytest.approx(refit.prefactor[0], rel=1e-3)


def test_derive_lists_28_29_30_with_errata():
    document = derivation_report().as_json()
    by_id = {e["id"]: e for e in document["equations"]}
    assert {"28", "29", "30"} <= set(by_id)
    assert by_id["29"]["status"] == "erratum" and by_id["29"]["kind"] == "label"
    assert by_id["30"]["status"] == "ok"
    assert any(e["id"] == "29" and e["kind"] == "label" for e in document["errata"])
