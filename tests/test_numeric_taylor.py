"""The Taylor kernel: accuracy against SciPy and the RK8, the builds per instruction-set level, the fallback."""

import math

import numpy as np
import pytest
from numeric_reference import reference_drift_ratio

from rocket_sym.codegen import cache as disk
from rocket_sym.numeric import integrator as rk
from rocket_sym.numeric import taylor
from rocket_sym.numeric.api import drift_ratio as rk8_drift_ratio
from rocket_sym.report.grid import case_arrays, report_cases

NAMES = ("K", "J", "B", "tau1", "theta1", "thetadot1", "length")


def columns(cases):
    return [np.ascontiguousarray([c[i] for c in cases], dtype=float) for i in range(7)]


def run(cases, level=None, **options):
    return taylor.evaluate(taylor.kernel(level), columns(cases), **options)


def unit_cases(tau1s, corners, lengths):
    return [(K, J, B, tau1, th, thd, L) for tau1 in tau1s for K, J in corners for L in lengths
            for B, th, thd in ((0.0, 1.0, 0.0), (0.0, 0.0, 1.0), (1.0, 0.0, 0.0))]


def test_extreme_cases_within_1e_9_of_solve_ivp():
    # The corners of the accepted range: tau1 = 0.1 and 10, K and J at 0 and 2, one yaw cycle and
    # 200 units of x (32 cycles); the study (benchmarks/taylor_convergence.py) goes to 100 cycles.
    cases = unit_cases((0.1, 10.0), ((0.0, 0.0), (2.0, 2.0), (2.0, 0.0), (0.0, 2.0)), (2 * math.pi, 200.0))
    computed = run(cases)
    reference = np.array([reference_drift_ratio(*c) for c in cases])
    relative = np.abs(computed - reference) / np.abs(reference)
    worst = int(np.argmax(relative))
    assert relative.max() <= 1e-9, (cases[worst], computed[worst], reference[worst])


def test_random_cases_over_the_accepted_range_within_1e_9_of_solve_ivp():
    rng = np.random.default_rng(1414)
    cases = []
    for _ in range(8):
        K, J = rng.uniform(0, 2, 2)
        cases.append((K, J, *rng.uniform(-1, 1, 1), 10 ** rng.uniform(-1, 1), *rng.uniform(-1, 1, 2),
                      2 * math.pi * 10 ** rng.uniform(0, 1.2)))
    computed = run(cases)
    units = [[dict(B=1.0), dict(theta1=1.0), dict(thetadot1=1.0)] for _ in cases]
    scale = np.zeros(len(cases))
    reference = np.zeros(len(cases))
    for i, c in enumerate(cases):
        base = dict(zip(NAMES, c), B=0.0, theta1=0.0, thetadot1=0.0)
        for name, unit in zip(("B", "theta1", "thetadot1"), units[i]):
            r = reference_drift_ratio(**{**base, **unit})
            weight = dict(zip(NAMES, c))[name]
            reference[i] += weight * r
            scale[i] += abs(weight * r)
    assert np.max(np.abs(computed - reference) / scale) <= 1e-9


def test_agrees_with_the_rk8_on_the_report_and_random_cases():
    # The RK8 (CasADi, a different method and step grid) is the independent second integrator.
    arrays = case_arrays(report_cases())
    cases = list(zip(*(np.broadcast_to(arrays.get(n, 36.0), arrays["K"].shape) for n in NAMES)))
    relative = np.abs(run(cases) - rk8_drift_ratio(**arrays)) / np.abs(rk8_drift_ratio(**arrays))
    assert relative.max() <= 1e-9
    rng = np.random.default_rng(7)
    n = 2000
    random = {"K": rng.uniform(0, 2, n), "J": rng.uniform(0, 2, n), "B": rng.uniform(-1, 1, n),
              "tau1": 10 ** rng.uniform(-1, 1, n), "theta1": rng.uniform(-1, 1, n),
              "thetadot1": rng.uniform(-1, 1, n), "length": rng.uniform(1, 100, n)}
    ours = taylor.evaluate(taylor.kernel(), [random[k] for k in NAMES])
    theirs = rk8_drift_ratio(**random)
    scale = sum(np.abs(random[k]) * np.abs(rk8_drift_ratio(**{**random, "B": 0.0, "theta1": 0.0,
                                                                "thetadot1": 0.0, k: 1.0}))
                for k in ("B", "theta1", "thetadot1"))
    assert np.max(np.abs(ours - theirs) / scale) <= 1e-9


def test_every_level_this_cpu_runs_and_numpy_agree():
    rng = np.random.default_rng(3)
    n = 301  # not a multiple of any block size
    cols = [rng.uniform(0, 2, n), rng.uniform(0, 2, n), rng.uniform(-1, 1, n), rng.uniform(0.1, 10, n),
            rng.uniform(-1, 1, n), rng.uniform(-1, 1, n), rng.uniform(1, 300, n)]
    best = taylor.cpu_level()
    levels = taylor.LEVELS[taylor.LEVELS.index(best):]
    values = {level: taylor.evaluate(taylor.kernel(level), cols) for level in levels}
    values["numpy"] = taylor.evaluate(taylor.kernel("numpy"), cols)
    base = values["numpy"]
    for level, v in values.items():
        assert taylor.kernel(level).level == level
        np.testing.assert_allclose(v, base, rtol=1e-12, atol=1e-14, err_msg=level)
    if best != "x86-64-v4":  # a library above the CPU's level is refused, not loaded (it would crash)
        with pytest.raises(ValueError, match="at best"):
            taylor.kernel(taylor.LEVELS[taylor.LEVELS.index(best) - 1])


def test_a_case_does_not_depend_on_its_neighbours():
    # Lanes of a block take their own step counts (a done lane takes steps of length zero).
    k = taylor.kernel()
    case = (0.2, 0.5, 0.3, 0.7, -0.4, 0.9, 36.0)
    alone = run([case])[0]
    mixed = [(0.1, 0.1, 1.0, 5.0, 0.0, 0.0, 3000.0)] * 5 + [case] + [(2.0, 2.0, 0.0, 0.1, 1.0, 0.0, 1.0)] * 30
    assert run(mixed)[5] == alone
    big = [case] * (taylor.PARALLEL_MIN_CASES + 3 * k.lanes + 1)
    assert np.all(run(big) == alone) and np.all(run(big, parallel=False) == alone)


def test_inputs_of_length_one_are_read_with_stride_zero():
    n = 50
    tau1 = np.linspace(0.2, 8, n)
    shared = [np.array([0.1]), np.array([0.3]), np.array([1.0]), tau1, np.array([0.0]), np.array([0.0]),
              np.array([36.0])]
    full = [np.broadcast_to(a, (n,)).copy() for a in shared]
    k = taylor.kernel()
    assert np.array_equal(taylor.evaluate(k, shared), taylor.evaluate(k, full))
    assert taylor.evaluate(k, [np.zeros(0)] * 7).shape == (0,)


def test_too_long_a_flight_is_reported_with_its_index():
    for level in (None, "numpy"):
        cases = [(0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 36.0)] * 3 + [(0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1e8)]
        with pytest.raises(taylor.TooLong) as info:
            run(cases, level)
        assert info.value.index == 3
    k = taylor.kernel()
    assert k.step_count(1.0, 36.0) == math.ceil(float(rk.span_of(1.0, 36.0)) / 5.0)
    assert k.step_count(1.0, 1e8) > k.max_steps and k.step_count(-1.0, 36.0) == -1


def test_cpu_level_from_flags():
    v2 = {"cx16", "lahf_lm", "popcnt", "sse4_1", "sse4_2", "ssse3"}
    v3 = v2 | {"avx", "avx2", "bmi1", "bmi2", "f16c", "fma", "abm", "movbe", "xsave"}
    assert taylor.cpu_level(set()) == "generic"
    assert taylor.cpu_level(v2) == "x86-64-v2"
    assert taylor.cpu_level(v3) == "x86-64-v3"
    assert taylor.cpu_level(v3 - {"fma"}) == "x86-64-v2"
    assert taylor.cpu_level(v3 | {"avx512f", "avx512bw", "avx512cd", "avx512dq", "avx512vl"}) == "x86-64-v4"
    with pytest.raises(ValueError, match="unknown"):
        taylor.kernel("avx9000")


def test_without_a_compiler_the_numpy_kernel_runs_with_a_notice(monkeypatch, tmp_path, capsys):
    monkeypatch.setenv("ROCKET_SYM_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(disk, "find_compiler", lambda: None)
    taylor.kernel.cache_clear()
    taylor._notice.cache_clear()
    try:
        k = taylor.kernel()
        assert k.level == "numpy" and not k.compiled
        assert "NumPy Taylor integrator" in capsys.readouterr().err
        value = run([(0.05, 0.0, 0.0, 1.0, 1.0, 0.0, 36.0)])
        assert round(float(value[0]), 3) == 0.332  # Table 2
    finally:
        taylor.kernel.cache_clear()


def test_sensitivities_agree_with_finite_differences_and_the_casadi_ad():
    from rocket_sym.numeric.api import sensitivities as rk8_sensitivities

    rng = np.random.default_rng(11)
    n = 40
    cols = [rng.uniform(0.05, 1.9, n), rng.uniform(0.05, 1.9, n), rng.uniform(-1, 1, n),
            10 ** rng.uniform(-0.9, 0.9, n), rng.uniform(-1, 1, n), rng.uniform(-1, 1, n), rng.uniform(2, 60, n)]
    k = taylor.kernel()
    s = taylor.evaluate(k, cols, kind="sensitivities")
    assert np.array_equal(s[0], taylor.evaluate(k, cols))  # the value is the drift_ratio kernel's, exactly
    for row, name in zip(s[1:], ("tau1", "K", "J", "B")):
        i = NAMES.index(name)
        step = 1e-5 * np.maximum(1.0, np.abs(cols[i]))
        plus, minus = list(cols), list(cols)
        plus[i], minus[i] = cols[i] + step, cols[i] - step
        fd = (taylor.evaluate(k, plus) - taylor.evaluate(k, minus)) / (2 * step)
        scale = np.abs(row) + 1e-3
        assert np.max(np.abs(row - fd) / scale) < 1e-6, name
    ad = rk8_sensitivities(*cols)  # CasADi's forward AD through the RK8
    for row, other in zip(s, (ad.y_over_x, ad.d_tau1, ad.d_K, ad.d_J, ad.d_B)):
        assert np.max(np.abs(row - other) / (np.abs(other) + 1e-2)) < 1e-8
    numpy_rows = taylor.evaluate(taylor.kernel("numpy"), cols, kind="sensitivities")
    np.testing.assert_allclose(numpy_rows, s, rtol=1e-12, atol=1e-13)


def test_the_kernels_check_refuses_what_validate_refuses_naming_the_same_field():
    # A plain batch (float64 arrays of one shape, Python floats) is checked inside the compiled kernel
    # (taylor.evaluate's bounds) instead of by validate; a refused value must still give validate's
    # message, wherever it sits (first case, a later block, the second thread's half of a large batch).
    from rocket_sym.errors import InputError
    from rocket_sym.numeric.api import _accepted, drift_ratio

    if not taylor.kernel().compiled:
        pytest.skip("no C compiler: the NumPy kernel has no check of its own")
    n = 2 * taylor.PARALLEL_MIN_CASES + 5
    base = {"K": np.full(n, 0.1), "J": np.full(n, 0.2), "B": np.ones(n), "tau1": np.full(n, 1.0),
            "theta1": np.zeros(n), "thetadot1": np.zeros(n), "length": np.full(n, 36.0)}
    bad_values = {"K": (2.0000001, -1e-300, np.nan), "J": (np.inf,), "B": (np.nan, -np.inf),
                  "tau1": (0.0999999, 10.000001, 0.0), "theta1": (np.inf,), "thetadot1": (np.nan,),
                  "length": (0.0, -1.0, np.inf)}
    for name, values in bad_values.items():
        for value in values:
            for index in (0, 17, n - 1):
                arrays = {k: v.copy() for k, v in base.items()}
                arrays[name][index] = value
                with pytest.raises(InputError) as fast:
                    drift_ratio(**arrays)
                with pytest.raises(InputError) as general:  # lists: not a plain batch, validate alone
                    drift_ratio(**{k: v.tolist() for k, v in arrays.items()})
                assert str(fast.value) == str(general.value), (name, value, index)
                assert name in str(fast.value)
    # The closed ranges' ends are accepted, by both paths alike.
    edges = {k: v[:4].copy() for k, v in base.items()}
    edges["K"][:] = (0.0, 2.0, 0.0, 2.0)
    edges["J"][:] = (2.0, 0.0, 0.0, 2.0)
    edges["tau1"][:] = (0.1, 10.0, 0.1, 10.0)
    assert np.array_equal(drift_ratio(**edges), drift_ratio(**{k: v.tolist() for k, v in edges.items()}))
    # The index the kernel reports is the first refused case.
    cols = [np.ascontiguousarray(base[k]) for k in NAMES]
    cols[3] = cols[3].copy()
    for bad, first in (([3000, 8000], 3000), ([8000], 8000), ([700, 701], 700)):
        cols[3][:] = 1.0
        cols[3][bad] = 20.0
        with pytest.raises(taylor.Invalid) as err:
            taylor.evaluate(taylor.kernel(), cols, bounds=_accepted())
        assert err.value.index == first


def test_plain_and_general_inputs_give_identical_results():
    from rocket_sym.numeric.api import drift_ratio, sensitivities

    a = case_arrays(report_cases())
    plain = drift_ratio(**a)
    general = drift_ratio(**{k: v.tolist() for k, v in a.items()})  # through validate
    assert np.array_equal(plain, general)
    assert drift_ratio(0.05, 0.0, 0.0, 1.0, 1.0) == drift_ratio(0.05, 0, 0, [1.0], theta1=1)[0]
    s_plain, s_general = sensitivities(**a), sensitivities(**{k: v.tolist() for k, v in a.items()})
    assert all(np.array_equal(getattr(s_plain, f), getattr(s_general, f)) for f in ("y_over_x", "d_K", "d_tau1"))
