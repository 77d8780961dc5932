"""Compiling the reproduction's LaTeX documents to PDF, when a TeX engine is installed.

rocket-sym does not need TeX: ``rocket-sym reproduce`` always writes ``tables.tex`` and ``derivation.tex``
(standalone documents); with ``--pdf`` it compiles them with the first engine of :data:`ENGINES` found on
the ``PATH``, and says so plainly when there is none.

Examples
--------
>>> tex_engine() in (None, *ENGINES)
True
"""

from __future__ import annotations

import shutil
import subprocess
import tempfile
from pathlib import Path

__all__ = ["ENGINES", "tex_engine", "compile_pdf", "TIMEOUT"]

ENGINES = ("pdflatex", "lualatex", "xelatex", "tectonic")
"""TeX engines tried, in order."""

TIMEOUT = 300
"""Seconds one compilation may take."""


def tex_engine() -> str | None:
    """The first engine of :data:`ENGINES` on the ``PATH``, or None."""
    return next((name for name in ENGINES if shutil.which(name)), None)


def _command(engine: str, tex: Path) -> list[str]:
    if engine == "tectonic":
        return [engine, "--keep-logs", tex.name]
    return [engine, "-interaction=nonstopmode", "-halt-on-error", tex.name]


def compile_pdf(tex, engine: str | None = None) -> Path:
    """Compile a standalone LaTeX document into a PDF beside it.

    Parameters
    ----------
    tex : str or Path
        The ``.tex`` file.
    engine : str, optional
        One of :data:`ENGINES`; the first found when omitted.

    Returns
    -------
    Path
        The PDF written.

    Raises
    ------
    RuntimeError
        No engine found, or the compilation failed (with the end of the engine's log).
    """
    tex = Path(tex)
    engine = engine or tex_engine()
    if engine is None:
        raise RuntimeError(f"no TeX engine found (looked for {', '.join(ENGINES)})")
    passes = 1 if engine == "tectonic" else 2  # the second pass settles references and longtables
    # In a scratch directory: the .aux and .log files stay out of the output directory.
    with tempfile.TemporaryDirectory(prefix="rocket-sym-tex-") as scratch:
        source = Path(scratch) / tex.name
        shutil.copyfile(tex, source)
        for _ in range(passes):
            result = subprocess.run(_command(engine, source), cwd=scratch, capture_output=True, text=True,
                                    timeout=TIMEOUT, stdin=subprocess.DEVNULL)
            if result.returncode != 0:
                log = (result.stdout + result.stderr).strip().splitlines()[-15:]
                raise RuntimeError(f"{engine} failed on {tex.name}:\n" + "\n".join(log))
        built = source.with_suffix(".pdf")
        if not built.is_file():
            raise RuntimeError(f"{engine} wrote no {built.name}")
        pdf = tex.with_suffix(".pdf")
        shutil.copyfile(built, pdf)
    return pdf
