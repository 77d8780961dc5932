"""Output written safely: directories, files never written through a symbolic link, JSON finite.

* :func:`write_file` writes through a temporary file in the same directory and :func:`os.replace`: a
  symbolic link at the destination is replaced, never followed (``reproduce``, ``figures`` and
  ``codegen --force`` used to overwrite the files such links pointed to), and a reader never sees half
  a file.
* :func:`staged_directory` builds a whole report in a temporary directory beside the target and moves
  it into place only when every part succeeded, so a failure leaves the old report whole.
* :func:`json_text` refuses NaN and infinities (naming the key) and writes with ``allow_nan=False``:
  the JSON written is always valid JSON.

Examples
--------
>>> json_text({"K": 0.05, "rows": [1.0, 2.0]}, indent=None)
'{"K": 0.05, "rows": [1.0, 2.0]}'
>>> json_text({"rows": [1.0, float("nan")]})
Traceback (most recent call last):
...
rocket_sym.errors.InputError: the output's rows[1] is nan, not a finite number
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import shutil
import tempfile
from pathlib import Path

from rocket_sym.errors import InputError

__all__ = ["output_directory", "write_file", "staged_directory", "json_text", "print_document"]


def _first_non_finite(value, where=""):
    if isinstance(value, float) and not math.isfinite(value):
        return where, value
    if isinstance(value, dict):
        items = ((f"{where}.{k}" if where else str(k), v) for k, v in value.items())
    elif isinstance(value, (list, tuple)):
        items = ((f"{where}[{i}]", v) for i, v in enumerate(value))
    else:
        return None
    for key, item in items:
        found = _first_non_finite(item, key)
        if found:
            return found
    return None


def json_text(doc, indent=2, ensure_ascii=False, **options) -> str:
    """``json.dumps(doc, allow_nan=False)``, with a message naming the first non-finite value.

    Parameters
    ----------
    doc : object
        JSON-serialisable.
    indent : int or None
        Spaces per level (default 2); ``None`` for one line.
    ensure_ascii : bool
        ``False`` keeps Unicode (θ₁, τ₁) as written; ``True`` escapes it.
    **options
        Further :func:`json.dumps` options.

    Returns
    -------
    str
        The JSON text, without a final newline.

    Raises
    ------
    InputError
        If a value is NaN or infinite (the input it came from is outside what can be computed).
    """
    found = _first_non_finite(doc)
    if found:
        raise InputError(f"the output's {found[0] or 'value'} is {found[1]!r}, not a finite number")
    return json.dumps(doc, indent=indent, ensure_ascii=ensure_ascii, allow_nan=False, **options)


def write_file(path, data) -> Path:
    """Write ``data`` (str as UTF-8, or bytes) to ``path`` atomically, replacing a symbolic link there.

    Parameters
    ----------
    path : path-like
    data : str or bytes

    Returns
    -------
    pathlib.Path

    Examples
    --------
    >>> import pathlib, tempfile
    >>> d = pathlib.Path(tempfile.mkdtemp())
    >>> _ = (d / "precious").write_text("keep")
    >>> (d / "index.md").symlink_to(d / "precious")
    >>> _ = write_file(d / "index.md", "new")
    >>> (d / "precious").read_text(), (d / "index.md").is_symlink()
    ('keep', False)
    """
    path = Path(path)
    raw = data.encode("utf-8") if isinstance(data, str) else bytes(data)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(raw)
        os.chmod(tmp, 0o644 & ~_umask())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


_LISTING = ".rocket-sym-files"


@contextlib.contextmanager
def staged_directory(path, option: str = "--out"):
    """Build a directory's new content beside it; move it into place only on success.

    Parameters
    ----------
    path : path-like
        The target (created if missing).  The new content replaces the old one; files in the old
        target that it did not write itself (the user's own notes; the list of what was written is
        kept in ``.rocket-sym-files``) are carried over.
    option : str
        The command-line option, for messages.

    Yields
    ------
    pathlib.Path
        The staging directory to write into.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> target = pathlib.Path(tempfile.mkdtemp()) / "report"
    >>> with staged_directory(target) as stage:
    ...     _ = write_file(stage / "index.md", "v1")
    >>> try:
    ...     with staged_directory(target) as stage:
    ...         _ = write_file(stage / "index.md", "v2")
    ...         raise RuntimeError("a part failed")
    ... except RuntimeError:
    ...     pass
    >>> (target / "index.md").read_text(), sorted(p.name for p in target.parent.iterdir())
    ('v1', ['report'])
    >>> sorted(p.name for p in target.iterdir())
    ['.rocket-sym-files', 'index.md']
    """
    target = Path(path)
    if os.path.lexists(target) and not target.is_dir():
        raise InputError(f"{option}: {str(target)!r} exists and is not a directory")
    target = target.resolve() if target.is_symlink() else target
    parent = target.parent
    try:
        parent.mkdir(parents=True, exist_ok=True)
        stage = Path(tempfile.mkdtemp(dir=parent, prefix=f".{target.name}.", suffix=".new"))
    except OSError as err:
        raise InputError(f"{option}: cannot create {str(target)!r}: {err.strerror}") from None
    try:
        yield stage
        written = sorted(p.name for p in stage.iterdir())
        write_file(stage / _LISTING, "\n".join(written) + "\n")
        os.chmod(stage, 0o777 & ~_umask())
        if not target.is_dir():
            os.rename(stage, target)
            return
        old = Path(tempfile.mkdtemp(dir=parent, prefix=f".{target.name}.", suffix=".old"))
        os.rename(target, old / target.name)
        try:
            os.rename(stage, target)
        except OSError:
            os.rename(old / target.name, target)  # the old report back, whole
            raise
        previous = old / target.name
        try:
            earlier = set((previous / _LISTING).read_text(encoding="utf-8").split("\n"))
        except (OSError, UnicodeDecodeError):
            earlier = set()
        for item in previous.iterdir():
            if item.name not in earlier and not os.path.lexists(target / item.name):
                os.rename(item, target / item.name)  # not the old report's: the user's, kept
        shutil.rmtree(old, ignore_errors=True)
    finally:
        if stage.exists():
            shutil.rmtree(stage, ignore_errors=True)


def output_directory(path, option: str = "--out") -> Path:
    """Create ``path`` (with its parents) for writing, or say why it cannot be.

    Parameters
    ----------
    path : str or Path
        The directory.
    option : str, optional
        The command-line option that named it, for the message.

    Returns
    -------
    Path

    Raises
    ------
    InputError
        If ``path`` is a file, or cannot be created or written.

    Examples
    --------
    >>> output_directory("/proc/rocket-sym-nope")
    Traceback (most recent call last):
    ...
    rocket_sym.errors.InputError: --out: cannot create '/proc/rocket-sym-nope': No such file or directory
    """
    out = Path(path)
    if out.exists() and not out.is_dir():
        raise InputError(f"{option}: {str(out)!r} exists and is not a directory")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise InputError(f"{option}: cannot create {str(out)!r}: {err.strerror}") from None
    if not _writable(out):
        raise InputError(f"{option}: cannot write to {str(out)!r}")
    return out


def _writable(directory: Path) -> bool:
    probe = directory / ".rocket-sym-write-probe"
    try:
        probe.write_bytes(b"")
        probe.unlink()
    except OSError:
        return False
    return True


def print_document(doc, fmt, to_markdown) -> None:
    """Print a command's document: JSON for ``fmt == "json"`` (:func:`json_text`), else ``to_markdown(doc)``.

    The text printed ends in exactly one newline whether or not the rendering ends in one.

    Parameters
    ----------
    doc : object
        The document (JSON-serialisable for ``json``; whatever ``to_markdown`` takes otherwise).
    fmt : str
        ``json``, or any other format ``to_markdown`` renders.
    to_markdown : callable
        ``doc`` to text.

    Examples
    --------
    >>> print_document({"K": 0.05}, "json", None)
    {
      "K": 0.05
    }
    >>> print_document({"K": 0.05}, "markdown", lambda d: f"K = {d['K']}")
    K = 0.05
    """
    text = json_text(doc, indent=2, ensure_ascii=False) if fmt == "json" else to_markdown(doc)
    print(text, end="" if text.endswith("\n") else "\n")
