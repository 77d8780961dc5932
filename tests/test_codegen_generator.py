"""The model generator: any registered first-order system gets the cached compiled batch integrator.

A toy model (three states, two parameters, exact solution known) is registered the way
``docs/architecture.md`` says and integrated through the same ``advance`` and ``sample`` as the planar
model; the planar model's segmented flights equal its whole flights.
"""

import math

import numpy as np
import pytest
import sympy as sp

from rocket_sym.codegen import models
from rocket_sym.codegen.models import Bound, Model
from rocket_sym.codegen.scheme import STEP_RULE
from rocket_sym.errors import InputError
from rocket_sym.numeric.advance import advance, names, sample
from rocket_sym.symbolic.dimensionless import first_order_system
from rocket_sym.symbolic.system import FirstOrderSystem

PLANAR_STATE = ("y", "ydot", "theta", "thetadot")


@pytest.fixture
def toy(monkeypatch):
    monkeypatch.setitem(models.MODELS, "toy_oscillator", Model(
        system="toy_models:oscillator", steps=STEP_RULE,
        bounds={"a": Bound(0.0, 4.0, "a < 0 makes u grow", "the step rule is measured up to a = 4")},
        readouts={}))
    return "toy_oscillator"


def _exact(a, b, tau_s, u0, v0, w0, distance):
    tau_e = np.sqrt(tau_s**2 + 2 * distance)
    s, r = tau_e - tau_s, np.sqrt(a)
    return {"tau": tau_e, "u": u0 * np.cos(r * s) + v0 * np.sin(r * s) / r,
            "v": -u0 * r * np.sin(r * s) + v0 * np.cos(r * s), "c": w0 * np.exp(-b * s)}


def test_toy_model_is_integrated_to_1e_9_of_its_exact_solution(toy):
    rng = np.random.default_rng(3)
    n = 200
    a, b = rng.uniform(0.1, 4.0, n), rng.uniform(0.0, 0.5, n)
    tau_s, distance = 10 ** rng.uniform(-1, 1, n), rng.choice([1.0, 36.0, 200.0], n)
    u0, v0, w0 = rng.uniform(-1, 1, (3, n))
    got = advance(toy, {"a": a, "b": b}, tau_s, {"u": u0, "v": v0, "c": w0}, distance)
    expected = _exact(a, b, tau_s, u0, v0, w0, distance)
    assert sorted(got) == ["c", "tau", "u", "v"]
    np.testing.assert_allclose(got["tau"], expected["tau"], rtol=1e-14)
    for name in ("u", "v", "c"):
        error = np.abs(got[name] - expected[name]).max()
        assert error < 1e-9, f"{name}: max abs error {error:.2e}"


def test_toy_model_names_broadcasting_and_sample(toy):
    assert names(toy) == (("a", "b"), ("u", "v", "c"))
    got = advance(toy, {"a": [[1.0], [2.0]], "b": 0.1}, 1.0, {"u": 1.0, "v": 0.0, "c": [1.0, 2.0, 3.0]}, 5.0)
    assert got["u"].shape == (2, 3) and got["c"].shape == (2, 3)
    flight = sample(toy, {"a": 1.0, "b": 0.1}, 1.0, {"u": 1.0, "v": 0.0, "c": 1.0}, 5.0, points=11)
    assert flight["distance"][0] == 0.0 and flight["distance"][-1] == pytest.approx(5.0, rel=1e-14)
    expected = _exact(1.0, 0.1, 1.0, 1.0, 0.0, 1.0, flight["distance"])
    np.testing.assert_allclose(flight["u"], expected["u"], atol=1e-10)


def test_toy_model_bounds_and_names_are_checked(toy):
    good = dict(parameters={"a": 1.0, "b": 0.0}, tau_start=1.0, state={"u": 1.0, "v": 0.0, "c": 1.0}, distance=1.0)
    with pytest.raises(InputError, match=r"a must be <= 4: the step rule is measured up to a = 4, got 5.0"):
        advance(toy, **{**good, "parameters": {"a": 5.0, "b": 0.0}})
    with pytest.raises(InputError, match="state of model toy_oscillator are u, v, c; missing c; unknown q"):
        advance(toy, **{**good, "state": {"u": 1.0, "v": 0.0, "q": 1.0}})
    with pytest.raises(InputError, match="tau_start must be > 0"):
        advance(toy, **{**good, "tau_start": 0.0})
    with pytest.raises(InputError, match="distance must be >= 0"):
        advance(toy, **{**good, "distance": -1.0})
    with pytest.raises(InputError, match="model must be one of"):
        advance("no_such_model", **good)


def test_factory_must_return_its_registered_name(monkeypatch):
    monkeypatch.setitem(models.MODELS, "toy_misnamed", Model(system="toy_models:misnamed", steps=STEP_RULE,
                                                             bounds={}, readouts={}))
    with pytest.raises(ValueError, match="returned the system 'something_else'"):
        models.model_system("toy_misnamed")


def test_toy_factory_source_enters_the_cache_key(toy):
    (path,) = models.source_files(toy)
    assert path.name == "toy_models.py"
    assert [p.name for p in models.source_files("planar")] == ["dimensionless.py", "planar.py", "planar.py"]


def test_planar_flight_in_two_segments_equals_the_whole_flight():
    rng = np.random.default_rng(5)
    n = 50
    p = {"K": rng.uniform(0, 0.2, n), "J": rng.uniform(0, 0.5, n), "B": rng.uniform(-1, 1, n)}
    start = {"y": np.zeros(n), "ydot": np.zeros(n), "theta": rng.uniform(-1, 1, n), "thetadot": rng.uniform(-1, 1, n)}
    tau1, window = rng.uniform(0.3, 3, n), rng.uniform(0.5, 10, n)
    first = advance("planar", p, tau1, start, window)
    second = advance("planar", p, first["tau"], {k: first[k] for k in PLANAR_STATE}, 36.0 - window)
    whole = advance("planar", p, tau1, start, 36.0)
    np.testing.assert_allclose(first["tau"] ** 2 / 2 - tau1**2 / 2, window, rtol=1e-13)
    np.testing.assert_allclose(second["tau"], whole["tau"], rtol=1e-13)
    scale = np.abs(whole["y"]) + 1.0
    assert (np.abs(second["y"] - whole["y"]) / scale).max() < 1e-9


def test_planar_advance_equals_drift_ratio_bit_for_bit():
    from rocket_sym import drift_ratio
    from rocket_sym.numeric.api import rk8_drift_ratio

    end = advance("planar", {"K": 0.2, "J": 0.1, "B": 1.0}, 2.0, dict.fromkeys(PLANAR_STATE, 0.0), 36.0)
    # advance is the RK8, bit for bit; drift_ratio is the Taylor kernel, within the integrators' errors.
    assert end["y"] / 36.0 == rk8_drift_ratio(0.2, 0.1, 1.0, 2.0)
    assert end["y"] / 36.0 == pytest.approx(drift_ratio(0.2, 0.1, 1.0, 2.0), rel=1e-9)


def test_first_order_system_rules_are_checked():
    tau, y, v, k = sp.symbols("tau y v k")
    with pytest.raises(ValueError, match="2 right-hand sides for 1 states"):
        FirstOrderSystem("m", tau, (y,), (), (y, y), tau**2 / 2)
    with pytest.raises(ValueError, match="distinct Python identifiers"):
        FirstOrderSystem("m", tau, (y, sp.Symbol("y")), (), (y, y), tau**2 / 2)
    with pytest.raises(ValueError, match="x must be a function of tau alone"):
        FirstOrderSystem("m", tau, (y,), (k,), (k * y,), tau**2 / 2 + k)
    with pytest.raises(ValueError, match="derivative or a function of tau"):
        FirstOrderSystem("m", tau, (y,), (), (sp.Function("f")(tau),), tau**2 / 2)
    with pytest.raises(ValueError, match="distance is reserved"):
        FirstOrderSystem("m", tau, (y,), (sp.Symbol("distance"),), (y,), tau**2 / 2)
    with pytest.raises(ValueError, match="Python identifier"):
        FirstOrderSystem("two words", tau, (y,), (), (y,), tau**2 / 2)


def test_planar_model_is_registered_in_the_contract_form():
    system = first_order_system()
    assert isinstance(system, FirstOrderSystem) and system.name == "planar"
    assert system.state_names == PLANAR_STATE and system.parameter_names == ("K", "J", "B")
    assert sp.simplify(system.x - system.independent**2 / 2) == 0  # (20)
    assert math.isclose(float(system.x.subs(system.independent, 2)), 2.0)
