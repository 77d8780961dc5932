"""The report's claims in words, tested with numbers.

1. "It is seen from the y/x curves in figure 2 that y/x does not change appreciably after the first
   yaw cycle" (initial yaw angle, K = .05, J = 0 and .5).  Quantified: the change of y/(x - x1)
   between x - x1 = 2 pi (one cycle) and 36 (5.73 cycles).  Measured: at most 0.013 absolute for the
   figure's cases, under 2.1 % for tau1 <= 1 but 11-22 % at tau1 = 2-3 (where y/x itself is small);
   over all 96 yaw-angle cases at most 0.022 absolute.  The claim does not carry over to off-axis
   thrust: the constant moment keeps acting and y/x changes by up to 0.28 (68 %).
2. Linearity in B (the report scales the B = 1 results by B).
3. Superposition: with B = 0 the equations are linear and homogeneous, so any initial (theta1,
   thetadot1) is theta1 x case (26) + thetadot1 x case (27); with B != 0 add the B case.
"""

import math

import numpy as np
import pytest

from rocket_sym.numeric.api import drift_ratio
from rocket_sym.report.grid import CASES, K_VALUES, LENGTH, TAU1_VALUES, case_arrays, report_cases

ONE_CYCLE = 2 * math.pi


@pytest.fixture(scope="module")
def change_after_first_cycle():
    cases = report_cases()
    arrays = case_arrays(cases)
    end = drift_ratio(**arrays, length=LENGTH)
    first = drift_ratio(**arrays, length=ONE_CYCLE)
    return cases, end, first


def test_claim_y_over_x_settles_after_first_yaw_cycle_figure_2(change_after_first_cycle):
    cases, end, first = change_after_first_cycle
    for c, e, f in zip(cases, end, first):
        if c.case == "yaw_angle" and c.K == 0.05 and c.J in (0.0, 0.5):
            assert abs(e - f) < 0.013, (c, e, f)
            if c.tau1 <= 1.0:
                assert abs(e - f) / e < 0.021, (c, e, f)


def test_claim_quantified_over_all_yaw_angle_cases(change_after_first_cycle):
    cases, end, first = change_after_first_cycle
    change = np.array([abs(e - f) for c, e, f in zip(cases, end, first) if c.case == "yaw_angle"])
    assert change.max() < 0.022
    assert np.median(change) < 0.01


def test_claim_does_not_hold_for_off_axis_thrust(change_after_first_cycle):
    cases, end, first = change_after_first_cycle
    change = np.array([abs(e - f) / e for c, e, f in zip(cases, end, first) if c.case == "off_axis_thrust"])
    assert change.max() > 0.5  # the thrust moment keeps acting after the first cycle


@pytest.mark.parametrize("K", K_VALUES)
def test_linear_in_B(K):
    B = np.array([-2.0, -0.5, 0.25, 1.0, 3.0])
    for tau1 in TAU1_VALUES:
        values = drift_ratio(K=K, J=0.25, B=B, tau1=tau1)
        unit = drift_ratio(K=K, J=0.25, B=1.0, tau1=tau1)
        np.testing.assert_allclose(values, B * unit, rtol=1e-12)


def test_superposition_of_the_initial_value_cases():
    rng = np.random.default_rng(7)
    n = 64
    K, J, tau1 = rng.uniform(0, 0.3, n), rng.uniform(0, 0.6, n), rng.uniform(0.3, 4, n)
    theta1, thetadot1, B = rng.uniform(-1, 1, (3, n))
    combined = drift_ratio(K, J, B, tau1, theta1, thetadot1)
    parts = {name: drift_ratio(K, J, tau1=tau1, **values) for name, values in CASES.items()}
    superposed = theta1 * parts["yaw_angle"] + thetadot1 * parts["yaw_rate"] + B * parts["off_axis_thrust"]
    scale = np.abs(theta1 * parts["yaw_angle"]) + np.abs(thetadot1 * parts["yaw_rate"]) + np.abs(
        B * parts["off_axis_thrust"])
    assert np.max(np.abs(combined - superposed) / scale) < 1e-12


def test_yaw_angle_response_is_theta1_times_the_unit_case():
    unit = case_arrays([c for c in report_cases() if c.case == "yaw_angle"])
    scaled = dict(unit, theta1=0.03 * unit["theta1"])
    np.testing.assert_allclose(drift_ratio(**scaled), 0.03 * drift_ratio(**unit), rtol=1e-12)
