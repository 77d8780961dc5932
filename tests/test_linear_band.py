"""Where the linear y/x stays within 5 % of the fuller model's: the computation behind the figure."""

import numpy as np
import pytest

from rocket_sym.numeric.linear_band import BAND, CASES, PANELS, band_panels, boundary


@pytest.fixture(scope="module")
def panels():
    return band_panels()["panels"]


def test_at_the_reports_assumptions_the_ratio_is_one(panels):
    # The first value of every panel is the report's: no drag, no gravity, thrust beyond x - x1 = 36, delta small.
    for key, panel in panels.items():
        for case in CASES:
            assert abs(panel.ratio(case)[0] - 1) < 1e-6, (key, case)
    # A burnout after the flight's end changes nothing: 8 yaw cycles > 36/(2 pi) = 5.73.
    assert PANELS["burn_length"][1][0] > 36 / (2 * np.pi)


def test_it_leaves_the_band_when_the_factor_grows(panels):
    burn = panels["burn_length"]
    for case in CASES:
        assert burn.boundary[case] is not None and abs(burn.ratio(case)[-1] - 1) > BAND
    # The off-axis thrust, which acts all along the flight, feels the burnout first (largest burn length).
    assert burn.boundary["off_axis_thrust"] == max(burn.boundary.values())
    drag = panels["drag"]
    assert abs(drag.ratio("off_axis_thrust")[-1] - 1) > BAND and 0 < drag.boundary["off_axis_thrust"] < 1
    # The departure with the disturbance's size grows as its square (exact angles): ratio(2d)-1 ~ 4 (ratio(d)-1).
    size = panels["size"]
    d = np.asarray(size.values)
    i, j = int(np.argmin(abs(d - 0.1))), int(np.argmin(abs(d - 0.2)))
    growth = (size.ratio("yaw_angle")[j] - 1) / (size.ratio("yaw_angle")[i] - 1)
    assert 3.5 < growth < 4.5


def test_boundary_interpolates_the_first_exit_and_says_none_inside():
    assert boundary([0, 1, 2], [1.0, 1.02, 1.08]) == pytest.approx(1.5)
    assert boundary([0, 1, 2], [1.0, 0.97, 0.93]) == pytest.approx(1.5)
    assert boundary([0, 1, 2], [1.0, 1.01, 0.99]) is None
    assert boundary([8, 4, 2, 1], [1.0, 1.1, 1.0, 1.2]) == pytest.approx(6.0)  # the first exit, half-way


def test_the_gravity_panel_flies_gravity_as_validate_does(panels):
    """Found by review: flown level with thrust throughout, the gravity panel showed 0.07 % at g0 where
    validate finds 1.2 %: it now flies the rocket's dive (30 deg) and burnout (1.4 s) with the coast, and its
    ratio is gravity's effect alone (the same flight without it over the flight with it)."""
    gravity = panels["gravity"]
    g0 = list(gravity.values).index(1.0)
    for case in CASES:
        assert 0.005 < gravity.ratio(case)[g0] - 1 < BAND  # about 1 %, as validate's gravity column
    assert "30°" in gravity.flies and "t_b = 1.4 s" in gravity.flies and "without gravity" in gravity.flies
    # Independently: validate's gravity column for the same rocket (its fuller flight, with drag, damping and
    # the falling mass as well) moves the off-axis thrust by the same amount, with the opposite sign (it is
    # fuller − without gravity, the panel's ratio is without gravity over fuller).
    from importlib.resources import files

    from rocket_sym.numeric.rocket import load_rocket
    from rocket_sym.numeric.validation import validate

    effect = validate(load_rocket(files("rocket_sym.data") / "generic.toml")).sources["off_axis_thrust"].effects
    assert gravity.ratio("off_axis_thrust")[g0] - 1 == pytest.approx(-effect["gravity"]["percent"] / 100, abs=1e-3)
    d = gravity.to_dict()
    assert d["flies"] == gravity.flies and d["reference_y_over_x"]["yaw_angle"][1] != d["fuller_y_over_x"]["yaw_angle"][1]
    assert "flies" in panels["drag"].to_dict() and panels["drag"].reference is None
