"""``rocket-sym fits [--format markdown|json]``: the empirical formulas (28)-(30), checked and refitted.

The checks are :func:`rocket_sym.report.fits.check_all`; JSON: ``{"28": FitCheck.to_json(), "29": ...,
"30": ...}``.
"""

from __future__ import annotations

from rocket_sym.errors import InputError
from rocket_sym.report.fits import check_all, render_markdown
from rocket_sym.report.output import json_text

__all__ = ["run"]


def run(args) -> int:
    """``rocket-sym fits [--format markdown|json]``.

    Parameters
    ----------
    args : argparse.Namespace
        ``format``.

    Returns
    -------
    int
        0.
    """
    fmt = getattr(args, "format", "markdown")
    if fmt not in ("markdown", "json"):
        raise InputError(f"--format: {fmt!r} is not one of 'markdown', 'json'")
    checks = check_all()
    if fmt == "json":
        print(json_text({k: c.to_json() for k, c in checks.items()}, indent=2, ensure_ascii=False))
    else:
        print(render_markdown(checks), end="")
    return 0
