"""The generated C formulas, compiled by the system's compiler, against the Python evaluation.

Targets ``parameters`` (eqs. (5), (8), (17)-(19), (24), (25)) and ``dispersion`` ((31)-(43)) are
generated with a non-default prefix, built with the generated Makefile, and evaluated on random inputs;
each value must agree to 1e-13 relative with the NumPy evaluation (``numpy_function``, i.e. SymPy's
lambdify) of the same SymPy expression, and a few with the report's printed formulas typed here.
"""

import math

import numpy as np
import pytest
from codegen_c_support import compile_program, formula_harness, make, run_lines

from rocket_sym.codegen.numpy_backend import numpy_function
from rocket_sym.commands.codegen import generate
from rocket_sym.symbolic.dispersion import derive_dispersion
from rocket_sym.symbolic.parameters import parameter_definitions
from rocket_sym.symbolic.quantities import QUANTITIES

PREFIX = "tf_"
RTOL = 1e-13


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    out = tmp_path_factory.mktemp("c_formulas")
    project = generate(out, targets=["parameters", "dispersion"], prefix=PREFIX)
    make(out)
    source = out / "harness.c"
    source.write_text(formula_harness(project.routines.values(), PREFIX, project.context.header_name))
    harness = compile_program(source, out, project.context.library_name, out / "harness")
    return project, harness


def _inputs(routine, rng, n):
    """Random SI values: positive quantities log-uniform over 1e-2..1e2, signed ones in [-1, 1]."""
    columns = []
    for a in routine.arguments:
        if QUANTITIES[a.name].symbol.is_positive:
            columns.append(10 ** rng.uniform(-2, 2, n))
        else:
            columns.append(rng.uniform(-1, 1, n))
    return columns


def _evaluate_c(harness, routine, columns):
    lines = [f"{routine.name} {len(columns)} " + " ".join(repr(float(c[i])) for c in columns)
             for i in range(len(columns[0]))]
    return np.array([float(v) for v in run_lines(harness, lines)])


def _check(harness, routine, expr, rng, n=200):
    columns = _inputs(routine, rng, n)
    symbols = [QUANTITIES[a.name].symbol for a in routine.arguments]
    expected = numpy_function(expr, symbols)(*columns)
    got = _evaluate_c(harness, routine, columns)
    scale = np.maximum(np.abs(expected), np.finfo(float).tiny)
    relative = np.abs(got - expected) / scale
    worst = int(np.argmax(relative))
    assert relative.max() <= RTOL, (
        f"{PREFIX}{routine.name}: max relative error {relative.max():.2e} at "
        f"{[float(c[worst]) for c in columns]}: C {got[worst]!r}, NumPy {expected[worst]!r}")


@pytest.mark.parametrize("key, name", [("lambda_", "lambda"), ("k", "k"), ("K", "K"), ("J", "J"), ("B", "B"),
                                       ("tau1", "tau1"), ("thetadot_factor", "thetadot_factor")])
def test_parameter_functions_agree_with_lambdify_to_1e_13(built, key, name):
    project, harness = built
    _check(harness, project.routines[name], parameter_definitions()[key], np.random.default_rng(17))


@pytest.mark.parametrize("key", ["31", "32", "33", "34", "35", "36", "37", "38", "39", "40", "41",
                                 "cross_flow_dispersion_general", "42", "43"])
def test_dispersion_functions_agree_with_lambdify_to_1e_13(built, key):
    project, harness = built
    name = f"eq{key}" if key.isdigit() else key
    _check(harness, project.routines[name], derive_dispersion()[key].solved(), np.random.default_rng(31))


def test_printed_formulas_5_17_24_and_42_typed_independently(built):
    """The report's own forms of (5), (17), (24) and (42), typed here, against the compiled C."""
    project, harness = built
    I, A, D, CM, CN, rho, M, T, V1 = 0.75, 0.04, 0.07, 6.0, 8.0, 1.2, 8.4, 5800.0, 230.0
    lam = 2 * math.pi * math.sqrt(2 * I / (CM * rho * A * D))                     # (5)
    K = CN / M * math.sqrt(rho * A * I / (2 * D * CM))                              # (17)
    tau1 = math.sqrt(2 * math.pi * M / (lam * T)) * V1                              # (24)
    C, theta_F, y_over_x, dV = 3.6, 0.1, 0.29, 0.1
    m42 = 1000 * theta_F * tau1**2 * y_over_x * math.sqrt(4 * math.pi * C / lam) * dV   # (42)
    values = {"I": I, "A": A, "D": D, "C_M_alpha": CM, "C_N_alpha": CN, "rho_a": rho, "M": M, "T": T,
              "V_1": V1, "C": C, "theta_F": theta_F, "y_over_x": y_over_x, "dV1_over_V1": dV,
              "lambda_": lam, "tau1": tau1}
    for name, expected in (("lambda", lam), ("K", K), ("tau1", tau1), ("eq42", m42)):
        routine = project.routines[name]
        got = _evaluate_c(harness, routine, [[values[a.name]] for a in routine.arguments])[0]
        assert got == pytest.approx(expected, rel=1e-13), f"{name}: C {got!r}, printed formula {expected!r}"


def test_signatures_state_argument_order_and_units(built):
    project, _ = built
    header = project.files[project.context.header_name]
    readme = project.files["README.md"]
    signature = ("double tf_tau1(double M, double I, double A, double D, double T, double C_M_alpha, "
                 "double rho_a, double V_1)")
    assert signature + ";" in header
    assert f"### `{signature}`" in readme
    assert "| 8 | `V_1` | m s^-1 |" in readme
    assert "double tf_eq31(double y_over_x, double Delta_alpha_A);" in header
    assert "Returns thetadot_factor [s]" in header


def test_sources_need_only_math_h_and_state_the_model_hash(built):
    project, _ = built
    from rocket_sym import __version__

    for name, text in project.files.items():
        if name.endswith((".c", ".h")):
            includes = {line.split()[1] for line in text.splitlines() if line.startswith("#include")}
            assert includes <= {"<math.h>", f'"{project.context.header_name}"'}, (name, includes)
        if name != "Makefile":
            assert f"Model hash: {project.context.model_hash}" in text, name
            assert f"rocket-sym {__version__}" in text, name
    assert "M_PI" not in project.files["tf_parameters.c"]
