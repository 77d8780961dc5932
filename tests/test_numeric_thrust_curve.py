"""Thrust curves from RASP .eng and RockSim .rse files (rocket_sym.numeric.thrust_curve)."""

import pytest

from rocket_sym.errors import InputError
from rocket_sym.numeric.thrust_curve import ThrustCurve, impulse_class, load_thrust_curve, parse_eng, parse_rse

ENG = """; a small test motor written for this test
; impulse: trapezoids of (0,0) (0.1,60) (0.5,55) (0.9,45) (1.0,0) = 3 + 23 + 20 + 2.25 = 48.25 N s
F48 29 98 4-6-9 0.0295 0.0828 TEST
0.1 60
0.5 55
0.9 45
1.0 0
"""


def test_eng_is_read_with_impulse_burn_time_and_propellant():
    curve = parse_eng(ENG, "F48.eng")
    assert curve.times == (0.0, 0.1, 0.5, 0.9, 1.0)
    assert curve.total_impulse == pytest.approx(48.25, rel=1e-14)
    assert curve.burn_time == 1.0
    assert curve.propellant_mass == 0.0295
    assert curve.notes == ()


def test_eng_average_thrust_in_the_name_is_compared():
    curve = parse_eng(ENG.replace("F48 ", "F30 "), "F30.eng")
    assert "average thrust 48.25 N" in curve.notes[0]


@pytest.mark.parametrize("edit, message", [
    (lambda s: s.replace("0.5 55\n0.9 45", "0.9 45\n0.5 55"), "line 6: time 0.5 s does not follow 0.9"),
    (lambda s: s.replace("0.5 55", "0.5 -55"), "line 5: thrust -55.0 N is negative"),
    (lambda s: s.replace("0.5 55", "0.5 lots"), "line 5: thrust 'lots' is not a number"),
    (lambda s: s.split("F48")[0] + "F48 29 98 4-6-9 0.0295 0.0828 TEST\n", "no thrust data points"),
    (lambda s: "; nothing\n", "empty thrust curve"),
    (lambda s: s.replace("F48 29 98", "F48 29"), "line 3: the header needs 7 fields"),
    (lambda s: s.replace("F48 ", "G48 "), "says class G, but the data give a total impulse of 48.25 N s (class F)"),
    (lambda s: s.replace("0.1 60", "0.1 60 7"), "line 4: expected 'time thrust'"),
])
def test_bad_eng_files_are_refused_naming_the_line(edit, message):
    with pytest.raises(InputError, match=message.replace("(", r"\(").replace(")", r"\)")):
        parse_eng(edit(ENG), "bad.eng")


RSE = """<engine-database><engine-list>
<engine code="F48" Itot="48.25" burn-time="1.0" propWt="29.5" mfg="TEST">
<data><eng-data t="0.1" f="60"/><eng-data t="0.5" f="55"/><eng-data t="0.9" f="45"/><eng-data t="1.0" f="0"/>
</data></engine></engine-list></engine-database>"""


def test_rse_agrees_with_the_same_curve_as_eng():
    rse, eng = parse_rse(RSE, "F48.rse"), parse_eng(ENG, "F48.eng")
    assert rse.table() == eng.table()
    assert rse.propellant_mass == pytest.approx(0.0295)


def test_rse_header_contradicted_by_the_data_is_refused():
    with pytest.raises(InputError, match="Itot = 60 N s, but the data give 48.25"):
        parse_rse(RSE.replace('Itot="48.25"', 'Itot="60"'), "bad.rse")
    with pytest.raises(InputError, match="point 2: thrust -55.0 N is negative"):
        parse_rse(RSE.replace('f="55"', 'f="-55"'), "bad.rse")


def test_files_by_extension(tmp_path):
    (tmp_path / "m.eng").write_text(ENG)
    (tmp_path / "m.rse").write_text(RSE)
    assert load_thrust_curve(tmp_path / "m.eng").table() == load_thrust_curve(tmp_path / "m.rse").table()
    (tmp_path / "m.txt").write_text(ENG)
    with pytest.raises(InputError, match="unknown format"):
        load_thrust_curve(tmp_path / "m.txt")


def test_constant_form_and_classes():
    assert ThrustCurve.constant(5782.7, 1.5).average_thrust == pytest.approx(5782.7)
    with pytest.raises(InputError, match="burn time"):
        ThrustCurve.constant(100.0, 0.0)
    assert [impulse_class(v) for v in (1.0, 2.0, 5.0, 10.0, 40.1, 640.0)] == ["1/2A or less", "A", "B", "C", "F", "I"]


def test_a_curve_beyond_the_point_limit_is_refused_naming_the_file_and_its_lines(tmp_path):
    from rocket_sym.numeric.thrust_curve import MAX_CURVE_BYTES, MAX_CURVE_POINTS

    header = "M5370 70 1280 0 3.49 8.39 TEST\n"
    lines = "".join(f"{0.001 * (i + 1):.4f} 5782.7\n" for i in range(MAX_CURVE_POINTS)) + "1.4 0\n"
    with pytest.raises(InputError, match=rf"^long.eng: {MAX_CURVE_POINTS + 1} thrust data points \(to line "
                                         rf"{MAX_CURVE_POINTS + 2}\), more than the {MAX_CURVE_POINTS}"):
        parse_eng(header + lines, "long.eng")
    at_limit = "".join(f"{0.001 * (i + 1):.4f} 5782.7\n" for i in range(MAX_CURVE_POINTS - 1)) + "1.4 0\n"
    assert len(parse_eng(header + at_limit, "ok.eng").times) == MAX_CURVE_POINTS + 1  # with (0, 0) prepended
    big = tmp_path / "big.eng"
    big.write_text(header + "; padding\n" * (MAX_CURVE_BYTES // 10) + at_limit)
    with pytest.raises(InputError, match=r"thrust curve '.*big.eng' has \d+ bytes, more than 100000 \(a curve may "
                                         rf"have {MAX_CURVE_POINTS} points"):
        load_thrust_curve(big)
