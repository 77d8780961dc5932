"""``rocket-sym examples [--format markdown|json]``: the report's worked numerical examples.

The examples are computed by :func:`rocket_sym.report.examples.compute_examples`; JSON keys (stable):
``{"<id>": {"value", "unit", "report", "formula", "inputs", "note"}}``.
"""

from __future__ import annotations

from rocket_sym.commands.document import markdown_or_json_command
from rocket_sym.report.examples import compute_examples, render_markdown

__all__ = ["run"]

run = markdown_or_json_command(compute_examples, dict, render_markdown)
"""``rocket-sym examples [--format markdown|json]``: ``run(args)`` prints and returns 0."""
