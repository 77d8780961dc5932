"""Monte Carlo: the linear budget within sampling error, exact order-independent reduction, Sobol indices,
bounded memory, CEP."""

import dataclasses
import math
import tomllib
import tracemalloc
from importlib.resources import files

import numpy as np
import pytest

from rocket_sym.numeric import montecarlo as mc
from rocket_sym.numeric.linear_budget import Budget, cep_of_normal, linear_budget
from rocket_sym.numeric.rocket import load_rocket, rocket_from_dict
from rocket_sym.numeric.sampling import Factor, build_model

DATA = files("rocket_sym.data")


def _small_gaussian_rocket():
    """The generic rocket with only small normal disturbances (no off-axis ring, no thrust offset)."""
    data = tomllib.loads((DATA / "generic.toml").read_text(encoding="utf-8"))
    del data["rocket"]["thrust_offset"]
    data["disturbances"].update(weight_factor_variation=0.01, aircraft_speed_variation=0.005,
                                air_density_variation=0.01, launch_speed_variation=0.01)
    data["uncertainty"] = {"rocket": {"mass": "0.5 %", "thrust": "1 %", "CM_alpha": "1 %"}}
    return rocket_from_dict(data)


def test_monte_carlo_sigma_matches_the_linear_budget_within_sampling_error():
    # The bound: the standard deviation of a sample standard deviation of N normal values is σ/√(2N),
    # that of a mean σ/√N.  With 1 % variations the second-order terms are ~1e-4 of σ, far below.
    model = build_model(_small_gaussian_rocket())
    budget = linear_budget(model)
    n = 40000
    result = mc.run(mc.make_plan(model, n, seed=3, sobol_samples=0, budget=budget), budget=budget)
    expected = np.sqrt(np.diag(budget.covariance))
    for plane in range(2):
        bound = 4 * expected[plane] / math.sqrt(2 * n)
        assert abs(result.sigma[plane] - expected[plane]) < bound, (plane, result.sigma, expected, bound)
        assert abs(result.mean[plane] - budget.mean[plane]) < 4 * expected[plane] / math.sqrt(n)
    assert abs(result.dispersion - budget.dispersion) < 4 * budget.dispersion / math.sqrt(2 * n)
    # CEP from the histogram against the normal CEP of the sample covariance (an independent quadrature).
    assert result.cep() == pytest.approx(cep_of_normal(result.covariance), rel=0.02)
    assert result.fraction_inside(0.95) == pytest.approx(0.95, abs=0.005)
    # normal samples: skewness 0, kurtosis 3, and the error of the dispersion from the fourth moments equals
    # the normal formula, Var(D) = (σ_u⁴ + σ_w⁴)/(8 N D²)
    for plane in result.shape().values():
        assert abs(plane["skewness"]) < 4 * math.sqrt(6 / n) and abs(plane["kurtosis"] - 3) < 4 * math.sqrt(24 / n)
    s_u, s_w = expected
    normal = math.sqrt((s_u**4 + s_w**4) / (8 * n * budget.dispersion**2))
    assert result.error_of_dispersion() == pytest.approx(normal, rel=0.1)


def test_budget_terms_equal_assess_for_each_source_alone():
    from rocket_sym.numeric.assessment import assess

    rocket = load_rocket(DATA / "generic.toml")
    budget = linear_budget(build_model(rocket))
    errors = {e.id: e for e in assess(rocket).errors}
    wc = errors["weathercocking_dispersion"].inputs
    got = budget.contributions
    assert abs(got["disturbances.weight_factor_variation"][1]) == pytest.approx(wc["mils_from_dW_over_W"],
                                                                                 rel=1e-6)
    assert abs(got["disturbances.aircraft_speed_variation"][1]) == pytest.approx(
        wc["mils_from_dV_A_over_V_A"], rel=1e-6)
    # the sources assess's total takes, as assess prints them: the gust as it acts, the two-plane rolled error
    assert got["disturbances.gust_speed"][0] == pytest.approx(errors["gust_dispersion_window"].mils, rel=1e-12)
    assert budget.off_axis_mils == pytest.approx(errors["off_axis_thrust_rolled"].mils, rel=1e-12)
    assert errors["off_axis_thrust_rolled"].mils == pytest.approx(1.86, abs=0.005)  # not the heuristic's 0.98
    # weathercocking below the pointing direction; the cross flow as it acts, against the (upward) flow
    assert errors["cross_flow_deviation_window"].inputs["direction"] == "against the flow"
    assert budget.mean[1] == pytest.approx(-errors["weathercocking_deviation"].mils
                                           - errors["cross_flow_deviation_window"].mils, rel=1e-12)
    assert round(errors["cross_flow_deviation_window"].mils, 1) == 12.3


def test_launch_speed_variation_is_the_window_and_the_weathercocking_together():
    # assess's windowed cross-flow dispersion varies the cross flow alone with V₁ (e_V,w); τ₁ ∝ V₁ moves the
    # weathercocking's y/x too.  The budget's derivative is both: checked against the integrator's own
    # sensitivity d(y/x)/dτ₁ of the θ₁ = 1 case and assess's signed windowed deviation times e_V,w.
    from rocket_sym.numeric.api import sensitivities
    from rocket_sym.numeric.assessment import assess

    rocket = load_rocket(DATA / "generic.toml")
    a = assess(rocket)
    window = {e.id: e for e in a.errors}["cross_flow_dispersion_window"]
    p, d = a.parameters, rocket.disturbances
    slope = float(sensitivities(p.K, p.J, 0.0, p.tau1, theta1=1.0).d_tau1)
    weathercocking = 1000 * d.aircraft_angle_of_attack * p.tau1 * slope
    signed_deviation = -{e.id: e for e in a.errors}["cross_flow_deviation_window"].mils  # against the flow
    cross_flow = signed_deviation * window.inputs["e_V_w"]
    expected = d.launch_speed_variation * (weathercocking + cross_flow)
    total = linear_budget(build_model(rocket)).contributions["disturbances.launch_speed_variation"][1]
    assert total == pytest.approx(expected, rel=1e-4)
    assert abs(total) > abs(window.mils)  # the two move the same way here


class _Toy:
    """u = z1 + 2 z2, w = z1 z3: V = 6, S = (1/6, 4/6, 0), S_T = (2/6, 4/6, 1/6)."""

    factors = (Factor("z1", "normal", 1.0), Factor("z2", "normal", 1.0), Factor("z3", "normal", 1.0))
    columns = 3

    def slices(self):
        return {"z1": slice(0, 1), "z2": slice(1, 2), "z3": slice(2, 3)}

    def draw(self, rng, n):
        return rng.standard_normal((3, n))

    def impact(self, v, first_index=0):
        return v[0] + 2 * v[1], v[0] * v[2]


def test_sobol_estimators_on_a_function_with_known_indices():
    budget = Budget(np.zeros(2), np.diag([5.0, 1.0]), {}, {}, 0.0, 0.0)
    plan = mc.make_plan(_Toy(), 60000, seed=11, sobol_samples=60000, budget=budget)
    sobol = mc.run(plan, budget=budget).sobol
    expected = {"z1": (1 / 6, 2 / 6), "z2": (4 / 6, 4 / 6), "z3": (0.0, 1 / 6)}
    for name, (first, total) in expected.items():
        assert sobol[name]["first_order"] == pytest.approx(first, abs=0.03), name
        assert sobol[name]["total"] == pytest.approx(total, abs=0.03), name


def test_the_sobol_standard_errors_match_the_spread_over_seeds():
    # 40 independent runs of 2000 base samples: the spread of each estimate over the runs must be what the
    # runs' own standard errors say (within the chi-square scatter of 40 runs and the variance's own error).
    budget = Budget(np.zeros(2), np.diag([5.0, 1.0]), {}, {}, 0.0, 0.0)
    runs = [mc.run(mc.make_plan(_Toy(), 2000, seed=seed, sobol_samples=2000, budget=budget), budget=budget).sobol
            for seed in range(40)]
    for name in ("z1", "z2", "z3"):
        for key in ("first_order", "total"):
            spread = np.std([r[name][key] for r in runs], ddof=1)
            stated = np.mean([r[name][key + "_error"] for r in runs])
            assert 0.6 < spread / stated < 1.6, (name, key, spread, stated)


def _plan(samples=3 * 2048, sobol=1000):
    model = build_model(load_rocket(DATA / "generic.toml"))
    return dataclasses.replace(mc.make_plan(model, samples, seed=9, sobol_samples=sobol), chunk=2048)


def _same(a, b):
    assert np.array_equal(a.mean, b.mean) and np.array_equal(a.covariance, b.covariance)
    assert np.array_equal(a.histogram, b.histogram) and a.cep() == b.cep() and a.sobol == b.sobol


def test_serial_threads_and_any_order_of_reduction_are_bit_identical():
    plan = _plan()
    serial = mc.run(plan)
    _same(serial, mc.run(plan, backend="threads", workers=2))
    chunks = [mc.run_chunk(plan, i) for i in range(plan.chunks)]
    reducer = mc.Reducer(plan)
    for chunk in reversed(chunks):
        reducer.add(chunk)
    _same(serial, reducer.result(serial.budget))
    with pytest.raises(ValueError, match="twice"):
        reducer.add(chunks[0])


def test_a_sample_depends_on_its_seed_and_index_only():
    plan = _plan(sobol=0)
    longer = dataclasses.replace(plan, samples=5 * 2048)
    a, b = mc.run_chunk(plan, 1), mc.run_chunk(longer, 1)
    assert a.sums == b.sums
    other = mc.run_chunk(dataclasses.replace(plan, seed=10), 1)
    assert other.sums != a.sums
    children = np.random.SeedSequence(9).spawn(3)
    assert all(np.array_equal(mc.chunk_seed(9, i).generate_state(4), c.generate_state(4))
               for i, c in enumerate(children))


def test_memory_per_chunk_does_not_grow_with_the_number_of_samples():
    # 1e8 samples are 48829 chunks of 2048; computing one (the last, a full one, or the first with its Sobol sums)
    # needs the same memory as for a run of 1e5.  Nothing of size `samples` is ever allocated.
    small = _plan(samples=100_000, sobol=0)
    huge = dataclasses.replace(small, samples=100_000_000)
    assert huge.chunks == 48829
    peaks = []
    for plan, index in ((small, 3), (huge, 3), (huge, huge.chunks - 1)):
        tracemalloc.start()
        result = mc.run_chunk(plan, index)
        peaks.append(tracemalloc.get_traced_memory()[1])
        tracemalloc.stop()
        assert result.histogram.size == mc.BINS**2 and result.scatter is None
    assert peaks[1] < 1.1 * peaks[0] + 1e5 and peaks[2] < 1.1 * peaks[0] + 1e5
    assert max(peaks) < 50e6  # a few MB per chunk of 2048
    reducer = mc.Reducer(huge)
    reducer.add(mc.run_chunk(huge, 5))
    assert sum(np.asarray(v).nbytes for v in vars(reducer).values() if isinstance(v, np.ndarray)) \
        == mc.BINS**2 * 8


def test_cep_of_normal_against_the_median_of_many_samples():
    rng = np.random.default_rng(2)
    for s1, s2 in ((1.0, 1.0), (4.6, 0.9), (2.0, 1e-12)):
        x, y = rng.normal(0, s1, 400_000), rng.normal(0, s2, 400_000)
        assert cep_of_normal(np.diag([s1**2, s2**2])) == pytest.approx(np.median(np.hypot(x, y)), rel=5e-3)


@pytest.fixture(scope="module")
def chunked():
    plan = _plan(samples=6 * 2048 - 100, sobol=2500)
    return plan, [mc.run_chunk(plan, i) for i in range(plan.chunks)], mc.run(plan)


from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402


@settings(max_examples=25, deadline=None)
@given(order=st.permutations(range(6)))
def test_any_order_of_the_chunks_gives_the_same_bits(chunked, order):
    plan, chunks, serial = chunked
    reducer = mc.Reducer(plan)
    for i in order:
        reducer.add(chunks[i])
    _same(serial, reducer.result(serial.budget))


def test_a_missing_chunk_is_refused(chunked):
    plan, chunks, serial = chunked
    reducer = mc.Reducer(plan)
    for chunk in chunks[:-1]:
        reducer.add(chunk)
    with pytest.raises(ValueError, match="5 of 6 chunks"):
        reducer.result(serial.budget)


def test_moments_from_the_power_sums_equal_numpy(chunked):
    plan, chunks, serial = chunked
    u, w = plan.model.impact(np.concatenate([plan.model.draw(np.random.default_rng(
        mc.chunk_seed(plan.seed, i).spawn(2)[0]), c.n) for i, c in enumerate(chunks)], axis=1))
    assert np.allclose(serial.mean, [u.mean(), w.mean()], rtol=1e-12, atol=1e-12)
    for plane, x in (("horizontal", u), ("vertical", w)):
        d = x - x.mean()
        m = serial.moments[plane]
        assert m["m2"] == pytest.approx(np.mean(d**2), rel=1e-9)
        assert m["m3"] == pytest.approx(np.mean(d**3), rel=1e-6, abs=1e-9 * np.mean(d**2) ** 1.5)
        assert m["m4"] == pytest.approx(np.mean(d**4), rel=1e-9)
    assert serial.moments["uuww"] == pytest.approx(np.mean((u - u.mean())**2 * (w - w.mean())**2), rel=1e-9)
    assert serial.shape()["vertical"]["skewness"] < -0.1  # α_A ∝ 1/V_A²: a longer tail below


def test_progress_bar_on_stderr(capsys):
    mc.run(_plan(samples=2 * 2048, sobol=0), progress=True)
    err = capsys.readouterr().err
    assert "2/2 chunks" in err and err.endswith("\n")


def test_every_role_of_the_budget_is_a_source_of_assess():
    # A renamed or removed record would silently drop out of the budget: refuse that here.
    from rocket_sym.numeric.error_sources import SOURCES
    from rocket_sym.numeric.linear_budget import ROLES

    ids = {s.id for s in SOURCES}
    assert set(ROLES) <= ids, set(ROLES) - ids
    kinds = {s.id: s.kind for s in SOURCES}
    assert {kinds[k] for k in ("weathercocking_deviation", "cross_flow_deviation", "yaw_rate_deviation")} \
        == {"deviation"}
