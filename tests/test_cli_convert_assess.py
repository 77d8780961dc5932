"""``rocket-sym convert`` and ``assess``: the same rocket in any unit system gives the same parameters."""

import json
import math
import tomllib
from importlib.resources import files

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from rocket_sym.cli import main
from rocket_sym.numeric.parameters import launch_speed_for_tau1, rocket_parameters, thrust_offset_for_B
from rocket_sym.numeric.rocket import load_rocket, rocket_from_dict, unit_registry

DATA = files("rocket_sym.data")
PARAMETERS = ("lambda_m", "k_per_s4", "K", "J", "B", "tau1", "thetadot_factor")


def convert_json(path, capsys, *extra):
    assert main(["convert", str(path), "--format", "json", *extra]) == 0
    return json.loads(capsys.readouterr().out)


def test_two_unit_systems_give_identical_convert_json(capsys):
    fps = convert_json(DATA / "ffar-mk4.toml", capsys)
    si = convert_json(DATA / "ffar-mk4-si.toml", capsys)
    for key in PARAMETERS:
        assert si[key] == pytest.approx(fps[key], rel=1e-12, abs=0), key
    for key, item in fps["inputs"].items():
        assert si["inputs"][key]["value"] == pytest.approx(item["value"], rel=1e-12, abs=1e-300), key


def test_convert_json_keys_and_inverse_answers(capsys):
    doc = convert_json(DATA / "generic.toml", capsys, "--tau1", "1.5", "--B", "0.5")
    assert set(PARAMETERS) <= set(doc)
    assert doc["inputs"]["rocket.thrust"]["unit"] == "N"
    (speed,) = doc["inverse"]["launch_speed_for_tau1"]
    (offset,) = doc["inverse"]["thrust_offset_for_B"]
    rocket = load_rocket(DATA / "generic.toml")
    # Put the answers back in and recompute: the forward formulas return the wanted values.
    data = tomllib.loads((DATA / "generic.toml").read_text())
    data["launch"]["speed"] = f"{speed['V1_m_per_s']!r} m/s"
    data["rocket"]["thrust_offset"] = offset["epsilon"]
    again = rocket_parameters(rocket_from_dict(data))
    assert again.tau1 == pytest.approx(1.5, rel=1e-13)
    assert again.B == pytest.approx(0.5, rel=1e-13)
    assert speed["V1_knot"] == pytest.approx(speed["V1_m_per_s"] * 3600 / 1852, rel=1e-13)
    assert launch_speed_for_tau1(rocket, rocket_parameters(rocket).tau1) == pytest.approx(rocket.launch.speed,
                                                                                         rel=1e-13)
    assert thrust_offset_for_B(rocket, rocket_parameters(rocket).B) == pytest.approx(rocket.thrust_offset,
                                                                                    rel=1e-13)


def test_tau1_scales_with_launch_speed_and_B_with_offset():
    data = tomllib.loads((DATA / "generic.toml").read_text())
    base = rocket_parameters(rocket_from_dict(data))
    data["launch"]["speed"] = "900 knot"
    data["rocket"]["thrust_offset"] = 0.001
    doubled = rocket_parameters(rocket_from_dict(data))
    assert doubled.tau1 == pytest.approx(2 * base.tau1, rel=1e-14)
    assert doubled.B == pytest.approx(2 * base.B, rel=1e-14)
    assert (doubled.K, doubled.J, doubled.lambda_m) == pytest.approx((base.K, base.J, base.lambda_m), rel=1e-15)


def test_bad_tau1_target_is_an_input_error(capsys):
    assert main(["convert", str(DATA / "generic.toml"), "--tau1", "-1"]) == 2
    captured = capsys.readouterr()
    assert "--tau1" in captured.err and captured.out == ""


UNIT_CHOICES = {
    ("rocket", "mass"): ["kg", "lb", "slug", "g"],
    ("rocket", "transverse_inertia"): ["kg*m**2", "slug*ft**2", "lb*ft**2", "lb*in**2", "g*cm**2"],
    ("rocket", "length"): ["m", "ft", "in", "cm", "mm"],
    ("rocket", "reference_area"): ["m**2", "ft**2", "in**2", "cm**2"],
    ("rocket", "reference_diameter"): ["m", "ft", "in", "mm"],
    ("rocket", "thrust"): ["N", "lbf", "kN", "kgf", "slug*ft/s**2"],
    ("rocket", "mass_flow_rate"): ["kg/s", "lb/s", "slug/s", "g/ms"],
    ("rocket", "jet_exit_distance"): ["m", "ft", "in"],
    ("rocket", "burning_surface_gyration_radius"): ["m", "ft", "in"],
    ("launch", "speed"): ["m/s", "knot", "ft/s", "km/h", "mph"],
    ("launch", "air_density"): ["kg/m**3", "slug/ft**3", "lb/ft**3", "g/cm**3"],
}


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.fixed_dictionaries({key: st.sampled_from(units) for key, units in UNIT_CHOICES.items()}))
def test_randomised_units_give_the_same_parameters(choice):
    reference = load_rocket(DATA / "generic.toml")
    expected = rocket_parameters(reference).to_dict()
    data = tomllib.loads((DATA / "generic.toml").read_text())
    echo = reference.to_dict()
    registry = unit_registry()
    for (table, key), unit in choice.items():
        si = echo[f"{table}.{key}"]
        value = registry.Quantity(si["value"], si["unit"]).m_as(unit)
        data[table][key] = f"{value!r} {unit}"
    got = rocket_parameters(rocket_from_dict(data)).to_dict()
    for key, value in expected.items():
        assert math.isclose(got[key], value, rel_tol=1e-12), (key, got[key], value, choice)


def test_assess_json_reports_every_error_source(capsys):
    assert main(["assess", str(DATA / "generic.toml"), "--format", "json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    expected = {"off_axis_thrust", "off_axis_thrust_one_cycle", "off_axis_thrust_rolled",
                "weathercocking_deviation", "weathercocking_dispersion", "cross_flow_deviation",
                "cross_flow_dispersion", "cross_flow_dispersion_slope", "gust_dispersion"}
    assert expected <= set(doc["errors"])
    assert {e["kind"] for e in doc["errors"].values()} == {"deviation", "dispersion"}
    assert all(e["mils"] >= 0 and math.isfinite(e["mils"]) for e in doc["errors"].values())
    # 12 rev/s (75.4 rad/s) against a yaw frequency growing to 38.2 rad/s by x = 36 would sit just inside the
    # report's rule-of-thumb band [omega/2, 2 omega]; the file's burn time (1.4 s, [full_model]) ends the
    # flight's yaw-frequency growth at burnout, x - x1 = 28.5, below Omega/2: outside the band. Either way the
    # two-plane model shows no resonance of a body-fixed thrust moment (no trim angle given): no warning.
    assert doc["burnout"]["distance"] < 36 and doc["roll"]["resonance_band"] is False
    assert doc["roll"]["model"]["resonance"] is False
    assert not any("resonance" in w for w in doc["warnings"])
    assert abs(doc["errors"]["off_axis_thrust_rolled"]["mils"] - 1.862) < 0.001
    assert doc["grid"] == {"K": "inside", "J": "inside", "tau1": "inside"}


def _assess_generic_with(tmp_path, capsys, old, new):
    """``assess --format json`` of examples/generic.toml with the line ``old`` replaced by ``new``."""
    text = (DATA / "generic.toml").read_text()
    assert old in text
    path = tmp_path / "variant.toml"
    path.write_text(text.replace(old, new))
    assert main(["assess", str(path), "--format", "json"]) == 0
    return json.loads(capsys.readouterr().out)


def test_assess_outside_the_grid_is_computed_and_said(capsys, tmp_path):
    doc = _assess_generic_with(tmp_path, capsys, 'speed = "450 knot"', 'speed = "1200 knot"')
    assert doc["grid"]["tau1"] == "outside"
    assert any("tau1" in w and "outside" in w for w in doc["warnings"])
    assert doc["errors"]["off_axis_thrust"]["mils"] > 0


def test_assess_markdown_names_the_roll_time_scale(capsys):
    assert main(["assess", str(DATA / "generic.toml")]) == 0
    out = capsys.readouterr().out
    assert "first yaw cycle" in out and "report's 1 s" in out


@pytest.mark.parametrize("name", ["ffar-mk4.toml", "zuni.toml", "hvar.toml"])
def test_assess_runs_on_every_example(name, capsys):
    assert main(["assess", str(DATA / name), "--format", "json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["parameters"]["K"] > 0


def test_assess_warns_when_the_angle_of_attack_leaves_the_linear_range(capsys, tmp_path):
    """B ≈ 1.85 (ε = .005) drives |α| to about .5 rad: the small-angle model is at risk, and it says so."""
    doc = _assess_generic_with(tmp_path, capsys, "thrust_offset = 0.0005", "thrust_offset = 0.005")
    assert doc["peak_angle_of_attack"]["off-axis thrust"] > 0.3
    assert any(w.startswith("off-axis thrust: the angle of attack reaches") for w in doc["warnings"])
    # The generic file's own disturbances stay within 0.1 rad except the cross flow's θ_F = 0.1 itself.
    assert doc["peak_angle_of_attack"]["weathercocking"] == pytest.approx(0.04, rel=1e-3)
