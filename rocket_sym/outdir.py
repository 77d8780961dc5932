"""One rule for every ``--out`` (``reproduce``, ``figures``, ``codegen``): never overwrite what is not ours.

A command writes into ``DIR`` when it is missing, empty, or holds only that command's own previous output,
unchanged; anything else (a file of yours, a generated file you edited) needs ``--force``, which replaces
the files of the same names and leaves the others alone.  What a command wrote is listed, with a hash of
each file, in :data:`MARKER` inside ``DIR``: that is how a previous output is recognised.

Examples
--------
>>> import tempfile, pathlib
>>> d = pathlib.Path(tempfile.mkdtemp())
>>> check_output_directory(d, "figures")           # empty: fine
>>> (d / "fig01.png").write_bytes(b"png")
3
>>> record_output(d, "figures", ["fig01.png"])
>>> check_output_directory(d, "figures")           # our own output, unchanged: fine
>>> (d / "notes.txt").write_text("mine")
4
>>> check_output_directory(d, "figures")  # doctest: +ELLIPSIS
Traceback (most recent call last):
...
rocket_sym.errors.InputError: --out: directory ... is not empty and holds files that are not an unchanged output of rocket-sym figures ('notes.txt'); choose another directory or pass --force to write into it (files of the same names are replaced, others left alone)
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path

from rocket_sym.errors import InputError

__all__ = ["MARKER", "check_output_directory", "record_output"]

MARKER = ".rocket-sym-output.json"
"""File listing what a command wrote into its output directory (``{"command", "files": {path: sha256}}``)."""


def _digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _listing(directory: Path) -> dict:
    try:
        data = json.loads((directory / MARKER).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}
    return data if isinstance(data, dict) and isinstance(data.get("files"), dict) else {}


def _foreign(directory: Path, command: str) -> list[str]:
    """Files in ``directory`` that are not an unchanged output of ``command`` (relative paths)."""
    listing = _listing(directory)
    ours = listing.get("files", {}) if listing.get("command") == command else {}
    foreign = []
    for path in sorted(directory.rglob("*")):
        if path.is_dir() and not path.is_symlink():
            continue
        rel = path.relative_to(directory).as_posix()
        if rel == MARKER and ours:
            continue
        try:
            unchanged = rel in ours and not path.is_symlink() and _digest(path) == ours[rel]
        except OSError:
            unchanged = False
        if not unchanged:
            foreign.append(rel)
    return foreign


def check_output_directory(path, command: str, force: bool = False, option: str = "--out") -> None:
    """Refuse to write into ``path`` unless it is missing, empty or ``command``'s unchanged output.

    Parameters
    ----------
    path : str or Path
        The output directory.
    command : str
        The sub-command writing (``"reproduce"``, ``"figures"``, ``"codegen"``).
    force : bool, optional
        Write anyway (``--force``).
    option : str, optional
        The option that named the directory, for the message.

    Raises
    ------
    InputError
        ``path`` is a file, or a directory holding other files, without ``force``.
    """
    out = Path(path)
    if out.exists() and not out.is_dir():
        raise InputError(f"{option}: {str(out)!r} exists and is not a directory")
    if force or not out.is_dir():
        return
    foreign = _foreign(out, command)
    if foreign:
        shown = ", ".join(repr(f) for f in foreign[:3]) + (f" and {len(foreign) - 3} more" if len(foreign) > 3
                                                           else "")
        raise InputError(f"{option}: directory {str(out)!r} is not empty and holds files that are not an "
                         f"unchanged output of "
                         f"rocket-sym {command} ({shown}); choose another directory or pass --force to "
                         "write into it (files of the same names are replaced, others left alone)")


def record_output(path, command: str, files) -> None:
    """List ``files`` (relative to ``path``) with their hashes as ``command``'s output in :data:`MARKER`.

    Files listed by an earlier run of the same command that are still there unchanged stay listed.

    Parameters
    ----------
    path : str or Path
        The output directory.
    command : str
    files : iterable of str or Path
        Relative to ``path`` (absolute paths inside it are accepted).
    """
    out = Path(path)
    listing = _listing(out)
    previous = listing.get("files", {}) if listing.get("command") == command else {}
    entries = {}
    for rel, digest in previous.items():
        candidate = out / rel
        try:
            if candidate.is_file() and _digest(candidate) == digest:
                entries[rel] = digest
        except OSError:
            continue
    for name in files:
        p = Path(name)
        p = p if p.is_absolute() else out / p
        rel = p.resolve().relative_to(out.resolve()).as_posix()
        entries[rel] = _digest(p)
    text = json.dumps({"command": command, "files": dict(sorted(entries.items()))}, indent=1) + "\n"
    temporary = out / f"{MARKER}.{os.getpid()}.tmp"
    temporary.write_text(text, encoding="utf-8")
    os.replace(temporary, out / MARKER)
