"""(31)-(43) as printed against the derivation: the check machinery's verdicts."""

import pytest

import derivation.interpretation as interpretation
from derivation.check import check_section
from derivation.sections import SECTIONS

CHECKS = {c.printed.id: c for c in check_section(interpretation.SECTION)}


def test_section_is_registered_after_the_empirical_formulas():
    import derivation.empirical as empirical

    # After the empirical formulas; the off-axis-thrust interpretation (the roll argument) may come between,
    # and the fuller equations, not in the report, may follow.
    assert SECTIONS.index(interpretation.SECTION) > SECTIONS.index(empirical.SECTION)
    assert list(CHECKS) == [str(n) for n in range(31, 44)]


@pytest.mark.parametrize("eq_id", [str(n) for n in range(31, 44)])
def test_printed_form_is_dimensionally_consistent(eq_id):
    assert CHECKS[eq_id].dimensions.consistent, CHECKS[eq_id].dimensions.message


def test_the_printed_mathematics_of_31_to_43_agrees_with_the_derivation():
    """Every disagreement the check finds in (31)-(43) is one of notation or transcription (the OCR's ρ_α,
    Δρα/ρα; (34)'s V for V_A), never a sign, factor or term: the report's formulas are right."""
    kinds = {d.kind for c in CHECKS.values() for d in c.discrepancies}
    assert kinds <= {"notation", "transcription"}, {k: c.note for k, c in CHECKS.items() if c.discrepancies}
    for eq_id in ("31", "32", "33", "37", "38", "39", "40", "41", "42", "43"):
        assert CHECKS[eq_id].status == "ok", (eq_id, CHECKS[eq_id].note)


def test_the_ocr_density_in_36_is_read_as_the_air_density():
    (d,) = CHECKS["36"].discrepancies
    assert d.kind == "transcription" and r"\rho_a" in d.reason
