"""``rocket-sym derive [--format markdown|json|latex]``: the derivation, its unit checks and the errata.

:func:`render` returns the text in one format; ``rocket-sym reproduce`` calls it (the command line
passes it in, since ``rocket_sym`` does not import ``derivation``).  :func:`run` is the sub-command.

Examples
--------
>>> import json
>>> document = json.loads(render("json"))
>>> sorted(document)[:2]
['dimension_checks', 'dimensions']
"""

from __future__ import annotations

import json

from derivation.render import latex_document, markdown
from derivation.report import derivation_report
from rocket_sym.errors import InputError

__all__ = ["FORMATS", "render", "run"]

FORMATS = ("markdown", "json", "latex")
"""The output formats of ``rocket-sym derive``."""


def render(fmt: str) -> str:
    """The derivation report as text.

    Parameters
    ----------
    fmt : {"markdown", "json", "latex"}
        ``markdown`` for a person, ``json`` for programs (design.md section 2), ``latex`` a standalone
        document.

    Returns
    -------
    str

    Raises
    ------
    InputError
        If ``fmt`` is not one of :data:`FORMATS`.
    """
    if fmt not in FORMATS:
        raise InputError(f"--format: unknown format {fmt!r}; expected one of {', '.join(FORMATS)}")
    report = derivation_report()
    if fmt == "json":
        return json.dumps(report.as_json(), indent=2, ensure_ascii=False) + "\n"
    if fmt == "latex":
        return latex_document(report)
    return markdown(report)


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
