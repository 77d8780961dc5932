"""The structure-of-arrays RK8 kernel of the fuller model against the CasADi RK8 it replaces.

Same scheme, same step counts: the two agree to rounding.  "Agree to 1e-12" is measured against each
output's size over the batch (a state near zero at the end of one flight has no relative digits to keep).
"""

import math
from importlib.resources import files

import numpy as np
import pytest

from rocket_sym.codegen import cache as disk
from rocket_sym.numeric import advance as generic
from rocket_sym.numeric import rk8_kernel
from rocket_sym.numeric.full import PARAMETER_NAMES, integrate
from rocket_sym.numeric.full_rocket import full_model_of
from rocket_sym.numeric.parameters import rocket_parameters
from rocket_sym.numeric.rocket import load_rocket

needs_compiler = pytest.mark.skipif(disk.find_compiler() is None, reason="needs a C compiler")


def _rocket(name):
    rocket = load_rocket(files("rocket_sym.data") / name)
    model, _ = full_model_of(rocket)
    return rocket, model, 36 * rocket_parameters(rocket).lambda_m / (2 * math.pi)


def _scaled_difference(a, b):
    """max |a - b| / max |b| over the batch, per output."""
    return {k: float(np.max(np.abs(np.asarray(a[k]) - np.asarray(b[k]))) / max(np.max(np.abs(b[k])), 1e-300))
            for k in b}


def _piece(n, seed):
    """One piece of powered flight of the generic rocket for n cases: parameters and states vary."""
    _, model, _ = _rocket("generic.toml")
    rng = np.random.default_rng(seed)
    names, states = generic.names("full")
    base = dict(zip(PARAMETER_NAMES, model.vector()))
    params = {k: base.get(k, 0.0) for k in names}
    params.update(epsilon=rng.uniform(-1e-3, 1e-3, n), C_D=rng.uniform(0.2, 0.5, n), dC_N_dMa=rng.uniform(-1, 1, n),
                  T0=base["T"], mu0=base["eta"] * base["T"], T1=-50.0, mu1=-0.02, omega_s=40.0)
    state = dict(downrange=rng.uniform(0, 50, n), y=rng.uniform(-1, 1, n), vx=rng.uniform(100, 300, n),
                 vy=rng.uniform(-5, 5, n), theta=rng.uniform(-0.05, 0.05, n), q=rng.uniform(-1, 1, n),
                 m=np.full(n, base["M"]))
    tau_start = rng.uniform(1.0, 20.0, n)
    distance = rng.uniform(1.0, 60.0, n)  # several groups of step counts
    return params, tau_start, state, distance


@needs_compiler
def test_kernel_agrees_with_casadi_advance_to_1e_12():
    params, tau_start, state, distance = _piece(300, 1)
    fast = rk8_kernel.advance("full", params, tau_start, state, distance)
    slow = generic.advance("full", params, tau_start, state, distance)
    counts = {n for n, _ in generic.step_groups("full", tau_start, distance)}
    assert len(counts) > 1  # more than one group of step counts
    worst = _scaled_difference(fast, slow)
    assert max(worst.values()) < 1e-12, worst
    assert rk8_kernel.kernel("full") is not None


@needs_compiler
def test_kernel_reads_shared_values_with_stride_zero():
    params, tau_start, state, distance = _piece(37, 2)  # not a multiple of the lanes
    k = rk8_kernel.kernel("full")
    names, states = generic.names("full")
    n_steps = 64.0
    columns = [np.atleast_1d(np.asarray(params[p], float)) for p in names] + [tau_start]
    columns += [state[s] for s in states] + [distance, np.array([n_steps])]
    shared = k.evaluate(columns)
    spread = k.evaluate([np.broadcast_to(c, (37,)).copy() for c in columns])
    assert np.array_equal(shared, spread)
    one = k.evaluate([c[5:6] if c.size > 1 else c for c in columns])  # a case alone: same bits as in a block
    assert np.array_equal(one[:, 0], shared[:, 5])


@needs_compiler
@pytest.mark.parametrize("rocket", ["generic.toml", "generic-mach.toml"])
def test_fuller_flights_agree_with_the_casadi_path(rocket, monkeypatch):
    rocket, model, X = _rocket(rocket)
    rng = np.random.default_rng(3)
    theta1, rate = rng.uniform(-0.05, 0.05, 40), rng.uniform(-1.0, 1.0, 40)
    fast = integrate(model, rocket.launch.speed, theta1, rate, end=("range", X)).to_dict()
    monkeypatch.setattr(rk8_kernel, "kernel", lambda model: None)
    slow = integrate(model, rocket.launch.speed, theta1, rate, end=("range", X)).to_dict()
    worst = _scaled_difference({k: fast[k] for k in "t x y vx vy theta q m".split()},
                               {k: slow[k] for k in "t x y vx vy theta q m".split()})
    # Through Mach tables each crossing is located to MACH_TOLERANCE = 1e-12 in Ma (regula falsi on
    # the time), so the two paths may stop a piece a few 1e-13 s apart; without tables the scheme alone.
    assert max(worst.values()) < (1e-11 if model.has_mach_tables() else 1e-12), worst


def test_without_a_compiler_the_casadi_path_runs_with_a_notice(monkeypatch, tmp_path, capsys):
    params, tau_start, state, distance = _piece(20, 4)
    monkeypatch.setattr(rk8_kernel, "_entry", lambda model: tmp_path)  # an empty cache entry
    monkeypatch.setattr(disk, "find_compiler", lambda: None)
    rk8_kernel.kernel.cache_clear()
    rk8_kernel._notice.cache_clear()
    try:
        assert rk8_kernel.kernel("full") is None
        fallback = rk8_kernel.advance("full", params, tau_start, state, distance)
    finally:
        rk8_kernel.kernel.cache_clear()
    assert "using CasADi's integrator" in capsys.readouterr().err
    casadi = generic.advance("full", params, tau_start, state, distance)
    assert all(np.array_equal(fallback[k], casadi[k]) for k in casadi)


@needs_compiler
def test_kernel_refuses_bad_input_as_advance_does():
    params, tau_start, state, distance = _piece(5, 5)
    state["vx"] = np.array([1.0, np.nan, 1.0, 1.0, 1.0])
    with pytest.raises(Exception, match="vx must be finite"):
        rk8_kernel.advance("full", params, tau_start, state, distance)
    with pytest.raises(ValueError, match="unknown instruction-set level"):
        rk8_kernel.kernel("full", "x86-64-v9")


def test_generated_source_names_its_inputs_and_vectorises_only_what_it_calls():
    from rocket_sym.codegen.models import model_system
    from rocket_sym.codegen.rk8_c import kernel_signature, kernel_source

    full = model_system("full")
    text = kernel_source(full, "rs_full_", vector_functions=("sin", "cos", "atan", "exp"))
    assert "Inputs: " + ", ".join(kernel_signature(full)[0]) + "." in text
    assert "double atan(double) __attribute__((const, simd" in text and "double exp(" not in text
    assert "#pragma" not in text
    planar = kernel_source(model_system("planar"), "rs_planar_", vector_functions=("sin", "cos"))
    assert "simd" not in planar
    # Subexpressions of the parameters alone are computed once per case, outside the step loop.
    setup, steps = text.split("for (step_ = 0.0;")
    assert "sin(delta)" in setup and "sin(delta)" not in steps


@needs_compiler
def test_the_plain_build_agrees_too():
    """The library of the lowest level, built without vector math (the build where libmvec is missing)."""
    params, tau_start, state, distance = _piece(50, 6)
    k = rk8_kernel.kernel("full", "generic")
    assert (k.level, k.vector_math) == ("generic", False)
    fast = generic.advance_with("full", params, tau_start, state, distance,
                                lambda n_steps, columns: k.evaluate([*columns, np.array([float(n_steps)])]))
    worst = _scaled_difference(fast, generic.advance("full", params, tau_start, state, distance))
    assert max(worst.values()) < 1e-12, worst


@needs_compiler
def test_a_column_of_the_wrong_length_is_refused_not_read_past_its_end():
    params, tau_start, state, distance = _piece(16, 6)
    k = rk8_kernel.kernel("full")
    names, states = generic.names("full")
    columns = [np.atleast_1d(np.asarray(params[p], float)) for p in names] + [tau_start]
    columns += [state[s] for s in states] + [distance, np.array([8.0])]
    columns[names.index("C_D")] = columns[names.index("C_D")][:3]
    with pytest.raises(ValueError, match=r"has 3 values; every column must have 16 \(the batch\) or 1"):
        k.evaluate(columns)


@needs_compiler
def test_a_failing_compiler_costs_one_source_generation_not_one_per_build(monkeypatch, tmp_path, capsys):
    # Found by review: with CC=/bin/false the source was generated through SymPy for each of 7 builds.
    calls = []
    source = rk8_kernel._source.__wrapped__
    monkeypatch.setattr(rk8_kernel, "_entry", lambda model: tmp_path)
    monkeypatch.setattr(disk, "find_compiler", lambda: "/bin/false")
    monkeypatch.setattr(rk8_kernel, "_source", rk8_kernel.cache(lambda model: calls.append(model) or source(model)))
    rk8_kernel.kernel.cache_clear()
    rk8_kernel._notice.cache_clear()
    try:
        assert rk8_kernel.kernel("full") is None
    finally:
        rk8_kernel.kernel.cache_clear()
    assert calls == ["full"]
    assert "using CasADi's integrator" in capsys.readouterr().err
