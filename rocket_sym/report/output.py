"""Output directories of the commands that write files (``reproduce``, ``figures``)."""

from __future__ import annotations

from pathlib import Path

from rocket_sym.errors import InputError

__all__ = ["output_directory"]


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
