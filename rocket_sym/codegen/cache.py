"""On-disk cache of generated CasADi functions and compiled kernels, keyed by a hash of the model.

The key is a SHA-256 of

* the bytes of every ``rocket_sym/symbolic/*.py`` and ``rocket_sym/codegen/*.py`` file (found with
  :func:`importlib.util.find_spec`, which locates a package without importing it, so checking the key
  imports neither SymPy nor the model), plus any further source files the caller names (the modules
  that assemble the generated functions);
* the versions of CasADi, SymPy (read from the installed distribution's metadata, not by importing
  it), rocket-sym and Python, and the platform;
* the generation options (compiler flags, step chunk, ...), as canonical JSON.

So a change to the model, the generator or a dependency gives a new key: a stale entry is never read,
it is regenerated.  An entry that cannot be read (truncated, corrupted) is regenerated too.  Every file
is written to a temporary name in its final directory and moved into place with :func:`os.replace`,
which is atomic on POSIX, so processes sharing the cache never see half a file.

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

__all__ = [
    "cache_dir",
    "model_key",
    "model_source_files",
    "entry_dir",
    "atomic_write_bytes",
    "save_function",
    "load_function",
    "find_compiler",
    "compile_shared_library",
]

_HASHED_PACKAGES = ("rocket_sym.symbolic", "rocket_sym.codegen")


def cache_dir() -> Path:
    """Return the cache directory (not created).

    Returns
    -------
    pathlib.Path
        ``$ROCKET_SYM_CACHE_DIR``, else ``$XDG_CACHE_HOME/rocket-sym``, else ``~/.cache/rocket-sym``.

    Examples
    --------
    >>> cache_dir().name in {"rocket-sym"} or "ROCKET_SYM_CACHE_DIR" in os.environ
    True
    """
    explicit = os.environ.get("ROCKET_SYM_CACHE_DIR")
    if explicit:
        return Path(explicit)
    xdg = os.environ.get("XDG_CACHE_HOME")
    base = Path(xdg) if xdg else Path.home() / ".cache"
    return base / "rocket-sym"


def model_source_files() -> list[Path]:
    """The source files whose bytes enter every key: ``symbolic/*.py`` and ``codegen/*.py``.

    Returns
    -------
    list of pathlib.Path
        Sorted paths.

    Examples
    --------
    >>> any(p.name == "cache.py" for p in model_source_files())
    True
    """
    files = []
    for package in _HASHED_PACKAGES:
        spec = importlib.util.find_spec(package)
        for location in spec.submodule_search_locations or ():
            files.extend(sorted(Path(location).glob("*.py")))
    return files


def _version(distribution: str) -> str:
    try:
        return importlib.metadata.version(distribution)
    except importlib.metadata.PackageNotFoundError:
        return "absent"


def model_key(extra_files=(), options=None) -> str:
    """Hash the model's source, the caller's source files, the versions involved and the options.

    Parameters
    ----------
    extra_files : iterable of path-like
        Further source files that shape the cached objects (e.g. the integrator's module).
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
    from rocket_sym import __version__

    digest = hashlib.sha256()
    for path in [*model_source_files(), *map(Path, extra_files)]:
        digest.update(path.name.encode())
        digest.update(b"\0")
        digest.update(path.read_bytes())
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
        From :func:`model_key`.

    Returns
    -------
    pathlib.Path
        ``cache_dir() / key[:32]``, created if missing.

    Examples
    --------
    >>> entry_dir(model_key()).is_dir()
    True
    """
    path = cache_dir() / key[:32]
    path.mkdir(parents=True, exist_ok=True)
    return path


def atomic_write_bytes(path, data: bytes) -> None:
    """Write ``data`` to ``path`` through a temporary file in the same directory and ``os.replace``.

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
    path = Path(path)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def save_function(function, path) -> None:
    """Serialise a CasADi function to ``path`` atomically.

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
    atomic_write_bytes(path, function.serialize().encode())


def load_function(path):
    """Load a function saved by :func:`save_function`; ``None`` if missing or unreadable.

    Parameters
    ----------
    path : path-like
        The file.

    Returns
    -------
    casadi.Function or None
        ``None`` when the file is missing or corrupted (the caller regenerates).

    Examples
    --------
    >>> load_function("/nonexistent/f.casadi") is None
    True
    """
    import casadi

    path = Path(path)
    try:
        text = path.read_text()
        function = casadi.Function.deserialize(text)
    except (OSError, UnicodeDecodeError, RuntimeError, ValueError):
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
    >>> (error is None and (d / "a.so").exists()) or find_compiler() is None
    True
    """
    destination = Path(destination)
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
    os.replace(tmp, destination)
    return None
