"""Compiling the LaTeX documents: the plumbing of ``reproduce --pdf``, with a real engine when there is one.

Without TeX on the machine, a small stand-in program on the PATH plays the engine's part at the process
boundary (it writes a .pdf, a .aux and a .log, or fails with a log), so the scratch directory, the copy back
and the error message are exercised; tests/test_report_reproduce.py compiles the real documents when an
engine is found.
"""

from __future__ import annotations

import os
import stat
import sys
from pathlib import Path

import pytest

from rocket_sym.commands.latex import compile_pdf, tex_engine


def _engine(directory: Path, fail: bool) -> None:
    script = directory / "pdflatex"
    body = ("import sys, pathlib\n"
            "tex = pathlib.Path(sys.argv[-1])\n"
            "assert tex.read_text().startswith('\\\\documentclass')\n"
            + ("print('! Undefined control sequence.'); sys.exit(1)\n" if fail else
               "tex.with_suffix('.aux').write_text('aux')\n"
               "tex.with_suffix('.log').write_text('log')\n"
               "tex.with_suffix('.pdf').write_bytes(b'%PDF-1.4 ' + tex.read_bytes())\n"))
    script.write_text(f"#!{sys.executable}\n{body}")
    script.chmod(script.stat().st_mode | stat.S_IXUSR)


@pytest.mark.parametrize("fail", [False, True])
def test_compile_in_a_scratch_directory(tmp_path, monkeypatch, fail):
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    _engine(bin_dir, fail)
    monkeypatch.setenv("PATH", f"{bin_dir}{os.pathsep}{os.environ['PATH']}")
    assert tex_engine() == "pdflatex"
    out = tmp_path / "out"
    out.mkdir()
    tex = out / "doc.tex"
    tex.write_text("\\documentclass{article}\\begin{document}x\\end{document}\n")
    if fail:
        with pytest.raises(RuntimeError, match="pdflatex failed on doc.tex:\n! Undefined control sequence"):
            compile_pdf(tex)
        assert sorted(p.name for p in out.iterdir()) == ["doc.tex"]
        return
    pdf = compile_pdf(tex)
    assert pdf == out / "doc.pdf" and pdf.read_bytes().startswith(b"%PDF-1.4 \\documentclass")
    assert sorted(p.name for p in out.iterdir()) == ["doc.pdf", "doc.tex"]  # no .aux or .log left


def test_no_engine_is_said(tmp_path, monkeypatch):
    monkeypatch.setenv("PATH", str(tmp_path))
    assert tex_engine() is None
    with pytest.raises(RuntimeError, match="no TeX engine found"):
        compile_pdf(tmp_path / "doc.tex")
