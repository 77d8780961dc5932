"""``rocket-sym fits [--format markdown|json]``: the empirical formulas (28)-(30), checked and refitted.

The checks are :func:`rocket_sym.report.fits.check_all`; JSON: ``{"28": FitCheck.to_json(), "29": ...,
"30": ...}``.
"""

from __future__ import annotations

from rocket_sym.commands.document import markdown_or_json_command
from rocket_sym.report.fits import check_all, render_markdown

__all__ = ["run"]

run = markdown_or_json_command(check_all, lambda checks: {k: c.to_json() for k, c in checks.items()},
                               render_markdown)
"""``rocket-sym fits [--format markdown|json]``: ``run(args)`` prints and returns 0."""
