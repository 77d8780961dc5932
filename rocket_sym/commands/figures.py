"""``rocket-sym figures [--out DIR] [--format png|pdf|svg] [--force]``: figures 1-13 and the rolling rocket's.

The figures are drawn by :mod:`rocket_sym.report.figures` and :mod:`rocket_sym.report.rolling`; this
command checks ``DIR`` (:mod:`rocket_sym.outdir`, the rule of every ``--out``), reports progress on
standard error and prints the paths written.
"""

from __future__ import annotations

import sys

from rocket_sym.codegen.progress import quiet
from rocket_sym.outdir import check_output_directory, record_output
from rocket_sym.report.figures import write_figures
from rocket_sym.report.rolling import write_rolling_figures

__all__ = ["run"]


def run(args) -> int:
    """``rocket-sym figures [--out DIR] [--format png|pdf|svg] [--force]``: figures 1-13, then the rolling rocket's.

    ``DIR`` must be missing, empty or an unchanged previous output of ``figures`` unless ``--force``
    (:mod:`rocket_sym.outdir`, the rule of every ``--out``).

    Parameters
    ----------
    args : argparse.Namespace
        ``out`` (directory), ``format`` and ``force``.

    Returns
    -------
    int
        0.
    """
    check_output_directory(args.out, "figures", getattr(args, "force", False))
    # Each figure takes a second or two: say so as they come (stderr), the paths at the end (stdout).
    paths = write_figures(args.out, args.format, progress=None if quiet() else (
        lambda message: print(f"rocket-sym figures: {message}", file=sys.stderr, flush=True)))
    paths += write_rolling_figures(args.out, args.format)  # the rolling rocket's findings (docs/rolling.md)
    record_output(args.out, "figures", paths)
    for path in paths:
        print(path)
    sys.stdout.flush()
    return 0
