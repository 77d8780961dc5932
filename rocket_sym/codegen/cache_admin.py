"""Keeping the cache tidy: stale temporary files, orphans, old key directories; ``rocket-sym cache``.

:func:`sweep` runs whenever a new key directory is created (a cold start after a change of model or
version): it removes, in every entry, temporary files (``*.tmp``) and generated C sources (``*.c``)
left by a process stopped mid-write, and payloads no manifest names, once they are older than
:data:`STALE_SECONDS` (younger ones may belong to a process writing right now); and key directories
unused for :data:`OLD_KEY_DAYS` days (each use refreshes its time stamp).  :func:`info` and :func:`clear`
back ``rocket-sym cache info`` and ``rocket-sym cache clear``.

Examples
--------
>>> import tempfile, pathlib
>>> sorted(info(pathlib.Path(tempfile.mkdtemp())))
['entries', 'exists', 'path', 'quarantined', 'total_bytes']
"""

from __future__ import annotations

import contextlib
import json
import os
import shutil
import time
from pathlib import Path

from rocket_sym.codegen.safe_store import ENTRY_NAME as _KEY
from rocket_sym.codegen.safe_store import MANIFEST_SUFFIX

__all__ = ["STALE_SECONDS", "OLD_KEY_DAYS", "sweep", "info", "clear"]

STALE_SECONDS = 3600.0
"""Age after which a temporary file, a C source or an orphan payload is removed."""

OLD_KEY_DAYS = 30.0
"""Age (since last use) after which a key directory is removed."""



def _entries(root: Path):
    try:
        items = list(root.iterdir())
    except OSError:
        return []
    return [p for p in items if _KEY.match(p.name) and p.is_dir() and not p.is_symlink()]


def _named_payloads(entry: Path) -> set[str]:
    named = set()
    for manifest in entry.glob(f"*{MANIFEST_SUFFIX}"):
        try:
            named.add(json.loads(manifest.read_text())["payload"])
        except (OSError, ValueError, KeyError, TypeError):
            continue
    return named


def _stale_files(entry: Path, now: float):
    named = _named_payloads(entry)
    for item in entry.iterdir():
        try:
            age = now - item.lstat().st_mtime
        except OSError:
            continue
        leftover = item.name.endswith((".tmp", ".c")) or (
            not item.name.endswith(MANIFEST_SUFFIX) and item.name not in named)
        if leftover and age > STALE_SECONDS:
            yield item


def _remove(item: Path) -> None:
    """Remove a file or a directory tree, as far as the file system lets (a read-only cache: nothing)."""
    if item.is_dir() and not item.is_symlink():
        shutil.rmtree(item, ignore_errors=True)
    else:
        with contextlib.suppress(OSError):
            item.unlink(missing_ok=True)


def sweep(root, keep=None, now: float | None = None) -> list[Path]:
    """Remove stale temporary files, C sources, orphan payloads and old key directories under ``root``.

    Parameters
    ----------
    root : path-like
        The cache root.
    keep : path-like, optional
        An entry never removed (the one being created).
    now : float, optional
        The time (seconds since the epoch); the clock by default.

    Returns
    -------
    list of pathlib.Path
        What was removed.
    """
    root = Path(root)
    now = time.time() if now is None else now
    removed = []
    for entry in _entries(root):
        try:
            old = now - entry.stat().st_mtime > OLD_KEY_DAYS * 86400
            stale = [entry] if old and entry != keep else list(_stale_files(entry, now))
        except OSError:
            continue
        for item in stale:
            _remove(item)
            removed.append(item)
    for item in root.glob(".*.tmp"):
        try:
            if now - item.lstat().st_mtime > STALE_SECONDS:
                _remove(item)
                removed.append(item)
        except OSError:
            continue
    return removed


def _size(path: Path) -> int:
    if path.is_file():
        return path.lstat().st_size
    return sum(p.lstat().st_size for p in path.rglob("*") if p.is_file() and not p.is_symlink())


def info(root) -> dict:
    """What the cache holds.

    Parameters
    ----------
    root : path-like
        The cache root (:func:`rocket_sym.codegen.cache.cache_dir`); it need not exist.

    Returns
    -------
    dict
        ``path``, ``exists``, ``entries`` (one per key directory: ``key``, ``files``, ``bytes``,
        ``last_used`` ISO time, ``stale`` files), ``quarantined`` (count), ``total_bytes``.
    """
    root = Path(root)
    entries = []
    now = time.time()
    for entry in sorted(_entries(root)):
        files = list(entry.iterdir())
        entries.append({"key": entry.name, "files": len(files), "bytes": _size(entry),
                        "last_used": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime(entry.stat().st_mtime)),
                        "stale": len(list(_stale_files(entry, now)))})
    quarantine = root / "quarantine"
    quarantined = len(list(quarantine.iterdir())) if quarantine.is_dir() else 0
    total = _size(root) if root.is_dir() else 0
    return {"path": str(root), "exists": root.is_dir(), "entries": entries, "quarantined": quarantined,
            "total_bytes": total}


def clear(root) -> tuple[int, int]:
    """Remove every key directory, pint's cache, the quarantine and leftovers; the root itself stays.

    Parameters
    ----------
    root : path-like
        The cache root; only what rocket-sym puts there is removed.

    Returns
    -------
    removed, kept : int
        The items removed, and those the file system would not let go (a read-only cache).
    """
    root = Path(root)
    removed = kept = 0
    if not root.is_dir():
        return 0, 0
    for item in root.iterdir():
        if _KEY.match(item.name) or item.name in {"quarantine"} or item.name.startswith(("pint", ".")):
            _remove(item)
            kept += os.path.lexists(item)
            removed += not os.path.lexists(item)
    return removed, kept
