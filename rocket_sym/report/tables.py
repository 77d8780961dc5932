"""Tables 1-24 of the report: y/(x - x1) at x - x1 = 36 for the 288 trajectories, with the printed values.

Every value is computed by :func:`rocket_sym.numeric.api.drift_ratio` (the integrator generated from
the SymPy model); the printed values of Tables 1-12 (package data ``tables-1-12.csv``, a
transcription of the report: Tables 13-24 and the B = 1 column of Tables 5 and 6 are not in it) are
shown beside them and compared at their printed precision: the computed value is rounded to the
printed number of decimals and the digits compared.  A computed value within ``TIE_TOLERANCE``
(relative) of a half unit of the last printed place is a rounding tie: either neighbour is accepted,
and the comparison says ``tie``.

``rocket-sym tables`` imports neither SymPy, SciPy nor matplotlib (the generated integrator comes
from the disk cache).

Examples
--------
>>> compare_printed(0.59344686, ".593").status
'match'
>>> compare_printed(0.0315, ".0315").status, compare_printed(0.03185, ".0319").status
('match', 'tie')
"""

from __future__ import annotations

import csv
import io
import math
from dataclasses import asdict, dataclass
from importlib import resources

import numpy as np

from rocket_sym.errors import InputError
from rocket_sym.notation import UNIT_CASES
from rocket_sym.numeric.api import drift_ratio
from rocket_sym.report.grid import (CASES, LENGTH, TAU1_VALUES, ReportCase, case_arrays, report_cases,
                                    table_parameters)
from rocket_sym.report.output import json_text

__all__ = ["TIE_TOLERANCE", "Agreement", "TableCell", "compare_printed", "printed_values", "compute_tables",
           "summary", "render"]

TIE_TOLERANCE = 1e-9
"""Relative distance from a half unit of the last printed place under which a value is a rounding tie."""

@dataclass(frozen=True)
class Agreement:
    """A computed value against a printed one, at the printed precision.

    Attributes
    ----------
    status : str
        ``match`` (same digits), ``tie`` (computed on a rounding tie; the printed value is one of the two
        roundings) or ``mismatch``.
    decimals : int
        Decimals printed.
    rounded : str
        The computed value rounded to them.
    units_off : float
        ``|computed - printed|`` in units of the last printed place (at most 0.5 for a match).
    """

    status: str
    decimals: int
    rounded: str
    units_off: float


def compare_printed(value: float, printed: str) -> Agreement:
    """Compare ``value`` with a printed decimal string at the printed number of decimals.

    The printed string sets the precision (``".0935"``: four decimals).  A value within
    :data:`TIE_TOLERANCE` (relative) of a half unit of the last printed place is a rounding tie: either
    neighbour is a correct rounding of it, so a printed value one of the two is a ``tie``, not a mismatch.

    Parameters
    ----------
    value : float
        The computed value.
    printed : str
        As printed, e.g. ``".0935"``.

    Returns
    -------
    Agreement

    Examples
    --------
    >>> compare_printed(0.0935, ".0935").rounded
    '0.0935'
    >>> compare_printed(0.293546, ".293").status
    'mismatch'
    """
    decimals = len(printed.split(".")[1]) if "." in printed else 0
    scale = 10.0**decimals
    rounded = f"{value:.{decimals}f}"
    printed_value = float(printed)
    units_off = abs(value - printed_value) * scale
    half = (math.floor(value * scale) + 0.5) / scale
    on_tie = abs(value - half) <= TIE_TOLERANCE * abs(value)
    if float(rounded) == printed_value:
        status = "tie" if on_tie else "match"
    elif on_tie and units_off <= 0.5 + TIE_TOLERANCE * abs(value) * scale:
        status = "tie"
    else:
        status = "mismatch"
    return Agreement(status, decimals, rounded, units_off)


def printed_values() -> dict[tuple[int, float, str], str]:
    """The printed values of Tables 1-12 from the package data, keyed ``(table, tau1, case)``.

    Empty cells (values the transcription lost) are left out.

    Returns
    -------
    dict

    Examples
    --------
    >>> printed_values()[(1, 0.5, "yaw_angle")]
    '.593'
    >>> (5, 0.5, "off_axis_thrust") in printed_values()
    False
    """
    text = resources.files("rocket_sym").joinpath("data/tables-1-12.csv").read_text()
    out = {}
    for row in csv.DictReader(io.StringIO(text)):
        for case in CASES:
            if row[case].strip():
                out[(int(row["table"]), float(row["tau1"]), case)] = row[case].strip()
    return out


@dataclass(frozen=True)
class TableCell(ReportCase):
    """One of the 288 values, with its printed counterpart when the transcription has one.

    The :class:`~rocket_sym.report.grid.ReportCase` (its fields come first, in the same order) with
    what :func:`compute_tables` found for it.

    Attributes
    ----------
    y_over_x : float
        The computed lateral drift ratio y/x at the end, x − x1 = ``length`` (36 for the tables).
    printed : str or None
        The value as printed (``".332"``); ``None`` where the transcription has none (Tables 13-24, cells
        it lost) and when ``length`` is not 36.
    agreement : Agreement or None
        ``y_over_x`` against ``printed`` at the printed precision; ``None`` when ``printed`` is.
    """

    y_over_x: float
    printed: str | None
    agreement: Agreement | None


def compute_tables(length: float = LENGTH) -> list[TableCell]:
    """Compute the 288 values of Tables 1-24.

    Parameters
    ----------
    length : float, optional
        ``x - x1`` at the end (the report: 36). The printed values are compared only at 36.

    Returns
    -------
    list of TableCell
        Ordered by table, tau1, case.

    Examples
    --------
    >>> cells = compute_tables()
    >>> len(cells), cells[0].agreement.status
    (288, 'match')
    """
    cases = report_cases()
    values = drift_ratio(**case_arrays(cases), length=length)
    printed = printed_values() if length == LENGTH else {}
    cells = []
    for c, v in zip(cases, np.atleast_1d(values)):
        p = printed.get((c.table, c.tau1, c.case))
        cells.append(TableCell(**asdict(c), y_over_x=float(v), printed=p,
                               agreement=compare_printed(float(v), p) if p else None))
    return cells


def summary(cells) -> dict:
    """Counts of the comparison with the printed values, and the disagreements, for reports.

    Parameters
    ----------
    cells : list of TableCell
        From :func:`compute_tables`.

    Returns
    -------
    dict
        ``computed, printed_compared, match, tie, mismatch`` (counts) and ``mismatches`` (list of dicts
        with ``table, tau1, case, printed, computed, units_off``).

    Examples
    --------
    >>> s = summary(compute_tables())
    >>> s["computed"], s["printed_compared"]
    (288, 136)
    """
    compared = [c for c in cells if c.agreement]
    counts = {s: sum(c.agreement.status == s for c in compared) for s in ("match", "tie", "mismatch")}
    return {"computed": len(cells), "printed_compared": len(compared), **counts,
            "mismatches": [{"table": c.table, "tau1": c.tau1, "case": c.case, "printed": c.printed,
                            "computed": c.y_over_x, "units_off": round(c.agreement.units_off, 3)}
                           for c in compared if c.agreement.status == "mismatch"]}


def _by_table(cells):
    for table in range(1, 25):
        K, J = table_parameters(table)
        rows = []
        for tau1 in TAU1_VALUES:
            rows.append((tau1, {c.case: c for c in cells if c.table == table and c.tau1 == tau1}))
        yield table, K, J, rows


def _fmt(value: float) -> str:
    return f"{value:.6f}" if abs(value) >= 0.01 else f"{value:.7f}"


def _printed_note(cell) -> str:
    if cell.printed is None:
        return "—"
    mark = {"match": "✓", "tie": "tie", "mismatch": "✗"}[cell.agreement.status]
    return f"{cell.printed} {mark}"


def _printed_columns(rows) -> list[str]:
    """The cases of one table whose printed column holds at least one value of the transcription."""
    return [case for case in CASES if any(by_case[case].printed is not None for _, by_case in rows)]


def _missing_note(cells) -> str:
    """Which printed values the transcription lacks, said once, from the data."""
    absent, partial = [], []
    for table, _, _, rows in _by_table(cells):
        kept = _printed_columns(rows)
        if not kept:
            absent.append(table)
        elif len(kept) < len(CASES):
            partial.append((table, [UNIT_CASES[c].title for c in CASES if c not in kept]))
    words = []
    if absent:
        words.append(f"Tables {_ranges(absent)}" if len(absent) > 1 else f"Table {absent[0]}")
    by_titles: dict[tuple, list[int]] = {}
    for table, titles in partial:
        by_titles.setdefault(tuple(titles), []).append(table)
    for titles, tables in by_titles.items():
        where = f"Tables {_and(tables)}" if len(tables) > 1 else f"Table {tables[0]}"
        words.append(f"the ({'), ('.join(titles)}) column of {where}")
    if not words:
        return ""
    return ("The printed values of " + _and(words) + " are not in the transcription of the report: "
            "there the computed values stand alone, without a printed column.")


def _and(items) -> str:
    items = [str(i) for i in items]
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]


def _ranges(numbers) -> str:
    groups, start = [], None
    for prev, n in zip([None, *numbers], numbers):
        if prev is None or n != prev + 1:
            if start is not None:
                groups.append((start, prev))
            start = n
    groups.append((start, numbers[-1]))
    return ", ".join(f"{a}-{b}" if a != b else f"{a}" for a, b in groups)


def render_markdown(cells, length) -> str:
    """The 24 tables in Markdown, computed value beside the printed one where the transcription has it."""
    from rocket_sym.markdown import table as md_table

    out = [f"# Tables 1-24: y/(x - x1) at x - x1 = {length:g} ({length / (2 * math.pi):.2f} yaw cycles)", ""]
    s = summary(cells)
    out.append(f"Computed by the generated RK8 integrator. Printed values (Tables 1-12, transcription) compared "
               f"at their printed precision: {s['printed_compared']} compared, {s['match']} match, "
               f"{s['tie']} on a rounding tie, {s['mismatch']} differ. ✓ same digits; ✗ differ; "
               f"— not in the copy.")
    note = _missing_note(cells) if s["printed_compared"] else ""
    if note:
        out += ["", note]
    if s["mismatches"]:
        out.append("")
    for m in s["mismatches"]:
        out.append(f"- Table {m['table']}, τ1 = {m['tau1']}, {m['case']}: printed {m['printed']}, computed "
                   f"{_fmt(m['computed'])} ({m['units_off']} units of the last printed place apart).")
    out.append("")
    for table, K, J, rows in _by_table(cells):
        out += [f"## Table {table}: K = {K:g}, J = {J:g}", ""]
        printed = _printed_columns(rows)
        head = ["τ1"]
        for case in CASES:
            head += [UNIT_CASES[case].title] + (["printed"] if case in printed else [])
        body = []
        for tau1, by_case in rows:
            cols = [f"{tau1:.1f}"]
            for case in CASES:
                cell = by_case[case]
                cols += [_fmt(cell.y_over_x)] + ([_printed_note(cell)] if case in printed else [])
            body.append(cols)
        out += [md_table(head, body), ""]
    return "\n".join(out)


def render_csv(cells) -> str:
    """One row per trajectory: ``table,K,J,tau1,case,y_over_x,printed,agreement,B,theta1,thetadot1``."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(["table", "K", "J", "tau1", "case", "y_over_x", "printed", "agreement",
                     "B", "theta1", "thetadot1"])
    for c in cells:
        writer.writerow([c.table, c.K, c.J, c.tau1, c.case, repr(c.y_over_x), c.printed or "",
                         c.agreement.status if c.agreement else "", c.B, c.theta1, c.thetadot1])
    return buffer.getvalue()


def render_json(cells, length) -> str:
    """``{"length", "summary", "tables": [{"table", "K", "J", "rows": [...]}]}``."""
    tables = []
    for table, K, J, rows in _by_table(cells):
        out_rows = []
        for tau1, by_case in rows:
            row = {"tau1": tau1}
            for case in CASES:
                c = by_case[case]
                row[case] = {"y_over_x": c.y_over_x, "printed": c.printed,
                             "agreement": asdict(c.agreement) if c.agreement else None}
            out_rows.append(row)
        tables.append({"table": table, "K": K, "J": J, "rows": out_rows})
    return json_text({"length": length, "summary": summary(cells), "tables": tables}, indent=1,
                     ensure_ascii=True)


def render_latex(cells, length) -> str:
    """The 24 tables as a standalone LaTeX document, one ``tabular`` each (printed value in parentheses)."""
    out = [f"% Tables 1-24: y/(x - x_1) at x - x_1 = {length:g}; printed values (Tables 1-12) in parentheses",
           "% A standalone document: pdflatex (or lualatex, xelatex, tectonic) compiles it as it is.",
           r"\documentclass[10pt]{article}", r"\usepackage[margin=2cm]{geometry}",
           r"\title{NOL BRR 103, Tables 1-24, computed}", r"\date{}", r"\begin{document}", r"\maketitle",
           f"$y/(x - x_1)$ at $x - x_1 = {length:g}$ ({length / (2 * math.pi):.2f} yaw cycles), computed by "
           "the RK8 integrator generated from equations (20)-(22). The value printed in the report, where "
           "this copy has it (Tables 1-12), follows in parentheses.", ""]
    for table, K, J, rows in _by_table(cells):
        out += [f"\\begin{{table}}[h]\\centering\\caption{{Table {table}: $K = {K:g}$, $J = {J:g}$}}",
                "\\begin{tabular}{rlll}", "\\hline",
                "$\\tau_1$ & $B=0,\\ \\theta_1=1.0$ & $B=0,\\ \\dot\\theta_1=1.0$ & "
                "$B=1.0,\\ \\theta_1=\\dot\\theta_1=0$ \\\\", "\\hline"]
        for tau1, by_case in rows:
            cols = [f"{tau1:.1f}"]
            for case in CASES:
                c = by_case[case]
                cols.append(_fmt(c.y_over_x) + (f" ({c.printed})" if c.printed else ""))
            out.append(" & ".join(cols) + " \\\\")
        out += ["\\hline", "\\end{tabular}", "\\end{table}", ""]
        if table % 4 == 0:
            out += [r"\clearpage", ""]  # four floats a page: no "too many unprocessed floats"
    out += [r"\end{document}", ""]
    return "\n".join(out)


def render(cells, fmt: str = "markdown", length: float = LENGTH) -> str:
    """Render the cells in one of ``markdown``, ``csv``, ``json``, ``latex``.

    Parameters
    ----------
    cells : list of TableCell
        From :func:`compute_tables`.
    fmt : str
        ``markdown``, ``csv``, ``json`` or ``latex``.
    length : float
        The distance flown the cells were computed for (shown in the titles).

    Examples
    --------
    >>> render(compute_tables(), "csv").splitlines()[0]
    'table,K,J,tau1,case,y_over_x,printed,agreement,B,theta1,thetadot1'
    """
    if fmt == "markdown":
        return render_markdown(cells, length)
    if fmt == "csv":
        return render_csv(cells)
    if fmt == "json":
        return render_json(cells, length)
    if fmt == "latex":
        return render_latex(cells, length)
    raise InputError(f"--format must be one of markdown, csv, json, latex; got {fmt!r}")
