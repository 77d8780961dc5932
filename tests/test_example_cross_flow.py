"""The cross-flow example: C = 12 ft, λ = 1200 ft, θ_F = .1 rad, τ₁ = 2, K = .05, ΔV₁/V₁ = .10, (41)-(42)."""

import pytest

from example_support import digits, examples, printed


def test_example_cross_flow_uses_the_drift_ratio_of_figure_9():
    """y/x for θ̇₁ = 1 at K = .05, J = 0, τ₁ = 2 is Table 2's .1050 at its printed precision."""
    text = printed(0.05, 0.0, 2.0, "yaw_rate")
    y = examples()["cross_flow_deviation"]["inputs"]["y_over_x"]
    assert round(y, digits(text)) == pytest.approx(float(text), abs=1e-12)


def test_example_cross_flow_deviation_is_ten_times_the_dispersion():
    """The report: the deviation 'would be expected to be perhaps ten times' the dispersion (42)."""
    deviation = examples()["cross_flow_deviation"]["value"]
    dispersion = examples()["cross_flow_dispersion"]["value"]
    assert deviation / dispersion == pytest.approx(10.0, rel=1e-12)
    # Independently: sqrt(4 pi C / lambda) = sqrt(4 pi / 100), theta_F tau1^2 = .4.
    assert deviation == pytest.approx(1000 * 0.1050 * (0.04 * 3.141592653589793) ** 0.5 * 0.4, rel=2e-3)
    assert round(dispersion, 1) == 1.5


def test_example_cross_flow_slope_of_figure_13_is_gentler_than_the_safe_assumption():
    e = examples()["cross_flow_dispersion_slope"]
    assert 0 < e["inputs"]["e_V"] < 1  # near the maximum of tau1^2 y/x the report's e_V = 1 overestimates
    assert e["value"] == pytest.approx(examples()["cross_flow_dispersion"]["value"] * e["inputs"]["e_V"],
                                       rel=1e-12)


def test_example_cross_flow_slope_agrees_with_a_finite_difference():
    import rocket_sym

    h = 1e-4
    up, down = (float(rocket_sym.drift_ratio(0.05, 0.0, 0.0, 2.0 + s, thetadot1=1.0)) for s in (h, -h))
    slope = (up - down) / (2 * h)
    e = examples()["cross_flow_dispersion_slope"]["inputs"]
    y = examples()["cross_flow_deviation"]["inputs"]["y_over_x"]
    assert e["e_V"] == pytest.approx(2 + 2.0 * slope / y, rel=1e-6)
