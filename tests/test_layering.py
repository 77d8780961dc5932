"""The dependency layering of docs/architecture.md, enforced by the import-linter contracts in pyproject."""

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def test_import_linter_contracts_are_kept():
    lint = shutil.which("lint-imports") or str(Path(sys.executable).with_name("lint-imports"))
    if not Path(lint).exists():
        pytest.skip("import-linter is not installed (it is part of the test extra)")
    if not (ROOT / "pyproject.toml").exists():
        pytest.skip("tests run outside a source checkout")
    result = subprocess.run([lint], cwd=ROOT, capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr
    assert "0 broken" in result.stdout


def test_no_sympy_import_under_numeric():
    package = Path(__file__).resolve().parents[1] / "rocket_sym" / "numeric"
    offenders = [p.name for p in package.glob("*.py")
                 if any(line.strip().startswith(("import sympy", "from sympy")) for line in p.read_text().splitlines())]
    assert offenders == []


@pytest.mark.parametrize("importer, imported", [
    ("derivation.check", "derivation.sections"),
    ("derivation.check", "derivation.empirical"),
    ("rocket_sym.commands.reproduce_parts", "rocket_sym.commands.reproduce"),
])
def test_former_import_circles_stay_broken(importer, imported):
    grimp = pytest.importorskip("grimp")  # import-linter's graph builder
    graph = grimp.build_graph("rocket_sym", "derivation")
    assert graph.find_shortest_chain(importer=importer, imported=imported) is None
    assert graph.find_shortest_chain(importer=imported, imported=importer) is not None  # the one direction kept
