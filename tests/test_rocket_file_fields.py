"""The rocket file's new fields (issue 11): [aircraft] with α_A by (32)-(33) evaluated by hand, the alternative
forms (static margin, misalignment angle, propellant mass), the renamed R_e and R_B, and every new field's bad
input exiting 2 with a message naming the field."""

from __future__ import annotations

import math
import tomllib
from importlib.resources import files

import pytest

from rocket_sym.cli import main
from rocket_sym.errors import InputError
from rocket_sym.numeric.rocket import rocket_from_dict

from tests.test_numeric_rocket import to_toml

DATA = files("rocket_sym.data")
LBF, FT, KNOT, SLUG_FT3 = 4.4482216152605, 0.3048, 1852 / 3600, 14.593902937206364 / 0.3048**3

AIRCRAFT = {"weight": "20000 lbf", "wing_area": "260 ft**2", "CN_alpha": 4.5, "dive_angle": "30 deg",
            "acceleration": "16 ft/s**2", "speed": "450 knot"}


def generic(**tables) -> dict:
    data = tomllib.loads((DATA / "generic.toml").read_text())
    for name, rows in tables.items():
        data.setdefault(name, {}).update(rows)
    return data


def with_aircraft() -> dict:
    data = generic(aircraft=dict(AIRCRAFT))
    del data["disturbances"]["aircraft_angle_of_attack"]
    return data


def test_alpha_A_from_aircraft_is_32_33_by_hand():
    rocket = rocket_from_dict(with_aircraft())
    W, S, C, V, rho = 20000 * LBF, 260 * FT**2, 4.5, 450 * KNOT, 0.0020 * SLUG_FT3
    W_prime = W * (math.cos(math.radians(30)) + 16 * FT / 9.80665)        # (33)
    alpha_A = 2 * W_prime / (rho * V**2 * C * S)                          # (32)
    assert rocket.disturbances.aircraft_angle_of_attack == pytest.approx(alpha_A, rel=1e-12)
    assert round(alpha_A, 4) == 0.0404  # the report's "of the order of .04 radian"
    assert rocket.aircraft.speed == pytest.approx(V, rel=1e-12)
    echo = rocket.to_dict()
    assert "(32)-(33)" in echo["disturbances.aircraft_angle_of_attack"]["given"]
    assert echo["aircraft.weight"]["unit"] == "N"


def test_launch_speed_defaults_to_the_aircraft_speed():
    data = with_aircraft()
    data["aircraft"]["speed"] = "500 knot"
    del data["launch"]["speed"]
    rocket = rocket_from_dict(data)
    assert rocket.launch.speed == pytest.approx(500 * KNOT, rel=1e-12)
    assert "V_A" in rocket.to_dict()["launch.speed"]["given"]
    data["launch"]["speed"] = "450 knot"                                   # given: the launch speed is kept
    assert rocket_from_dict(data).launch.speed == pytest.approx(450 * KNOT, rel=1e-12)


def test_static_margin_and_misalignment_angle_and_propellant_mass():
    base = rocket_from_dict(generic())
    data = generic()
    del data["rocket"]["CM_alpha"], data["rocket"]["thrust_offset"], data["rocket"]["burn_time"]
    del data["uncertainty"]  # it varies CM_alpha and thrust_offset, which this file gives in other forms
    data["rocket"].update(static_margin=0.75, thrust_misalignment_angle="0.05 deg",
                          nozzle_exit_distance="2.1 ft", propellant_mass="8.25 lb")
    rocket = rocket_from_dict(data)
    assert rocket.CM_alpha == pytest.approx(0.75 * 8.0, rel=1e-14)      # C_Mα = h C_Nα
    assert rocket.CM_alpha == pytest.approx(base.CM_alpha, rel=1e-14)
    assert rocket.thrust_offset == pytest.approx(2.1 * math.radians(0.05) / 4.2, rel=1e-12)  # l_N δ_T / L
    assert rocket.burn_time == pytest.approx(8.25 / 5.5, rel=1e-12)    # m_p / μ
    assert "static_margin" in rocket.to_dict()["rocket.CM_alpha"]["given"]


def test_old_names_of_R_e_and_R_B_are_read_with_a_notice():
    data = generic()
    data["rocket"]["nozzle_flow_radius"] = data["rocket"].pop("jet_exit_distance")
    data["rocket"]["burning_surface_radius"] = data["rocket"].pop("burning_surface_gyration_radius")
    old, new = rocket_from_dict(data), rocket_from_dict(generic())
    assert old.jet_damping_radius == new.jet_damping_radius
    assert len(old.notices) == 2 and "rocket.jet_exit_distance" in old.notices[0] and not new.notices


def test_negative_CM_alpha_is_refused_with_the_sign_convention(tmp_path, capsys):
    data = generic()
    data["rocket"]["CM_alpha"] = -6.0
    path = tmp_path / "r.toml"
    path.write_text(to_toml(data))
    assert main(["assess", str(path)]) == 2
    err = capsys.readouterr().err
    for needle in ("rocket.CM_alpha", "aerospace convention", "C_mα < 0", "static_margin", "centre of mass"):
        assert needle in err


NEW_FIELDS = {
    # table.field: (wrong dimension, negative, the base data it is added to)
    "rocket.static_margin": ("2 ft", -0.5),
    "rocket.thrust_misalignment_angle": ("2 ft", None),
    "rocket.nozzle_exit_distance": ("2 s", "-2 ft"),
    "rocket.burn_time": ("2 ft", "-1.5 s"),
    "rocket.propellant_mass": ("8 lbf", "-8 lb"),
    "rocket.jet_exit_distance": ("2 s", "-2 ft"),
    "rocket.burning_surface_gyration_radius": ("2 s", "-0.8 ft"),
    "aircraft.weight": ("20000 lb", "-20000 lbf"),
    "aircraft.wing_area": ("260 ft", "-260 ft**2"),
    "aircraft.CN_alpha": ("4.5 ft", -4.5),
    "aircraft.dive_angle": ("30 ft", None),
    "aircraft.acceleration": ("16 ft/s", None),
    "aircraft.speed": ("450 ft", "-450 knot"),
}
"""None: a negative value is meaningful (a misalignment either way, a climb, a push-over)."""


def _base_for(field: str) -> dict:
    data = with_aircraft() if field.startswith("aircraft.") else generic()
    table, key = field.split(".")
    if key == "static_margin":
        del data["rocket"]["CM_alpha"]
    if key in ("thrust_misalignment_angle", "nozzle_exit_distance"):
        del data["rocket"]["thrust_offset"]
        data["rocket"].update(thrust_misalignment_angle="0.05 deg", nozzle_exit_distance="2.1 ft")
    data[table].setdefault(key, {"static_margin": 0.75, "burn_time": "1.5 s", "propellant_mass": "8 lb"}.get(key))
    return data


def _cases():
    for field, (wrong, negative) in NEW_FIELDS.items():
        yield pytest.param(field, wrong, "dimension", id=f"{field}-dimension")
        yield pytest.param(field, "nan" if "CN_alpha" in field or "margin" in field else "inf s",
                           "not finite" if "CN_alpha" in field or "margin" in field else "", id=f"{field}-nonfinite")
        if negative is not None:
            yield pytest.param(field, negative, "must be >", id=f"{field}-negative")


@pytest.mark.parametrize("field, value, needle", list(_cases()))
def test_new_field_bad_input_exits_2_naming_the_field(field, value, needle, tmp_path, capsys):
    data = _base_for(field)
    table, key = field.split(".")
    data[table][key] = float(value) if value == "nan" else value
    path = tmp_path / "r.toml"
    path.write_text(to_toml(data))
    assert main(["assess", str(path), "--format", "json"]) == 2
    out, err = capsys.readouterr()
    assert out == "" and "Traceback" not in err
    assert field in err and needle in err, err


@pytest.mark.parametrize("field", sorted(NEW_FIELDS))
def test_new_field_unknown_neighbour_exits_2_naming_it(field, tmp_path, capsys):
    data = _base_for(field)
    table, key = field.split(".")
    data[table][key + "s"] = data[table].pop(key)
    path = tmp_path / "r.toml"
    path.write_text(to_toml(data))
    assert main(["convert", str(path)]) == 2
    err = capsys.readouterr().err
    assert f"unknown field '{field}s'" in err and f"'{field}'" in err, err


@pytest.mark.parametrize("edit, needle", [
    (lambda d: d["rocket"].update(static_margin=0.75), "rocket.CM_alpha and rocket.static_margin"),
    (lambda d: d["rocket"].update(thrust_misalignment_angle="0.1 deg", nozzle_exit_distance="2 ft"),
     "rocket.thrust_offset and rocket.thrust_misalignment_angle"),
    (lambda d: d["rocket"].update(thrust_misalignment_angle="0.1 deg") or d["rocket"].pop("thrust_offset"),
     "rocket.nozzle_exit_distance go together"),
    (lambda d: d["rocket"].update(burn_time="1.5 s", propellant_mass="8 lb"), "rocket.burn_time and rocket.propellant_mass"),
    (lambda d: d["rocket"].update(propellant_mass="30 lb"), "rocket.propellant_mass"),
    (lambda d: d["rocket"].update(nozzle_flow_radius="2 ft"), "rocket.nozzle_flow_radius and rocket.jet_exit_distance"),
    (lambda d: d.update(aircraft=dict(AIRCRAFT)), "aircraft_angle_of_attack given together with [aircraft]"),
    (lambda d: d.update(aircraft={k: v for k, v in AIRCRAFT.items() if k != "wing_area"}), "aircraft.wing_area"),
    (lambda d: d.update(aircraft={k: v for k, v in AIRCRAFT.items() if k != "dive_angle"} | {
        "acceleration": "-30 ft/s**2"}) or d["launch"].update(dive_angle="80 deg") or d["disturbances"].pop(
        "aircraft_angle_of_attack"), "W′ = W(cos δ + a/g) must be > 0"),
    (lambda d: d["launch"].pop("speed"), "launch.speed"),
    (lambda d: d["rocket"].pop("CM_alpha"), "rocket.CM_alpha (or rocket.static_margin)"),
])
def test_conflicting_or_incomplete_forms_are_refused(edit, needle):
    data = generic()
    edit(data)
    with pytest.raises(InputError) as info:
        rocket_from_dict(data)
    assert needle in str(info.value)
