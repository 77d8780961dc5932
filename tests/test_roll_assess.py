"""assess with roll: the rolled off-axis-thrust error from the two-plane model at the rocket's ω̂, and the
roll-yaw resonance warning only where the model computes a large amplification of the rocket's trim.

examples/generic.toml at 12 rev/s: ω̂ = Ω k^(-1/4) = 17.0, rolled error 1.86 mils (the report's heuristic
R_Ω = Ω t_r gave 0.98), no warning.  With a trim angle of 2 mrad: at 12 rev/s roll reduces the trim's
peak angle of attack (0.24 times the unrolled), no warning; at ω̂ = 7 (4.9 rev/s) the roll meets the yaw
frequency during the flight and multiplies it by about 4: warned, with the numbers.
"""

import json
import math

import pytest

from rocket_sym.cli import main
from rocket_sym.numeric.rocket import load_rocket
from rocket_sym.numeric.parameters import rocket_parameters
from importlib.resources import files

DATA = files("rocket_sym.data")


def _assess(capsys, tmp_path, replace=(), add_rocket=""):
    text = (DATA / "generic.toml").read_text()
    for old, new in replace:
        assert old in text
        text = text.replace(old, new)
    text = text.replace("[launch]", add_rocket + "\n[launch]")
    path = tmp_path / "rocket.toml"
    path.write_text(text)
    assert main(["assess", str(path), "--format", "json"]) == 0
    return json.loads(capsys.readouterr().out)


def test_generic_rolled_error_is_computed_for_its_omega_hat(capsys, tmp_path):
    doc = _assess(capsys, tmp_path)
    rolled = doc["errors"]["off_axis_thrust_rolled"]
    p = rocket_parameters(load_rocket(DATA / "generic.toml"))
    assert rolled["inputs"]["omega_hat"] == pytest.approx(2 * math.pi * 12 * p.thetadot_factor_s, rel=1e-12)
    assert rolled["mils"] == pytest.approx(1.862, abs=5e-4)
    assert rolled["inputs"]["report_heuristic_mils"] == pytest.approx(0.98, abs=0.01)
    assert rolled["inputs"]["asymptote_mils"] == pytest.approx(rolled["mils"], rel=0.005)
    assert rolled["inputs"]["roll_phase_size_spread"] < 1e-10
    assert not any("resonance" in w for w in doc["warnings"])


def test_trim_at_a_high_roll_rate_is_not_a_resonance(capsys, tmp_path):
    doc = _assess(capsys, tmp_path, add_rocket='trim_angle = "2 mrad"')
    trim = doc["errors"]["trim"]
    assert trim["inputs"]["trim_amplification"] == pytest.approx(0.241, abs=0.002)
    assert trim["mils"] < 0.05 < trim["inputs"]["trim_mils_unrolled"]
    assert not any("resonance" in w for w in doc["warnings"])


def test_trim_near_the_yaw_frequency_is_warned_with_numbers(capsys, tmp_path):
    p = rocket_parameters(load_rocket(DATA / "generic.toml"))
    omega = 7.0 / p.thetadot_factor_s  # rad/s giving ω̂ = 7
    doc = _assess(capsys, tmp_path, replace=[('roll_rate = "12 rev/s"', f'roll_rate = "{omega!r} rad/s"')],
                  add_rocket='trim_angle = "2 mrad"')
    (warning,) = [w for w in doc["warnings"] if "resonance" in w]
    amplification = doc["errors"]["trim"]["inputs"]["trim_amplification"]
    assert amplification == pytest.approx(3.98, abs=0.02)
    assert f"{amplification:.3g}" in warning and "rad" in warning


def test_without_roll_a_trim_is_an_error_of_its_own(capsys, tmp_path):
    doc = _assess(capsys, tmp_path, replace=[('roll_rate = "12 rev/s"', "")], add_rocket='trim_angle = "2 mrad"')
    assert "off_axis_thrust_rolled" not in doc["errors"]
    assert doc["errors"]["trim"]["mils"] == pytest.approx(doc["errors"]["trim"]["inputs"]["trim_mils_unrolled"])
    assert doc["errors"]["trim"]["inputs"]["trim_amplification"] == pytest.approx(1.0)


def test_trajectory_with_roll_gives_both_planes(capsys):
    assert main(["trajectory", "--K", "0.05", "--J", "0", "--B", "1", "--tau1", "1", "--roll-rate", "5",
                 "--points", "5", "--format", "json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    for key in ("distance", "x", "tau", "theta", "y", "y_over_x", "final_y_over_x", "theta_z", "z", "z_over_x",
                "phi", "roll_rate", "final_z_over_x"):
        assert key in doc, key
    import rocket_sym

    d = rocket_sym.rolling_drift(0.05, 0.0, 1.0, 1.0, 5.0)
    assert abs(doc["final_y_over_x"] + 1j * doc["final_z_over_x"] - d) < 1e-9
    assert main(["trajectory", "--K", "0.05", "--J", "0", "--B", "1", "--tau1", "1", "--roll-rate", "0",
                 "--points", "3"]) == 0
    header = [line for line in capsys.readouterr().out.splitlines() if not line.startswith("#")][0]
    assert header == "distance,x,tau,theta,y,y_over_x,theta_z,z,z_over_x,phi,roll_rate"


@pytest.mark.parametrize("args, name", [(["--roll-rate", "80"], "roll_rate"),
                                        (["--roll-acceleration", "1"], "--roll-acceleration"),
                                        (["--roll-rate", "x"], "--roll-rate")])
def test_trajectory_roll_bad_input_exits_2(args, name, capsys):
    try:
        code = main(["trajectory", "--K", "0.05", "--J", "0", "--B", "1", "--tau1", "1", *args])
    except SystemExit as exit_:  # argparse refuses a non-number itself
        code = exit_.code
    assert code == 2
    assert name in capsys.readouterr().err
