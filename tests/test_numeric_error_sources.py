"""``assess`` walks a table of error sources: every record is well formed, and a new one is one record."""

import dataclasses
from importlib.resources import files

import pytest

from rocket_sym.codegen.names import function_name
from rocket_sym.numeric import assessment
from rocket_sym.numeric.dispersion import formulas
from rocket_sym.numeric.error_sources import DISTURBANCES, SOURCES, ErrorSource, field_value, satisfied
from rocket_sym.numeric.rocket import load_rocket

GENERIC = files("rocket_sym.data") / "generic.toml"


def _fields(needs):
    return [alt.partition("!=")[0].strip() for need in needs for alt in need.split("|")]


def test_every_record_is_well_formed():
    rocket = load_rocket(GENERIC)
    ids = [s.id for s in SOURCES]
    assert len(set(ids)) == len(ids)
    available = set(dir(formulas()))
    for s in SOURCES:
        assert s.kind in {"deviation", "dispersion"}, s.id
        assert function_name(s.formula) in available, f"{s.id}: no generated formula {s.formula}"
        for field in _fields(s.needs):
            field_value(rocket, field)  # raises AttributeError for a field the rocket does not have
    for d in DISTURBANCES:
        assert d.case in {f.name for f in dataclasses.fields(assessment.PeakAngles)}, d.label
        for field in _fields(d.needs + d.own_angle_needs):
            field_value(rocket, field)


def test_a_source_is_reported_exactly_when_its_needs_are_met():
    rocket = load_rocket(GENERIC)
    a = assessment.assess(rocket)
    reported = {e.id for e in a.errors}
    assert reported == {s.id for s in SOURCES if satisfied(s.needs, rocket)}
    without_gust = dataclasses.replace(rocket, disturbances=dataclasses.replace(rocket.disturbances, gust_length=None))
    assert "gust_dispersion" in reported
    assert "gust_dispersion" not in {e.id for e in assessment.assess(without_gust).errors}


def test_a_new_source_is_one_record(monkeypatch):
    doubled = ErrorSource(
        "gust_dispersion_doubled", "the gust, twice (a test record)", "dispersion", "43",
        ("disturbances.gust_speed", "disturbances.gust_length"),
        lambda s: {"G": s.rocket.disturbances.gust_length, "M": s.rocket.mass, "T": s.rocket.thrust,
                   "lambda_": s.parameters.lambda_m, "v": 2 * s.rocket.disturbances.gust_speed,
                   "y_over_x": s.drift.yaw_rate},
        lambda s, inputs: s.formula("eq43", inputs),
        lambda s, inputs: [f"doubled gust of {inputs['v']:.3g} m/s"])
    monkeypatch.setattr(assessment, "SOURCES", (*SOURCES, doubled))
    a = assessment.assess(load_rocket(GENERIC))
    by_id = {e.id: e for e in a.errors}
    assert by_id["gust_dispersion_doubled"].mils == pytest.approx(2 * by_id["gust_dispersion"].mils, rel=1e-12)
    assert any(w.startswith("doubled gust of") for w in a.warnings)
