"""The rolling model's Taylor kernel: against SciPy and the rolling RK8, at zero roll against the planar kernel,
the NumPy fallback, the lanes of a block.

* SciPy's DOP853 at rtol 1e-13 on ``rolling_system()`` as derived (sin φ and cos φ of a state φ, not the
  kernel's linear form) is the reference; the generated RK8 of the ``"rolling"`` model
  (``rk8_rolling_drift``: another method, variable, step rule and form of the equations) the second
  integrator;
* the extreme cases: |ω̂| = 50 with σ = 2 (the nutation turns at about 100 per unit τ), a roll spun from
  −50 through zero to +50, K = J = 2, τ1 at 0.1 and 10, a flight of 32 yaw cycles;
* at ω̂ = 0 the step grid is the planar kernel's, so the two agree to rounding.
"""

import math

import numpy as np
import pytest
from numeric_reference import reference_rolling_drift

import rocket_sym
from rocket_sym.codegen import cache as disk
from rocket_sym.numeric import taylor
from rocket_sym.numeric.rolling import KERNEL_INPUTS, _kernel_inputs, _validate, rk8_rolling_drift, rolling_drift

SWEEP = 2 * 50.0 / (math.sqrt(1 + 72) - 1)  # from -50 at launch to +50 at the end (tau1 = 1, length 36)

CASES = [  # (case, what the RK8 holds against SciPy there)
    (dict(K=2.0, J=2.0, B=1.0, tau1=0.1, roll_rate=50.0, inertia_ratio=2.0, roll_phase=0.3), 1e-9),
    (dict(K=0.0, J=0.0, B=0.0, tau1=10.0, roll_rate=-50.0, inertia_ratio=2.0, theta1=1j, length=2 * math.pi), 1e-9),
    (dict(K=0.05, J=0.0, B=1.0, tau1=1.0, roll_rate=-50.0, roll_acceleration=SWEEP, trim=0.01), 1e-8),
    (dict(K=2.0, J=0.0, B=0.0, tau1=1.0, roll_rate=5.0, inertia_ratio=0.5, thetadot1=1 + 0.5j, roll_phase=2.0,
          length=200.0), 1e-9),
    (dict(K=0.2, J=0.3, B=0.5, tau1=0.5, roll_rate=3.0, theta1=0.01 + 0.02j, thetadot1=-0.01j, roll_phase=0.7,
          roll_acceleration=0.5, inertia_ratio=0.1, trim=0.002 - 0.001j), 1e-9),
]


def test_the_numeric_side_reads_the_kernels_inputs_in_the_generated_order():
    from rocket_sym.codegen.taylor_rolling import ROLLING_INPUTS, rolling_drift_spec

    assert KERNEL_INPUTS == ROLLING_INPUTS == tuple(map(str, rolling_drift_spec().inputs))


@pytest.mark.parametrize("case, rk8_holds", CASES)
def test_taylor_rk8_and_scipy_agree_on_extreme_rolling_cases(case, rk8_holds):
    reference = reference_rolling_drift(**case)
    ours, rk8 = rolling_drift(**case), rk8_rolling_drift(**case)
    assert abs(ours - reference) <= 1e-9 * abs(reference), (ours, reference)
    assert abs(ours - rk8) <= rk8_holds * abs(reference), (ours, rk8)


def test_the_rk8_misses_1e_9_on_a_roll_spun_through_zero_where_the_taylor_kernel_does_not():
    # The finding behind CASES[2]'s 1e-8: the RK8's step count adds the roll angle flown (2.5 units of xi
    # per radian) but its steps are equal in xi, so they are longest where the roll is fastest here (at
    # launch, tau small); the Taylor grid's blend covers the fastest rate all along the flight.
    case = CASES[2][0]
    reference = reference_rolling_drift(**case)
    taylor_error = abs(rolling_drift(**case) - reference) / abs(reference)
    rk8_error = abs(rk8_rolling_drift(**case) - reference) / abs(reference)
    assert taylor_error < 1e-11 and 1e-9 < rk8_error < 1e-8, (taylor_error, rk8_error)


def test_random_cases_taylor_within_1e_9_of_the_rk8():
    rng = np.random.default_rng(1415)
    n = 64
    tau1 = 10 ** rng.uniform(-1, 1, n)
    length = rng.uniform(2 * math.pi, 100, n)
    rate = rng.uniform(-40, 40, n)
    args = dict(K=rng.uniform(0, 2, n), J=rng.uniform(0, 2, n), B=rng.uniform(-1, 1, n), tau1=tau1, roll_rate=rate,
                theta1=rng.uniform(-1, 1, n) + 1j * rng.uniform(-1, 1, n),
                thetadot1=rng.uniform(-1, 1, n) + 1j * rng.uniform(-1, 1, n), length=length,
                roll_phase=rng.uniform(0, 2 * np.pi, n), roll_acceleration=rng.uniform(-0.5, 0.5, n),
                inertia_ratio=rng.uniform(0, 0.5, n), trim=0.01 * (rng.normal(size=n) + 1j * rng.normal(size=n)))
    ours, rk8 = rolling_drift(**args), rk8_rolling_drift(**args)
    # The drift is linear in the disturbances: scale by the sum of their separate sizes.
    zero = dict(B=0.0, theta1=0.0, thetadot1=0.0, trim=0.0)
    scale = sum(np.abs(np.real(args[d] / unit)) * np.abs(rolling_drift(**{**args, **zero, d: unit}))
                for d in zero for unit in ((1.0,) if d == "B" else (1.0, 1j)))
    assert np.max(np.abs(ours - rk8) / scale) <= 1e-9


def test_at_zero_roll_the_planar_kernel_to_rounding():
    rng = np.random.default_rng(100)
    K, J, B = rng.uniform(0, 2, 40), rng.uniform(0, 2, 40), rng.uniform(-1, 1, 40)
    tau1, theta1, thetadot1 = 10 ** rng.uniform(-1, 1, 40), rng.normal(size=40), rng.normal(size=40)
    length = rng.uniform(1, 300, 40)
    d = rolling_drift(K, J, B, tau1, 0.0, theta1=theta1, thetadot1=thetadot1, length=length, inertia_ratio=1.5)
    planar = rocket_sym.drift_ratio(K, J, B, tau1, theta1=theta1, thetadot1=thetadot1, length=length)
    scale = np.abs(B) + np.abs(theta1) + np.abs(thetadot1)
    assert np.max(np.abs(d - planar) / scale) <= 1e-13 and np.all(d.imag == 0)


def test_a_case_does_not_depend_on_its_neighbours_and_numpy_agrees():
    rng = np.random.default_rng(5)
    n = 37  # not a multiple of a block
    a = _validate(dict(K=rng.uniform(0, 2, n), J=rng.uniform(0, 2, n), B=rng.uniform(-1, 1, n),
                       tau1=10 ** rng.uniform(-1, 1, n), roll_rate=rng.uniform(-50, 50, n),
                       theta1=rng.normal(size=n) + 1j * rng.normal(size=n), thetadot1=rng.normal(size=n),
                       length=rng.uniform(1, 80, n), roll_phase=rng.uniform(-4, 4, n), roll_acceleration=0.0,
                       inertia_ratio=rng.uniform(0, 2, n), trim=0.01j))
    columns = _kernel_inputs(a)
    k = taylor.kernel(family="rolling")
    batch = taylor.evaluate(k, columns, kind="rolling_drift")
    alone = [taylor.evaluate(k, [c[i:i + 1] for c in columns], kind="rolling_drift")[:, 0] for i in (0, 17, n - 1)]
    assert all(np.array_equal(batch[:, i], v) for i, v in zip((0, 17, n - 1), alone))
    numpy_rows = taylor.evaluate(taylor.kernel("numpy", family="rolling"), columns, kind="rolling_drift")
    np.testing.assert_allclose(numpy_rows, batch, rtol=1e-11, atol=1e-13)
    with pytest.raises(ValueError, match="rolling"):
        taylor.evaluate(k, columns, kind="drift_ratio")


def test_without_a_compiler_rolling_drift_runs_on_the_numpy_kernel(monkeypatch, tmp_path, capsys):
    case = CASES[4][0]
    compiled = rolling_drift(**case)
    monkeypatch.setenv("ROCKET_SYM_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(disk, "find_compiler", lambda: None)
    taylor.kernel.cache_clear()
    taylor._notice.cache_clear()
    try:
        assert not taylor.kernel(family="rolling").compiled
        value = rolling_drift(**case)
        assert "NumPy Taylor integrator" in capsys.readouterr().err
        assert abs(value - compiled) <= 1e-12 * abs(compiled)
    finally:
        taylor.kernel.cache_clear()


def test_too_long_a_flight_at_high_roll_is_refused_naming_length():
    from rocket_sym.errors import InputError

    with pytest.raises(InputError, match=r"length = 1000000000.0 is too long a flight"):
        rolling_drift(0.05, 0.0, 1.0, 1.0, 50.0, length=1e9)
