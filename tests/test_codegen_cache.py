"""The disk cache: keyed by the model's source and versions, atomic, never stale, no SymPy when warm."""

import os
import subprocess
import sys
import textwrap

import pytest

from rocket_sym.codegen import cache as disk
from rocket_sym.codegen import kernels, safe_store
from rocket_sym.codegen.flight import FUNCTION_NAMES
from rocket_sym.numeric import integrator as rk


def payload(artifact):
    """The content-addressed file a cache artifact's manifest names."""
    return artifact.with_name(safe_store._manifest(artifact)["payload"])


def _run(code, cache_dir, **env):
    environment = dict(os.environ, ROCKET_SYM_CACHE_DIR=str(cache_dir), **env)
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True, text=True,
                          env=environment, timeout=600)


TABLES_AND_MODULES = """
    import contextlib, io, sys
    from rocket_sym.cli import main
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        assert main(["tables", "--format", "csv"]) == 0
    assert len(out.getvalue().splitlines()) == 289
    print(sorted(m for m in ("sympy", "scipy", "matplotlib", "pint") if m in sys.modules))
"""


def test_second_tables_process_imports_no_sympy(tmp_path):
    first = _run(TABLES_AND_MODULES, tmp_path)
    assert first.returncode == 0, first.stderr
    assert "sympy" in first.stdout  # the cold process generated the functions from the model
    second = _run(TABLES_AND_MODULES, tmp_path)
    assert second.returncode == 0, second.stderr
    assert second.stdout.strip() == "[]", second.stdout
    assert second.stderr == ""


def test_parallel_cold_processes_share_the_cache_safely(tmp_path):
    code = "from rocket_sym import drift_ratio; print(repr(drift_ratio(0.1, 0.1, 1.0, 1.0)))"
    env = dict(os.environ, ROCKET_SYM_CACHE_DIR=str(tmp_path))
    procs = [subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              text=True, env=env) for _ in range(2)]
    outs = [p.communicate(timeout=600) for p in procs]
    assert all(p.returncode == 0 for p in procs), outs
    assert outs[0][0] == outs[1][0] and round(float(outs[0][0]), 3) == 0.367  # Table 7
    assert not list(tmp_path.rglob("*.tmp")), "no temporary file left behind"


def test_key_covers_model_sources_versions_and_options(tmp_path):
    names = {p.name for p in disk.model_source_files()}
    assert {"cache.py", "safe_store.py"} <= names  # the cache's own rules enter every key
    from rocket_sym.codegen.imports import import_closure, module_file

    model = {p.name for p in import_closure([module_file("rocket_sym.symbolic.dimensionless"),
                                             module_file("rocket_sym.codegen.kernels")])}
    assert {"dimensionless.py", "quantities.py", "casadi_walker.py", "rhs.py", "cache.py"} <= model
    extra = tmp_path / "integrator_stand_in.py"
    extra.write_text("A = 1\n")
    key = disk.model_key([extra], {"o": 1})
    assert disk.model_key([extra], {"o": 1}) == key
    assert disk.model_key([extra], {"o": 2}) != key
    extra.write_text("A = 2\n")
    assert disk.model_key([extra], {"o": 1}) != key


def test_stale_entry_is_not_served(tmp_path, monkeypatch):
    monkeypatch.setenv("ROCKET_SYM_CACHE_DIR", str(tmp_path))
    kernels.generated.__wrapped__("planar")
    (old,) = list(tmp_path.iterdir())
    # A changed generation option (as a changed model source would) gives a new key, a new entry.
    monkeypatch.setattr(kernels, "OPTIONS", {**kernels.OPTIONS, "format": -1})
    kernels.generated.__wrapped__("planar")
    entries = sorted(tmp_path.iterdir())
    assert len(entries) == 2 and old in entries
    (new,) = [e for e in entries if e != old]
    assert sorted(p.name for p in new.glob("*.casadi.manifest")) == [f"{n}.casadi.manifest"
                                                                     for n in sorted(FUNCTION_NAMES)]


def test_corrupted_files_are_regenerated(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("ROCKET_SYM_CACHE_DIR", str(tmp_path))
    good = kernels.generated.__wrapped__("planar")["span"](1.0, 36.0)
    (entry,) = [p for p in tmp_path.iterdir() if p.name != "quarantine"]
    payload(entry / "span.casadi").write_text("garbage")
    payload(entry / "chunk.casadi").write_bytes(b"\x00\xff" * 10)
    functions = kernels.generated.__wrapped__("planar")
    err = capsys.readouterr().err
    assert err.count("refused") == 2 and ("SHA-256" in err or "bytes" in err), err
    assert float(functions["span"](1.0, 36.0)) == float(good)
    assert disk.load_function(entry / "span.casadi") is not None


def test_empty_function_file_is_treated_as_missing(tmp_path, monkeypatch):
    # casadi.Function.deserialize("") returns a null Function instead of raising.
    monkeypatch.setenv("ROCKET_SYM_CACHE_DIR", str(tmp_path))
    good = kernels.generated.__wrapped__("planar")["span"](1.0, 36.0)
    (entry,) = list(tmp_path.iterdir())
    for name in ("span.casadi", "chunk.casadi"):
        payload(entry / name).write_text("")
    assert disk.load_function(entry / "span.casadi") is None
    functions = kernels.generated.__wrapped__("planar")
    assert float(functions["span"](1.0, 36.0)) == float(good)
    assert disk.load_function(entry / "span.casadi") is not None


@pytest.mark.skipif(disk.find_compiler() is None, reason="needs a C compiler")
def test_corrupted_library_is_rebuilt(tmp_path):
    code = """
        from rocket_sym.numeric import integrator as rk
        c = rk.compiled_drift_ratio(16)
        print(c.compiled, repr(float(c.function(0, 0, 1, 1, 0, 0, 36))))
    """
    first = _run(code, tmp_path)
    assert first.returncode == 0 and first.stdout.startswith("True"), first.stderr
    (library,) = list(tmp_path.rglob("drift_ratio_16.so.manifest"))
    library = library.with_name("drift_ratio_16.so")
    # Replace (never overwrite in place: a loaded library is memory-mapped).
    disk.atomic_write_bytes(payload(library), b"not a library")
    second = _run(code, tmp_path)
    assert second.returncode == 0, second.stderr
    assert second.stdout == first.stdout and "refused" in second.stderr
    assert payload(library).read_bytes()[:4] == b"\x7fELF"


def test_no_compiler_falls_back_to_the_virtual_machine_with_one_line(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("ROCKET_SYM_CACHE_DIR", str(tmp_path))
    # The first-use progress lines (generating the model into this empty cache) are not the point here;
    # the fallback notice is not silenced by ROCKET_SYM_QUIET.
    monkeypatch.setenv("ROCKET_SYM_QUIET", "1")
    monkeypatch.setattr(disk, "find_compiler", lambda: None)
    kernels.notice.cache_clear()
    result = kernels.compiled.__wrapped__("planar", "drift_ratio", 32)
    err = capsys.readouterr().err
    assert not result.compiled
    assert err.count("\n") == 1 and "virtual machine" in err and "no C compiler" in err
    compiled = rk.compiled_drift_ratio(32)
    args = (0.05, 0.0, 0.0, 1.0, 1.0, 0.0, 36.0)
    assert float(result.function(*args)) == pytest.approx(float(compiled.function(*args)), rel=1e-13)


def test_broken_compiler_falls_back_too(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("ROCKET_SYM_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(disk, "find_compiler", lambda: "/bin/false")
    kernels.notice.cache_clear()
    result = kernels.compiled.__wrapped__("planar", "drift_ratio", 16)
    assert not result.compiled and "virtual machine" in capsys.readouterr().err


def test_cache_dir_resolution(monkeypatch, tmp_path):
    monkeypatch.setenv("ROCKET_SYM_CACHE_DIR", str(tmp_path / "a"))
    assert disk.cache_dir() == tmp_path / "a"
    monkeypatch.delenv("ROCKET_SYM_CACHE_DIR")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "x"))
    assert disk.cache_dir() == tmp_path / "x" / "rocket-sym"
    monkeypatch.delenv("XDG_CACHE_HOME")
    monkeypatch.setenv("HOME", str(tmp_path / "h"))
    assert disk.cache_dir() == tmp_path / "h" / ".cache" / "rocket-sym"
