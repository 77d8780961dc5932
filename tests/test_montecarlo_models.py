"""Monte Carlo models: rolling and fuller flights per sample, bit-identical however run, against the linear one."""

import dataclasses
import tomllib
from importlib.resources import files

import numpy as np
import pytest

from rocket_sym.numeric import montecarlo as mc
from rocket_sym.numeric.flights import expansion_error
from rocket_sym.numeric.full_rocket import full_model_of, restore
from rocket_sym.numeric.linear_budget import Budget
from rocket_sym.numeric.rocket import load_rocket, rocket_from_dict
from rocket_sym.numeric.sampling import build_model

DATA = files("rocket_sym.data")


def _rocket(**disturbances):
    data = tomllib.loads((DATA / "generic.toml").read_text(encoding="utf-8"))
    for key, value in disturbances.items():
        if value is None:
            data["disturbances"].pop(key, None)
        else:
            data["disturbances"][key] = value
    return rocket_from_dict(data)


def _budget():
    """A stand-in budget (the histogram's grid only): these tests compare flights, not the budget."""
    return Budget(np.array([0.0, -44.0]), np.diag([4.0, 25.0]), {}, {}, 0.0, 0.0)


def _plan(model, samples, chunk):
    plan = mc.make_plan(model, samples, seed=5, sobol_samples=chunk // 2, budget=_budget())
    return dataclasses.replace(plan, chunk=chunk)


def _same(a, b):
    assert np.array_equal(a.mean, b.mean) and np.array_equal(a.covariance, b.covariance)
    assert np.array_equal(a.histogram, b.histogram) and a.sobol == b.sobol


@pytest.mark.parametrize("kind, samples, chunk", [("rolling", 48, 16), ("full", 12, 4)])
def test_rolling_and_full_are_bit_identical_serial_threads_and_in_any_order(kind, samples, chunk):
    plan = _plan(build_model(load_rocket(DATA / "generic.toml"), kind=kind), samples, chunk)
    budget = plan.budget
    serial = mc.run(plan, budget=budget)
    _same(serial, mc.run(plan, backend="threads", workers=2, budget=budget))
    reducer = mc.Reducer(plan)
    for i in reversed(range(plan.chunks)):
        reducer.add(mc.run_chunk(plan, i))
    _same(serial, reducer.result(budget))
    assert serial.plan.model.kind == kind and np.all(np.isfinite(serial.mean))


def test_rolling_at_zero_roll_is_the_linear_model():
    # Without roll the two-plane model is the planar one in each plane (σ = 0): the same samples agree to the
    # integrators' 1e-9 plus the linear model's expansions of the windowed flights (which it checks itself).
    rocket = _rocket(roll_rate=None)
    linear, rolling = build_model(rocket), build_model(rocket, kind="rolling")
    v = linear.draw(np.random.default_rng(2), 24)
    bound = max(expansion_error(linear, v).values()) + 1e-6
    for a, b in zip(linear.impact(v), rolling.impact(v)):
        assert np.max(np.abs(a - b)) < bound, (np.max(np.abs(a - b)), bound)
    assert 0 < bound < 0.1  # mils: the expansions are good to a small fraction of the 3.7 mils dispersion


def test_rolling_with_roll_is_the_linear_models_rolled_expansion_flown_exactly():
    # With 12 rev/s the off-axis thrust of each sample is the two-plane model's: exactly in --model rolling,
    # by the expansion of ρ(K, J, τ₁, ω̂) in --model linear; the unrolled planar error (39 mils) is far away.
    rocket = load_rocket(DATA / "generic.toml")
    linear, rolling = build_model(rocket), build_model(rocket, kind="rolling")
    v = linear.draw(np.random.default_rng(3), 16)
    bound = sum(expansion_error(linear, v).values()) + 1e-6
    u_l, w_l = linear.impact(v)
    u_r, w_r = rolling.impact(v)
    assert np.max(np.abs(u_l - u_r)) < bound and np.max(np.abs(w_l - w_r)) < bound
    # and the two-plane model's size, not the planar model's unrolled 39 mils
    planar = build_model(rocket, kind="linear")
    assert np.max(np.hypot(u_r - u_l, w_r - w_l)) < 0.05 and planar.extras["rolled"].value != 0


def test_full_with_the_reports_assumptions_restored_is_the_linear_model():
    # No drag, damping or gravity, constant mass and thrust throughout: the fuller model is the report's but
    # with exact angles and a fixed range (36 λ/2π of the nominal rocket, not of each sample).  Without the
    # windowed flows (the fuller model has no air-velocity forcing) and without roll the samples agree to
    # about 1 % of the deviation.
    rocket = _rocket(roll_rate=None, cross_flow_angle=None, cross_flow_distance=None, gust_speed=None,
                     gust_length=None)
    restored = restore(full_model_of(rocket)[0], "all")
    linear, full = build_model(rocket), build_model(rocket, kind="full", full_model=restored)
    assert full.extras["drop"] == 0.0  # no gravity: the undisturbed flight stays on the axis
    v = linear.draw(np.random.default_rng(4), 8)
    (u_l, w_l), (u_f, w_f) = linear.impact(v), full.impact(v)
    assert np.max(np.abs(w_f - w_l)) < 0.01 * np.max(np.abs(w_l)), (w_f, w_l)
    assert np.max(np.abs(u_f - u_l)) < 0.01 * np.max(np.abs(w_l)), (u_f, u_l)
    # and the rocket's own fuller model differs from it: gravity, drag, burnout act
    own = build_model(rocket, kind="full")
    assert own.extras["drop"] < 0 and np.max(np.abs(own.impact(v)[1] - w_l)) > 0.01 * np.max(np.abs(w_l))
