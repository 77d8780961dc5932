"""``rocket-sym derive [--format markdown|json|latex]``: the derivation, its unit checks and the errata.

:func:`render` returns the text in one format; ``rocket-sym reproduce`` calls it (the command line
passes it in, since ``rocket_sym`` does not import ``derivation``).  :func:`run` is the sub-command.

Examples
--------
>>> import json
>>> document = json.loads(render("json"))
>>> sorted(document)[:3]
['derived_only', 'dimension_checks', 'dimensions']
"""

from __future__ import annotations

from pathlib import Path

import rocket_sym
from derivation.render import render_report
from derivation.report import derivation_report
from rocket_sym.codegen import cache as disk
from rocket_sym.codegen.progress import first_use
from rocket_sym.errors import InputError
from rocket_sym.report.output import json_text

__all__ = ["FORMATS", "render", "run"]

FORMATS = ("markdown", "json", "latex")
"""The output formats of ``rocket-sym derive``."""


def render(fmt: str) -> str:
    """The derivation report as text.

    Parameters
    ----------
    fmt : {"markdown", "json", "latex"}
        ``markdown`` for a person, ``json`` for programs (docs/contracts.md), ``latex`` a standalone
        document.

    Returns
    -------
    str
        The whole document in that format (the JSON ends with a newline); read from the cache when this
        source tree and these versions have rendered it before.

    Raises
    ------
    InputError
        If ``fmt`` is not one of :data:`FORMATS`.
    """
    if fmt not in FORMATS:
        raise InputError(f"--format: unknown format {fmt!r}; expected one of {', '.join(FORMATS)}")
    path = _cached_path(fmt)
    cached = disk.read_bytes(path)
    if cached is not None:
        try:
            return cached.decode("utf-8")
        except UnicodeDecodeError:
            pass
    if derivation_report.cache_info().currsize:  # derived already in this process: no notice
        report = derivation_report()
    else:
        with first_use("deriving equations (1)-(43) with SymPy and checking them against the printed forms"):
            report = derivation_report()
    if fmt == "json":
        text = json_text(report.as_json(), indent=2, ensure_ascii=False) + "\n"
    else:
        text = render_report(report, fmt)
    disk.write_bytes(path, text.encode("utf-8"))
    return text


def _cached_path(fmt: str) -> Path:
    """Where the rendered report of this source tree is kept.

    The derivation takes seconds of SymPy; its text depends on the source of ``rocket_sym`` and
    ``derivation``, the versions and the kernel the fits' numbers come from (the level it runs at, not the
    one asked for: the minimax refits of (28)-(30) move with the last bits of the drift ratios, FMA or not,
    NumPy or C), which the key
    hashes, so a changed source, version or kernel is recomputed, never served stale.
    """
    from rocket_sym.numeric.taylor import kernel

    sources = sorted(p for package in (Path(__file__).parent, Path(rocket_sym.__file__).parent)
                     for pattern in ("*.py", "*.csv", "*.toml") for p in package.rglob(pattern))
    key = disk.model_key(extra_files=sources, options={"derive": fmt, "isa": kernel().level})
    return disk.entry_dir(key) / f"derivation.{fmt}"


def run(args) -> int:
    """Run ``rocket-sym derive``.

    Parameters
    ----------
    args : argparse.Namespace
        With ``format``.

    Returns
    -------
    int
        0.
    """
    print(render(args.format), end="")
    return 0
