"""Rocket description files: loading with pint, the SI echo, and every kind of bad input (exit 2)."""

import math
import subprocess
import sys
import tomllib
from importlib.resources import files
from pathlib import Path

import pytest

from rocket_sym.cli import main
from rocket_sym.errors import InputError
from rocket_sym.numeric.rocket import load_rocket, rocket_from_dict, unit_registry

DATA = files("rocket_sym.data")
EXAMPLES = ("generic.toml", "generic-mach.toml", "ffar-mk4.toml", "ffar-mk4-si.toml", "zuni.toml", "hvar.toml")


def generic() -> dict:
    return tomllib.loads((DATA / "generic.toml").read_text())


def to_toml(data: dict) -> str:
    """A minimal TOML writer for the test files (tables of strings and numbers)."""
    def value(v):
        if isinstance(v, bool):
            return "true" if v else "false"
        if isinstance(v, str):
            return '"' + v.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'
        if isinstance(v, float) and math.isnan(v):
            return "nan"
        if isinstance(v, float) and math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)

    lines = []
    for table, rows in data.items():
        lines.append(f"[{table}]")
        lines += [f"{k} = {value(v)}" for k, v in rows.items()]
        lines.append("")
    return "\n".join(lines)


REPO_EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


@pytest.mark.skipif(not REPO_EXAMPLES.is_dir(), reason="tests run outside a source checkout")
def test_examples_folder_and_package_data_hold_the_same_rockets():
    # examples/ is what a user starts from; the package ships the same files for the tests and the CLI.
    in_repo = sorted(p.name for p in REPO_EXAMPLES.glob("*.toml"))
    assert in_repo == sorted(EXAMPLES)
    for name in in_repo:
        assert (REPO_EXAMPLES / name).read_text() == (DATA / name).read_text(), name


@pytest.mark.parametrize("name", EXAMPLES)
def test_every_shipped_example_loads(name):
    rocket = load_rocket(DATA / name)
    assert rocket.mass > 0 and rocket.thrust > 0 and rocket.CM_alpha > 0
    echo = rocket.to_dict()
    assert echo["rocket.mass"]["unit"] == "kg"
    assert all(math.isfinite(item["value"]) for item in echo.values())


def test_the_design_example_is_converted_to_si():
    rocket = load_rocket(DATA / "generic.toml")
    assert rocket.mass == pytest.approx(18.5 * 0.45359237, rel=1e-15)  # lb is the pound-mass
    assert rocket.thrust == pytest.approx(1300 * 0.45359237 * 9.80665, rel=1e-15)
    assert rocket.launch.speed == pytest.approx(450 * 1852 / 3600, rel=1e-15)
    assert rocket.reference_diameter == pytest.approx(2.75 * 0.0254, rel=1e-15)
    assert rocket.jet_damping_radius == pytest.approx(math.sqrt(2.0**2 - 0.8**2) * 0.3048, rel=1e-14)
    assert rocket.disturbances.roll_rate == pytest.approx(12 * 2 * math.pi, rel=1e-15)
    echo = rocket.to_dict()
    assert echo["rocket.mass"]["given"] == "18.5 lb"
    assert echo["rocket.jet_damping_radius"]["given"] == "(from R_e² − R_B²)"


def test_optional_fields_default_to_no_jet_damping_and_no_offset():
    data = generic()
    for key in ("mass_flow_rate", "jet_exit_distance", "burning_surface_gyration_radius", "thrust_offset"):
        del data["rocket"][key]
    del data["disturbances"]
    rocket = rocket_from_dict(data)
    assert rocket.mass_flow_rate == 0 and rocket.jet_damping_radius == 0 and rocket.thrust_offset == 0
    assert rocket.disturbances.roll_rate is None
    assert "not given" in rocket.to_dict()["rocket.mass_flow_rate"]["given"]


def test_jet_damping_radius_may_be_given_directly():
    data = generic()
    del data["rocket"]["jet_exit_distance"], data["rocket"]["burning_surface_gyration_radius"]
    data["rocket"]["jet_damping_radius"] = "0.5 m"
    assert rocket_from_dict(data).jet_damping_radius == 0.5


def test_angles_accept_degrees_and_bare_radians():
    data = generic()
    data["disturbances"]["cross_flow_angle"] = "5.729577951308232 deg"
    data["disturbances"]["aircraft_angle_of_attack"] = 0.04
    data["rocket"]["CN_alpha"] = "0.13962634015954636 / deg"  # 8 per radian
    rocket = rocket_from_dict(data)
    assert rocket.disturbances.cross_flow_angle == pytest.approx(0.1, rel=1e-14)
    assert rocket.disturbances.aircraft_angle_of_attack == 0.04
    assert rocket.CN_alpha == pytest.approx(8.0, rel=1e-14)


def test_the_unit_registry_is_one_cached_object():
    assert unit_registry() is unit_registry()


def _edit(table, key, value):
    def apply(data):
        if value is _DELETE:
            del data[table][key]
        else:
            data[table][key] = value
    return apply


_DELETE = object()

BAD = {
    "missing field": (_edit("rocket", "thrust", _DELETE), ["rocket.thrust", "missing"]),
    "missing table": (lambda d: d.pop("launch"), ["[launch]"]),
    "unknown field (typo)": (lambda d: d["rocket"].update(trust=d["rocket"].pop("thrust")),
                             ["'rocket.trust'", "did you mean 'rocket.thrust'"]),
    "unknown table": (lambda d: d.update(lauch=d.pop("launch")), ["'lauch'", "unknown table", "did you mean 'launch'"]),
    "wrong dimension": (_edit("rocket", "thrust", "590 kg"),
                        ["rocket.thrust", "'590 kg'", "must be a force", "lbf", "pound-force"]),
    "lb for a force": (_edit("rocket", "thrust", "1300 lb"), ["rocket.thrust", "pound-mass", "lbf"]),
    "not a quantity": (_edit("launch", "speed", "fast"), ["launch.speed", "'fast'", "not a quantity"]),
    "no unit": (_edit("rocket", "mass", 18.5), ["rocket.mass", "no unit"]),
    "not a string or number": (_edit("rocket", "mass", [18.5]), ["rocket.mass", "not a quantity"]),
    "non-positive mass": (_edit("rocket", "mass", "-18.5 lb"), ["rocket.mass", "must be > 0"]),
    "zero thrust": (_edit("rocket", "thrust", "0 lbf"), ["rocket.thrust", "must be > 0"]),
    "zero inertia": (_edit("rocket", "transverse_inertia", "0 slug*ft**2"),
                     ["rocket.transverse_inertia", "must be > 0"]),
    "negative density": (_edit("launch", "air_density", "-0.002 slug/ft**3"),
                         ["launch.air_density", "must be > 0"]),
    "zero speed": (_edit("launch", "speed", "0 knot"), ["launch.speed", "must be > 0"]),
    "unstable CM_alpha": (_edit("rocket", "CM_alpha", -2.0),
                          ["rocket.CM_alpha", "statically unstable", "no yaw wavelength"]),
    "zero CM_alpha": (_edit("rocket", "CM_alpha", 0.0), ["rocket.CM_alpha", "statically unstable"]),
    "nozzle below burning surface": (_edit("rocket", "jet_exit_distance", "0.5 ft"),
                                     ["rocket.jet_exit_distance", "burning_surface_gyration_radius", "negative"]),
    "half of R_e, R_B": (_edit("rocket", "burning_surface_gyration_radius", _DELETE),
                         ["rocket.burning_surface_gyration_radius", "missing"]),
    "nan thrust": (_edit("rocket", "thrust", "nan lbf"), ["rocket.thrust", "not finite"]),
    "inf mass": (_edit("rocket", "mass", "inf lb"), ["rocket.mass", "not finite"]),
    "nan coefficient": (_edit("rocket", "CN_alpha", float("nan")), ["rocket.CN_alpha", "not finite"]),
    "wrong dimension in a ratio": (_edit("disturbances", "launch_speed_variation", "3 ft"),
                                   ["disturbances.launch_speed_variation", "dimension"]),
    "roll rate without time": (_edit("disturbances", "roll_rate", "12 rev"),
                               ["disturbances.roll_rate", "angular rate"]),
    "unparseable": (_edit("rocket", "length", "4.2 ft ("), ["rocket.length", "not a quantity"]),
    "division by zero": (_edit("rocket", "length", "1/0 ft"), ["rocket.length", "not a quantity"]),
    "operator only": (_edit("rocket", "length", "**"), ["rocket.length", "not a quantity"]),
    "empty string": (_edit("rocket", "length", ""), ["rocket.length", "not a quantity"]),
    "boolean": (_edit("rocket", "CN_alpha", True), ["rocket.CN_alpha", "not a quantity"]),
    "both r_e forms": (_edit("rocket", "jet_damping_radius", "1 ft"), ["rocket.jet_damping_radius", "not both"]),
    "name not text": (_edit("rocket", "name", 3), ["rocket.name = 3", "printable text"]),
    "empty name": (_edit("rocket", "name", ""), ["rocket.name = ''", "1-200 characters"]),
    "name over two lines": (_edit("rocket", "name", "Mk 4\nMod 0"), ["rocket.name", "printable text"]),
    "blank name": (_edit("rocket", "name", "   "), ["rocket.name = '   '", "not blank"]),
    "name with a right-to-left override": (_edit("rocket", "name", "Mk 4\u202e0 doM"), ["rocket.name", "one line"]),
    "name with a line separator": (_edit("rocket", "name", "Mk 4\u2028Mod 0"), ["rocket.name", "one line"]),
    "name of 10 kB": (_edit("rocket", "name", "n" * 10_000), ["rocket.name = 'nnn", "...", "1-200 characters"]),
    "empty thrust curve": (lambda d: d.setdefault("full_model", {}).update(thrust_curve=" "),
                           ["full_model.thrust_curve = ' '", "must be a file name"]),
    "field name of 10 kB": (lambda d: d["rocket"].update({"z" * 10_000: 1}), ["unknown field 'rocket.zzz", "..."]),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_input_raises_input_error_naming_the_field(case):
    edit, needles = BAD[case]
    data = generic()
    edit(data)
    with pytest.raises(InputError) as info:
        rocket_from_dict(data)
    for needle in needles:
        assert needle in str(info.value), f"{case}: {needle!r} not in {info.value}"


def test_a_file_name_that_is_not_one_line_is_shown_quoted(tmp_path):
    data = generic()
    del data["rocket"]["name"]
    path = tmp_path / "two\nlines.toml"
    path.write_text(to_toml(data))
    assert load_rocket(path).name == repr("two\nlines")  # the stem, quoted: one line


def test_a_name_in_any_script_with_a_no_break_space_is_accepted():
    data = generic()
    data["rocket"]["name"] = "Mk 4\u00a0Mod 0 — 2,75-дюймовая"
    assert rocket_from_dict(data).name == data["rocket"]["name"]


@pytest.mark.parametrize("case", ["name of 10 kB", "field name of 10 kB"])
def test_an_error_shows_a_line_of_a_long_input_not_all_of_it(case):
    data = generic()
    BAD[case][0](data)
    with pytest.raises(InputError) as info:
        rocket_from_dict(data)
    assert len(str(info.value)) < 1000 and "n" * 100 not in str(info.value) and "z" * 100 not in str(info.value)


@pytest.mark.parametrize("command", ["convert", "assess"])
@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_input_at_the_command_line_exits_2_and_writes_nothing(case, command, tmp_path, capsys):
    edit, needles = BAD[case]
    data = generic()
    edit(data)
    path = tmp_path / "rocket.toml"
    path.write_text(to_toml(data))
    assert main([command, str(path), "--format", "json"]) == 2
    out, err = capsys.readouterr()
    assert out == ""
    assert "Traceback" not in err
    assert needles[0] in err


def test_invalid_toml_and_missing_file(tmp_path, capsys):
    path = tmp_path / "broken.toml"
    path.write_text("[rocket\nmass = 1")
    assert main(["convert", str(path)]) == 2
    assert "not valid TOML" in capsys.readouterr().err
    assert main(["convert", str(tmp_path / "absent.toml")]) == 2
    assert "cannot read rocket file" in capsys.readouterr().err


def test_real_command_line_prints_no_traceback(tmp_path):
    data = generic()
    data["rocket"]["thrust"] = "590 kg"
    path = tmp_path / "rocket.toml"
    path.write_text(to_toml(data))
    done = subprocess.run([sys.executable, "-m", "rocket_sym.cli", "convert", str(path)],
                          capture_output=True, text=True)
    assert done.returncode == 2
    assert done.stdout == ""
    assert "Traceback" not in done.stderr and "rocket.thrust" in done.stderr
