"""``rocket-sym reproduce``: the whole report into one directory, with an index a reader can follow.

Each part of the reproduction is a :class:`Part`: a function that writes its files into the output
directory and returns a :class:`PartResult` saying what it reproduced, what matched the report and what did
not.  :func:`reproduce` runs them in order with progress on stderr and writes ``index.md`` from the results.

The derivation report comes from :mod:`derivation`, which ``rocket_sym`` may not import
(docs/architecture.md); the command line passes its renderer in as ``render_derivation``.
"""

from __future__ import annotations

import json
import sys
import time
from collections.abc import Callable
from pathlib import Path

from rocket_sym.markdown import table
from rocket_sym.outdir import check_output_directory, record_output
from rocket_sym.report.output import json_text, staged_directory, write_file
from rocket_sym.commands.reproduce_parts import Part, PartResult

__all__ = ["Part", "PartResult", "reproduce", "run"]


def _progress(message: str) -> None:
    from rocket_sym.codegen.progress import quiet

    if not quiet():  # --quiet silences the progress of the parts too
        print(f"rocket-sym reproduce: {message}", file=sys.stderr, flush=True)


SLIP_KINDS = frozenset({"notation", "transcription"})
"""Erratum kinds that are not errors of substance (the report's variant notation, OCR slips)."""


def _kinds(erratum: dict) -> set[str]:
    return {k.strip() for k in erratum.get("kind", "").split(",") if k.strip()}


def _derivation_part(render: Callable[[str], str]) -> Part:
    def write(out: Path, progress) -> PartResult:
        markdown = render("markdown")
        document = json.loads(render("json"))
        write_file(out / "derivation.md", markdown)
        write_file(out / "derivation.json", json_text(document, indent=2, ensure_ascii=True) + "\n")
        write_file(out / "derivation.tex", render("latex"))
        equations = document["equations"]
        errata = [e for e in equations if e["status"] == "erratum"]
        substantive = [e for e in errata if _kinds(e) - SLIP_KINDS]
        slips = [e for e in errata if not _kinds(e) - SLIP_KINDS]
        inconsistent = [e["id"] for e in equations if not e["dimensionally_consistent"]]
        lines = [
            f"{len(equations)} equations and expressions of the report were rebuilt by SymPy from the "
            f"physical quantities and compared with the printed forms: "
            f"{len(equations) - len(errata)} agree; {len(substantive)} disagree in substance (the "
            "mathematics or a claim of the report is wrong as printed) and {0} only in notation or by a "
            "transcription (OCR) slip. Each erratum comes with the derived form and a reason.".format(
                len(slips)),
        ]
        if inconsistent:
            lines.append(f"Printed forms that are not dimensionally homogeneous: {', '.join(inconsistent)}.")
        for title, group in (("In substance", substantive), ("Notation and transcription", slips)):
            if group:
                lines += ["", f"**{title}** (each linked to its section of the derivation)", "",
                          table(["equation", "kind", "reason"],
                                [[f"[({e['id']})](derivation.md#eq-{e['id']})", e.get("kind", ""), e["note"]]
                                 for e in group])]
        lines += ["", "The derivation is also a standalone LaTeX document, `derivation.tex`."]
        status = (f"{len(equations) - len(errata)} agree; errata: {len(substantive)} in substance, "
                  f"{len(slips)} notation/transcription")
        return PartResult("Derivation and errata", ["derivation.md", "derivation.json", "derivation.tex"],
                          "\n".join(lines), status=status)

    return Part("derivation", write)


def _pdf_part() -> Part:
    """Compile every ``.tex`` the parts wrote, when a TeX engine is found; otherwise say so."""

    def write(out: Path, progress) -> PartResult:
        from rocket_sym.commands.latex import ENGINES, compile_pdf, tex_engine

        sources = sorted(out.glob("*.tex"))
        engine = tex_engine()
        if engine is None:
            notice = (f"--pdf: no TeX engine found (looked for {', '.join(ENGINES)}); PDF skipped. "
                      f"The LaTeX sources are standalone: {', '.join(p.name for p in sources)}.")
            progress(notice)
            return PartResult("PDF documents", [], notice.replace("--pdf: n", "N", 1),
                              status="skipped: no TeX engine")
        pdfs = []
        for tex in sources:
            progress(f"{engine} {tex.name} ...")
            pdfs.append(compile_pdf(tex, engine).name)
        return PartResult("PDF documents", pdfs, f"Compiled by {engine}: " + ", ".join(pdfs) + ".",
                          status=f"{len(pdfs)} compiled by {engine}")

    return Part("pdf", write)


def default_parts(render_derivation: Callable[[str], str] | None, pdf: bool = False) -> list[Part]:
    """The parts of the report's reproduction, in the order ``index.md`` presents them.

    Parameters
    ----------
    render_derivation : callable or None
        ``render(fmt) -> str`` of the derivation report (from the command line); None leaves it out.
    pdf : bool, optional
        Add a last part compiling the LaTeX documents (skipped, with a notice, without a TeX engine).

    Returns
    -------
    list of Part
    """
    from rocket_sym.commands import reproduce_parts

    parts = [_derivation_part(render_derivation)] if render_derivation is not None else []
    return parts + reproduce_parts.parts() + ([_pdf_part()] if pdf else [])


def _index(results: list[PartResult], seconds: float) -> str:
    lines = [
        "# NOL Ballistics Research Report 103, reproduced",
        "",
        "*Accuracy and dispersion of unguided, air-launched rockets* (NOL, 12 October 1965), rebuilt by "
        "rocket-sym: the equations derived by SymPy with their units checked, the 288 trajectories "
        "integrated by CasADi functions generated from those equations, the figures, the worked examples "
        "and the empirical fits. Each section says what was reproduced, what matched the report, and what "
        "did not and why.",
        "",
        "## Contents",
        "",
    ]
    rows = []
    for r in results:
        links = ", ".join(f"[{f}]({f})" for f in r.files[:6]) + (" ..." if len(r.files) > 6 else "")
        rows.append([f"[{r.title}](#{_anchor(r.title)})", r.status, links])
    lines.append(table(["part", "status", "files"], rows))
    for r in results:
        lines += ["", f"## {r.title}", "", r.summary.strip()]
        for image, caption in zip(r.images, r.captions):
            lines += ["", f"![{Path(image).stem}]({image})", "", caption]
    lines += ["", "---", f"Written by rocket-sym {_version()} in {seconds:.1f} s.", ""]
    return "\n".join(lines)


def _anchor(title: str) -> str:
    return "".join(c for c in title.lower().replace(" ", "-") if c.isalnum() or c == "-")


def _version() -> str:
    from rocket_sym import __version__

    return __version__


def reproduce(out_dir: str | Path, parts: list[Part], progress=_progress) -> list[PartResult]:
    """Run ``parts`` into ``out_dir`` and write ``index.md``.

    Parameters
    ----------
    out_dir : str or Path
        Output directory; created if missing.  The report is built beside it and moved into place on
        success (files of an older report are replaced; other files in it are kept).
    parts : list of Part
        The parts to run, in order.
    progress : callable, optional
        Receives one-line progress messages.

    Returns
    -------
    list of PartResult
    """
    start = time.perf_counter()
    results = []
    # Built in a directory beside the target, moved into place when every part is done: a failure (or
    # an interruption) leaves the old report whole, never a mix of new files and an old index.md.
    with staged_directory(out_dir) as out:
        for part in parts:
            t0 = time.perf_counter()
            progress(f"{part.name} ...")
            results.append(part.write(out, progress))
            progress(f"{part.name} done ({time.perf_counter() - t0:.1f} s)")
        write_file(out / "index.md", _index(results, time.perf_counter() - start))
    progress(f"wrote {Path(out_dir) / 'index.md'}")
    return results


def run(args, render_derivation: Callable[[str], str] | None = None) -> int:
    """``rocket-sym reproduce [--out DIR] [--pdf] [--force]``.

    ``DIR`` must be missing, empty or an unchanged previous output of ``reproduce`` unless ``--force``
    (:mod:`rocket_sym.outdir`, the rule of every ``--out``).

    Parameters
    ----------
    args : argparse.Namespace
        ``out`` (the output directory), ``pdf`` and ``force``.
    render_derivation : callable, optional
        ``render(fmt) -> str`` of the derivation report (handed over by the command line, since
        ``rocket_sym`` does not import ``derivation``); without it the derivation part is left out.
    """
    check_output_directory(args.out, "reproduce", getattr(args, "force", False))
    results = reproduce(args.out, default_parts(render_derivation, pdf=getattr(args, "pdf", False)))
    record_output(args.out, "reproduce", ["index.md", *(f for r in results for f in r.files)])
    return 0
