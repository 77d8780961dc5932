"""rolling_drift: the Taylor kernel of the two-plane model against the planar model, symmetry,
the large-roll asymptote and an independent integration of the complex equations.

* Ω = 0: equal to drift_ratio to 1e-12 (the same step count: the roll adds steps only when it rolls);
* turning the initial disturbance and the roll phase by an angle turns the result by that angle;
* large ω̂: the rolled thrust moment acts as a yaw-rate impulse B/ω̂ ahead of it by 90°, so
  |(y + iz)/x| → B (y/x)_{θ̇₁=1}/ω̂ (error ∝ 1/ω̂²), in the direction i e^{iφ₁} (lagging by ~1.14/ω̂);
* the complex equations written by hand and integrated by SciPy (tests/test_symbolic_rolling.py) agree
  to 1e-9 over random K, J, τ₁, ω̂ (the issue asks 1e-8);
* the gyroscopic term matters only with roll and in proportion to σω̂; the trim only through its own
  drift, which roll reduces;
* bad input names the argument.
"""

import numpy as np
import pytest
from test_symbolic_rolling import _integrate_complex

import rocket_sym
from rocket_sym.errors import InputError


def test_must_show_no_roll_equals_drift_ratio():
    # The planar Taylor kernel to rounding (the same step grid at zero roll); its RK8 to 1e-9; the rolling
    # model's RK8 exactly the planar RK8 (the same scheme and steps).
    from rocket_sym.numeric.api import rk8_drift_ratio
    from rocket_sym.numeric.rolling import rk8_rolling_drift

    d = rocket_sym.rolling_drift(K=.05, J=0, B=1, tau1=1, roll_rate=0)
    assert abs(d - rocket_sym.drift_ratio(K=.05, J=0, B=1, tau1=1)) <= 1e-14
    assert abs(d - rk8_drift_ratio(K=.05, J=0, B=1, tau1=1)) <= 1e-9
    assert abs(rk8_rolling_drift(K=.05, J=0, B=1, tau1=1, roll_rate=0) - rk8_drift_ratio(K=.05, J=0, B=1, tau1=1)) \
        <= 1e-12


def test_no_roll_equals_drift_ratio_on_random_cases():
    rng = np.random.default_rng(100)
    K, J, B = rng.uniform(0, 0.2, 40), rng.uniform(0, 0.5, 40), rng.uniform(-1, 1, 40)
    tau1, theta1, thetadot1 = rng.uniform(0.2, 3, 40), rng.normal(size=40), rng.normal(size=40)
    d = rocket_sym.rolling_drift(K, J, B, tau1, 0.0, theta1=theta1, thetadot1=thetadot1, inertia_ratio=0.3)
    from rocket_sym.numeric.api import rk8_drift_ratio
    from rocket_sym.numeric.rolling import rk8_rolling_drift

    planar = rocket_sym.drift_ratio(K, J, B, tau1, theta1=theta1, thetadot1=thetadot1)  # the same step grid
    assert np.max(np.abs(d - planar)) <= 1e-13
    assert np.max(np.abs(d - rk8_drift_ratio(K, J, B, tau1, theta1=theta1, thetadot1=thetadot1))) <= 1e-9
    rk8 = rk8_rolling_drift(K, J, B, tau1, 0.0, theta1=theta1, thetadot1=thetadot1, inertia_ratio=0.3)
    assert np.max(np.abs(rk8 - rk8_drift_ratio(K, J, B, tau1, theta1=theta1, thetadot1=thetadot1))) <= 1e-12
    assert np.all(d.imag == 0)


def test_turning_the_disturbance_turns_the_result():
    rng = np.random.default_rng(101)
    for chi in rng.uniform(-np.pi, np.pi, 4):
        kw = dict(K=0.1, J=0.2, B=0.7, tau1=1.3, roll_rate=3.0, roll_acceleration=0.4, inertia_ratio=0.1,
                  trim=0.01 - 0.02j)
        base = rocket_sym.rolling_drift(theta1=0.3, thetadot1=-0.2 + 0.1j, roll_phase=0.5, **kw)
        turned = rocket_sym.rolling_drift(theta1=0.3 * np.exp(1j * chi), thetadot1=(-0.2 + 0.1j) * np.exp(1j * chi),
                                          roll_phase=0.5 + chi, **kw)
        assert abs(turned - base * np.exp(1j * chi)) <= 1e-12 * abs(base) + 1e-15


def test_large_roll_rate_asymptote():
    K, J, tau1, phase = 0.05, 0.0, 1.0, 0.7
    yaw_rate = rocket_sym.drift_ratio(K, J, 0.0, tau1, thetadot1=1.0)
    omega = np.array([5.0, 10.0, 20.0, 40.0])
    d = rocket_sym.rolling_drift(K, J, 1.0, tau1, omega, roll_phase=phase)
    asymptote = 1j * np.exp(1j * phase) * yaw_rate / omega
    error = np.abs(np.abs(d) / np.abs(asymptote) - 1)
    assert error[0] < 0.03 and error[1] < 0.007 and error[3] < 5e-4
    assert np.all(np.diff(error) < 0)
    # The size's error falls like 1/ω̂² (ratio of successive doublings near 4) ...
    assert 3.0 < error[2] / error[3] < 5.0
    # ... the direction lags the asymptote's by about 1.14/ω̂ radians.
    lag = -np.angle(d / asymptote) * omega
    assert np.all((1.0 < lag) & (lag < 1.2)), lag


def test_against_the_hand_written_complex_equations():
    rng = np.random.default_rng(102)
    worst = 0.0
    for _ in range(8):
        K, J, tau1, omega = rng.uniform(0, 0.2), rng.uniform(0, 0.5), rng.uniform(0.3, 3), rng.uniform(0, 40)
        a, sigma, phase = rng.uniform(-0.1, 0.1), rng.uniform(0, 0.05), rng.uniform(0, 2 * np.pi)
        trim = 0.01 * (rng.normal() + 1j * rng.normal())
        ours = rocket_sym.rolling_drift(K, J, 1.0, tau1, omega, roll_phase=phase, roll_acceleration=a,
                                        inertia_ratio=sigma, trim=trim)
        scipy = _integrate_complex(K, J, 1.0, tau1, omega, a=a, sigma=sigma, trim=trim, phase=phase)
        worst = max(worst, abs(ours - scipy) / abs(scipy))
    assert worst < 1e-9, worst


def test_gyroscopic_term_matters_only_with_roll():
    K, J, B, tau1 = 0.066, 0.173, 0.185, 1.49
    assert rocket_sym.rolling_drift(K, J, B, tau1, 0.0, inertia_ratio=0.5) == \
        rocket_sym.rolling_drift(K, J, B, tau1, 0.0)
    d0 = abs(rocket_sym.rolling_drift(K, J, B, tau1, 17.0))
    change = [abs(abs(rocket_sym.rolling_drift(K, J, B, tau1, 17.0, inertia_ratio=s)) / d0 - 1)
              for s in (0.005, 0.05, 0.5)]
    # A slender rocket (σ ~ .005) barely notices; σ = .5 changes the rolled error by more than half.
    assert change[0] < 1e-3 and 0.01 < change[1] < 0.03 and change[2] > 0.5


def test_trim_adds_its_own_drift_which_roll_reduces():
    K, J, tau1 = 0.066, 0.173, 1.49
    unrolled = abs(rocket_sym.rolling_drift(K, J, 0.0, tau1, 0.0, trim=1.0))
    rolled = abs(rocket_sym.rolling_drift(K, J, 0.0, tau1, np.array([5.0, 17.0, 40.0]), trim=1.0))
    assert unrolled > 0.9 and np.all(np.diff(rolled) < 0) and rolled[-1] < 0.01 * unrolled
    # Linear in the trim and independent of the thrust moment (superposition).
    both = rocket_sym.rolling_drift(K, J, 0.2, tau1, 17.0, trim=0.003)
    apart = rocket_sym.rolling_drift(K, J, 0.2, tau1, 17.0) + 0.003 * rocket_sym.rolling_drift(K, J, 0, tau1, 17.0,
                                                                                                  trim=1.0)
    assert abs(both - apart) < 1e-12


def test_trajectory_ends_at_the_drift():
    t = rocket_sym.rolling_trajectory(0.05, 0.1, 1.0, 1.0, 8.0, roll_phase=0.3, points=50)
    assert abs(t.final - rocket_sym.rolling_drift(0.05, 0.1, 1.0, 1.0, 8.0, roll_phase=0.3)) < 1e-9
    assert t.phi[0] == pytest.approx(0.3) and t.roll_rate[-1] == pytest.approx(8.0)
    assert t.y_over_x[-1] + 1j * t.z_over_x[-1] == pytest.approx(t.final)


@pytest.mark.parametrize("kwargs, name", [
    (dict(tau1=0.0), "tau1"), (dict(tau1=0.09), "tau1"), (dict(tau1=10.5), "tau1"), (dict(K=-0.1), "K"), (dict(J=3.0), "J"), (dict(roll_rate=60.0), "roll_rate"),
    (dict(roll_acceleration=10.0), "roll_acceleration"), (dict(inertia_ratio=-1.0), "inertia_ratio must be >= 0"),
    (dict(inertia_ratio=2.5), "inertia_ratio must be <= 2: σ = I_x/I <= 2"), (dict(K=2.5), "K must be <= 2"),
    (dict(trim="x"), "trim"), (dict(length=0.0), "length"), (dict(theta1=np.nan), "theta1"),
    (dict(roll_phase=1j), "roll_phase"), (dict(K=[0.1, 0.2], B=[1, 2, 3]), "broadcast"),
])
def test_bad_input_names_the_argument(kwargs, name):
    args = dict(K=0.05, J=0.0, B=1.0, tau1=1.0, roll_rate=5.0, **{})
    args.update(kwargs)
    with pytest.raises(InputError, match=name):
        rocket_sym.rolling_drift(**args)
