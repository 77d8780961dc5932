"""Cache-key granularity: a model's key depends on the modules it imports, not on every file of the package.

The key of a model (:func:`rocket_sym.codegen.kernels.entry_key`) hashes the model's own modules, the
generator and their import closure within rocket_sym.  Checked on a copy of the package: an edit to a
module the planar model does not import (the Taylor C printer, the C project writer, the error budget)
leaves its key; an edit to one it does import (the quantities, the RK8 tableau) changes it.  The model
registry names every model's module as a string ("rocket_sym.symbolic.rolling:rolling_system"), and what
uses the registry depends on all of them: so does the Taylor kernel, whose right-hand side is the planar
model's, looked up in the registry.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

import rocket_sym
from rocket_sym.codegen import cache as disk
from rocket_sym.codegen import imports, kernels

PACKAGE = Path(rocket_sym.__file__).parent


@pytest.fixture
def copy(tmp_path, monkeypatch):
    monkeypatch.setenv("ROCKET_SYM_CACHE_DIR", str(tmp_path / "cache"))  # key directories made here, if any
    root = tmp_path / "rocket_sym"
    shutil.copytree(PACKAGE, root, ignore=shutil.ignore_patterns("__pycache__", "data"))
    monkeypatch.setattr(imports, "_package_root", lambda: root)
    return root


def _touch(path: Path):
    path.write_text(path.read_text() + "\n# an edit\n")


def test_closure_of_the_planar_model(copy):
    names = {str(p.relative_to(copy)) for p in imports.import_closure(
        [*kernels.source_files("planar"), imports.module_file("rocket_sym.codegen.kernels")])}
    assert {"symbolic/dimensionless.py", "symbolic/quantities.py", "codegen/planar.py", "codegen/kernels.py",
            "codegen/cache.py", "codegen/safe_store.py"} <= names
    assert not names & {"codegen/taylor_c.py", "codegen/c_project.py", "numeric/assessment.py", "cli.py"}


@pytest.mark.parametrize("module, changes", [
    ("codegen/taylor_c.py", False), ("codegen/c_project.py", False), ("numeric/budget.py", False),
    ("derivation_free_probe", False),
    ("symbolic/quantities.py", True), ("symbolic/rolling.py", True), ("codegen/rk8.py", True), ("codegen/planar.py", True),
    ("codegen/cache.py", True),
])
def test_an_edit_changes_the_key_only_of_models_that_import_it(copy, module, changes):
    before = kernels.entry_key("planar")
    if module == "derivation_free_probe":  # a new module nothing imports
        (copy / "numeric" / "probe.py").write_text("A = 1\n")
        assert kernels.entry_key("planar") == before
        return
    _touch(copy / module)
    assert (kernels.entry_key("planar") != before) is changes


def test_the_taylor_kernel_follows_the_planar_model_through_the_registry(copy):
    from rocket_sym.numeric import taylor

    before = taylor._entry().name
    _touch(copy / "codegen" / "c_project.py")
    assert taylor._entry().name == before
    _touch(copy / "symbolic" / "dimensionless.py")  # reached only as "rocket_sym.symbolic.dimensionless:..."
    assert taylor._entry().name != before


def test_lazy_package_names_count_as_their_modules(tmp_path, monkeypatch):
    root = tmp_path / "rocket_sym"
    (root / "sub").mkdir(parents=True)
    (root / "__init__.py").write_text("")
    (root / "sub" / "__init__.py").write_text('_LAZY = {"thing": "rocket_sym.sub.impl"}\n')
    (root / "sub" / "impl.py").write_text("from rocket_sym.sub import helper\n")
    (root / "sub" / "helper.py").write_text("A = 1\n")
    user = root / "user.py"
    user.write_text("def f():\n    from rocket_sym.sub import (\n        thing,\n    )\n")
    monkeypatch.setattr(imports, "_package_root", lambda: root)
    assert {p.name for p in imports.import_closure([user])} == {"user.py", "__init__.py", "impl.py", "helper.py"}


@pytest.mark.parametrize("module, changes", [
    ("symbolic/burnout.py", True), ("symbolic/dispersion.py", True), ("codegen/manifest.py", True),
    ("codegen/formula_modules.py", True), ("codegen/taylor_c.py", False), ("numeric/budget.py", False),
])
def test_a_generated_formula_module_follows_its_derivation(copy, module, changes):
    # Found by review: the key of the generated NumPy modules hashed only the cache's own files, so an edit
    # to a derivation (symbolic/burnout.py) was served the module generated before it.
    from rocket_sym.codegen import formula_modules, numpy_module

    def key():
        return numpy_module.module_key("burnout", formula_modules._sources("burnout"))

    before = key()
    _touch(copy / module)
    assert (key() != before) is changes


def test_each_formula_module_is_keyed_by_its_sources(monkeypatch):
    from rocket_sym.codegen import formula_modules

    seen = {}
    monkeypatch.setattr(formula_modules, "_LOADED", {})
    monkeypatch.setattr(formula_modules, "cached_numpy_module",
                        lambda name, build, extra_files=(), expected=(): seen.setdefault(name, list(extra_files)))
    formula_modules.burnout_module()
    assert [p.name for p in seen["burnout"]] == ["formula_modules.py", "formulas.py"]
