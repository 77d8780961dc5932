"""Roll: 'a reduction of the error of off-axis thrust of the order of a factor of 50 to 100 could be achieved
by rolling the rocket at speeds from 8 to 16 revolutions per second (50 to 100 radians per second)'; the
roll-yaw resonance and the yaw frequency along the flight."""

import math

import numpy as np
import pytest

from example_support import examples
from rocket_sym.numeric.dispersion import REPORT_ROLL_TIME_S, roll_effect


@pytest.mark.parametrize("rev, factor", [(8, 50), (16, 100)])
def test_example_roll_reduction_factor_50_to_100(rev, factor):
    e = examples()[f"roll_reduction_{rev}_rev_s"]
    assert e["inputs"]["t_ref"] == REPORT_ROLL_TIME_S == 1.0
    assert round(e["inputs"]["Omega"], -1) == factor  # "50 to 100 radians per second"
    assert e["value"] == pytest.approx(2 * math.pi * rev, rel=1e-14)
    assert round(e["value"], -1) == factor


def test_example_roll_reduces_the_300_mils():
    """The rolled example computed by the two-plane model at ω̂ = Ω k^(-1/4) (the generic rocket's time
    unit): a reduction by about 1.05 ω̂ (the asymptote (y/x)_B=1 / (y/x)_θ̇₁=1 × ω̂), not the report's Ω × 1 s."""
    import rocket_sym

    full = examples()["off_axis_thrust"]["value"]
    yaw_rate = rocket_sym.drift_ratio(0.05, 0.0, 0.0, 1.0, thetadot1=1.0)
    for rev in (8, 16):
        e = examples()[f"off_axis_thrust_rolled_{rev}_rev_s"]
        omega_hat = e["inputs"]["omega_hat"]
        assert omega_hat == pytest.approx(2 * math.pi * rev * e["inputs"]["k_to_the_minus_quarter_s"], rel=1e-14)
        assert e["value"] == pytest.approx(1000 * abs(rocket_sym.rolling_drift(0.05, 0, 1, 1, omega_hat)), rel=1e-12)
        assert e["value"] == pytest.approx(1000 * yaw_rate / omega_hat, rel=0.01)
        assert full / e["value"] < 2 * math.pi * rev / 2  # well short of the report's factor 50 to 100
    assert examples()["off_axis_thrust_rolled_16_rev_s"]["value"] == pytest.approx(12.80, abs=0.01)


def test_roll_resonance_band_is_half_to_twice_the_yaw_frequency():
    k, tau1 = 100.0, 1.0
    low = roll_effect(1.0, k, tau1)
    w1, w_end = low.yaw_frequency_launch, low.yaw_frequency_end
    assert w1 == pytest.approx(k**0.25 * tau1, rel=1e-14)  # omega = k^(1/4) tau
    assert w_end == pytest.approx(k**0.25 * math.sqrt(tau1**2 + 72), rel=1e-14)
    assert not roll_effect(0.49 * w1, k, tau1).resonance_band
    assert roll_effect(0.51 * w1, k, tau1).resonance_band
    assert roll_effect(1.99 * w_end, k, tau1).resonance_band
    assert not roll_effect(2.01 * w_end, k, tau1).resonance_band


def test_roll_reference_times_are_the_model_times():
    k, tau1 = 100.0, 1.5
    r = roll_effect(50.0, k, tau1)
    assert r.first_cycle_time == pytest.approx((math.sqrt(tau1**2 + 4 * math.pi) - tau1) / k**0.25, rel=1e-14)
    assert r.reduction == pytest.approx(50.0 * r.first_cycle_time, rel=1e-14)
    assert r.reduction_report == pytest.approx(50.0, rel=1e-14)


def test_yaw_frequency_along_the_trajectory_is_tau():
    """Check by the model: the zero crossings of the angle of attack α = θ − ẏ/τ (θ₁ = 1, K = J = 0) are
    π/τ apart, i.e. the dimensionless yaw frequency is τ (ω = k^(1/4) τ = k^(1/2) t physically)."""
    import rocket_sym

    traj = rocket_sym.trajectory(0.0, 0.0, 0.0, 1.0, theta1=1.0, points=4001)
    tau, theta, y = np.asarray(traj.tau), np.asarray(traj.theta), np.asarray(traj.y)
    alpha = theta - np.gradient(y, tau, edge_order=2) / tau
    sign = np.signbit(alpha)
    idx = np.nonzero(sign[1:] != sign[:-1])[0]
    crossings = tau[idx] - alpha[idx] * (tau[idx + 1] - tau[idx]) / (alpha[idx + 1] - alpha[idx])
    middle = 0.5 * (crossings[1:] + crossings[:-1])
    frequency = math.pi / np.diff(crossings)
    assert len(crossings) >= 11  # 5.73 yaw cycles
    assert np.max(np.abs(frequency / middle - 1)) < 1e-3
