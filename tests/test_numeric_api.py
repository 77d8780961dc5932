"""rocket_sym.drift_ratio / sensitivities: broadcasting, bad input, forward AD against finite differences."""

import math
import re

import numpy as np
import pytest

import rocket_sym
from rocket_sym.errors import InputError
from rocket_sym.numeric import integrator as rk
from rocket_sym.numeric.api import drift_ratio, sensitivities, trajectory


def test_lazy_top_level_names():
    assert rocket_sym.drift_ratio is drift_ratio and rocket_sym.sensitivities is sensitivities


def test_broadcasting_shapes():
    tau1 = np.array([[0.5], [1.0], [2.0]])
    K = np.array([0.0, 0.05, 0.1, 0.2])
    out = drift_ratio(K=K, J=0.0, B=0.0, tau1=tau1, theta1=1.0)
    assert out.shape == (3, 4)
    assert out[1, 1] == drift_ratio(K=0.05, J=0.0, B=0.0, tau1=1.0, theta1=1.0)
    assert isinstance(drift_ratio(0, 0, 1, 1.0), float)
    assert drift_ratio(0, 0, 1, np.array(1.0)) == drift_ratio(0, 0, 1, 1.0)
    assert drift_ratio(0, 0, 1, np.ones((0, 3))).shape == (0, 3)


def test_mixed_lengths_in_one_batch():
    lengths = np.array([1.0, 36.0, 400.0, 3.0])
    batch = drift_ratio(0.1, 0.1, 1.0, 1.0, length=lengths)
    single = [drift_ratio(0.1, 0.1, 1.0, 1.0, length=float(v)) for v in lengths]
    np.testing.assert_allclose(batch, single, rtol=1e-9)


def test_step_count_grows_with_distance_flown():
    n = [rk.steps_for_span(float(rk.span_of(1.0, L))) for L in (36.0, 360.0, 3600.0)]
    assert n[0] < n[1] < n[2] and n[2] / n[0] > 50
    for tau1 in (0.1, 1.0, 10.0):  # with the density of the launch time, too
        n = [rk.steps_for_span(float(rk.span_of(tau1, L)), tau1) for L in (1.0, 36.0, 360.0, 3600.0)]
        assert n[0] <= n[1] < n[2] < n[3] and n[3] / n[1] > 50, (tau1, n)


@pytest.mark.parametrize("kwargs, field", [
    (dict(tau1=0.0), "tau1"),
    (dict(tau1=-1.0), "tau1"),
    (dict(tau1=[1.0, -2.0]), "tau1"),
    (dict(tau1=1.0, length=0.0), "length"),
    (dict(tau1=1.0, length=-36.0), "length"),
    (dict(tau1=math.nan), "tau1"),
    (dict(tau1=1.0, theta1=math.inf), "theta1"),
    (dict(tau1=1.0, thetadot1=[0.0, -math.inf]), "thetadot1"),
    (dict(tau1=1.0, K=math.nan), "K"),
    (dict(tau1=1.0, J="abc"), "J"),
    (dict(tau1=1.0, B=None), "B"),
    (dict(tau1=[1.0, 2.0], K=[0.0, 0.1, 0.2]), "broadcast"),
    (dict(tau1=1.0, K=-0.05), "K must be >= 0"),
    (dict(tau1=1.0, J=[0.1, -3.0]), "J must be >= 0"),
    (dict(tau1=1.0, K=2.5), "K must be <= 2"),
    (dict(tau1=1.0, K=np.array([0.1 + 0.5j])), "K must be a real number"),  # NumPy dropped the imaginary part
    (dict(tau1=1.0, K=[np.complex128(0.1 + 0.5j)]), "K must be a real number"),
    (dict(tau1=1.0, B=10**400), "B must be a real number"),  # an int beyond float: was an OverflowError
    (dict(tau1=1.0, J=[0.5, 12.0]), "J must be <= 2"),
])
def test_bad_input_names_the_argument(kwargs, field):
    args = dict(K=0.0, J=0.0, B=0.0)
    args.update(kwargs)
    for function in (drift_ratio, sensitivities):
        with pytest.raises(InputError, match=field):
            function(**args)
    assert issubclass(InputError, ValueError)


def test_inputs_are_not_modified():
    tau1 = np.array([1.0, 2.0])
    drift_ratio(0.0, 0.0, 1.0, tau1)
    assert tau1.tolist() == [1.0, 2.0]


@pytest.mark.parametrize("case", [dict(theta1=1.0), dict(thetadot1=1.0), dict(B=1.0)],
                         ids=["yaw_angle", "yaw_rate", "off_axis_thrust"])
def test_sensitivities_match_central_differences(case):
    base = dict(K=0.1, J=0.18, B=0.0, tau1=1.3, theta1=0.0, thetadot1=0.0, length=36.0)
    base.update(case)
    s = sensitivities(**base)
    assert s.y_over_x == pytest.approx(drift_ratio(**base), rel=1e-12)
    for name in ("tau1", "K", "J", "B"):
        h = 1e-5
        plus, minus = dict(base), dict(base)
        plus[name] += h
        minus[name] -= h
        fd = (drift_ratio(**plus) - drift_ratio(**minus)) / (2 * h)
        ad = getattr(s, f"d_{name}")
        assert ad == pytest.approx(fd, rel=1e-6, abs=1e-9), (name, ad, fd)


def test_sensitivities_broadcast_and_linearity_in_B():
    s = sensitivities(K=0.05, J=0.0, B=[0.0, 1.0, 2.0], tau1=2.0)
    assert s.d_B.shape == (3,)
    np.testing.assert_allclose(s.d_B, s.d_B[1], rtol=1e-12)  # y/x is linear in B
    np.testing.assert_allclose(s.y_over_x, [0.0, s.d_B[1], 2 * s.d_B[1]], rtol=1e-12, atol=1e-15)


def test_too_long_a_flight_is_refused_with_the_argument_named():
    with pytest.raises(InputError, match="length"):
        drift_ratio(K=0.0, J=0.0, B=1.0, tau1=1.0, length=1e9)
    from rocket_sym.numeric.api import trajectory

    with pytest.raises(InputError, match="length"):
        trajectory(K=0.0, J=0.0, B=1.0, tau1=1.0, length=1e9)


def test_one_hundred_yaw_cycles():
    length = 200 * math.pi
    value = drift_ratio(K=0.05, J=0.1, B=0.0, tau1=1.0, theta1=1.0, length=length)
    assert math.isfinite(value) and value > 0


@pytest.mark.parametrize("tau1", [0.099, 10.01, 50.0])
def test_tau1_outside_the_established_range_is_refused_like_K_and_J(tau1):
    with pytest.raises(InputError, match=r"tau1 must be >= 0\.1 and <= 10: outside 0\.1 to 10 the integrator's "
                                         rf"accuracy is not established .*got {tau1!r}"):
        drift_ratio(K=0.0, J=0.0, B=1.0, tau1=[1.0, tau1])
    assert np.isfinite(drift_ratio(K=0.0, J=0.0, B=1.0, tau1=[0.1, 10.0])).all()  # the ends are accepted


@pytest.mark.parametrize("length", [1e13, 1e300, 1.7e308])
def test_huge_lengths_are_an_input_error_not_an_integer_overflow(length):
    for f in (drift_ratio, sensitivities):
        with pytest.raises(InputError, match=re.escape(f"length = {length!r} is too long a flight: it needs")):
            f(K=0.0, J=0.0, B=1.0, tau1=1.0, length=[36.0, length])
    with pytest.raises(InputError, match="too long a flight"):
        trajectory(K=0.0, J=0.0, B=1.0, tau1=1.0, length=length)


def test_a_step_count_past_what_an_integer_holds_is_not_printed_as_negative():
    with pytest.raises(InputError, match="it needs more integration steps than a count can hold") as caught:
        drift_ratio(K=0.0, J=0.0, B=1.0, tau1=1.0, length=1e300)
    assert "-1" not in str(caught.value)
