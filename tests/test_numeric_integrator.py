"""The generated integrator's parts: RK8 order, change of variable, standalone C of drift_ratio."""

import math
import subprocess

import casadi
import numpy as np
import pytest

from rocket_sym.codegen import cache as disk
from rocket_sym.codegen.rhs import kinematics_functions
from rocket_sym.numeric import integrator as rk
from rocket_sym.numeric.api import drift_ratio
from rocket_sym.codegen.rk8 import dop853_tableau, rk8_step


def test_tableau_is_consistent():
    tab = dop853_tableau()
    assert sum(tab.b) == pytest.approx(1.0, abs=1e-14)
    for i, row in enumerate(tab.a):
        assert sum(row) == pytest.approx(tab.c[i], abs=1e-13)
        assert all(v == 0.0 for v in row[i:])


def test_rk8_has_order_8():
    t, z = casadi.SX.sym("t"), casadi.SX.sym("z")
    step = rk8_step(casadi.Function("f", [t, z], [-z * casadi.cos(t)]), 1)   # z = exp(-sin t)

    def error(n):
        h, value = 2.0 / n, 1.0
        for i in range(n):
            value = float(step(i * h, value, h))
        return abs(value - math.exp(-math.sin(2.0)))

    order = math.log2(error(8) / error(16))
    assert 7.3 < order < 9.5, order


def test_change_of_variable_round_trips():
    k = kinematics_functions()
    for tau in (0.01, 0.1, 1.0, 10.0, 100.0):
        assert float(k.tau_of_xi(k.xi_of_tau(tau))) == pytest.approx(tau, rel=1e-13)
        assert float(k.tau_of_x(k.x_of_tau(tau))) == pytest.approx(tau, rel=1e-13)
        assert float(k.dtau_dxi(tau)) == pytest.approx(1 / (tau + 2), rel=1e-14)


def test_step_counts_are_bucketed_multiples_of_the_chunk():
    spans = np.linspace(1, 5000, 400)
    steps = rk.steps_for_span(spans)
    assert np.all(steps % rk.CHUNK == 0) and np.all(steps >= rk.STEPS_PER_XI * spans)
    assert np.all(steps <= np.maximum(rk.MIN_STEPS, np.ceil(rk.STEPS_PER_XI * spans)) * 1.125 + rk.CHUNK)
    assert len(set(steps.tolist())) < 70


def test_step_density_is_lower_only_in_the_core_range_of_tau1():
    tau1 = np.array([0.1, rk.CORE_TAU1_MIN, 1.0, rk.CORE_TAU1_MAX, np.nextafter(rk.CORE_TAU1_MAX, 5.0), 10.0])
    core = np.array([False, True, True, True, False, False])
    assert rk.CORE_STEPS_PER_XI < rk.STEPS_PER_XI
    np.testing.assert_array_equal(rk.steps_per_xi(tau1), np.where(core, rk.CORE_STEPS_PER_XI, rk.STEPS_PER_XI))
    spans = rk.span_of(tau1, 36.0)
    steps = rk.steps_for_span(spans, tau1)
    assert np.all(steps >= rk.steps_per_xi(tau1) * spans) and np.all(steps % rk.CHUNK == 0)
    assert np.all(steps <= rk.steps_for_span(spans))  # never more than the density for any tau1
    assert np.all(steps[core] < rk.steps_for_span(spans[core]))
    assert rk.steps_for_span(float(spans[2]), 1.0) == rk.steps_for_span(spans, tau1)[2]  # scalars as arrays


def test_compose_rejects_bad_step_counts():
    with pytest.raises(ValueError, match="multiple"):
        rk.compose(rk.generated(), 10)


@pytest.mark.skipif(disk.find_compiler() is None, reason="needs a C compiler")
def test_standalone_c_of_drift_ratio_agrees(tmp_path):
    n_steps = rk.steps_for_span(rk.span_of(2.0, 36.0))
    f = rk.drift_ratio_function(n_steps)
    assert f.name_in() == list(rk.CASE_INPUTS) and f.name_out() == ["y_over_x"]
    generator = casadi.CodeGenerator("standalone", {"with_header": True})
    generator.add(f)
    generator.generate(str(tmp_path) + "/")
    library = tmp_path / "standalone.so"
    subprocess.run([disk.find_compiler(), "-O2", "-std=c99", "-fPIC", "-shared", str(tmp_path / "standalone.c"),
                    "-o", str(library), "-lm"], check=True)
    compiled = casadi.external("drift_ratio", str(library))
    args = (0.1, 0.18, 1.0, 2.0, 0.2, -0.1, 36.0)
    assert float(compiled(*args)) == pytest.approx(drift_ratio(*args), rel=1e-14)
