"""Hard limits: values beyond which no model here means anything are refused (exit 2), not warned about.

Each field with a limit in the bounds table (:mod:`rocket_sym.notation`) is refused just beyond it and read
just inside; the relations between fields (:data:`rocket_sym.notation.FIELD_RELATIONS`) likewise; and a
disturbance that drives the angle of attack beyond :data:`~rocket_sym.numeric.input_limits.MAX_ANGLE_OF_ATTACK`
is refused by ``assess`` naming the field (the soft limit, 0.1 rad, warns).
"""

from __future__ import annotations

import tomllib
from importlib.resources import files

import pytest

from rocket_sym.cli import main
from rocket_sym.errors import InputError
from rocket_sym.notation import FIELD_RELATIONS, FIELD_TABLES
from rocket_sym.numeric.assessment import assess
from rocket_sym.numeric.input_limits import MAX_ANGLE_OF_ATTACK
from rocket_sym.numeric.rocket import rocket_from_dict

AIRCRAFT = {"weight": "20000 lbf", "wing_area": "260 ft**2", "CN_alpha": 4.5, "acceleration": "16 ft/s**2",
            "speed": "450 knot"}
LIMITED = [(table, f) for table, fields in FIELD_TABLES.items() for f in fields if f.limit is not None]


def generic() -> dict:
    return tomllib.loads((files("rocket_sym.data") / "generic.toml").read_text())


def _with(table, key, value) -> dict:
    data = generic()
    if table == "aircraft":
        data["disturbances"].pop("aircraft_angle_of_attack")
        data["aircraft"] = dict(AIRCRAFT)
    if key == "thrust_misalignment_angle":
        data["rocket"].pop("thrust_offset")
        data["rocket"]["nozzle_exit_distance"] = "2 ft"
    if table in ("aircraft", "full_model") and key == "dive_angle":
        data["launch"].pop("dive_angle")
    data.setdefault(table, {})[key] = value
    return data


def test_the_limits_asked_for():
    limits = {f"{t}.{f.key}": f.limit for t, f in LIMITED}
    assert limits["rocket.thrust_offset"] == 0.2 and limits["rocket.thrust_misalignment_angle"] == 0.2
    assert limits["disturbances.aircraft_angle_of_attack"] == 1.0 and limits["launch.dive_angle"] > 1.57


@pytest.mark.parametrize("table, f", LIMITED, ids=[f"{t}.{f.key}" for t, f in LIMITED])
def test_beyond_the_hard_limit_is_refused(table, f):
    beyond = -1.01 * f.limit if f.sign == "any" else 1.01 * f.limit
    raw = f"{beyond!r} {f.si_unit}" if f.dimension else beyond  # a field with a dimension is given with its unit
    with pytest.raises(InputError) as info:
        rocket_from_dict(_with(table, f.key, raw))
    message = str(info.value)
    assert f"{table}.{f.key} = {raw!r}" in message and f"<= {f.limit:.6g}" in message and f.why_limit in message
    inside = f"{0.5 * f.limit!r} {f.si_unit}" if f.dimension else 0.5 * f.limit
    rocket_from_dict(_with(table, f.key, inside))  # inside: read (assess may still warn)


@pytest.mark.parametrize("name, other, factor, why", FIELD_RELATIONS, ids=[r[0] for r in FIELD_RELATIONS])
def test_relations_between_fields(name, other, factor, why):
    data = generic()
    table, key = name.split(".")
    length = {"rocket.length": "4.2 ft", "rocket.transverse_inertia": "0.75 slug*ft**2"}[other]
    number, unit = length.split(" ", 1)
    if key == "jet_damping_radius":
        for k in ("jet_exit_distance", "burning_surface_gyration_radius"):
            data["rocket"].pop(k)
    if key == "nozzle_exit_distance":
        data["rocket"].pop("thrust_offset")
        data["rocket"]["thrust_misalignment_angle"] = "0.1 deg"
    data["rocket"][key] = f"{1.01 * factor * float(number)} {unit}"
    with pytest.raises(InputError) as info:
        rocket_from_dict(data)
    assert name in str(info.value) and other in str(info.value) and why in str(info.value)


def test_absurd_thrust_offset_is_refused_by_assess(tmp_path, capsys):
    """ε = 0.05 passes the field's limit but drives α to radians: assess refuses it (exit 2), naming the field."""
    path = tmp_path / "r.toml"
    path.write_text((files("rocket_sym.data") / "generic.toml").read_text().replace(
        "thrust_offset = 0.0005", "thrust_offset = 0.05"))
    assert main(["assess", str(path)]) == 2
    err = capsys.readouterr().err
    assert "rocket.thrust_offset = '0.05' drives the angle of attack to" in err and "hard limit of 1 rad" in err
    path.write_text((files("rocket_sym.data") / "generic.toml").read_text().replace(
        "thrust_offset = 0.0005", "thrust_offset = 0.5"))
    assert main(["assess", str(path)]) == 2
    assert "rocket.thrust_offset = 0.5 is beyond the hard limit" in capsys.readouterr().err


def test_soft_limit_warns_with_the_number():
    data = generic()
    data["rocket"]["thrust_offset"] = 0.005  # α about 0.55 rad: beyond 0.1 (warned), inside 1 (read)
    a = assess(rocket_from_dict(data))
    peak = a.peak_angle_of_attack["off-axis thrust"]
    assert 0.1 < peak < MAX_ANGLE_OF_ATTACK
    assert any(f"{peak:.3g} rad" in w and "assumption 3" in w for w in a.warnings)
