"""Hostile and broken inputs (issue 16): every one answered with exit 2 / InputError naming the field,
within seconds, or with correct numbers; never a traceback, a hang or NaN in the output."""

import contextlib
import json
import math
import os
import signal
import subprocess
import sys
import tomllib
from importlib.resources import files

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from rocket_sym import drift_ratio, trajectory
from rocket_sym.cli import main
from rocket_sym.errors import InputError
from rocket_sym.numeric import input_limits
from rocket_sym.numeric.parameters import rocket_parameters
from rocket_sym.numeric.rocket import ROCKET_FIELDS, load_rocket, rocket_from_dict
from rocket_sym.report.output import json_text

GENERIC = tomllib.loads((files("rocket_sym.data") / "generic.toml").read_text())


def _with(table, field, value):
    data = json.loads(json.dumps(GENERIC))
    data[table][field] = value
    return data


def _write(tmp_path, data, name="rocket.toml"):
    lines = []
    for table, fields in data.items():
        lines.append(f"[{table}]")
        for key, value in fields.items():
            lines.append(f"{key} = {json.dumps(value)}")
    path = tmp_path / name
    path.write_text("\n".join(lines) + "\n")
    return path


HOSTILE_QUANTITIES = [
    ("10**10**10 lb", "a power raised to a power"),
    ("1" * 100_000 + " lb", "100003 characters"),
    ("1" * 400 + " lb", "403 characters"),
    ("(" * 1000 + "18.5 lb" + ")" * 1000, "characters"),
    ("((((((18.5)))))) lb", "nested parentheses"),
    ("1e300 kg", "outside 1e-100 to 1e+100 kg"),
    ("1e-300 kg", "outside 1e-100 to 1e+100 kg"),
    ("18.5 lb**40", "the power 40 is larger than 12"),
    ("18.5 lb**x", "a power must be a plain number"),
    ("1e999 kg", "not finite"),
    ("nan kg", "not finite"),
    ("(-1)**0.5 kg", "not a real quantity"),
    ("18.5\x00 lb", "control characters"),
    ("__import__('os').system('true') kg", "rocket.mass"),
]


@pytest.mark.parametrize("raw, needle", HOSTILE_QUANTITIES, ids=[n for _, n in HOSTILE_QUANTITIES])
def test_hostile_quantity_strings_are_refused_naming_the_field(raw, needle, tmp_path, capsys):
    path = _write(tmp_path, _with("rocket", "mass", raw))
    assert main(["convert", str(path)]) == 2
    err = capsys.readouterr().err
    assert "rocket.mass" in err and needle in err, err
    assert "Traceback" not in err


def test_quantity_checks_leave_valid_strings_alone():
    for raw in ("0.75 slug*ft**2", "0.0020 slug/ft**3", "12 rev/s", "0.14/deg", "1300 lbf", "2.75 in",
                "386.6 s**-4", "1e-3 kg*m**2"):
        input_limits.check_quantity_text("rocket.x", raw)


@pytest.mark.parametrize("table, field, value, needles", [
    ("rocket", "transverse_inertia", "1e-70 slug*ft**2",
     ["J = 4.40176e+51 from rocket.transverse_inertia = '1e-70 slug*ft**2'", "rocket.mass_flow_rate",
      "rocket.jet_exit_distance", "J must be <= 2"]),
    ("rocket", "CN_alpha", 300.0, ["K = 2.47484 from rocket.CN_alpha = '300.0'", "K must be <= 2"]),
    ("rocket", "thrust_offset", 1e90, ["B = ", "from rocket.thrust_offset"]),
])
def test_out_of_range_parameters_name_the_rocket_fields(table, field, value, needles, tmp_path, capsys):
    path = _write(tmp_path, _with(table, field, value))
    for command in ("convert", "assess"):
        status = main([command, str(path), "--format", "json"])
        err = capsys.readouterr().err
        if field == "thrust_offset":  # B is linear: accepted, but its errors must come out finite or refused
            assert status in (0, 2), err
            assert "Traceback" not in err and "NaN" not in capsys.readouterr().out
            continue
        assert status == 2, err
        for needle in needles:
            assert needle in err, (needle, err)


@pytest.mark.parametrize("kind", ["fifo", "device", "directory"])
def test_special_files_are_refused_without_blocking(kind, tmp_path):
    if kind == "fifo":
        path = tmp_path / "rocket.toml"
        os.mkfifo(path)
    elif kind == "device":
        path = "/dev/zero"
    else:
        path = tmp_path
    done = subprocess.run([sys.executable, "-m", "rocket_sym.cli", "convert", str(path)],
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 2, done.stderr
    assert "not a regular file" in done.stderr and str(path) in done.stderr


def test_oversized_rocket_file_is_refused(tmp_path):
    path = tmp_path / "big.toml"
    path.write_text("# " + "x" * input_limits.MAX_FILE_BYTES + "\n")
    with pytest.raises(InputError, match="more than 1000000"):
        load_rocket(path)


def test_points_are_capped(capsys):
    with pytest.raises(InputError, match="points must be an integer from 2 to 100000, got 1099511627776"):
        trajectory(0.05, 0.0, 0.0, 1.0, points=2**40)
    assert main(["trajectory", "--K", "0", "--J", "0", "--B", "1", "--tau1", "1", "--points", "20000000"]) == 2
    assert "--points must be an integer from 2 to 100000" in capsys.readouterr().err


def test_overflowing_results_are_refused_not_written_as_nan(capsys):
    with pytest.raises(InputError, match=r"not finite.*theta1 = 1e\+308"):
        drift_ratio(0.05, 0.0, 0.0, 1.0, theta1=1e308)
    argv = ["trajectory", "--K", "0.05", "--J", "0", "--B", "0", "--tau1", "1", "--theta1", "1e308",
            "--format", "json"]
    assert main(argv) == 2
    captured = capsys.readouterr()
    assert "NaN" not in captured.out and "Infinity" not in captured.out and "theta1" in captured.err
    assert drift_ratio(0.05, 0.0, 0.0, 1.0, theta1=1e300) == pytest.approx(1e300 * drift_ratio(
        0.05, 0.0, 0.0, 1.0, theta1=1.0), rel=1e-12)  # large but finite: computed (linear in theta1)


def test_json_output_is_always_finite():
    with pytest.raises(InputError, match=r"the output's a\.b\[1\] is inf"):
        json_text({"a": {"b": [0.0, math.inf]}})
    assert json.loads(json_text({"a": [1.5]})) == {"a": [1.5]}


# --- fuzz: only results or InputError, never another exception, never a hang -------------------------

_VALUES = st.one_of(
    st.text(max_size=120),
    st.sampled_from(["18.5 lb", "1e-70 kg", "1e99 kg", "10**10**10 lb", "(((1))) kg", "kg**-1**2",
                     "1 lb**12", "0 kg", "-1 kg", "1300 lbf", "450 knot", "nan", "inf lb", "1e308 slug",
                     "2**-1074 kg", "0.0020 slug/ft**3", "1/0 kg", "** kg", "(", "1e-5 rad"]),
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(min_value=-2**63, max_value=2**63 - 1),
    st.booleans(),
    st.lists(st.integers(), max_size=3),
    st.dictionaries(st.text(max_size=5), st.integers(), max_size=2),
)
_FIELDS = st.sampled_from([("rocket", f.key) for f in ROCKET_FIELDS]
                          + [("launch", "speed"), ("launch", "air_density"), ("rocket", "name"),
                             ("disturbances", "gust_speed"), ("disturbances", "roll_rate"),
                             ("rocket", "no_such_field"), ("nonsense", "x")])


@settings(max_examples=150, deadline=5000, suppress_health_check=[HealthCheck.too_slow])
@given(changes=st.lists(st.tuples(_FIELDS, _VALUES), min_size=1, max_size=3))
def test_fuzz_rocket_reader(changes):
    data = json.loads(json.dumps(GENERIC))
    for (table, field), value in changes:
        data.setdefault(table, {})[field] = value
    try:
        with hard_deadline(30):
            parameters = rocket_parameters(rocket_from_dict(data))
    except InputError as err:
        assert str(err)
        return
    for value in parameters.to_dict().values():
        assert math.isfinite(value)


_NUMBERS = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-10**6, 10**6),
                     st.sampled_from([0.0, -0.0, 1e-300, 1e300, 2.0, 2.0000001, "1", None, "x", [1.0, 2.0]]))
_INVALID = st.sampled_from([0.0, -1.0, math.nan, math.inf, -math.inf, "1", None, [1.0, -1.0], 1e-320])


@contextlib.contextmanager
def hard_deadline(seconds):
    """Fail (TimeoutError) if the block runs longer than ``seconds``: a hang cannot pass unnoticed."""
    def expire(signum, frame):
        raise TimeoutError(f"no answer within {seconds} s")

    previous = signal.signal(signal.SIGALRM, expire)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


# tau1 and length span few step counts (each new one compiles a library); K, J, B and the initial values
# take any value.  tau1 above 1e2 and very long flights are issue 9's (the tau1 bound, the step count).
@settings(max_examples=150, deadline=20000, suppress_health_check=[HealthCheck.too_slow])
@given(K=_NUMBERS, J=_NUMBERS, B=_NUMBERS, theta1=_NUMBERS, thetadot1=_NUMBERS,
       tau1=st.one_of(st.sampled_from([0.5, 1.0, 2.0, 3.0]), _INVALID),
       length=st.one_of(st.sampled_from([36.0, 18.0]), _INVALID))
def test_fuzz_api(K, J, B, tau1, theta1, thetadot1, length):
    with hard_deadline(60):
        try:
            value = drift_ratio(K, J, B, tau1, theta1, thetadot1, length)
        except InputError as err:
            assert str(err)
            return
    assert all(math.isfinite(v) for v in (value if hasattr(value, "__iter__") else [value]))
