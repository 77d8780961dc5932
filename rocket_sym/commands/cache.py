"""``rocket-sym cache info|clear``: what the on-disk cache holds, and emptying it.

The cache never needs clearing to give correct results (stale entries have other keys, damaged ones are
refused and regenerated: ``docs/safety.md``); ``clear`` frees the space, ``info`` shows where it is and
what it holds.
"""

from __future__ import annotations

import sys

from rocket_sym.codegen import cache_admin
from rocket_sym.codegen.cache import configured_dir
from rocket_sym.report.output import json_text

__all__ = ["run", "render_markdown"]


def render_markdown(doc: dict) -> str:
    """A person's view of :func:`rocket_sym.codegen.cache_admin.info`.

    Parameters
    ----------
    doc : dict
        As returned by :func:`rocket_sym.codegen.cache_admin.info`.

    Returns
    -------
    str
        Markdown.
    """
    lines = [f"# rocket-sym cache: {doc['path']}", ""]
    if not doc["exists"]:
        return "\n".join(lines + ["(not created yet)"]) + "\n"
    lines += ["| key directory | files | bytes | last used | stale files |", "|---|---|---|---|---|"]
    lines += [f"| {e['key']} | {e['files']} | {e['bytes']} | {e['last_used']} | {e['stale']} |"
              for e in doc["entries"]]
    lines += ["", f"Quarantined items: {doc['quarantined']}.  Total: {doc['total_bytes']} bytes."]
    return "\n".join(lines) + "\n"


def run(args) -> int:
    """Run ``rocket-sym cache info [--format markdown|json]`` or ``rocket-sym cache clear``.

    Parameters
    ----------
    args : argparse.Namespace
        ``action`` (``info`` or ``clear``) and ``format``.

    Returns
    -------
    int
        The exit status: 0, or 1 when ``clear`` could not remove everything.
    """
    root = configured_dir()
    if args.action == "clear":
        removed, kept = cache_admin.clear(root)
        print(f"removed {removed} item(s) from {root}")
        if kept:
            print(f"rocket-sym cache: error: {kept} item(s) of {root} could not be removed (a read-only or "
                  "foreign cache?)", file=sys.stderr)
            return 1
        return 0
    doc = cache_admin.info(root)
    print(json_text(doc, indent=2) if args.format == "json" else render_markdown(doc), end="\n"
          if args.format == "json" else "")
    return 0
