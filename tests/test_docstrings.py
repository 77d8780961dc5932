"""Every public function of rocket_sym documents each of its parameters (numpydoc ``Parameters``)."""

import ast
import re
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "rocket_sym"
_SECTION = re.compile(r"Parameters\n\s*-+\n(.*?)(?:\n\s*\n\s*[A-Z][A-Za-z ]+\n\s*-+\n|\Z)", re.S)


def _public_functions():
    for path in sorted(PACKAGE.rglob("*.py")):
        tree = ast.parse(path.read_text())
        exported = None
        for node in tree.body:
            if isinstance(node, ast.Assign) and any(getattr(t, "id", "") == "__all__" for t in node.targets) \
                    and isinstance(node.value, (ast.List, ast.Tuple)):
                exported = {e.value for e in node.value.elts if isinstance(e, ast.Constant)}
        for node in tree.body:
            if isinstance(node, ast.FunctionDef) and not node.name.startswith("_") \
                    and (exported is None or node.name in exported):
                yield pytest.param(path, node, id=f"{path.relative_to(PACKAGE)}::{node.name}")


def documented(docstring: str) -> set[str]:
    """Names listed in the ``Parameters`` section (``a, b : float`` lists two)."""
    match = _SECTION.search(docstring)
    names = set()
    for line in (match.group(1).splitlines() if match else ()):
        head = re.match(r"(\s*)([\w, *]+?)\s*(?::|$)", line)
        if head and len(head.group(1)) <= 4:
            names.update(n.strip().lstrip("*") for n in head.group(2).split(","))
    return names


@pytest.mark.parametrize("path, node", list(_public_functions()))
def test_public_function_documents_each_parameter(path, node):
    parameters = [a.arg for a in (*node.args.posonlyargs, *node.args.args, *node.args.kwonlyargs)]
    parameters += [a.arg for a in (node.args.vararg, node.args.kwarg) if a is not None]
    missing = [p for p in parameters if p not in documented(ast.get_docstring(node) or "")]
    assert not missing, f"{path.name}:{node.lineno} {node.name} does not document {missing}"


def test_the_check_sees_a_missing_parameter():
    node = ast.parse('def f(a, b):\n    """Sum.\n\n    Parameters\n    ----------\n    a : int\n        One.\n    """\n').body[0]
    assert documented(ast.get_docstring(node)) == {"a"}
