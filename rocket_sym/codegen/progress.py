"""First use says what it is doing: a notice and a progress indication on standard error.

Generating code from the SymPy model and compiling it takes seconds, once; afterwards the disk cache
serves it in milliseconds.  Every slow step on a cache miss runs inside :func:`first_use`, which writes
one line to standard error as the step starts (the first one of a process also says where the cache is),
appends a dot every :data:`TICK` seconds while it runs, and ends the line with the time taken, so a cold
start is never a silent wait:

    rocket-sym: generating the trajectory integrator from the SymPy model (first use; cached in
    ~/.cache/rocket-sym for next time) ...... done (6.1 s)

Steps run inside others (compiling inside generating) get a line of their own.  Setting
``ROCKET_SYM_QUIET=1`` (the command line's ``--quiet``) silences all of it.

Examples
--------
>>> import io
>>> stream = io.StringIO()
>>> with first_use("generating an example", stream=stream, environ={}):
...     pass
>>> text = stream.getvalue()
>>> text.startswith("rocket-sym: generating an example"), text.endswith(" s)\\n")
(True, True)
"""

from __future__ import annotations

import os
import sys
import threading
import time
from contextlib import contextmanager

__all__ = ["QUIET_ENV", "TICK", "quiet", "first_use"]

QUIET_ENV = "ROCKET_SYM_QUIET"
"""Environment variable that silences the notices when set to anything but ``""`` or ``"0"``."""

TICK = 1.0
"""Seconds between two dots of the progress indication."""


def quiet(environ=None) -> bool:
    """Whether the notices are silenced (:data:`QUIET_ENV`).

    Parameters
    ----------
    environ : mapping, optional
        The environment to read; ``os.environ`` when omitted.

    Examples
    --------
    >>> quiet({"ROCKET_SYM_QUIET": "1"}), quiet({"ROCKET_SYM_QUIET": "0"}), quiet({})
    (True, False, False)
    """
    environ = os.environ if environ is None else environ
    return environ.get(QUIET_ENV, "") not in ("", "0")


class _Lines:
    """The notice lines of one process: which step's line is open, and the steps running."""

    def __init__(self):
        self.lock = threading.Lock()
        self.steps: list[str] = []
        self.open: str | None = None
        self.announced = False


_LINES = _Lines()


def _cache_hint() -> str:
    from rocket_sym.codegen.safe_store import active_fallback
    from rocket_sym.codegen.cache import cache_dir

    if active_fallback() is not None:
        return "not in the cache; kept for this process only"
    return f"first use; cached in {cache_dir()} for next time"


@contextmanager
def first_use(what: str, stream=None, environ=None, tick: float | None = None):
    """Announce a slow first-use step on standard error and show progress until it ends.

    Parameters
    ----------
    what : str
        What is being done, as a person would say it ("compiling the integrator (64 steps) to C").
    stream : file-like, optional
        Where to write (standard error by default).
    environ : mapping, optional
        Environment consulted for :data:`QUIET_ENV` (``os.environ`` by default).
    tick : float, optional
        Seconds between dots (default :data:`TICK`).

    Yields
    ------
    None
    """
    if quiet(environ):
        yield
        return
    stream = sys.stderr if stream is None else stream
    tick = TICK if tick is None else tick
    lines = _LINES
    start = time.perf_counter()
    with lines.lock:
        if lines.open is not None:
            stream.write("\n")
        hint = "" if lines.announced else f" ({_cache_hint()})"
        lines.announced = True
        stream.write(f"rocket-sym: {what}{hint} ...")
        stream.flush()
        lines.open = what
        lines.steps.append(what)
    stop = threading.Event()
    ticker = threading.Thread(target=_tick, args=(stream, what, stop, tick), daemon=True)
    ticker.start()
    try:
        yield
    finally:
        stop.set()
        ticker.join()
        seconds = time.perf_counter() - start
        with lines.lock:
            lines.steps.remove(what)
            if lines.open == what:
                stream.write(f" done ({seconds:.1f} s)\n")
            else:
                if lines.open is not None:
                    stream.write("\n")
                stream.write(f"rocket-sym: {what}: done ({seconds:.1f} s)\n")
            lines.open = None
            stream.flush()


def _tick(stream, what: str, stop: threading.Event, tick: float) -> None:
    """Append a dot to the open line every ``tick`` seconds; reopen this step's line if another closed it."""
    while not stop.wait(tick):
        with _LINES.lock:
            if _LINES.steps and _LINES.steps[-1] != what:
                continue  # an inner step is running and shows its own progress
            if _LINES.open is None:
                stream.write(f"rocket-sym: {what} (continued) ...")
                _LINES.open = what
            stream.write(".")
            stream.flush()
