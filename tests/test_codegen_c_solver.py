"""The generated standalone C solver: the Python API's Taylor kernel, and a status per argument.

``rocket-sym codegen --out DIR --targets solver`` is run through the command line, ``make -C DIR``
builds the library and ``drift_ratio`` with the system compiler at the Makefile's default flags
(``-O2 -std=c99``, no instruction-set flags), and the values are compared with

* the Python side's Taylor library built for the ``generic`` level (the same generated C, compiled
  without fused multiply-adds on x86-64, as the default build is): bit for bit on x86-64, 1e-14 elsewhere;
* ``rocket_sym.drift_ratio`` itself (the library of this CPU's best level, with fused multiply-adds where
  the CPU has them): 1e-14 relative on the report's 288 cases; on random cases across the accepted range
  1e-13 of the size of the separate effects of B, theta1 and thetadot1 (the last bits of the two
  arithmetics, accumulated over up to about 700 steps; measured at most 5e-14).

The argument checks are the library's (``rs_drift_ratio`` returns ``RS_ARGUMENT_STATUS(index, reason)``),
compared with what ``rocket_sym.numeric.api.validate`` accepts, value by value at each bound.
"""

import math
import platform
import shutil
import subprocess

import numpy as np
import pytest
from codegen_c_support import compile_program, make, run_lines
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from rocket_sym import drift_ratio
from rocket_sym.cli import main
from rocket_sym.codegen.c_solver import REASONS, interval
from rocket_sym.codegen.taylor_c import kernel_source
from rocket_sym.errors import InputError
from rocket_sym.notation import CASE_INPUT_NAMES, CASE_INPUTS
from rocket_sym.numeric import taylor
from rocket_sym.numeric.api import sensitivities, validate
from rocket_sym.report.grid import case_arrays, report_cases

X86_64 = platform.machine().lower() in {"x86_64", "amd64"}
BASE = (0.05, 0.1, 0.5, 1.0, 1.0, 0.5, 36.0)
"""A valid case; each test moves one argument."""

_HARNESS = """#include <stdio.h>
#include "rs_rocket.h"
/* "d K J B tau1 theta1 thetadot1 length" -> status, argument, reason, y/x;
   "c ..." -> rs_check_arguments; "s ..." -> status and the five values of rs_sensitivities. */
int main(void)
{
    char kind[4];
    double v[7], y, s[5];
    int status, i;
    while (scanf("%3s %lf %lf %lf %lf %lf %lf %lf", kind, &v[0], &v[1], &v[2], &v[3], &v[4], &v[5], &v[6]) == 8) {
        y = -12345.0;
        if (kind[0] == 's') {
            status = rs_sensitivities(v[0], v[1], v[2], v[3], v[4], v[5], v[6], s);
            printf("%d", status);
            for (i = 0; i < 5; ++i) printf(" %.17g", s[i]);
            printf("\\n");
            continue;
        }
        status = kind[0] == 'c' ? rs_check_arguments(v[0], v[1], v[2], v[3], v[4], v[5], v[6])
                                : rs_drift_ratio(v[0], v[1], v[2], v[3], v[4], v[5], v[6], &y);
        printf("%d %d %d %.17g\\n", status, rs_status_argument(status), rs_status_reason(status), y);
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


def _report_cases():
    arrays = case_arrays(report_cases())
    return np.array([[float(arrays[n][i]) for n in CASE_INPUT_NAMES[:-1]] + [36.0]
                     for i in range(len(arrays["K"]))])


def _random_cases(n=400, seed=6):
    """Across the accepted range: K, J 0 to 2, tau1 0.1 to 10, flights of 0.01 to 3600 (100 yaw cycles)."""
    rng = np.random.default_rng(seed)
    return np.column_stack([rng.uniform(0, 2, n), rng.uniform(0, 2, n), rng.uniform(-2, 2, n),
                            10 ** rng.uniform(-1, 1, n), rng.uniform(-1, 1, n), rng.uniform(-1, 1, n),
                            10 ** rng.uniform(-2, math.log10(3600), n)])


def _run(harness, cases, kind="d"):
    out = run_lines(harness, [kind + " " + " ".join(repr(float(v)) for v in c) for c in cases])
    rows = np.array(out, dtype=object).reshape(len(cases), -1)
    return rows[:, 0].astype(int), rows[:, 1].astype(int), rows[:, 2].astype(int), rows[:, 3].astype(float)


def _c_values(harness, cases):
    status, _, _, values = _run(harness, cases)
    assert (status == 0).all(), status
    return values


def _generic(cases):
    k = taylor.kernel("generic")
    return taylor.evaluate(k, [np.ascontiguousarray(c) for c in cases.T])


def test_the_project_holds_the_python_kernel_text(built):
    out, _ = built
    text = (out / "rs_taylor.c").read_text()
    assert kernel_source(taylor.PREFIX) in text  # the very text the Python side compiles, not a copy
    assert not (out / "rs_solver_casadi.c").exists()


@pytest.mark.parametrize("which", ["report", "random"])
def test_bit_identical_to_the_python_kernel_of_the_same_arithmetic(built, which):
    _, harness = built
    cases = _report_cases() if which == "report" else _random_cases()
    c_values, python = _c_values(harness, cases), _generic(cases)
    if X86_64:  # no fused multiply-add in either build
        differ = np.flatnonzero(c_values != python)
        assert not differ.size, f"{differ.size} of {len(cases)} differ, e.g. {cases[differ[0]]}"
    np.testing.assert_allclose(c_values, python, rtol=1e-14, atol=0)


def test_report_cases_agree_with_drift_ratio_to_1e_14(built):
    _, harness = built
    cases = _report_cases()
    c_values, python = _c_values(harness, cases), drift_ratio(*cases.T)
    relative = np.abs(c_values - python) / np.abs(python)
    worst = int(np.argmax(relative))
    assert relative.max() <= 1e-14, (f"{relative.max():.2e} at {cases[worst]}: C {c_values[worst]!r}, "
                                     f"drift_ratio {python[worst]!r} ({taylor.kernel().level})")


def test_random_cases_agree_with_drift_ratio_to_rounding(built):
    _, harness = built
    cases = _random_cases()
    c_values, python = _c_values(harness, cases), drift_ratio(*cases.T)
    K, J, B, tau1, theta1, thetadot1, length = cases.T
    zero = np.zeros(len(cases))
    # Where B, theta1 and thetadot1 nearly cancel, the value is small but its rounding is not.
    scale = sum(np.abs(drift_ratio(K, J, b, tau1, t, td, length))
                for b, t, td in ((B, zero, zero), (zero, theta1, zero), (zero, zero, thetadot1)))
    worst = np.abs(c_values - python) / scale
    assert worst.max() <= 1e-13, (worst.max(), cases[int(np.argmax(worst))])


def test_sensitivities_agree_with_python(built):
    _, harness = built
    cases = _report_cases()[::24]
    out = run_lines(harness, ["s " + " ".join(repr(float(v)) for v in c) for c in cases])
    rows = np.array(out, float).reshape(len(cases), 6)
    assert (rows[:, 0] == 0).all()
    s = sensitivities(*cases.T)
    np.testing.assert_allclose(rows[:, 1], s.y_over_x, rtol=1e-14)
    for j, name in enumerate(("d_tau1", "d_K", "d_J", "d_B"), 2):
        np.testing.assert_allclose(rows[:, j], getattr(s, name), rtol=1e-12, atol=1e-14, err_msg=name)


def _edge_values(c):
    """Values at and beyond each bound of one argument: (value, expected reason or None when accepted)."""
    low, low_open, high, _ = interval(c)
    return [(math.nan, "NAN"), (-math.inf, "BELOW"), (math.inf, "ABOVE"),
            (math.nextafter(low, -math.inf), "BELOW"), (math.nextafter(high, math.inf), "ABOVE"),
            (low, "BELOW" if low_open else None), (high, None), (math.nextafter(low, math.inf), None)]


def _python_accepts(args) -> bool:
    try:
        validate(*args)
    except InputError:
        return False
    return True


@pytest.mark.parametrize("index", range(len(CASE_INPUTS)))
def test_library_status_names_each_argument_out_of_range(built, index):
    _, harness = built
    c = CASE_INPUTS[index]
    edges = _edge_values(c)
    cases = [[value if i == index else v for i, v in enumerate(BASE)] for value, _ in edges]
    status, argument, reason, _ = _run(harness, cases, kind="c")  # rs_check_arguments: no integration
    refused = [case for case, (_, expected) in zip(cases, edges) if expected is not None]
    flown = _run(harness, refused)  # rs_drift_ratio: the same status, y_over_x untouched
    assert list(flown[0]) == [s for s, (_, e) in zip(status, edges) if e is not None]
    assert (flown[3] == -12345.0).all()
    for (value, expected), s, a, r, args in zip(edges, status, argument, reason, cases):
        if expected is None:
            assert s == 0 and a == -1 and r == 0, (c.name, value, s)
        else:
            assert s == 16 + 4 * index + REASONS[expected], (c.name, value, s)
            assert (a, r) == (index, REASONS[expected]), (c.name, value)
        assert (s == 0) == _python_accepts(args), (c.name, value, s)  # the same table as the Python API


def test_refused_arguments_leave_the_output_untouched(built):
    _, harness = built
    status, _, _, values = _run(harness, [[0.05, 0, 0, 1, 1, 0, -1], [math.nan] * 7])
    assert list(status) == [16 + 4 * 6 + 2, 16 + 1] and (values == -12345.0).all()


@pytest.mark.parametrize("index", range(len(CASE_INPUTS)))
def test_program_refuses_each_argument_out_of_range_with_its_name_value_and_range(built, index):
    out, _ = built
    c = CASE_INPUTS[index]
    words = interval(c)[3]
    for value, expected in _edge_values(c):
        if expected is None:
            continue
        args = [repr(v) for v in BASE]
        args[index] = repr(value)
        done = subprocess.run([str(out / "drift_ratio"), *args], capture_output=True, text=True, timeout=60)
        how = {"NAN": "is not a number, outside", "BELOW": "is below", "ABOVE": "is above"}[expected]
        assert done.returncode == 2 and done.stdout == "", (args, done.stderr)
        first = done.stderr.splitlines()[0]
        assert first.startswith(f"drift_ratio: error: {c.name} {how} the accepted range ({words})"), first
        assert first.endswith(f", got '{args[index]}'"), first
        assert "usage: drift_ratio K J B tau1 theta1 thetadot1 length" in done.stderr


def test_too_long_a_flight_is_refused_as_python_refuses_it(built):
    out, harness = built
    with pytest.raises(InputError, match="too long a flight"):
        drift_ratio(0.05, 0.0, 0.0, 1.0, 1.0, 0.0, 1e9)
    assert _run(harness, [[0.05, 0, 0, 1, 1, 0, 1e9]])[0][0] == 2  # RS_TOO_LONG
    done = subprocess.run([str(out / "drift_ratio"), "0.05", "0", "0", "1", "1", "0", "1e9"],
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 2 and "too long a flight" in done.stderr and done.stdout == ""
    steps = taylor.kernel().step_count(1.0, 1e9)
    assert f"needs {steps} integration steps, more than the limit of {taylor.kernel().max_steps}" in done.stderr


def test_overflow_is_reported_not_printed(built):
    out, _ = built
    done = subprocess.run([str(out / "drift_ratio"), "0.05", "0", "0", "1", "1e308", "0", "36"],
                          capture_output=True, text=True, timeout=60)
    # Exit 2, the status of bad input, as the Python API refuses the same inputs with an InputError.
    assert done.returncode == 2 and "not finite" in done.stderr and done.stdout == ""


def _accepted(text: str) -> float | None:
    """What strtod reads from the whole string (None: not a number)."""
    try:
        hexadecimal = text.lstrip("+-")[:2].lower() == "0x"
        return float.fromhex(text) if hexadecimal else float(text)
    except ValueError:
        return None


_ARGUMENT = st.one_of(
    st.floats(min_value=0.01, max_value=40.0).map(repr),
    st.sampled_from(["0", "-1", "1e999", "-0", "nan", "inf", "", "1e", ".", "+-1", "1.5x", "0x", "--2"]),
    st.text(alphabet="0123456789.-+eEx", min_size=1, max_size=4),
)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.lists(_ARGUMENT, min_size=7, max_size=7))
def test_program_accepts_exactly_what_drift_ratio_accepts(built, args):
    out, _ = built
    args = list(args)
    values = [_accepted(a) for a in args]
    if values[6] is not None and values[6] > 1000:
        args[6], values[6] = "36", 36.0  # the property is about parsing and ranges, not long flights
    done = subprocess.run([str(out / "drift_ratio"), *args], capture_output=True, text=True, timeout=60)
    if any(v is None for v in values):
        assert done.returncode == 2 and "must be a number" in done.stderr, (args, done.stderr)
    elif _python_accepts(values):
        assert done.returncode == 0, (args, done.stderr)
        assert float(done.stdout) == pytest.approx(drift_ratio(*values), rel=1e-13, abs=1e-300)
    else:
        assert done.returncode == 2, (args, done.stdout, done.stderr)
        assert "usage: drift_ratio" in done.stderr and "the accepted range" in done.stderr


def test_program_prints_y_over_x_with_17_digits(built):
    out, _ = built
    args = ["0.05", "0", "0", "1", "1", "0", "36"]
    done = subprocess.run([str(out / "drift_ratio"), *args], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    value = float(done.stdout)
    assert round(value, 3) == 0.332  # Table 2, K = .05, J = 0, tau1 = 1, theta1 = 1
    assert value == pytest.approx(drift_ratio(*map(float, args)), rel=1e-14)


@pytest.mark.parametrize("args, message", [
    ([], "expected 7 arguments, got 0"),
    (["0.05", "0", "0", "1", "1", "0"], "expected 7 arguments, got 6"),
    (["0.05", "0", "0", "1", "1", "0", "36", "9"], "expected 7 arguments, got 8"),
    (["0.05", "zero", "0", "1", "1", "0", "36"], "J must be a number (0 to 2), got 'zero'"),
    (["0.05", "0", "0", "1x", "1", "0", "36"], "tau1 must be a number (0.1 to 10), got '1x'"),
    (["0.05", "0", "0", "1", "1", "0", ""], "length must be a number (finite and > 0), got ''"),
])
def test_program_refuses_what_is_not_a_number_with_exit_2_and_usage(built, args, message):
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
        allowed = {"<math.h>", "<stdio.h>", "<stdlib.h>", "<string.h>", '"rs_rocket.h"'}
        allowed |= {'"rs_taylor.c"'} if path.name == "rs_solver.c" else set()  # the kernel for one lane
        assert includes <= allowed, (path.name, includes)
    if shutil.which("ldd") is None:
        pytest.skip("no ldd to list the program's shared libraries")
    linked = subprocess.run(["ldd", str(out / "drift_ratio")], capture_output=True, text=True).stdout
    assert "python" not in linked.lower() and "casadi" not in linked.lower(), linked
