"""Defects found by the second review of issue 12's fixes, each a test that failed before its fix."""

from __future__ import annotations

import tomllib
from importlib.resources import files

import pytest

from rocket_sym.errors import InputError
from rocket_sym.numeric.rocket import rocket_from_dict


def _example(name: str, table=None, **fields) -> dict:
    data = tomllib.loads((files("rocket_sym.data") / name).read_text())
    if table:
        data[table].update(fields)
    return data


def test_the_printed_critical_damping_bound_is_accepted():
    from rocket_sym.numeric.full_rocket import full_model_of

    with pytest.raises(InputError) as info:
        full_model_of(rocket_from_dict(_example("generic-mach.toml", "full_model", pitch_damping=-1e6)))
    bound = float(str(info.value).split("expected ")[1].split(" <=")[0])
    model, _ = full_model_of(rocket_from_dict(_example("generic-mach.toml", "full_model", pitch_damping=bound)))
    assert model.C_M_q == bound


def test_montecarlo_names_the_fields_behind_tau1():
    from rocket_sym.numeric.sampling import build_model

    rocket = rocket_from_dict(_example("generic.toml", "launch", speed="5000 knot"))
    with pytest.raises(InputError) as info:
        build_model(rocket, kind="full")
    assert "launch.speed" in str(info.value)


def test_montecarlo_near_the_propellant_limit_names_no_sampled_value_as_the_files(tmp_path):
    import subprocess
    import sys

    text = (files("rocket_sym.data") / "generic.toml").read_text()
    limit = 0.9 * 18.5 / 5.5  # s: mu t_b < 0.9 M
    assert 'burn_time = "1.4 s"' in text
    path = tmp_path / "near.toml"
    path.write_text(text.replace('burn_time = "1.4 s"', f'burn_time = "{0.999 * limit} s"'))
    done = subprocess.run([sys.executable, "-m", "rocket_sym.cli", "montecarlo", str(path), "--model", "full",
                           "--samples", "100"], capture_output=True, text=True, timeout=300)
    assert "Traceback" not in done.stderr
    assert done.returncode == 0 or "uncertainty.rocket.mass" in done.stderr, done.stderr


@pytest.mark.parametrize("value", ["1e-90 kg*m**2", "0.01 kg*m**2", "1000 kg*m**2"])
def test_a_burnout_inertia_outside_what_burning_can_give_is_refused_by_name(value):
    # Found by review: 1e-90 was a ZeroDivisionError blamed on nothing, 1e-12 was blamed on pitch_damping, and
    # 1000 (the loaded inertia is 1.02) was flown to a verdict of "+5979.6 %".
    from rocket_sym.numeric.full_rocket import full_model_of

    with pytest.raises(InputError, match=r"full_model\.burnout_inertia = .*: expected 0\.1017 <= burnout_inertia "
                                         r"<= 1\.017 kg m²"):
        full_model_of(rocket_from_dict(_example("generic.toml", "full_model", burnout_inertia=value)))
    model, _ = full_model_of(rocket_from_dict(_example("generic.toml", "full_model", burnout_inertia="0.5 kg*m**2")))
    assert model.smallest_inertia() == pytest.approx(0.5)


def test_a_trajectory_end_out_of_reach_names_the_option():
    # Found by review: "distance must be finite, got inf" for --time 1e300, an internal scaled distance for
    # --range 1e6, and "runs away (overflows, or tumbles)" for --range 1e-300.
    from rocket_sym.numeric.full_rocket import full_trajectory

    rocket = files("rocket_sym.data") / "generic.toml"
    for kwargs, words in (({"time": 1e300}, r"--time = 1e\+300 s: expected 1e-06 to 100000 s"), ({"range": 1e6}, r"--range = 1000000\.0 m: .*too long"),
                          ({"range": 1e-300}, r"--range = 1e-300 m: expected 0\.001 to 1e\+07 m")):
        with pytest.raises(InputError, match=words):
            full_trajectory(rocket, **kwargs)


def test_an_air_temperature_or_gravity_no_launch_has_is_refused_by_name():
    # Found by review: air_temperature = "1 K" (speed of sound 20 m/s: the whole flight supersonic, so not even
    # the transonic warning) and gravity = "1000 m/s**2" were flown without a word.
    with pytest.raises(InputError, match=r"launch\.air_temperature = 1 K is outside 180 to 330 K"):
        from rocket_sym.numeric.atmosphere import launch_atmosphere

        launch_atmosphere(rocket_from_dict(_example("generic.toml", "launch", air_temperature="1 K")).launch)
    with pytest.raises(InputError, match=r"full_model\.gravity = '1000 m/s\*\*2'.*30"):
        rocket_from_dict(_example("generic.toml", "full_model", gravity="1000 m/s**2"))
    rocket_from_dict(_example("generic.toml", "full_model", gravity="9.81 m/s**2"))
