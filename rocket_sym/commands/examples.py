"""``rocket-sym examples [--format markdown|json]``: the report's worked numerical examples.

The examples are computed by :func:`rocket_sym.report.examples.compute_examples`; JSON keys (stable):
``{"<id>": {"value", "unit", "report", "formula", "inputs", "note"}}``.
"""

from __future__ import annotations

from rocket_sym.report.examples import compute_examples, render_markdown
from rocket_sym.report.output import json_text

__all__ = ["run"]


def run(args) -> int:
    """``rocket-sym examples [--format markdown|json]``.

    Parameters
    ----------
    args : argparse.Namespace
        ``format``.

    Returns
    -------
    int
        0.
    """
    examples = compute_examples()
    text = json_text(examples, indent=2, ensure_ascii=False) if args.format == "json" else \
        render_markdown(examples)
    print(text, end="" if text.endswith("\n") else "\n")
    return 0
