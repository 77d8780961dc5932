"""The cache's file layer: directories that are the user's own, files that are intact, writes that are atomic.

Rules (``docs/safety.md``), applied before anything read from the cache is loaded (``dlopen`` of a
library, import of a generated module, deserialisation of a CasADi function or a pickle):

1. Every directory is created with mode 0700.  The cache root and each entry directory must be owned by
   the user and not writable by group or others; an entry directory that fails is quarantined.  A root
   that fails makes the whole cache unusable for this process (rule 5).
2. Each cached file (an *artifact*, e.g. ``chunk.casadi``) is stored under a content-addressed name
   (``chunk.<16 hex of its SHA-256>.casadi``) with a *manifest* ``chunk.casadi.manifest`` naming that
   file, its size and its full SHA-256.  The payload is written first, the manifest last, each through a
   temporary file and :func:`os.replace`, so a reader sees either the old artifact, the new one, or none;
   two processes writing the same artifact at once never pair one's manifest with the other's bytes.
3. A reader opens the manifest and the payload without following symbolic links, checks owner and mode
   (owned by the user, not group/other-writable, a regular file), size and SHA-256, and only then hands
   the bytes (or the verified path, for ``dlopen``) to the loader.  A failing artifact is moved to
   ``<root>/quarantine/`` and reported in one line on standard error; the caller regenerates it.
4. A *sealed directory* (pint's cache) is a directory built privately, given a ``MANIFEST.json`` of every
   file, and renamed into place; it is used only while every file matches.
5. Any :class:`OSError` (permission, read-only file system, a file where the directory should be, a full
   disk) switches the process to a temporary cache directory, removed at exit, with one notice: the
   numbers are the same.  Everything is written there; an artifact not found there is still read from
   the configured cache, under rules 1 and 3, so a read-only cache keeps its entries and only what it
   lacks is regenerated.  A refused artifact that cannot be moved to quarantine is left where it is
   (named in the notice) and not used.

Examples
--------
>>> import tempfile, pathlib
>>> d = pathlib.Path(tempfile.mkdtemp())
>>> write_artifact(d / "a.txt", b"abc")
>>> read_artifact(d / "a.txt")[1]
b'abc'
"""

from __future__ import annotations

import atexit
import contextlib
import hashlib
import json
import os
import re
import shutil
import stat
import sys
import tempfile
import time
from pathlib import Path

__all__ = [
    "notice",
    "check_directory",
    "secure_directory",
    "fallback_root",
    "active_fallback",
    "resolve",
    "atomic_write",
    "write_artifact",
    "read_artifact",
    "quarantine",
    "sealed_directory",
    "MANIFEST_SUFFIX",
    "ENTRY_NAME",
]

MANIFEST_SUFFIX = ".manifest"
ENTRY_NAME = re.compile(r"^[0-9a-f]{32}$")
"""The name of an entry directory: the first 32 hex digits of its key."""
_MANIFEST_MAX = 65536
_PAYLOAD = re.compile(r"^[A-Za-z0-9_.+-]+\.[0-9a-f]{16}(\.[A-Za-z0-9]+)?$")
_STATE: dict = {"fallback": None, "configured": None, "readable": False, "noticed": set()}
"""Per-process state: the temporary cache once in use, whether the configured one may still be read (rule 5),
and the notices already printed."""


def notice(message: str) -> None:
    """Print ``rocket-sym: <message>`` once per process on standard error.

    Parameters
    ----------
    message : str
        One line.
    """
    if message not in _STATE["noticed"]:
        _STATE["noticed"].add(message)
        print(f"rocket-sym: {message}", file=sys.stderr)


def _ownership_problem(st: os.stat_result) -> str | None:
    if st.st_uid != os.geteuid():
        return f"owned by uid {st.st_uid}, not by this user (uid {os.geteuid()})"
    if st.st_mode & 0o022:
        return f"writable by group or others (mode {stat.S_IMODE(st.st_mode):04o})"
    return None


def check_directory(path, follow: bool = False) -> str | None:
    """Why ``path`` is not a directory safe to load from (``None`` when it is).

    Parameters
    ----------
    path : path-like
        An existing directory.
    follow : bool
        Follow a symbolic link at ``path`` itself (the configured root may be one); entries may not.

    Returns
    -------
    str or None
        The problem, e.g. ``"writable by group or others (mode 0777)"``.

    Examples
    --------
    >>> import tempfile
    >>> check_directory(tempfile.mkdtemp()) is None
    True
    """
    st = os.stat(path) if follow else os.lstat(path)
    if not stat.S_ISDIR(st.st_mode):
        return "not a directory"
    return _ownership_problem(st)


def secure_directory(path, follow: bool = False) -> Path:
    """Create ``path`` (mode 0700) if missing and check it (rule 1).

    Parameters
    ----------
    path : path-like
    follow : bool
        See :func:`check_directory`.

    Returns
    -------
    pathlib.Path

    Raises
    ------
    PermissionError
        If the directory is not the user's own or others can write to it (the message names the path).
    OSError
        If it cannot be created.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    try:
        path.mkdir(mode=0o700)
    except FileExistsError:
        pass
    problem = check_directory(path, follow=follow)
    if problem:
        raise PermissionError(f"{path} is {problem}")
    return path


def active_fallback() -> Path | None:
    """The temporary cache of this process, if one is in use."""
    return _STATE["fallback"]


def fallback_root(configured, reason: str) -> Path:
    """Switch this process to a temporary cache (rule 5) and return it; one notice.

    Parameters
    ----------
    configured : path-like
        The cache directory that could not be used.
    reason : str
        Why (the :class:`OSError`'s message).

    Returns
    -------
    pathlib.Path
        A fresh 0700 directory, removed when the process exits.
    """
    if _STATE["fallback"] is None:
        root = Path(tempfile.mkdtemp(prefix="rocket-sym-cache-"))
        atexit.register(shutil.rmtree, root, ignore_errors=True)
        _STATE["fallback"], _STATE["configured"] = root, Path(configured)
        try:  # a root that fails rule 1 (someone else's, or writable by others) is never read
            _STATE["readable"] = os.path.isdir(configured) and check_directory(configured, follow=True) is None
        except OSError:
            _STATE["readable"] = False
        notice(f"cache {configured} unusable ({reason}); using a temporary cache for this process "
               + ("(same results; the entries it has are still read, what it lacks is regenerated)"
                  if _STATE["readable"] else "(same results, regenerated)"))
    return _STATE["fallback"]


def resolve(path) -> Path:
    """``path``, moved into the temporary cache when the process has switched to it.

    Parameters
    ----------
    path : path-like
        A path inside the configured cache directory.

    Returns
    -------
    pathlib.Path
        The same path, or its counterpart in the per-process temporary cache.
    """
    path = Path(path)
    root, configured = _STATE["fallback"], _STATE["configured"]
    if root is None or root in path.parents:
        return path
    try:
        return root / path.relative_to(configured)
    except ValueError:
        return root / path.parent.name / path.name


def atomic_write(path, data: bytes, mode: int = 0o600) -> None:
    """Write ``data`` to ``path`` through a temporary file in the same directory and :func:`os.replace`.

    Parameters
    ----------
    path : path-like
        Destination (a symbolic link there is replaced, not followed).
    data : bytes
    mode : int
        Permissions of the file.
    """
    path = Path(path)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
            handle.flush()
            os.fsync(handle.fileno())
        os.chmod(tmp, mode)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def payload_name(path: Path, digest: str) -> str:
    """``chunk.casadi`` with SHA-256 ``digest`` -> ``chunk.<digest[:16]>.casadi``."""
    suffix = path.suffix
    stem = path.name[: -len(suffix)] if suffix else path.name
    return f"{stem}.{digest[:16]}{suffix}"


def write_manifest(path: Path, payload: str, digest: str, size: int) -> None:
    """Write the manifest of artifact ``path`` last (rule 2)."""
    record = {"format": 1, "artifact": path.name, "payload": payload, "sha256": digest, "size": size}
    atomic_write(path.with_name(path.name + MANIFEST_SUFFIX), json.dumps(record, sort_keys=True).encode())


def write_artifact(path, data: bytes, mode: int = 0o600) -> None:
    """Store ``data`` as the artifact ``path``: the content-addressed payload, then its manifest.

    Parameters
    ----------
    path : path-like
        The artifact's name in its entry directory (``<entry>/chunk.casadi``).
    data : bytes
    mode : int
        Permissions of the payload (0700 for a library).
    """
    path = Path(path)
    digest = hashlib.sha256(data).hexdigest()
    name = payload_name(path, digest)
    atomic_write(path.with_name(name), data, mode)
    write_manifest(path, name, digest, len(data))


def _read_nofollow(path: Path, limit: int | None = None) -> tuple[bytes, os.stat_result]:
    fd = os.open(path, os.O_RDONLY | os.O_NOFOLLOW | getattr(os, "O_NONBLOCK", 0))
    with os.fdopen(fd, "rb") as handle:
        st = os.fstat(handle.fileno())
        if not stat.S_ISREG(st.st_mode):
            raise ValueError("not a regular file")
        problem = _ownership_problem(st)
        if problem:
            raise ValueError(problem)
        if limit is not None and st.st_size > limit:
            raise ValueError(f"{st.st_size} bytes, more than a manifest holds")
        return handle.read(), st


def _manifest(path: Path) -> dict:
    data, _ = _read_nofollow(path.with_name(path.name + MANIFEST_SUFFIX), _MANIFEST_MAX)
    record = json.loads(data.decode("utf-8"))
    if not (isinstance(record, dict) and record.get("format") == 1 and record.get("artifact") == path.name
            and isinstance(record.get("payload"), str) and _PAYLOAD.match(record["payload"])
            and isinstance(record.get("sha256"), str) and isinstance(record.get("size"), int)):
        raise ValueError("malformed manifest")
    return record


def read_artifact(path) -> tuple[Path, bytes] | None:
    """The verified payload of artifact ``path``: ``(payload path, bytes)``, or ``None``.

    ``None`` when there is no manifest (never written, or a writer was stopped before its manifest), or
    when the artifact fails a check; a failing artifact is quarantined with a notice (rule 3).

    Parameters
    ----------
    path : path-like
        The artifact's name (``<entry>/chunk.casadi``).

    Returns
    -------
    tuple of (pathlib.Path, bytes) or None
    """
    path = resolve(path)
    found = _read_verified(path)
    counterpart = _configured_counterpart(path)
    if found is None and counterpart is not None:
        found = _read_verified(counterpart)
    return found


def _configured_counterpart(path: Path) -> Path | None:
    """The configured cache's copy of ``path``, a path in the temporary cache (rule 5); else ``None``."""
    root, configured = _STATE["fallback"], _STATE["configured"]
    if root is None or not _STATE["readable"] or root not in path.parents:
        return None
    return configured / path.relative_to(root)


def _read_verified(path: Path) -> tuple[Path, bytes] | None:
    problem = check_directory(path.parent) if path.parent.exists() else "missing"
    if problem == "missing":
        return None
    if problem:
        quarantine(path.parent, problem)
        return None
    if not os.path.lexists(path.with_name(path.name + MANIFEST_SUFFIX)):
        return None
    payload = None
    try:
        record = _manifest(path)
        payload = path.with_name(record["payload"])
        data, _ = _read_nofollow(payload)
        if len(data) != record["size"]:
            raise ValueError(f"{len(data)} bytes, the manifest says {record['size']}")
        if hashlib.sha256(data).hexdigest() != record["sha256"]:
            raise ValueError("SHA-256 differs from the manifest (modified after it was written)")
    except FileNotFoundError:
        quarantine(path.with_name(path.name + MANIFEST_SUFFIX), "its payload file is missing")
        return None
    except (OSError, ValueError, UnicodeDecodeError) as err:
        target = payload if payload is not None and os.path.lexists(payload) else None
        quarantine(path.with_name(path.name + MANIFEST_SUFFIX), str(err), also=target, shown=target)
        return None
    return payload, data


def quarantine(path, reason: str, also=None, shown=None) -> None:
    """Move ``path`` (and ``also``) to ``<root>/quarantine/`` with a one-line notice naming it.

    Parameters
    ----------
    path : path-like
        A refused file or entry directory.
    reason : str
        Why it was refused.
    also : path-like, optional
        A second file to move with it (the payload of a manifest).
    shown : path-like, optional
        The path to name in the notice (default ``path``).
    """
    path = Path(path)
    root = _root_of(path)
    try:
        folder = secure_directory(root / "quarantine")
    except OSError as err:  # a read-only or foreign cache (rule 5): the caller regenerates elsewhere
        notice(f"cache entry {shown or path} refused ({reason}); left in place (cannot quarantine: "
               f"{err.strerror or err}), not used")
        return
    stamp = f"{os.getpid()}-{time.time_ns()}"
    for item in (path, also):
        if item is None or not os.path.lexists(item):
            continue
        item = Path(item)
        target = folder / f"{item.parent.name}-{item.name}-{stamp}"
        try:
            os.replace(item, target)
        except OSError as err:
            if item.is_dir() and not item.is_symlink():
                shutil.rmtree(item, ignore_errors=True)
            else:
                with contextlib.suppress(OSError):
                    item.unlink()
            if os.path.lexists(item):  # a read-only cache: rmtree's errors are ignored, so look
                notice(f"cache entry {shown or path} refused ({reason}); left in place (cannot move or remove "
                       f"it: {err.strerror or err}), not used")
                return
    notice(f"cache entry {shown or path} refused ({reason}); quarantined in {folder}, regenerating")


def _root_of(path: Path) -> Path:
    """The cache root holding ``path``: an entry directory's (or pint's folder's) parent, a file's grandparent.

    An entry is known by its own name, so a symbolic link in place of one is an entry too (its quarantine
    stays in the cache, not beside it), whatever the root itself is called."""
    if ENTRY_NAME.match(path.name) or (path.is_dir() and not path.is_symlink()):
        return path.parent
    return path.parent.parent


def _seal(folder: Path) -> None:
    files = {}
    for item in sorted(folder.iterdir()):
        if item.name != "MANIFEST.json":
            files[item.name] = hashlib.sha256(item.read_bytes()).hexdigest()
            os.chmod(item, 0o600)
    atomic_write(folder / "MANIFEST.json", json.dumps({"format": 1, "files": files}, sort_keys=True).encode())


def _sealed_problem(folder: Path) -> str | None:
    problem = check_directory(folder)
    if problem:
        return problem
    try:
        data, _ = _read_nofollow(folder / "MANIFEST.json", _MANIFEST_MAX)
        files = json.loads(data.decode("utf-8"))["files"]
    except (OSError, ValueError, KeyError, TypeError, UnicodeDecodeError) as err:
        return f"manifest unreadable ({err})"
    present = {p.name for p in folder.iterdir()} - {"MANIFEST.json"}
    if present != set(files):
        return f"files differ from the manifest ({sorted(present ^ set(files))[:3]})"
    for name, digest in files.items():
        try:
            content, _ = _read_nofollow(folder / name)
        except (OSError, ValueError) as err:
            return f"{name}: {err}"
        if hashlib.sha256(content).hexdigest() != digest:
            return f"{name}: SHA-256 differs from the manifest"
    return None


def sealed_directory(folder, build):
    """Use a sealed directory (rule 4): ``build(path)`` on a verified one, else built privately, then sealed.

    Parameters
    ----------
    folder : path-like
        Where the sealed directory lives.
    build : callable
        ``build(directory) -> object``; reads (and on a first run fills) ``directory``.

    Returns
    -------
    object
        What ``build`` returned.
    """
    folder = resolve(folder)
    if folder.exists() or folder.is_symlink():
        problem = _sealed_problem(folder)
        if problem is None:
            return build(folder)
        quarantine(folder, problem)
    private = Path(tempfile.mkdtemp(dir=folder.parent, prefix=f".{folder.name}.", suffix=".tmp"))
    result = build(private)
    try:
        _seal(private)
        os.rename(private, folder)
    except OSError:
        # another process sealed it first (the target exists) or the disk refused: ours is not needed
        shutil.rmtree(private, ignore_errors=True)
    return result
