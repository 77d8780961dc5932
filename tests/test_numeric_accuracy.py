"""The generated RK8 integrator against an independent one: SciPy solve_ivp (DOP853, rtol 1e-12).

Tolerance 1e-9 relative on the report's 288 cases; on random cases, where superposition can make
y/x pass near zero, 1e-9 relative to the scale |theta1| r_yaw + |thetadot1| r_rate + |B| r_thrust of
the three unit responses of the same K, J, tau1 (y/x is linear in theta1, thetadot1 and B).
"""

import numpy as np
import pytest
from numeric_reference import reference_batch, reference_drift_ratio

from rocket_sym.numeric.api import drift_ratio
from rocket_sym.report.grid import LENGTH, case_arrays, report_cases


@pytest.fixture(scope="module")
def report_288():
    arrays = case_arrays(report_cases())
    return arrays, reference_batch(arrays, LENGTH)


def test_288_report_cases_within_1e_9_of_solve_ivp(report_288):
    arrays, reference = report_288
    computed = drift_ratio(**arrays, length=LENGTH)
    relative = np.abs(computed - reference) / np.abs(reference)
    worst = int(np.argmax(relative))
    assert relative.max() <= 1e-9, (
        f"max relative error {relative.max():.2e} at case {worst}: computed {computed[worst]!r}, "
        f"solve_ivp {reference[worst]!r}")


def test_random_cases_within_1e_9_of_solve_ivp():
    rng = np.random.default_rng(20261214)
    n = 40
    arrays = {
        "K": rng.uniform(0, 0.3, n), "J": rng.uniform(0, 0.6, n), "tau1": rng.uniform(0.3, 4, n),
        "B": rng.uniform(-1, 1, n), "theta1": rng.uniform(-1, 1, n), "thetadot1": rng.uniform(-1, 1, n),
    }
    computed = drift_ratio(**arrays)
    reference = reference_batch(arrays)
    scale = np.zeros(n)
    for name, unit in (("theta1", (0, 1, 0)), ("thetadot1", (0, 0, 1)), ("B", (1, 0, 0))):
        unit_arrays = dict(arrays, B=np.full(n, unit[0]), theta1=np.full(n, unit[1]),
                           thetadot1=np.full(n, unit[2]))
        scale += np.abs(arrays[name]) * np.abs(drift_ratio(**unit_arrays))
    error = np.abs(computed - reference) / scale
    assert error.max() <= 1e-9, f"max scaled error {error.max():.2e}"


@pytest.mark.parametrize("tau1", [0.1, 0.2, 5.0, 10.0])
@pytest.mark.parametrize("length", [2 * np.pi, 36.0, 200.0])
def test_accuracy_holds_for_small_and_large_tau1_and_long_flights(tau1, length):
    args = dict(K=0.1, J=0.2, tau1=tau1, length=length)
    for case in ({"theta1": 1.0}, {"thetadot1": 1.0}, {"B": 1.0}):
        full = {"B": 0.0, **args, **case}
        reference = reference_drift_ratio(**full)
        assert drift_ratio(**full) == pytest.approx(reference, rel=1e-9), full


@pytest.mark.parametrize("tau1", [0.3, 4.0])
@pytest.mark.parametrize("length", [2 * np.pi, 36.0, 200.0])
def test_accuracy_holds_at_the_edges_of_the_lower_step_density(tau1, length):
    # tau1 = 0.3 and 4 are integrated at CORE_STEPS_PER_XI, where its error is largest; the worst
    # corners of K and J found there (J = 0.6 with a yaw rate at 0.3, K = J = 0 with a yaw angle at 4).
    from rocket_sym.numeric import integrator as rk

    assert rk.CORE_TAU1_MIN <= tau1 <= rk.CORE_TAU1_MAX
    for K, J in ((0.0, 0.6), (0.0, 0.0), (0.1, 0.0)):
        for case in ({"theta1": 1.0}, {"thetadot1": 1.0}, {"B": 1.0}):
            full = {"K": K, "J": J, "B": 0.0, "tau1": tau1, "length": length, **case}
            assert drift_ratio(**full) == pytest.approx(reference_drift_ratio(**full), rel=1e-9), full


def test_radau_agrees_too():
    # A third integrator (implicit Radau IIA), on a few cases.
    for tau1 in (0.5, 3.0):
        args = dict(K=0.05, J=0.1, B=1.0, tau1=tau1)
        assert drift_ratio(**args) == pytest.approx(
            reference_drift_ratio(**args, method="Radau", rtol=1e-12), rel=1e-8)
