"""Inputs of the fuller model that used to end in a message naming no field (found by review).

``drag_coefficient = 1e4`` gave "distance must be >= 0, got -1247.56"; ``pitch_damping = 2000`` and ``-1e6``
gave "downrange must be finite, got nan"; ``burn_time = "1000 s"`` gave "distance = 9837204 is too long a
flight".  Each is now refused before any flight, naming the field, its value and the accepted range.
"""

from __future__ import annotations

import tomllib
from importlib.resources import files

import pytest

from rocket_sym.errors import InputError
from rocket_sym.numeric.budget import BURNOUT_LIMIT, burnout
from rocket_sym.numeric.full_rocket import MAX_DAMPING_RATIO, full_model_of
from rocket_sym.numeric.parameters import rocket_parameters
from rocket_sym.numeric.rocket import rocket_from_dict


def _generic(table=None, **fields) -> dict:
    data = tomllib.loads((files("rocket_sym.data") / "generic.toml").read_text())
    if table:
        data[table].update(fields)
    return data


def test_a_positive_pitch_damping_is_refused_naming_the_sign():
    with pytest.raises(InputError, match=r"full_model.pitch_damping = 2000.0 must be <= 0 \(negative = damping"):
        rocket_from_dict(_generic("full_model", pitch_damping=2000.0))


def test_a_pitch_damping_beyond_critical_is_refused_with_the_rockets_range():
    with pytest.raises(InputError) as info:
        full_model_of(rocket_from_dict(_generic("full_model", pitch_damping=-1e6)))
    message = str(info.value)
    assert "full_model.pitch_damping = -1000000.0" in message and "ζ = 108.7" in message
    bound = float(message.split("expected ")[1].split(" <=")[0])
    assert -9300 < bound < -9100  # ζ = 1 at burnout: I M_b/M and C_Mα = 6 of the generic rocket
    model, _ = full_model_of(rocket_from_dict(_generic("full_model", pitch_damping=0.99 * bound)))
    assert model.C_M_q == pytest.approx(0.99 * bound) and MAX_DAMPING_RATIO == 1.0


@pytest.mark.parametrize("table", [False, True], ids=["scalar", "mach_table"])
def test_a_drag_coefficient_beyond_2_is_refused(table):
    data = _generic()
    if table:
        del data["full_model"]["drag_coefficient"]
        data["full_model"]["mach_table"] = {"mach": [0.5, 1.0], "drag_coefficient": [0.35, 1e4]}
        where = "full_model.mach_table.drag_coefficient[1] = 10000.0"
    else:
        data["full_model"]["drag_coefficient"] = 1e4
        where = "full_model.drag_coefficient = 10000.0"
    with pytest.raises(InputError, match=rf"{where.replace('[', '.').replace(']', '.')} is beyond the hard limit: "
                                         r"expected \|C_D\| <= 2"):
        rocket_from_dict(data)


def test_a_burn_time_far_beyond_the_flight_names_the_field_and_its_range():
    data = _generic("rocket", burn_time="1000 s")
    with pytest.raises(InputError, match=r"rocket.mass_flow_rate × rocket.burn_time = '5.5 lb/s × 1000 s'"):
        rocket_from_dict(data)  # 5500 lb of propellant
    del data["rocket"]["mass_flow_rate"]
    rocket = rocket_from_dict(data)  # constant mass: the burnout is beyond any flight
    with pytest.raises(InputError) as info:
        burnout(rocket, rocket_parameters(rocket))
    message = str(info.value)
    assert message.startswith("rocket.burn_time = '1000 s' (1000 s) puts burnout at x − x₁ = 9.837e+06 λ/2π")
    longest = float(message.split("burn_time <= ")[1].split(" s")[0])
    data["rocket"]["burn_time"] = f"{0.999 * longest} s"
    rocket = rocket_from_dict(data)
    assert burnout(rocket, rocket_parameters(rocket)).distance == pytest.approx(BURNOUT_LIMIT, rel=3e-3)


def test_a_climb_is_flown_with_gravity_slowing_it_and_noted():
    """launch.dive_angle < 0 is a climb: g (sin δ, −cos δ) holds for it (the review found it read silently
    while the docs said 0–90°)."""
    import math

    import numpy as np

    from rocket_sym.numeric.full import FullModel, integrate

    model, notes = full_model_of(rocket_from_dict(_generic("launch", dive_angle="-60 deg")))
    assert model.delta == pytest.approx(-math.pi / 3)
    note = next(n for n in notes if n.startswith("launch.dive_angle = -60°: a climb"))
    assert "g sin 60° = 8.49 m/s²" in note
    # In vacuum with no thrust the path is the parabola of g (sin δ, −cos δ): ẋ = V + g t sin δ, ẏ = −g t cos δ.
    coast = FullModel.report(M=8.39, I=1.016, L=1.28, A=3.83e-3, D=0.0699, T=5783.0, C_N_alpha=8.0,
                             C_M_alpha=6.0, rho_a=1e-12).with_changes(T=0.0, g=9.80665, delta=-math.pi / 6)
    end = integrate(coast, speed=200.0, end=("time", 2.0))
    assert np.allclose([end.vx[0], end.vy[0]], [200.0 - 9.80665, -2 * 9.80665 * math.cos(math.pi / 6)], rtol=1e-9)
