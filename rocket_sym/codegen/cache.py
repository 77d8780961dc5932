"""On-disk cache of generated CasADi functions and compiled kernels, keyed by a hash of the model.

The key is a SHA-256 of

* the bytes of the source files the cached objects are built from: the files the caller names (the model's
  module, the generator's module) and every ``rocket_sym`` module they import, transitively
  (:func:`rocket_sym.codegen.imports.import_closure`: the import statements are read as text, anywhere
  in a file, including the imports inside functions and the names a package's lazy ``__init__`` maps to
  modules; nothing is imported, so checking the key imports neither SymPy nor the model).  An edit to a module a model does
  not import leaves its key, and its cache entry, as they are;
* the versions of CasADi, SymPy (read from the installed distribution's metadata, not by importing
  it), rocket-sym and Python, and the platform;
* the generation options (compiler flags, step chunk, ...), as canonical JSON.

So a change to the model, the generator, a module they import or a dependency gives a new key: a stale entry is never read,
it is regenerated.  Nothing read back is trusted unchecked (:mod:`rocket_sym.codegen.safe_store`, the
rules in ``docs/safety.md``): directories are created 0700 and must be the user's own and not writable
by group or others; every artifact is written as a content-addressed file plus a SHA-256 manifest
(manifest last, both through a temporary file and :func:`os.replace`), and verified before it is
deserialised, imported or loaded with ``dlopen``; a failing artifact is quarantined and regenerated,
with a one-line notice.  Any :class:`OSError` from the cache (unwritable, read-only, a file in its place,
a full disk) moves the process to a temporary cache, with one notice: the results are the same.

The cache directory is ``$ROCKET_SYM_CACHE_DIR`` if set, else ``$XDG_CACHE_HOME/rocket-sym``, else
``~/.cache/rocket-sym``.

Examples
--------
>>> key = model_key(options={"example": 1})
>>> len(key)
64
>>> key == model_key(options={"example": 1}) != model_key(options={"example": 2})
True
"""

from __future__ import annotations

import functools
import hashlib
import importlib.metadata
import importlib.util
import json
import os
import platform
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from rocket_sym.codegen import safe_store as store
from rocket_sym.codegen import imports

__all__ = [
    "cache_dir",
    "model_key",
    "model_source_files",
    "entry_dir",
    "atomic_write_bytes",
    "save_function",
    "load_function",
    "find_compiler",
    "load_ctypes_library",
    "compile_shared_library",
    "configured_dir",
    "write_bytes",
    "read_bytes",
    "load_library",
    "load_module",
    "sealed_folder",
]



def cache_dir() -> Path:
    """Return the cache directory in use (not created).

    Returns
    -------
    pathlib.Path
        :func:`configured_dir`, or the process's temporary cache once the configured one failed.

    Examples
    --------
    >>> cache_dir().name in {"rocket-sym"} or "ROCKET_SYM_CACHE_DIR" in os.environ
    True
    """
    return store.active_fallback() or configured_dir()


def configured_dir() -> Path:
    """The configured cache directory (not created).

    Returns
    -------
    pathlib.Path
        ``$ROCKET_SYM_CACHE_DIR``, else ``$XDG_CACHE_HOME/rocket-sym``, else ``~/.cache/rocket-sym``.
    """
    explicit = os.environ.get("ROCKET_SYM_CACHE_DIR")
    if explicit:
        return Path(explicit)
    xdg = os.environ.get("XDG_CACHE_HOME")
    base = Path(xdg) if xdg else Path.home() / ".cache"
    return base / "rocket-sym"


def model_source_files() -> list[Path]:
    """The source files whose bytes enter every key: this module's own import closure (the cache's rules).

    Returns
    -------
    list of pathlib.Path
        Sorted paths; the model's and generator's files are added by each key's caller
        (:func:`model_key`'s ``extra_files``) with their own import closure.

    Examples
    --------
    >>> sorted(p.name for p in model_source_files())[:3]
    ['__init__.py', '__init__.py', 'cache.py']
    """
    return imports.import_closure([Path(__file__)])


@functools.lru_cache(maxsize=None)
def _version(distribution: str) -> str:
    # Read once per process: parsing a distribution's metadata costs milliseconds, and model_key is
    # called for every generated module a computation looks up.
    try:
        return importlib.metadata.version(distribution)
    except importlib.metadata.PackageNotFoundError:
        return "absent"


def model_key(extra_files=(), options=None) -> str:
    """Hash the caller's source files and their import closure, the versions involved and the options.

    Parameters
    ----------
    extra_files : iterable of path-like
        The source files that shape the cached objects (the model's module, the generator's); every
        ``rocket_sym`` module they import enters the key too
        (:func:`rocket_sym.codegen.imports.import_closure`), and so do this module's own.
    options : dict, optional
        Generation options; JSON-serialisable.

    Returns
    -------
    str
        A 64-character hexadecimal SHA-256 digest.

    Examples
    --------
    >>> model_key() == model_key()
    True
    """
    roots = (Path(__file__), *map(Path, extra_files))
    memo_key = (imports.package_root(), roots, json.dumps(options or {}, sort_keys=True))
    known = _KEYS.get(memo_key)
    if known is not None and all(_stamp(path) == stamp for path, stamp in known[0]):
        return known[1]
    closure = imports.import_closure(roots)
    stamps = tuple((path, _stamp(path)) for path in closure)
    key = _digest(closure, options)
    _KEYS[memo_key] = (stamps, key)
    return key


_KEYS: dict = {}
"""Per process: ``(package root, roots, options) -> (((path, (mtime_ns, size)), ...), key)``; a key is recomputed when any
file of its import closure has changed since (the closure itself is recomputed then too)."""


def _stamp(path: Path) -> tuple[int, int] | None:
    try:
        st = path.stat()
    except OSError:
        return None
    return st.st_mtime_ns, st.st_size


def _digest(closure, options) -> str:
    from rocket_sym import __version__

    digest = hashlib.sha256()
    root = imports.package_root()
    for path in closure:
        digest.update((str(path.relative_to(root)) if path.is_relative_to(root) else path.name).encode())
        digest.update(b"\0")
        digest.update(imports.source_bytes(path))
        digest.update(b"\0")
    versions = {
        "casadi": _version("casadi"),
        "sympy": _version("sympy"),
        "scipy": _version("scipy"),
        "rocket-sym": __version__,
        "python": sys.version,
        "platform": platform.platform(),
        "machine": platform.machine(),
    }
    digest.update(json.dumps({"versions": versions, "options": options or {}}, sort_keys=True).encode())
    return digest.hexdigest()


def entry_dir(key: str) -> Path:
    """Return (and create) the directory of one cache entry.

    Parameters
    ----------
    key : str
        A SHA-256 hex digest from :func:`model_key`; its first 32 characters name the directory.

    Returns
    -------
    pathlib.Path
        ``cache_dir() / key[:32]``, created (mode 0700) if missing; an existing one that is not the
        user's own or is writable by group or others is quarantined and created afresh.  When the cache
        cannot be used the directory is in the process's temporary cache.

    Examples
    --------
    >>> entry_dir(model_key()).is_dir()
    True
    """
    try:
        return _entry_in(cache_dir(), key)
    except OSError as err:
        return _entry_in(_fall_back(err), key)


def _fall_back(err: OSError) -> Path:
    return store.fallback_root(configured_dir(), _reason(err))


def _reason(err: OSError) -> str:
    if err.filename and err.strerror:
        return f"{err.strerror}: {err.filename}"
    return str(err)


def _entry_in(root: Path, key: str) -> Path:
    from rocket_sym.codegen import cache_admin

    store.secure_directory(root, follow=True)
    path = root / key[:32]
    fresh = not os.path.lexists(path)
    try:
        store.secure_directory(path)
    except PermissionError as err:
        if not os.path.lexists(path) or store.check_directory(root, follow=True):
            raise
        store.quarantine(path, str(err).removeprefix(f"{path} is "))
        store.secure_directory(path)
    if fresh:
        cache_admin.sweep(root, keep=path)
    else:
        os.utime(path)  # last use, for the clean-up of old key directories
    return path


def _guarded(operation, path):
    """``operation(path)`` in the cache, or in the temporary cache after an OSError."""
    try:
        return operation(store.resolve(path))
    except OSError as err:
        _fall_back(err)
        target = store.resolve(path)
        store.secure_directory(target.parent)
        return operation(target)


def write_bytes(path, data: bytes) -> None:
    """Store ``data`` as the cache artifact ``path`` (payload and SHA-256 manifest, atomically).

    Parameters
    ----------
    path : path-like
        ``entry_dir(key) / name``.
    data : bytes

    Examples
    --------
    >>> p = entry_dir(model_key(options={"doc": "write_bytes"})) / "note.txt"
    >>> write_bytes(p, b"kept"); read_bytes(p)
    b'kept'
    """
    _guarded(lambda target: store.write_artifact(target, data), path)


def read_bytes(path) -> bytes | None:
    """The verified content of the cache artifact ``path``, or ``None`` (missing or refused).

    Parameters
    ----------
    path : path-like

    Returns
    -------
    bytes or None
    """
    found = store.read_artifact(path)
    return None if found is None else found[1]


def atomic_write_bytes(path, data: bytes) -> None:
    """Write ``data`` to ``path`` through a temporary file in the same directory and ``os.replace``.

    For files outside the cache; a cache artifact is written with :func:`write_bytes` (with its manifest).

    Parameters
    ----------
    path : path-like
        Destination.
    data : bytes
        Content.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "a.bin"
    >>> atomic_write_bytes(p, b"abc"); p.read_bytes()
    b'abc'
    """
    store.atomic_write(path, data, mode=0o644)


def save_function(function, path) -> None:
    """Serialise a CasADi function to the cache artifact ``path`` (atomically, with its manifest).

    Parameters
    ----------
    function : casadi.Function
        An SX or MX function without external dependencies.
    path : path-like
        Destination file.

    Examples
    --------
    >>> import casadi, tempfile, pathlib
    >>> x = casadi.SX.sym("x")
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "f.casadi"
    >>> save_function(casadi.Function("f", [x], [2 * x]), p)
    >>> float(load_function(p)(3))
    6.0
    """
    write_bytes(path, function.serialize().encode())


def load_function(path):
    """Load a function saved by :func:`save_function`, verified first; ``None`` if missing or refused.

    Parameters
    ----------
    path : path-like
        The file.

    Returns
    -------
    casadi.Function or None
        ``None`` when the artifact is missing, or fails its checks (then quarantined with a notice);
        the caller regenerates.

    Examples
    --------
    >>> load_function("/nonexistent/f.casadi") is None
    True
    """
    import casadi

    data = read_bytes(path)
    if data is None:
        return None
    try:
        function = casadi.Function.deserialize(data.decode())
    except (UnicodeDecodeError, RuntimeError, ValueError):
        return None
    # An empty file deserializes to a null Function rather than raising.
    return None if function.is_null() else function


def find_compiler() -> str | None:
    """Return the C compiler to use: ``$CC`` if set and found, else ``cc``, ``gcc`` or ``clang``.

    Returns
    -------
    str or None
        The compiler's path, or ``None`` when there is none.

    Examples
    --------
    >>> find_compiler() is None or os.path.exists(find_compiler())
    True
    """
    for name in (os.environ.get("CC"), "cc", "gcc", "clang"):
        if name:
            found = shutil.which(name)
            if found:
                return found
    return None


def compile_shared_library(source, destination, compiler: str, flags=("-O2",)) -> str | None:
    """Compile a C file into a shared library, atomically; return an error message or ``None``.

    Parameters
    ----------
    source : path-like
        The C source.
    destination : path-like
        The library to create (written under a temporary name, then moved into place).
    compiler : str
        The compiler executable.
    flags : sequence of str
        Optimisation flags (``-fPIC -shared`` and ``-lm`` are added).

    Returns
    -------
    str or None
        ``None`` on success, else the compiler's message.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> d = pathlib.Path(tempfile.mkdtemp())
    >>> _ = (d / "a.c").write_text("double twice(double x) { return 2 * x; }\\n")
    >>> error = compile_shared_library(d / "a.c", d / "a.so", find_compiler() or "cc")
    >>> error is None or find_compiler() is None
    True
    >>> sorted(p.name.split(".")[-1] for p in d.iterdir())  # a.c, a.<sha256[:16]>.so, a.so.manifest
    ['c', 'manifest', 'so']
    """
    return _guarded(lambda target: _compile_into(source, target, compiler, flags), destination)


def _compile_into(source, destination: Path, compiler: str, flags) -> str | None:
    fd, tmp = tempfile.mkstemp(dir=destination.parent, prefix=f".{destination.name}.", suffix=".tmp")
    os.close(fd)
    command = [compiler, *flags, "-fPIC", "-shared", str(source), "-o", tmp, "-lm"]
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=300)
    except (OSError, subprocess.SubprocessError) as err:
        Path(tmp).unlink(missing_ok=True)
        return f"{' '.join(command)}: {err}"
    if done.returncode != 0:
        Path(tmp).unlink(missing_ok=True)
        return (done.stderr or done.stdout or f"exit status {done.returncode}").strip()
    try:
        data = Path(tmp).read_bytes()
        digest = hashlib.sha256(data).hexdigest()
        payload = store.payload_name(destination, digest)
        os.chmod(tmp, 0o700)
        os.replace(tmp, destination.with_name(payload))
    finally:
        Path(tmp).unlink(missing_ok=True)
    store.write_manifest(destination, payload, digest, len(data))
    return None


def load_library(name: str, path):
    """``casadi.external(name, ...)`` of a library compiled by :func:`compile_shared_library`, verified first.

    Parameters
    ----------
    name : str
        The function's name in the library.
    path : path-like
        The library's artifact name (the ``destination`` given to :func:`compile_shared_library`).

    Returns
    -------
    casadi.Function or None
        The library's function ``name`` (inputs and outputs as compiled); ``None`` when the library is
        missing, fails its checks (quarantined, with a notice) or CasADi refuses it (a ``RuntimeError``,
        e.g. no function ``name`` in it; quarantined likewise).

    Examples
    --------
    >>> load_library("f", "/nonexistent/f.so") is None
    True
    """
    import casadi

    return _open_verified(path, lambda payload: casadi.external(name, payload), RuntimeError)


def load_ctypes_library(path):
    """``ctypes.CDLL`` of a library compiled by :func:`compile_shared_library`, verified first.

    Parameters
    ----------
    path : path-like
        The library's artifact name (the ``destination`` given to :func:`compile_shared_library`).

    Returns
    -------
    ctypes.CDLL or None
        The loaded library, its functions untyped until the caller sets ``argtypes`` and ``restype``;
        ``None`` when the library is missing, fails its checks (quarantined, with a notice) or the
        dynamic loader refuses it (an ``OSError``, e.g. a library built for another machine; quarantined
        likewise).

    Examples
    --------
    >>> load_ctypes_library("/nonexistent/f.so") is None
    True
    """
    import ctypes

    return _open_verified(path, ctypes.CDLL, OSError)


def _open_verified(path, opener, failure):
    """``opener(payload path)`` of the artifact ``path`` once its checks pass; a library that the opener
    refuses (``failure``) is quarantined. None when missing, refused or unloadable."""
    found = store.read_artifact(path)
    if found is None:
        return None
    try:
        return opener(str(found[0]))
    except failure as err:
        store.quarantine(found[0], f"cannot be loaded: {str(err).strip().splitlines()[0]}")
        return None


def load_module(path, module_name: str):
    """Import the generated Python module stored as the artifact ``path``, from its verified bytes.

    Parameters
    ----------
    path : path-like
        The artifact (``<entry>/numpy_parameters.py``).
    module_name : str
        Name of the module object.

    Returns
    -------
    types.ModuleType or None
        ``None`` when missing, refused (quarantined, with a notice) or not valid Python.
    """
    import types

    found = store.read_artifact(path)
    if found is None:
        return None
    module = types.ModuleType(module_name)
    module.__file__ = str(found[0])
    try:
        exec(compile(found[1], str(found[0]), "exec"), module.__dict__)  # noqa: S102 - verified bytes
    except (SyntaxError, ImportError, NameError, AttributeError, TypeError, ValueError) as err:
        store.quarantine(found[0], f"does not run: {type(err).__name__}")
        return None
    return module


def sealed_folder(name: str, build):
    """``build(folder)`` on the cache's sealed folder ``name`` (pint's cache), verified or built afresh.

    Parameters
    ----------
    name : str
        Folder name under the cache root.
    build : callable
        ``build(path) -> object``.

    Returns
    -------
    object
        What ``build`` returned.
    """
    def run(root):
        store.secure_directory(root, follow=True)
        return store.sealed_directory(root / name, build)

    try:
        return run(cache_dir())
    except OSError as err:
        return run(_fall_back(err))
