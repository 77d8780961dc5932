"""The off-axis-thrust example: B = 1, τ₁ = 1, K = .05: 'a lateral error of .30 of the range, or 300 mils,
after a flight of 5.7 yaw cycles'; 'at least half the error ... occurs ... within the first yaw cycle'."""

import pytest

from example_support import examples, printed


def test_example_off_axis_thrust_is_300_mils():
    e = examples()["off_axis_thrust"]
    assert e["report"] == ".30 of the range, or 300 mils"
    assert round(e["value"] / 1000, 2) == 0.30
    assert round(e["value"] / 1000, 3) == float(printed(0.05, 0.0, 1.0, "off_axis_thrust"))  # Table 2: .305


def test_example_off_axis_thrust_at_least_half_within_the_first_yaw_cycle():
    one = examples()["off_axis_thrust_one_cycle"]["value"]
    full = examples()["off_axis_thrust"]["value"]
    # The drift y/(x - x1) after one cycle, times the shorter range, is the lateral error at that range;
    # the report's claim is about y/x, which after one cycle already exceeds half its final value.
    assert one > full / 2


def test_example_off_axis_thrust_is_linear_in_B():
    import rocket_sym

    assert float(rocket_sym.drift_ratio(0.05, 0.0, 0.37, 1.0)) == pytest.approx(
        0.37 * examples()["off_axis_thrust"]["value"] / 1000, rel=1e-9)
