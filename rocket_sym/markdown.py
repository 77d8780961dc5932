"""Markdown tables that stay tables: every cell escaped, every row as many cells as the header.

Used by the notebook displays (``_repr_markdown_``) and the reproduced report, so a ``|`` in a note
(an absolute value, a conditional) never splits a cell.

Examples
--------
>>> print(table(["equation", "reason"], [["(7)", "|y| > 0"]]))
| equation | reason |
|---|---|
| (7) | \\|y\\| > 0 |
"""

from __future__ import annotations

__all__ = ["cell", "table", "row_cells"]


def cell(value) -> str:
    """One cell's text: ``|`` escaped, line breaks as spaces.

    Parameters
    ----------
    value : object
        The cell's content (turned into text with ``str``).

    Examples
    --------
    >>> cell("a|b\\nc")
    'a\\\\|b c'
    """
    text = str(value).replace("\r", " ").replace("\n", " ")
    # A "|" already escaped stays as it is; a bare one is escaped.
    return text.replace("\\|", "\x00").replace("|", "\\|").replace("\x00", "\\|")


def table(header, rows) -> str:
    """A Markdown table (GitHub / Python-Markdown syntax).

    Parameters
    ----------
    header : sequence
        Column titles.
    rows : iterable of sequence
        Cells, each row as long as ``header``.

    Returns
    -------
    str
        Lines joined by newlines, without a final newline.

    Raises
    ------
    ValueError
        If a row does not have as many cells as the header.
    """
    header = [cell(h) for h in header]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for row in rows:
        row = [cell(c) for c in row]
        if len(row) != len(header):
            raise ValueError(f"table row of {len(row)} cells under a header of {len(header)}: {row!r}")
        lines.append("| " + " | ".join(row) + " |")
    return "\n".join(lines)


def row_cells(line: str) -> int:
    """Number of cells of one Markdown table line, as GitHub counts them: only an escaped ``\\|``
    does not split a cell (not even inside a code span).

    Parameters
    ----------
    line : str
        One line of a Markdown table.

    Examples
    --------
    >>> row_cells("| a | b \\\\| c | `x|y` |")
    4
    """
    text = line.strip()
    count, i = 1, 0
    body = text[1:] if text.startswith("|") else text
    if body.endswith("|") and not body.endswith("\\|"):
        body = body[:-1]
    while i < len(body):
        char = body[i]
        if char == "\\":
            i += 2
            continue
        if char == "|":
            count += 1
        i += 1
    return count
