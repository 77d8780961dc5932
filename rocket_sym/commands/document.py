"""What the commands that print a document share: how a command runs, and a missing value's cell.

* :func:`markdown_or_json_command` makes the ``run(args)`` of a command with no input file (``examples``,
  ``fits``); :func:`rocket_command` the ``run(args)`` of one that reads a rocket file and prints its
  document (``assess``, ``validate``).  Both print with :func:`rocket_sym.report.output.print_document`.
* :func:`cell` writes a value of a Markdown table, or "—" for one that is not known (``None``, never 0).

Examples
--------
>>> cell(None), cell(0.012345), cell(2.5, "+.1f")
('—', '0.0123', '+2.5')
"""

from __future__ import annotations

from rocket_sym.errors import InputError
from rocket_sym.numeric.rocket import load_rocket
from rocket_sym.report.output import print_document

__all__ = ["cell", "markdown_or_json_command", "rocket_command"]


def cell(value, spec: str = ".3g") -> str:
    """``value`` formatted with ``spec``, or "—" when it is not known.

    Parameters
    ----------
    value : float or None
    spec : str, optional
        A :func:`format` specification.

    Returns
    -------
    str
    """
    return "—" if value is None else format(value, spec)


def rocket_command(document_of, to_markdown):
    """A command's ``run(args)`` that loads ``args.rocket`` and prints its document as Markdown or JSON.

    Parameters
    ----------
    document_of : callable
        A loaded :class:`~rocket_sym.numeric.rocket.Rocket` to the command's JSON-ready document.
    to_markdown : callable
        The document to Markdown text.

    Returns
    -------
    callable
        ``run(args) -> int``: prints for ``args.format`` and returns 0 (bad input raises
        :class:`~rocket_sym.errors.InputError`, exit status 2).

    Examples
    --------
    >>> import argparse
    >>> from importlib.resources import files
    >>> run = rocket_command(lambda rocket: {"rocket": rocket.name}, lambda doc: f"# {doc['rocket']}")
    >>> run(argparse.Namespace(rocket=files("rocket_sym.data") / "generic.toml", format="markdown"))
    # generic 2.75-inch class rocket (design example)
    0
    """
    def run(args) -> int:
        print_document(document_of(load_rocket(args.rocket)), args.format, to_markdown)
        return 0

    return run


def markdown_or_json_command(compute, to_json, to_markdown):
    """A command's ``run(args)`` that computes a result once and prints it as Markdown or JSON.

    Parameters
    ----------
    compute : callable
        No arguments; returns the result.
    to_json : callable
        Result to a JSON-serialisable document (written by :func:`json_text`, indent 2, UTF-8).
    to_markdown : callable
        Result to Markdown text.

    Returns
    -------
    callable
        ``run(args) -> int``: prints for ``args.format`` (``markdown`` when absent) and returns 0; raises
        :class:`~rocket_sym.errors.InputError` for another format.

    Examples
    --------
    >>> import argparse
    >>> run = markdown_or_json_command(lambda: {"K": 0.05}, dict, lambda r: f"K = {r['K']}\\n")
    >>> run(argparse.Namespace(format="json"))
    {
      "K": 0.05
    }
    0
    >>> run(argparse.Namespace(format="xml"))
    Traceback (most recent call last):
    ...
    rocket_sym.errors.InputError: --format: 'xml' is not one of 'markdown', 'json'
    """
    def run(args) -> int:
        fmt = getattr(args, "format", "markdown")
        if fmt not in ("markdown", "json"):
            raise InputError(f"--format: {fmt!r} is not one of 'markdown', 'json'")
        result = compute()
        print_document(to_json(result) if fmt == "json" else result, fmt, to_markdown)
        return 0

    return run
