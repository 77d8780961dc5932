"""The generated standalone C solver against the Python API and CasADi's own evaluation.

``rocket-sym codegen --out DIR --targets solver`` is run through the command line, ``make -C DIR``
builds the library and ``drift_ratio`` with the system compiler at the Makefile's default flags
(``-O2 -std=c99``, no ``-march=native``), and the values are compared with

* ``rocket_sym.drift_ratio`` (one scalar case per call, so each uses its own step count): 1e-12
  relative, and bit for bit on x86-64;
* CasADi's virtual machine evaluating ``compose(generated(), n)`` (the same graph, not compiled).
"""

import math
import platform
import shutil
import subprocess

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from codegen_c_support import compile_program, make, run_lines

import rocket_sym
from rocket_sym.cli import main
from rocket_sym.errors import InputError
from rocket_sym.numeric import integrator
from rocket_sym.report.grid import case_arrays, report_cases

RTOL = 1e-12
X86_64 = platform.machine().lower() in {"x86_64", "amd64"}

_HARNESS = """#include <stdio.h>
#include "rs_rocket.h"
/* Lines "d K J B tau1 theta1 thetadot1 length" -> status and y/x; "s tau1 length" -> step count. */
int main(void)
{
    char kind[4];
    double v[7], y;
    int status;
    while (scanf("%3s", kind) == 1) {
        if (kind[0] == 's') {
            if (scanf("%lf %lf", &v[0], &v[1]) != 2) return 3;
            printf("%lld\\n", rs_drift_ratio_steps(v[0], v[1]));
        } else {
            if (scanf("%lf %lf %lf %lf %lf %lf %lf", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5], &v[6]) != 7)
                return 3;
            y = -12345.0;
            status = rs_drift_ratio(v[0], v[1], v[2], v[3], v[4], v[5], v[6], &y);
            printf("%d %.17g\\n", status, y);
        }
    }
    return 0;
}
"""


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    out = tmp_path_factory.mktemp("c_solver")
    assert main(["codegen", "--out", str(out), "--targets", "solver"]) == 0
    make(out)
    source = out / "harness.c"
    source.write_text(_HARNESS)
    harness = compile_program(source, out, "librs_rocket.a", out / "harness")
    return out, harness


def _cases():
    arrays = case_arrays(report_cases())
    grid = [tuple(float(arrays[n][i]) for n in integrator.CASE_INPUTS[:-1]) + (36.0,)
            for i in range(len(arrays["K"]))]
    rng = np.random.default_rng(6)
    # Few distinct lengths keep the number of step counts (one compiled kernel each in the cache) small.
    extra = [(float(rng.uniform(0, 0.3)), float(rng.uniform(0, 0.6)), float(rng.uniform(-2, 2)),
              float(10 ** rng.uniform(-1, 1)), float(rng.uniform(-1, 1)), float(rng.uniform(-1, 1)),
              float(rng.choice([1.0, 36.0, 360.0]))) for _ in range(24)]
    return grid + extra


def _run_cases(harness, cases):
    out = run_lines(harness, ["d " + " ".join(repr(v) for v in c) for c in cases])
    status, values = np.array(out[0::2], int), np.array(out[1::2], float)
    assert (status == 0).all()
    return values


@pytest.fixture(scope="module")
def compared(built):
    _, harness = built
    cases = _cases()
    c_values = _run_cases(harness, cases)
    python = np.array([rocket_sym.drift_ratio(*c) for c in cases])
    return cases, c_values, python


def test_report_grid_and_random_cases_agree_with_drift_ratio_to_1e_12(compared):
    cases, c_values, python = compared
    relative = np.abs(c_values - python) / np.abs(python)
    worst = int(np.argmax(relative))
    assert relative.max() <= RTOL, (
        f"max relative difference {relative.max():.2e} at {cases[worst]}: C {c_values[worst]!r}, "
        f"rocket_sym.drift_ratio {python[worst]!r}")


@pytest.mark.skipif(not X86_64, reason="bit identity measured on x86-64 only (other ISAs may contract "
                                       "a*b+c into fused multiply-adds in either build)")
def test_bit_identical_to_drift_ratio_at_O2_without_march_native(compared):
    cases, c_values, python = compared
    differ = [(c, a, b) for c, a, b in zip(cases, c_values, python) if a != b]
    assert not differ, f"{len(differ)} of {len(cases)} differ, e.g. {differ[0]}"


def test_bit_identical_to_casadi_virtual_machine(built):
    _, harness = built
    cases = _cases()[::29]
    c_values = _run_cases(harness, cases)
    functions = integrator.generated()
    for case, value in zip(cases, c_values):
        n = integrator.steps_for_span(float(integrator.span_of(case[3], case[6])), case[3])
        vm = float(integrator.compose(functions, n)(*case))
        assert value == pytest.approx(vm, rel=RTOL, abs=0)
        if X86_64:
            assert value == vm, (case, value, vm)


def test_step_count_rule_matches_python(built):
    _, harness = built
    rng = np.random.default_rng(3)
    edges = [integrator.CORE_TAU1_MIN, integrator.CORE_TAU1_MAX]  # where the step density changes
    edges += [float(np.nextafter(e, d)) for e in edges for d in (0.0, np.inf)]
    tau1 = np.concatenate([10 ** rng.uniform(-1.5, 1.2, 600), [0.1, 0.5, 1.0, 2.0, 3.0, 10.0], edges])
    length = np.concatenate([10 ** rng.uniform(-3, 3.5, 600), [36.0] * (6 + len(edges))])
    got = [int(v) for v in run_lines(harness, [f"s {float(t)!r} {float(l)!r}" for t, l in zip(tau1, length)])]
    spans = integrator.span_of(tau1, length)
    expected = [integrator.steps_for_span(float(s), float(t)) for s, t in zip(spans, tau1)]
    assert got == expected
    assert len(set(expected)) > 20  # the sample crosses many buckets


def test_library_refuses_bad_input_with_a_status(built):
    _, harness = built
    out = run_lines(harness, ["d 0 0 0 0 1 0 36", "d 0 0 0 1 1 0 -1", "d nan 0 0 1 1 0 36",
                              "d 0 0 inf 1 1 0 36", "d -1 0 0 1 1 0 36", "d 0 -0.5 0 1 1 0 36"])
    assert out[0::2] == ["1"] * 6 and out[1::2] == ["-12345"] * 6


def test_too_long_a_flight_is_refused_as_python_refuses_it(built):
    out, _ = built
    with pytest.raises(InputError, match="too long a flight"):
        rocket_sym.drift_ratio(0.05, 0.0, 0.0, 1.0, 1.0, 0.0, 1e9)
    done = subprocess.run([str(out / "drift_ratio"), "0.05", "0", "0", "1", "1", "0", "1e9"],
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 2 and "too long" in done.stderr and done.stdout == ""


@pytest.mark.parametrize("K, J", [(1e6, 0.0), (2.5, 0.0), (0.05, 2.5)])
def test_K_and_J_beyond_the_accurate_range_are_refused_as_python_refuses_them(built, K, J):
    # Near K = 12 the fixed-step scheme goes unstable; above K_MAX, J_MAX its 1e-9 is not established.
    out, harness = built
    status, value = run_lines(harness, [f"d {K!r} {J!r} 0 0.1 1 0 36"])
    assert status == "1" and value == "-12345"  # RS_BAD_INPUT, y_over_x untouched
    with pytest.raises(InputError, match="must be <= 2"):
        rocket_sym.drift_ratio(K, J, 0.0, 0.1, 1.0, 0.0, 36.0)
    done = subprocess.run([str(out / "drift_ratio"), repr(K), repr(J), "0", "0.1", "1", "0", "36"],
                          capture_output=True, text=True)
    assert done.returncode == 2 and "accuracy is not established" in done.stderr and done.stdout == ""


@pytest.mark.parametrize("tau1", [0.099, 10.5])
def test_tau1_outside_the_established_range_is_refused_as_python_refuses_it(built, tau1):
    out, harness = built
    status, value = run_lines(harness, [f"d 0.05 0 0 {tau1!r} 1 0 36"])
    assert status == "1" and value == "-12345"  # RS_BAD_INPUT, y_over_x untouched
    with pytest.raises(InputError, match="tau1 must be >= 0.1 and <= 10"):
        rocket_sym.drift_ratio(0.05, 0.0, 0.0, tau1, 1.0, 0.0, 36.0)
    done = subprocess.run([str(out / "drift_ratio"), "0.05", "0", "0", repr(tau1), "1", "0", "36"],
                          capture_output=True, text=True)
    assert done.returncode == 2 and "tau1 must be >= 0.1 and <= 10" in done.stderr and done.stdout == ""


def test_largest_accepted_K_and_J_are_integrated(built):
    out, _ = built
    args = ["2", "2", "1", "1", "1", "1", "36"]
    done = subprocess.run([str(out / "drift_ratio"), *args], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert float(done.stdout) == pytest.approx(rocket_sym.drift_ratio(*map(float, args)), rel=RTOL)


def _accepted(text: str) -> float | None:
    """What the program must accept: a C floating constant that is finite (strtod, whole string)."""
    try:
        hexadecimal = text.lstrip("+-")[:2].lower() == "0x"
        value = float.fromhex(text) if hexadecimal else float(text)
    except ValueError:
        return None
    return value if math.isfinite(value) else None


_ARGUMENT = st.one_of(
    st.floats(min_value=0.01, max_value=40.0).map(repr),
    st.sampled_from(["0", "-1", "1e999", "-0", "nan", "inf", "", "1e", ".", "+-1", "1.5x", "0x", "--2"]),
    st.text(alphabet="0123456789.-+eEx", min_size=1, max_size=4),
)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.lists(_ARGUMENT, min_size=7, max_size=7))
def test_program_accepts_exactly_the_finite_numbers_with_tau1_in_range_and_positive_length(built, args):
    out, _ = built
    # Bounded parameters: the property is about parsing, not about huge K or J.
    args = list(args)
    values = [_accepted(a) for a in args]
    for i in (0, 1):
        if values[i] is not None and abs(values[i]) > 1:
            args[i], values[i] = "0.1", 0.1
    done = subprocess.run([str(out / "drift_ratio"), *args], capture_output=True, text=True, timeout=60)
    valid = (all(v is not None for v in values) and values[0] >= 0 and values[1] >= 0
             and 0.1 <= values[3] <= 10 and values[6] > 0)
    if valid:
        assert done.returncode == 0, (args, done.stderr)
        assert float(done.stdout) == pytest.approx(rocket_sym.drift_ratio(*values), rel=RTOL, abs=1e-300)
    else:
        assert done.returncode == 2, (args, done.stdout, done.stderr)
        assert "usage: drift_ratio" in done.stderr


def test_program_prints_y_over_x_with_17_digits(built):
    out, _ = built
    args = ["0.05", "0", "0", "1", "1", "0", "36"]
    done = subprocess.run([str(out / "drift_ratio"), *args], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    value = float(done.stdout)
    assert round(value, 3) == 0.332  # Table 2, K = .05, J = 0, tau1 = 1, theta1 = 1
    assert value == pytest.approx(rocket_sym.drift_ratio(*map(float, args)), rel=RTOL)


@pytest.mark.parametrize("args, message", [
    ([], "expected 7 arguments, got 0"),
    (["0.05", "0", "0", "1", "1", "0"], "expected 7 arguments, got 6"),
    (["0.05", "0", "0", "1", "1", "0", "36", "9"], "expected 7 arguments, got 8"),
    (["0.05", "zero", "0", "1", "1", "0", "36"], "J must be a finite number, got 'zero'"),
    (["0.05", "0", "0", "1x", "1", "0", "36"], "tau1 must be a finite number, got '1x'"),
    (["0.05", "0", "nan", "1", "1", "0", "36"], "B must be a finite number, got 'nan'"),
    (["0.05", "0", "0", "1", "1e999", "0", "36"], "theta1 must be a finite number, got '1e999'"),
    (["0.05", "0", "0", "0", "1", "0", "36"], "tau1 must be > 0"),
    (["-0.05", "0", "0", "1", "1", "0", "36"], "K must be >= 0"),
    (["0.05", "-0.1", "0", "1", "1", "0", "36"], "J must be >= 0"),
    (["0.05", "0", "0", "1", "1", "0", "-36"], "length must be > 0"),
    (["0.05", "0", "0", "1", "1", "0", ""], "length must be a finite number, got ''"),
])
def test_program_refuses_bad_arguments_with_exit_2_and_usage(built, args, message):
    out, _ = built
    done = subprocess.run([str(out / "drift_ratio"), *args], capture_output=True, text=True)
    assert done.returncode == 2
    assert message in done.stderr
    assert "usage: drift_ratio K J B tau1 theta1 thetadot1 length" in done.stderr
    assert done.stdout == ""


def test_program_links_neither_python_nor_casadi(built):
    out, _ = built
    sources = [p for p in out.iterdir() if p.suffix in {".c", ".h"}]
    for path in sources:
        includes = {line.split()[1] for line in path.read_text().splitlines() if line.startswith("#include")}
        assert includes <= {"<math.h>", "<stdio.h>", "<stdlib.h>", "<string.h>", '"rs_rocket.h"',
                            '"rs_solver_casadi.h"'}, (path.name, includes)
    if shutil.which("ldd") is None:
        pytest.skip("no ldd to list the program's shared libraries")
    linked = subprocess.run(["ldd", str(out / "drift_ratio")], capture_output=True, text=True).stdout
    assert "python" not in linked.lower() and "casadi" not in linked.lower(), linked
