"""The cache loads nothing that is not the user's own and intact (issue 16): planted, truncated,
bit-flipped, group-writable and foreign entries are refused or regenerated with a notice, and the
numbers stay right; an unusable cache gives a temporary one; concurrent and killed cold starts."""

import os
import random
import shutil
import signal
import subprocess
import sys
import textwrap
import time

import pytest

from rocket_sym.codegen import cache as disk
from rocket_sym.codegen import cache_admin, formula_modules, kernels, safe_store
from rocket_sym.numeric import parameters

EXAMPLE = "rocket_sym/data/generic.toml"
NUMBERS = """
    from rocket_sym import drift_ratio
    from rocket_sym.numeric.parameters import rocket_parameters
    from rocket_sym.numeric.rocket import load_rocket
    from importlib.resources import files
    p = rocket_parameters(load_rocket(files("rocket_sym.data") / "generic.toml"))
    print(repr(float(drift_ratio(0.1, 0.1, 1.0, 1.0))), repr(p.K), repr(p.J), repr(p.tau1))
    # drift_ratio runs the Taylor kernel (a ctypes library); advance runs the generated CasADi functions
    # (serialized .casadi entries and their compiled library): every kind of entry is in use.
    from rocket_sym.numeric.advance import advance
    end = advance("planar", {"K": 0.1, "J": 0.1, "B": 1.0}, 1.0,
                  {"y": 0.0, "ydot": 0.0, "theta": 0.0, "thetadot": 0.0}, 36.0)
    print(repr(float(end["y"])))
"""
CONVERT = """
    from importlib.resources import files
    from rocket_sym.numeric.parameters import rocket_parameters
    from rocket_sym.numeric.rocket import load_rocket
    p = rocket_parameters(load_rocket(files("rocket_sym.data") / "generic.toml"))
    print(repr(p.K), repr(p.J), repr(p.tau1))
"""


def _env(cache_dir):
    # ROCKET_SYM_QUIET: no first-use progress lines, so standard error holds only the cache's own notices.
    return dict(os.environ, ROCKET_SYM_CACHE_DIR=str(cache_dir), ROCKET_SYM_QUIET="1")


def _run(code, cache_dir, timeout=300):
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True, text=True,
                          env=_env(cache_dir), timeout=timeout)


@pytest.fixture(scope="module")
def template(tmp_path_factory):
    """A cache after one clean cold start, and the numbers it printed (every check must print these)."""
    root = tmp_path_factory.mktemp("template") / "cache"
    done = _run(NUMBERS, root)
    assert done.returncode == 0 and done.stderr == "", done.stderr
    return root, done.stdout


@pytest.fixture
def reference(template):
    return template[1]


@pytest.fixture
def warm(template, tmp_path):
    """A private copy of the warm cache (modes kept)."""
    root = tmp_path / "warm"
    shutil.copytree(template[0], root, symlinks=True)
    return root


@pytest.fixture
def fresh_state(monkeypatch):
    monkeypatch.setattr(safe_store, "_STATE", {"fallback": None, "configured": None, "readable": False,
                                               "noticed": set()})


def _entries(root):
    return [p for p in root.iterdir() if cache_admin._KEY.match(p.name)]


def _payloads(root, pattern):
    """The content-addressed payload files of the artifacts matching ``pattern`` (e.g. ``*.so``)."""
    out = []
    for manifest in root.rglob(f"{pattern}{safe_store.MANIFEST_SUFFIX}"):
        artifact = manifest.with_name(manifest.name.removesuffix(safe_store.MANIFEST_SUFFIX))
        out.append(artifact.with_name(safe_store._manifest(artifact)["payload"]))
    return out


def _flip_bit(path, offset_fraction=0.5):
    data = bytearray(path.read_bytes())
    data[int(len(data) * offset_fraction)] ^= 0x10
    path.write_bytes(bytes(data))


def _damage(path, how, scratch):
    if how == "truncate":
        path.write_bytes(path.read_bytes()[: len(path.read_bytes()) // 2])
    elif how == "bit_flip":
        _flip_bit(path)
    elif how == "group_writable":
        path.chmod(0o664)
    else:  # a symbolic link to a copy: never followed
        decoy = scratch / f"decoy-{path.name}"
        decoy.write_bytes(path.read_bytes())
        path.unlink()
        path.symlink_to(decoy)


@pytest.mark.parametrize("damages", [
    {"*.so": "truncate", "*.casadi": "bit_flip", "*.py": "group_writable"},
    {"*.so": "bit_flip", "*.casadi": "replace_by_symlink", "*.py": "truncate"},
    {"*.so": "group_writable", "*.casadi": "truncate", "*.py": "bit_flip"},
])
def test_damaged_entries_are_refused_and_regenerated(warm, tmp_path, reference, damages):
    damaged = 0
    for pattern, how in damages.items():
        targets = _payloads(warm, pattern)
        assert targets, pattern
        _damage(targets[0], how, tmp_path)
        damaged += 1
    second = _run(NUMBERS, warm)
    assert second.returncode == 0, second.stderr
    assert second.stdout == reference  # the numbers are right: nothing damaged was used
    assert second.stderr.count("refused") == damaged, second.stderr
    assert "Traceback" not in second.stderr
    third = _run(NUMBERS, warm)  # regenerated: clean from now on
    assert third.stdout == reference and third.stderr == ""
    assert cache_admin.info(warm)["quarantined"] >= damaged


def test_a_planted_module_without_manifest_is_never_run(warm, tmp_path, reference):
    marker = tmp_path / "pwned"
    for entry in _entries(warm):
        # Code under the artifact's name (as an older cache, or an attacker, would leave it).
        for name in ("numpy_parameters.py", "span.casadi", "drift_ratio_64.so"):
            (entry / name).write_text(f"open({str(marker)!r}, 'w').write('ran')\n")
    again = _run(NUMBERS, warm)
    assert again.stdout == reference and not marker.exists()


def test_a_group_writable_entry_directory_is_quarantined(warm, reference):
    entries = _entries(warm)
    entries[0].chmod(0o777)
    again = _run(NUMBERS, warm)
    assert again.stdout == reference
    assert "writable by group or others (mode 0777)" in again.stderr and "refused" in again.stderr
    assert all(oct(e.stat().st_mode)[-3:] == "700" for e in _entries(warm))


def test_a_cache_writable_by_others_is_not_used(warm, reference):
    # A complete, valid-looking cache, in a directory anyone could have written to.
    shared = warm
    shared.chmod(0o777)
    done = _run(NUMBERS, shared)
    assert done.returncode == 0 and done.stdout == reference
    assert f"cache {shared} unusable ({shared} is writable by group or others (mode 0777))" in done.stderr
    assert done.stderr.count("\n") == 1
    # Not read through either (a read-only cache's entries are, rule 5): the process regenerated everything.
    assert "(same results, regenerated)" in done.stderr and "still read" not in done.stderr


def _make_foreign(path, monkeypatch):
    """Make ``path`` belong to another user: chown as root, else the owner check is told so."""
    if os.geteuid() == 0:
        os.chown(path, 4242, -1)
        return
    inode, real = path.stat().st_ino, safe_store._ownership_problem

    def problem(st):
        return f"owned by uid {st.st_uid + 1}, not by this user" if st.st_ino == inode else real(st)

    monkeypatch.setattr(safe_store, "_ownership_problem", problem)


def test_entries_owned_by_someone_else_are_refused(tmp_path, monkeypatch, fresh_state, capsys):
    monkeypatch.setenv("ROCKET_SYM_CACHE_DIR", str(tmp_path))
    good = float(kernels.generated.__wrapped__("planar")["span"](1.0, 36.0))
    (entry,) = _entries(tmp_path)
    _make_foreign(_payloads(tmp_path, "span.casadi")[0], monkeypatch)
    assert disk.load_function(entry / "span.casadi") is None
    assert "not by this user" in capsys.readouterr().err
    assert float(kernels.generated.__wrapped__("planar")["span"](1.0, 36.0)) == good
    assert disk.load_function(entry / "span.casadi") is not None


def test_pint_cache_is_sealed_and_verified(warm, reference):
    (folder,) = warm.glob("pint-*")
    pickles = sorted(folder.glob("*.pickle"))
    assert pickles and (folder / "MANIFEST.json").exists()
    _flip_bit(pickles[0])
    again = _run(NUMBERS, warm)
    assert again.stdout == reference and "SHA-256 differs" in again.stderr and "pint-" in again.stderr
    (folder,) = warm.glob("pint-*")
    (folder / "extra.pickle").write_bytes(b"planted")
    third = _run(NUMBERS, warm)
    assert third.stdout == reference and "files differ from the manifest" in third.stderr


@pytest.mark.parametrize("where", ["file_in_place", "under_proc", "disk_full"])
def test_unusable_cache_gives_a_temporary_one(tmp_path, reference, where):
    if where == "file_in_place":
        target = tmp_path / "cache"
        target.write_text("not a directory")
        done = _run(NUMBERS, target)
    elif where == "under_proc":
        target = "/proc/rocket-sym-no-cache-here"
        done = _run(NUMBERS, target)
    else:
        target = tmp_path / "full"
        code = textwrap.dedent(f"""
            import errno, os
            from rocket_sym.codegen import safe_store
            real = safe_store.atomic_write
            def full(path, data, mode=0o600):
                if str(path).startswith({str(target)!r}):
                    raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), str(path))
                real(path, data, mode)
            safe_store.atomic_write = full
        """) + textwrap.dedent(NUMBERS)
        done = _run(code, target)
    assert done.returncode == 0, done.stderr
    assert done.stdout == reference
    assert done.stderr.count("using a temporary cache") == 1, done.stderr
    assert "Traceback" not in done.stderr


def test_a_read_only_cache_is_still_read(warm, reference):
    # The file system refuses every write below the cache (EROFS), as a read-only mount does: the process
    # writes to a temporary cache, but reads the intact entries it finds, so nothing is regenerated.
    code = textwrap.dedent(f"""
        import errno, os
        from rocket_sym.codegen import safe_store
        ROOT = {str(warm)!r}
        def read_only(real):
            def call(path, *args, **kwargs):
                if os.fspath(path).startswith(ROOT):
                    if real is os.mkdir and os.path.lexists(path):
                        raise FileExistsError(errno.EEXIST, os.strerror(errno.EEXIST), os.fspath(path))
                    raise OSError(errno.EROFS, os.strerror(errno.EROFS), os.fspath(path))
                return real(path, *args, **kwargs)
            return call
        os.utime, os.mkdir, os.replace = read_only(os.utime), read_only(os.mkdir), read_only(os.replace)
        safe_store.atomic_write = read_only(safe_store.atomic_write)
        WRITTEN = []
        def counted(real):
            def call(path, data, *args):
                WRITTEN.append(os.fspath(path))
                return real(path, data, *args)
            return call
        safe_store.write_artifact = counted(safe_store.write_artifact)
    """) + textwrap.dedent(NUMBERS) + "print('written', WRITTEN)\n"
    done = _run(code, warm)
    assert done.returncode == 0, done.stderr
    assert done.stdout == reference + "written []\n"
    assert done.stderr.count("using a temporary cache") == 1 and "still read" in done.stderr, done.stderr
    # A damaged entry in the read-only cache is not used (it cannot be quarantined): it is regenerated.
    _flip_bit(_payloads(warm, "span.casadi")[0])
    again = _run(code, warm)
    assert again.returncode == 0 and "Traceback" not in again.stderr, again.stderr
    assert again.stdout.startswith(reference) and "span.casadi" in again.stdout
    assert "SHA-256 differs" in again.stderr and "left in place" in again.stderr


def test_no_entry_of_a_root_that_others_may_write_is_read_through(tmp_path, monkeypatch, fresh_state):
    # The fallback's read-through (rule 5) reads only a root that passes rule 1: a valid-looking artifact
    # in a root writable by others is not returned, even once the process has moved to a temporary cache.
    root = tmp_path / "shared"
    artifact = root / ("a" * 32) / "note.txt"
    safe_store.secure_directory(root)
    safe_store.secure_directory(artifact.parent)
    safe_store.write_artifact(artifact, b"planted")
    fallback = safe_store.fallback_root(root, "test")
    assert safe_store.read_artifact(artifact)[1] == b"planted"  # rule 1 holds: read through
    monkeypatch.setattr(safe_store, "_STATE", {"fallback": None, "configured": None, "readable": False,
                                               "noticed": set()})
    root.chmod(0o777)
    assert safe_store.fallback_root(root, "test") != fallback
    assert safe_store.read_artifact(artifact) is None


def test_a_refused_entry_that_cannot_be_moved_is_named_and_left(tmp_path, monkeypatch, fresh_state, capsys):
    # A read-only cache: neither os.replace nor rmtree can move the entry; the notice must not claim it did.
    entry = tmp_path / ("b" * 32)
    safe_store.secure_directory(tmp_path)
    safe_store.secure_directory(entry)
    (tmp_path / "quarantine").mkdir(mode=0o700)

    def refuse(*args, **kwargs):
        raise OSError(30, "Read-only file system")
    monkeypatch.setattr(safe_store.os, "replace", refuse)
    monkeypatch.setattr(safe_store.shutil, "rmtree", lambda *a, **k: None)
    safe_store.quarantine(entry, "a test")
    assert entry.is_dir() and "left in place" in capsys.readouterr().err


def test_a_symlinked_entry_is_quarantined_inside_the_cache(tmp_path, fresh_state):
    root = tmp_path / "cache"
    safe_store.secure_directory(root)
    (tmp_path / "elsewhere").mkdir()
    link = root / ("c" * 32)
    link.symlink_to(tmp_path / "elsewhere")
    safe_store.quarantine(link, "a link")
    assert not os.path.lexists(link) and (root / "quarantine").is_dir()
    assert not (tmp_path / "quarantine").exists()


def test_sweep_removes_leftovers_and_old_keys(tmp_path):
    old_key, live_key = tmp_path / ("a" * 32), tmp_path / ("b" * 32)
    for entry in (old_key, live_key):
        entry.mkdir(mode=0o700)
    (live_key / ".x.tmp").write_bytes(b"")
    (live_key / "chunk_123.c").write_text("int x;")
    (live_key / "orphan.0123456789abcdef.so").write_bytes(b"")
    (live_key / "young.tmp").write_bytes(b"")
    now = time.time()
    for item in (live_key / ".x.tmp", live_key / "chunk_123.c", live_key / "orphan.0123456789abcdef.so"):
        os.utime(item, (now - 2 * cache_admin.STALE_SECONDS,) * 2)
    os.utime(old_key, (now - 40 * 86400,) * 2)
    removed = {p.name for p in cache_admin.sweep(tmp_path)}
    assert removed == {old_key.name, ".x.tmp", "chunk_123.c", "orphan.0123456789abcdef.so"}
    assert (live_key / "young.tmp").exists()  # may belong to a process writing right now


def test_cache_info_and_clear_commands(warm):
    env = _env(warm)
    info = subprocess.run([sys.executable, "-m", "rocket_sym.cli", "cache", "info", "--format", "json"],
                          capture_output=True, text=True, env=env)
    assert info.returncode == 0 and '"entries"' in info.stdout and str(warm) in info.stdout
    clear = subprocess.run([sys.executable, "-m", "rocket_sym.cli", "cache", "clear"],
                           capture_output=True, text=True, env=env)
    assert clear.returncode == 0 and "removed" in clear.stdout
    assert not _entries(warm) and not list(warm.glob("pint-*"))


def test_concurrent_cold_starts(tmp_path, monkeypatch):
    """Four processes at once on an empty cache, two rounds: all the same numbers, no notice.

    They race on pint's sealed folder and the generated NumPy module (the CasADi functions and the
    compiled libraries go through the same code: payload, then manifest; the issue's crash was pint's).
    """
    monkeypatch.setenv("ROCKET_SYM_CACHE_DIR", str(tmp_path / "alone"))
    from importlib.resources import files

    from rocket_sym.numeric.rocket import load_rocket
    p = parameters.rocket_parameters(load_rocket(files("rocket_sym.data") / "generic.toml"))
    expected = f"{p.K!r} {p.J!r} {p.tau1!r}\n"
    for round_ in range(2):
        root = tmp_path / f"round{round_}"
        procs = [subprocess.Popen([sys.executable, "-c", textwrap.dedent(CONVERT)], stdout=subprocess.PIPE,
                                  stderr=subprocess.PIPE, text=True, env=_env(root)) for _ in range(4)]
        outs = [p.communicate(timeout=300) for p in procs]
        assert all(p.returncode == 0 for p in procs), outs
        assert all(out == expected and err == "" for out, err in outs), outs
        assert not list(root.rglob("*.tmp")) and not list(root.rglob("*.c"))


def test_killed_cold_start_then_clean_rerun(tmp_path, reference):
    rng = random.Random()
    seed = rng.randrange(10**6)
    rng.seed(seed)
    for attempt in range(2):
        root = tmp_path / f"kill{attempt}"
        proc = subprocess.Popen([sys.executable, "-c", textwrap.dedent(NUMBERS)], stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, env=_env(root))
        time.sleep(rng.uniform(0.3, 4.0))
        proc.send_signal(signal.SIGKILL)
        proc.communicate()
        rerun = _run(NUMBERS, root)
        assert rerun.returncode == 0, (seed, rerun.stderr)
        assert rerun.stdout == reference, seed
        assert "Traceback" not in rerun.stderr, seed


def test_parameters_module_damaged_by_one_character(tmp_path, monkeypatch, fresh_state, capsys):
    """The issue's case: one line end cut from the parameters module gave a wrong ε silently."""
    monkeypatch.setenv("ROCKET_SYM_CACHE_DIR", str(tmp_path))
    module = parameters.generated()
    source = _payloads(tmp_path, "numpy_parameters.py")[0]
    text = source.read_text()
    source.write_text(text.replace("\n", "", 1))
    formula_modules._LOADED.clear()  # as the next process: this one keeps the module it verified
    again = parameters.generated()
    assert "refused" in capsys.readouterr().err
    assert again.FORMULA_TEXT == module.FORMULA_TEXT


def test_clear_says_what_a_read_only_cache_kept(tmp_path, monkeypatch, capsys):
    from rocket_sym.cli import main

    (tmp_path / ("d" * 32)).mkdir()
    monkeypatch.setenv("ROCKET_SYM_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(cache_admin.shutil, "rmtree", lambda *a, **k: None)  # as a read-only mount does
    assert cache_admin.clear(tmp_path) == (0, 1)
    assert main(["cache", "clear"]) == 1
    out, err = capsys.readouterr()
    assert "removed 0 item(s)" in out and "1 item(s)" in err and "could not be removed" in err


def test_the_first_use_line_promises_no_cache_once_it_is_temporary(tmp_path, fresh_state):
    from rocket_sym.codegen import progress

    assert progress._cache_hint().endswith("for next time")
    safe_store.fallback_root(tmp_path / "unusable", "a test")
    assert progress._cache_hint() == "not in the cache; kept for this process only"


def test_a_root_named_like_an_entry_keeps_its_quarantine_inside(tmp_path, fresh_state):
    # Review: a cache root called by 32 hex digits (a uuid4().hex) sent pint's folder's quarantine beside it.
    root = tmp_path / ("e" * 32)
    sealed = root / "pint-0.0"
    safe_store.secure_directory(root)
    safe_store.secure_directory(sealed)
    safe_store.quarantine(sealed, "a test")
    assert (root / "quarantine").is_dir() and not (tmp_path / "quarantine").exists()
    entry_file = root / ("f" * 32) / "a.txt"
    safe_store.secure_directory(entry_file.parent)
    entry_file.write_text("x")
    safe_store.quarantine(entry_file, "a test")
    assert not entry_file.exists() and not (tmp_path / "quarantine").exists()
