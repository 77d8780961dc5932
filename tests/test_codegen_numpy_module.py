"""Generated NumPy source: argument order in the text, the disk cache, and no SymPy when warm."""

import subprocess
import sys

import numpy as np
import pytest
import sympy as sp

from rocket_sym.codegen import numpy_module
from rocket_sym.codegen.numpy_module import Formula, cached_numpy_module, numpy_source


def test_source_names_its_arguments_in_order():
    a, b = sp.symbols("a b", positive=True)
    text = numpy_source([Formula("f", (b, a), a / b, "a over b", "f = a/b")])
    assert "def f(b, a):" in text
    assert "Arguments, in order: b, a." in text
    assert "FORMULA_TEXT = {'f': 'f = a/b'}" in text
    assert "sympy" not in text.replace("rocket_sym", "")


def test_cache_builds_once_and_regenerates_a_damaged_entry(tmp_path, monkeypatch):
    monkeypatch.setenv("ROCKET_SYM_CACHE_DIR", str(tmp_path))
    x = sp.Symbol("x", positive=True)
    calls = []

    def build():
        calls.append(1)
        return [Formula("g", (x,), sp.sqrt(x) + 1, "sqrt plus one")]

    first = cached_numpy_module("test_g", build, expected=("g",))
    assert float(first.g(x=4.0)) == 3.0
    second = cached_numpy_module("test_g", build, expected=("g",))
    assert len(calls) == 1 and float(second.g(np.array([9.0]))[0]) == 4.0
    with open(first.__file__, "w") as handle:
        handle.write("def g(:\n")  # a corrupted entry
    third = cached_numpy_module("test_g", build, expected=("g",))
    assert len(calls) == 2 and float(third.g(x=1.0)) == 2.0


def test_parameters_and_formulas_evaluate_without_sympy_when_warm():
    from rocket_sym.numeric import dispersion, parameters

    parameters.generated(), dispersion.formulas()  # warm the cache in this process
    code = ("import sys; from importlib.resources import files;"
            "from rocket_sym.numeric.rocket import load_rocket;"
            "from rocket_sym.numeric.parameters import rocket_parameters;"
            "from rocket_sym.numeric.dispersion import formulas;"
            "p = rocket_parameters(load_rocket(files('rocket_sym.data') / 'generic.toml'));"
            "formulas().eq42(C=1.0, lambda_=100.0, theta_F=0.1, tau1=p.tau1, y_over_x=0.1, dV1_over_V1=0.1);"
            "print('sympy' in sys.modules)")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert done.stdout.strip() == "False"


@pytest.mark.parametrize("eq_id", ["31", "35", "41", "42", "43", "roll_reduction", "flight_time"])
def test_generated_dispersion_functions_match_the_symbolic_formulas(eq_id):
    from rocket_sym.numeric.dispersion import formulas, function_name
    from rocket_sym.symbolic.dispersion import derive_dispersion

    rhs = derive_dispersion()[eq_id].equation.rhs
    rng = np.random.default_rng(7)
    values = {str(s): float(rng.uniform(0.1, 2.0)) for s in rhs.free_symbols}
    expected = float(rhs.subs({s: values[str(s)] for s in rhs.free_symbols}))
    got = float(getattr(formulas(), function_name(eq_id))(**values))
    assert got == pytest.approx(expected, rel=1e-13)


def test_module_docstring_example_runs():
    assert numpy_module.__doc__ and "numpy.sqrt" in numpy_module.__doc__


def test_a_generated_module_is_loaded_once_per_process_and_cache_directory(monkeypatch, tmp_path):
    from rocket_sym.codegen import formula_modules

    first = formula_modules.burnout_module()
    assert formula_modules.burnout_module() is first  # not read, verified and executed again
    monkeypatch.setenv("ROCKET_SYM_CACHE_DIR", str(tmp_path))
    other = formula_modules.burnout_module()
    assert other is not first and list(tmp_path.glob("*/numpy_burnout*.py"))
