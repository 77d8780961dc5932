"""``rocket-sym tables [--format markdown|csv|json|latex] [--length 36]``: Tables 1-24, computed.

The tables and their renderings are :mod:`rocket_sym.report.tables`; this command checks ``--length``
and prints.  It imports neither SymPy, SciPy nor matplotlib (the integrator comes from the disk cache).
"""

from __future__ import annotations

import math

from rocket_sym.errors import InputError
from rocket_sym.report.tables import compute_tables, render

__all__ = ["run"]


def run(args) -> int:
    """``rocket-sym tables [--format ...] [--length 36]``: print the tables; exit status 0.

    Parameters
    ----------
    args : argparse.Namespace
        ``format`` and ``length``.

    Returns
    -------
    int
        0.
    """
    length = float(args.length)
    if not math.isfinite(length) or length <= 0:
        raise InputError(f"--length must be a finite number > 0, got {args.length!r}")
    text = render(compute_tables(length), args.format, length)
    print(text, end="" if text.endswith("\n") else "\n")
    return 0
