"""The end of a fuller flight at a range (rocket_sym.numeric.full_range) and the propellant it may burn.

Found by review: ``mass_flow_rate = "13 lb/s"`` in examples/generic.toml (18.2 of 18.5 lb burnt) ran
``validate`` for a minute and died with "the end at x = 1261.78 m was not found in 12 iterations": a rocket at
2.2 km/s whose Newton iterates rounded to ±1.6e-8 m about the end for ever.  Now the propellant fraction is
refused at once, Newton's rounding is accepted at the scheme's accuracy, and a flight that never gets to
the range is an InputError that names what slows it.
"""

from __future__ import annotations

import math
import tomllib
from importlib.resources import files

import numpy as np
import pytest

from rocket_sym.errors import InputError
from rocket_sym.numeric.full import FullModel, integrate
from rocket_sym.numeric.full_range import FOUND, NEWTON_TOLERANCE, ROUNDING_FLOOR, to_range
from rocket_sym.numeric.input_limits import MAX_PROPELLANT_FRACTION
from rocket_sym.numeric.rocket import rocket_from_dict


def _generic(**rocket) -> dict:
    data = tomllib.loads((files("rocket_sym.data") / "generic.toml").read_text())
    data["rocket"].update(rocket)
    return data


def test_a_mass_flow_burning_almost_the_whole_rocket_is_refused_at_once():
    with pytest.raises(InputError) as info:
        rocket_from_dict(_generic(mass_flow_rate="13 lb/s"))
    message = str(info.value)
    assert "rocket.mass_flow_rate × rocket.burn_time = '13 lb/s × 1.4 s'" in message
    assert "0.984 of rocket.mass = '18.5 lb'" in message and f"< {MAX_PROPELLANT_FRACTION:g}" in message


def test_the_propellant_fraction_limit_both_sides():
    data = _generic(propellant_mass="16.7 lb")  # 0.903 of 18.5 lb
    del data["rocket"]["burn_time"]
    with pytest.raises(InputError, match=r"rocket.propellant_mass = '16.7 lb' burns .* 0.903 of rocket.mass"):
        rocket_from_dict(data)
    data["rocket"]["propellant_mass"] = "16.5 lb"  # 0.892: read
    assert rocket_from_dict(data).propellant_mass > 0


def _rounding(value):
    """x(Δt) at 100 m/s whose rounding flips by ±1.6e-8 m with the last bits of Δt (two step counts)."""
    def run(params, omega, tc, zc, dt):
        wobble = np.where(np.floor(dt * 1e15) % 2 == 0, 1.6e-8, -1.6e-8)
        return np.vstack([zc[0] + 100.0 * dt + wobble, zc[1], np.full_like(dt, 100.0), *zc[3:]])
    return run


def test_newton_stopped_by_the_integrators_rounding_ends_at_its_accuracy():
    value = 1261.7832839816576
    assert 1.6e-8 > NEWTON_TOLERANCE * value  # the old rule could never be met here
    start = np.zeros((7, 2))
    dt, z, status = to_range(_rounding(value), {}, None, np.zeros(2), start, value, np.array([20.0, 20.0]),
                             reached=True)
    assert np.all(status == FOUND)
    assert np.all(np.abs(z[0] - value) <= ROUNDING_FLOOR * value)
    assert np.allclose(dt, value / 100.0, rtol=1e-12)


def _climb():
    """The report's generic rocket, 0.3 s of thrust, then a vertical climb's coast with drag: it falls back."""
    model = FullModel.report(M=8.39, I=1.016, L=1.28, A=3.83e-3, D=0.0699, T=5783.0, C_N_alpha=8.0,
                             C_M_alpha=6.0, rho_a=1.03)
    return model.with_changes(t_b=0.3, g=9.80665, delta=-math.pi / 2, C_D=0.35)


def test_a_flight_that_never_reaches_the_range_names_what_slows_it():
    with pytest.raises(InputError) as info:
        integrate(_climb(), speed=100.0, end=("range", 6000.0))
    message = str(info.value)
    assert "does not reach x = 6000 m" in message and "launch.dive_angle" in message and "-90°" in message
    assert "full_model.drag_coefficient" in message
    # The same rocket in a dive gets there.
    flight = integrate(_climb().with_changes(delta=math.pi / 6), speed=100.0, end=("range", 6000.0))
    assert abs(float(flight.x[0]) - 6000.0) <= NEWTON_TOLERANCE * 6000.0


def test_a_mach_segment_carried_past_its_points_does_not_stop_the_flight():
    """Found with `montecarlo examples/generic-mach.toml --model full --samples 300`, which died on main with
    "the end at x = 1262.13 m was not found in 12 iterations": a thrust piece flown whole on the Mach
    1.1-1.3 segment's line (C_Mα falling 4 per Mach) carried to Mach 5 tumbles, and its finite but wild end
    misplaced the crossing and the end.  A tumbling end now counts as run away (the trial is shortened to one
    that ends past the segment), so the crossing is found first; the same sample on main failed."""
    from rocket_sym.numeric.full_rocket import full_model_of
    from rocket_sym.numeric.rocket import load_rocket

    rocket = load_rocket(files("rocket_sym.data") / "generic-mach.toml")
    model, _ = full_model_of(rocket)
    fast = model.with_changes(T=1.6 * model.T, eta=model.eta / 1.6, I=0.8 * model.I, kappa_I=0.8 * model.kappa_I)
    flight = integrate(fast, rocket.launch.speed, 0.0, 0.5, end=("range", 1262.0))
    assert abs(float(flight.x[0]) - 1262.0) <= 1e-9 * 1262.0 and 5.3 < float(flight.mach_max[0]) < 5.5
    # Beside its neighbours (a heavier rocket, a smaller thrust), which flew before too: y grows with T/M.
    slower = integrate(fast.with_changes(T=1.4 * model.T, eta=model.eta / 1.4), rocket.launch.speed, 0.0, 0.5,
                       end=("range", 1262.0))
    assert float(slower.y[0]) < float(flight.y[0])


def test_a_climb_that_gravity_turns_over_is_called_so_and_the_climb_named_first(tmp_path):
    # Found by review: a -90° climb on a 0.05 s burn, which stalls and turns over, was reported as "runs away
    # (overflows, or tumbles)" with the drag named first and "g sin δ" for δ < 0.
    from rocket_sym.cli import main

    text = (files("rocket_sym.data") / "generic.toml").read_text()
    for old, new in (('burn_time = "1.4 s"', 'burn_time = "0.05 s"'), ('dive_angle = "30 deg"', 'dive_angle = "-90 deg"'),
                     ('speed = "450 knot"', 'speed = "200 knot"')):
        assert old in text
        text = text.replace(old, new)
    (tmp_path / "up.toml").write_text(text)
    with pytest.raises(InputError) as info:
        from rocket_sym.numeric.validation import validate
        from rocket_sym.numeric.rocket import load_rocket

        validate(load_rocket(tmp_path / "up.toml"))
    message = str(info.value)
    assert "gravity turns the climb over before the range" in message and "runs away" not in message
    assert message.split("what slows it: ")[1].startswith("the climb: δ = -90° (launch.dive_angle), gravity "
                                                          "slowing it by g sin|δ| = 9.807 m/s²")
    assert main(["validate", str(tmp_path / "up.toml")]) == 2
