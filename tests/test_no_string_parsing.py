"""No string reaches SymPy's parser (which runs ``eval``) anywhere in the library (issue 16)."""

import ast
from pathlib import Path

import pytest
import sympy as sp

import derivation
import rocket_sym
from rocket_sym.codegen.casadi_walker import to_casadi
from rocket_sym.symbolic.dimensions import dimension_of

PAYLOAD = "__import__('pathlib').Path({path!r}).write_text('ran')"


def test_dimension_of_refuses_a_string(tmp_path):
    marker = tmp_path / "marker"
    with pytest.raises(sp.SympifyError):
        dimension_of(PAYLOAD.format(path=str(marker)))
    assert not marker.exists()


def test_to_casadi_refuses_a_string(tmp_path):
    import casadi

    marker = tmp_path / "marker"
    with pytest.raises(sp.SympifyError):
        to_casadi(PAYLOAD.format(path=str(marker)), {"x": casadi.SX.sym("x")})
    assert not marker.exists()


def _calls(package):
    for path in Path(package.__file__).parent.rglob("*.py"):
        tree = ast.parse(path.read_text(), str(path))
        for node in ast.walk(tree):
            if isinstance(node, ast.Call):
                name = node.func.attr if isinstance(node.func, ast.Attribute) else getattr(node.func, "id", "")
                yield path, node, name


@pytest.mark.parametrize("package", [rocket_sym, derivation])
def test_no_eval_parse_expr_or_lenient_sympify_in_the_source(package):
    offenders = []
    for path, node, name in _calls(package):
        strict = any(k.arg == "strict" and getattr(k.value, "value", None) is True for k in node.keywords)
        if name in {"eval", "parse_expr", "parse_latex"} or (name == "sympify" and not strict):
            offenders.append(f"{path.name}:{node.lineno}: {name}")
    assert offenders == []
