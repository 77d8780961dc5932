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
