"""The C example of docs/codegen.md, extracted, compiled against the generated library and run.

Its printed K, J, B, tau1 must agree with the NumPy evaluation of the parameter definitions to 1e-13,
its y/x with ``rocket_sym.drift_ratio`` (the same Taylor kernel) to 1e-14 and its dispersion with (31) to 1e-13.
"""

import re
import subprocess
from pathlib import Path

import pytest
from codegen_c_support import compile_program, make

from rocket_sym import drift_ratio  # the C solver is the same Taylor kernel
from rocket_sym.codegen.numpy_backend import numpy_function
from rocket_sym.commands.codegen import generate
from rocket_sym.symbolic.dispersion import derive_dispersion
from rocket_sym.symbolic.parameters import parameter_definitions
from rocket_sym.symbolic.quantities import QUANTITIES

DOC = Path(__file__).resolve().parents[1] / "docs" / "codegen.md"


def _c_example() -> str:
    if not DOC.exists():
        pytest.skip("docs/codegen.md is not in this checkout")
    blocks = re.findall(r"```c\n(.*?)```", DOC.read_text(), re.S)
    assert len(blocks) == 1, f"expected one C example in {DOC.name}, found {len(blocks)}"
    return blocks[0]


@pytest.fixture(scope="module")
def example_output(tmp_path_factory):
    source_text = _c_example()
    out = tmp_path_factory.mktemp("c_docs")
    generate(out, prefix="rs_")
    make(out)
    source = out / "example.c"
    source.write_text(source_text)
    program = compile_program(source, out, "librs_rocket.a", out / "example")
    done = subprocess.run([str(program)], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    printed = dict(line.split() for line in done.stdout.splitlines())
    constants = {name: float(value) for name, value in
                 re.findall(r"\b(\w+) = ([-+0-9.eE]+)[,;]", source_text)}
    return {k: float(v) for k, v in printed.items()}, constants


def _value(expr, constants):
    symbols = sorted(expr.free_symbols, key=lambda s: s.name)
    return float(numpy_function(expr, symbols)(*[constants[s.name] for s in symbols]))


def test_docs_example_parameters_match_python(example_output):
    printed, constants = example_output
    definitions = parameter_definitions()
    assert set(QUANTITIES) >= set(constants) - {"Delta_alpha_A"}
    for name in ("K", "J", "B", "tau1"):
        assert printed[name] == pytest.approx(_value(definitions[name], constants), rel=1e-13), name


def test_docs_example_drift_ratio_and_dispersion_match_python(example_output):
    printed, constants = example_output
    expected = drift_ratio(printed["K"], printed["J"], 0.0, printed["tau1"], 1.0, 0.0, 36.0)
    assert printed["y_over_x"] == pytest.approx(expected, rel=1e-14)
    m31 = _value(derive_dispersion()["31"].solved(), {**constants, "y_over_x": printed["y_over_x"]})
    assert printed["m_mils"] == pytest.approx(m31, rel=1e-13)
    assert 0 < printed["m_mils"] < 4  # (31): at most the 4-mil variation itself, as 0 < y/x < 1
