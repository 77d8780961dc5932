"""One place for each rocket-file field: burn_time and propellant_mass in [rocket], dive_angle in [launch].

Their old second places ([full_model], [aircraft]) are still read when given alone, with a deprecation notice;
given in both places with different values, the file is refused naming both fields.
"""

from __future__ import annotations

import math
import tomllib
from importlib.resources import files

import pytest

from rocket_sym.errors import InputError
from rocket_sym.numeric.full_rocket import full_model_of
from rocket_sym.numeric.rocket import rocket_from_dict

AIRCRAFT = {"weight": "20000 lbf", "wing_area": "260 ft**2", "CN_alpha": 4.5, "acceleration": "16 ft/s**2",
            "speed": "450 knot"}


def generic() -> dict:
    data = tomllib.loads((files("rocket_sym.data") / "generic.toml").read_text())
    assert data["rocket"]["burn_time"] == "1.4 s" and data["launch"]["dive_angle"] == "30 deg"
    return data


def test_the_homes():
    rocket = rocket_from_dict(generic())
    assert rocket.burn_time == 1.4 and rocket.launch.dive_angle == pytest.approx(math.radians(30), rel=1e-15)
    model, _ = full_model_of(rocket)
    assert model.t_b == 1.4 and model.delta == rocket.launch.dive_angle
    assert not rocket.notices


@pytest.mark.parametrize("old, new, value", [
    ("full_model.burn_time", "rocket.burn_time", "1.4 s"),
    ("full_model.propellant_mass", "rocket.propellant_mass", "7 lb"),
    ("full_model.dive_angle", "launch.dive_angle", "30 deg"),
])
def test_old_place_alone_is_read_with_a_notice(old, new, value):
    reference = generic()
    reference["rocket"].pop("burn_time")
    home_table, home_key = new.split(".")
    old_table, old_key = old.split(".")
    reference[home_table][home_key] = value
    expected = rocket_from_dict(reference)
    moved = generic()
    moved["rocket"].pop("burn_time")
    moved[home_table].pop(home_key, None)
    moved.setdefault(old_table, {})[old_key] = value
    rocket = rocket_from_dict(moved)
    assert rocket.burn_time == expected.burn_time and rocket.launch.dive_angle == expected.launch.dive_angle
    assert full_model_of(rocket)[0] == full_model_of(expected)[0]
    assert any(old in n and new in n and "deprecated" in n for n in rocket.notices), rocket.notices


def test_aircraft_dive_angle_is_the_launch_one():
    with_launch = generic()
    with_launch["disturbances"].pop("aircraft_angle_of_attack")
    with_launch["aircraft"] = dict(AIRCRAFT)
    old = generic()
    old["disturbances"].pop("aircraft_angle_of_attack")
    old["launch"].pop("dive_angle")
    old["aircraft"] = {**AIRCRAFT, "dive_angle": "30 deg"}
    a, b = rocket_from_dict(with_launch), rocket_from_dict(old)
    assert a.disturbances.aircraft_angle_of_attack == b.disturbances.aircraft_angle_of_attack
    assert any("aircraft.dive_angle is read as launch.dive_angle" in n for n in b.notices)
    none = generic()
    none["disturbances"].pop("aircraft_angle_of_attack")
    none["launch"].pop("dive_angle")
    none["aircraft"] = dict(AIRCRAFT)
    with pytest.raises(InputError, match="missing field launch.dive_angle"):
        rocket_from_dict(none)


@pytest.mark.parametrize("table, key, home, written", [
    ("full_model", "burn_time", "rocket.burn_time", "1.5 s"),
    ("full_model", "dive_angle", "launch.dive_angle", "20 deg"),
    ("aircraft", "dive_angle", "launch.dive_angle", "20 deg"),
])
def test_contradicting_values_are_refused_naming_both(table, key, home, written):
    data = generic()
    if table == "aircraft":
        data["disturbances"].pop("aircraft_angle_of_attack")
        data["aircraft"] = dict(AIRCRAFT)
    data[table][key] = written
    with pytest.raises(InputError) as info:
        rocket_from_dict(data)
    message = str(info.value)
    assert f"{table}.{key} = {written!r} contradicts {home}" in message


def test_the_same_value_twice_is_a_notice():
    data = generic()
    data["full_model"]["burn_time"] = "1400 ms"
    rocket = rocket_from_dict(data)
    assert rocket.burn_time == pytest.approx(1.4) and any("repeats rocket.burn_time" in n for n in rocket.notices)


def test_both_old_forms_consistent_with_the_flow_are_one():
    data = generic()
    data["rocket"].pop("burn_time")
    data["full_model"].update(burn_time="1.4 s", propellant_mass="7.7 lb")  # μ t_b = 5.5 lb/s × 1.4 s
    rocket = rocket_from_dict(data)
    assert rocket.burn_time == pytest.approx(1.4)
