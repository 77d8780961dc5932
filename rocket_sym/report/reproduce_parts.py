"""The numeric parts of ``rocket-sym reproduce``: tables, figures, worked examples, empirical fits.

Each function writes its files and returns a :class:`PartResult` whose
summary says, from the computed results themselves, what matched the report and what did not.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from rocket_sym.markdown import table
from rocket_sym.report.output import json_text, write_file

__all__ = ["Part", "PartResult", "parts"]


@dataclass
class PartResult:
    """What one part of the reproduction wrote and found.

    Attributes
    ----------
    title : str
        Section title in ``index.md``.
    files : list of str
        Files written, relative to the output directory.
    summary : str
        Markdown paragraph(s): what was reproduced, what matched, what did not and why.
    images : list of str
        Images to show inline, relative to the output directory.
    status : str
        One line for the index's overview: what matched.
    captions : list of str
        Markdown caption and commentary under each image, in the order of ``images``.
    """

    title: str
    files: list[str] = field(default_factory=list)
    summary: str = ""
    images: list[str] = field(default_factory=list)
    status: str = "reproduced"
    captions: list[str] = field(default_factory=list)

    def __post_init__(self):
        if len(self.captions) != len(self.images):
            raise ValueError(f"{self.title}: {len(self.images)} images but {len(self.captions)} captions")


@dataclass(frozen=True)
class Part:
    """A named step of the reproduction: ``write(out_dir, progress) -> PartResult``."""

    name: str
    write: Callable[[Path, Callable[[str], None]], PartResult]


def _tables(out: Path, progress):
    from rocket_sym.report.tables import LENGTH, compute_tables, render

    cells = compute_tables(LENGTH)
    files = {"tables.md": "markdown", "tables.csv": "csv", "tables.json": "json", "tables.tex": "latex"}
    for name, fmt in files.items():
        write_file(out / name, render(cells, fmt, LENGTH))
    compared = [c for c in cells if c.agreement is not None]
    status = {s: [c for c in compared if c.agreement.status == s] for s in ("match", "tie", "mismatch")}
    lines = [
        f"All {len(cells)} trajectories of Tables 1-24 were integrated to x − x₁ = {LENGTH:g} by the "
        "CasADi integrator generated from equations (20)-(22). Of the "
        f"{len(compared)} values printed in Tables 1-12 (the transcription lost the B = 1 column of "
        "Tables 5 and 6; Tables 13-24 are computed only), "
        f"**{len(status['match'])} match at the printed precision**, {len(status['tie'])} lie on a "
        f"rounding tie, and {len(status['mismatch'])} differ in the last printed digit.",
    ]
    if status["tie"]:
        lines.append("")
        lines.append("Rounding ties (either rounding is right): " + ", ".join(
            f"Table {c.table} τ₁ = {c.tau1:g} {c.case} (computed {c.y_over_x:.6g}, printed {c.printed})"
            for c in status["tie"]) + ".")
    if status["mismatch"]:
        lines += ["", table(["table", "K", "J", "τ₁", "case", "printed", "computed", "rounded",
                             "off by (last place)"],
                            [[c.table, f"{c.K:g}", f"{c.J:g}", f"{c.tau1:g}", c.case, c.printed,
                              f"{c.y_over_x:.7f}", c.agreement.rounded, f"{c.agreement.units_off:.2f}"]
                             for c in status["mismatch"]])]
        worst = max(c.agreement.units_off for c in status["mismatch"])
        lines += ["", f"Each differing value lies within {worst - 0.5:.2f} of a unit of the last printed "
                  "place beyond the rounding boundary: the printed digit is decided by the fifth "
                  "significant figure, where the 1965 computation (or the transcription) and this one "
                  "part. The computed values are confirmed independently to 1e-9 by SciPy's `solve_ivp` "
                  "(see the test suite and `docs/numerics.md`), and no other end point or simple "
                  "fixed-step scheme makes all printed values agree."]
    overview = f"{len(status['match'])} of {len(compared)} printed values match"
    if status["tie"]:
        overview += f", {len(status['tie'])} ties"
    if status["mismatch"]:
        overview += f", {len(status['mismatch'])} differ in the last digit (explained)"
    return PartResult("Tables 1-24", list(files), "\n".join(lines), status=overview)


def _figures(out: Path, progress):
    from rocket_sym.report.figure_catalog import FIGURES, FLIGHT_K, FLIGHT_TAU1
    from rocket_sym.report.figures import write_figures

    directory = out / "figures"
    paths = write_figures(directory, "png", progress=progress)
    rel = [str(p.relative_to(out)) for p in paths]
    lines = ["Figures 1-13 drawn from computed trajectories (the originals did not survive the "
             "transcription; their captions and the report's text say what each shows).",
             "",
             "**Conventions in every figure.** One colour per K (K = 0 blue, .05 vermilion, .10 green, "
             ".20 purple); J = 0 solid, J = .5 dashed; y/x means y/(x − x₁), the lateral drift as a "
             "fraction of the distance flown; distances are in units of λ/2π (one yaw cycle is 2π of them, "
             "the tables' x − x₁ = 36 is 5.73 cycles). In figures 7-13 circles mark the computed values at "
             "the tables' 16 points and black crosses the values printed in Tables 1-4 (J = 0). The "
             f"report's text gives K = {FLIGHT_K:g} for figures 1-6 but not τ₁: rocket-sym uses "
             f"τ₁ = {FLIGHT_TAU1:g} and says so on each figure.", ""]
    lines += [f"- [Figure {n}: {FIGURES[n].title}]({r})" for n, r in zip(sorted(FIGURES), rel)]
    captions = [f"{FIGURES[n].commentary()} *Report's caption: {FIGURES[n].title}.*" for n in sorted(FIGURES)]
    from rocket_sym.report.rolling import ROLLING_CAPTIONS, write_rolling_figures

    rolling = [str(p.relative_to(out)) for p in write_rolling_figures(directory, "png")]
    lines += ["", "The rolling rocket (two planes, derived from the same forces; docs/rolling.md):", ""]
    lines += [f"- [{Path(r).stem.replace('_', ' ')}]({r})" for r in rolling]
    captions += [ROLLING_CAPTIONS[Path(r).stem] for r in rolling]
    return PartResult("Figures 1-13", rel + rolling, "\n".join(lines), images=rel + rolling, captions=captions,
                      status=f"{len(rel)} figures drawn, and {len(rolling)} of the rolling rocket")


def _examples(out: Path, progress):
    from rocket_sym.report.examples import compute_examples, render_markdown

    examples = compute_examples()
    write_file(out / "examples.md", render_markdown(examples))
    write_file(out / "examples.json", json_text(examples, indent=2, ensure_ascii=False) + "\n")
    lines = [table(["example", "computed", "report", "note"],
                   [[f"`{key}`", f"{e['value']:.4g} {e['unit']}", e["report"] or "— (not in this copy)",
                     e["note"]] for key, e in examples.items()])]
    with_value = [e for e in examples.values() if e["report"]]
    return PartResult("Worked examples", ["examples.md", "examples.json"], "\n".join(lines),
                      status=f"{len(examples)} computed, {len(with_value)} with the report's value beside")


def _fits(out: Path, progress):
    from rocket_sym.report.figures import write_fit_figures
    from rocket_sym.report.fits import check_all, render_markdown

    checks = check_all()
    write_file(out / "fits.md", render_markdown(checks))
    write_file(out / "fits.json", json_text({k: c.to_json() for k, c in checks.items()}, indent=2,
                                            ensure_ascii=True) + "\n")
    images = [str(p.relative_to(out)) for p in write_fit_figures(out / "figures", "png")]
    captions = [f"**Errors of ({key})**: formula / computed y/x − 1 in percent against τ₁, per K, for the "
                f"{c.best_fit_case.replace('_', ' ')} case it fits best (J = 0, x − x₁ = 36); solid as "
                f"printed (at most {c.printed.table_max_rel_error:.1%} at the table points), dashed the "
                f"minimax refit of the same form ({c.refit_errors.table_max_rel_error:.1%})"
                + ("; the shaded band is the accuracy the report claims." if c.formula.claimed_accuracy
                   is not None else ".") for key, c in checks.items()]
    lines = []
    for key, c in checks.items():
        lines.append(f"- ({key}): worst error {c.printed.table_max_rel_error:.1%} over the 16 table points "
                     f"(refit {c.refit_errors.table_max_rel_error:.1%}); fits the {c.best_fit_case} case"
                     + ("" if c.label_consistent else
                        f", **but the report labels it {c.formula.label_case}** (an erratum)") + ". "
                     + c.verdict())
    mislabelled = [k for k, c in checks.items() if not c.label_consistent]
    return PartResult("Empirical formulas (28)-(30)", ["fits.md", "fits.json", *images], "\n".join(lines),
                      images=images, captions=captions,
                      status=f"checked and refitted; mislabelled: {', '.join(mislabelled) or 'none'}")


def _validation(out: Path, progress):
    from importlib.resources import files

    from rocket_sym.numeric.rocket import load_rocket
    from rocket_sym.report.validate import render_markdown, validate_document

    documents, pages = {}, []
    for path in sorted(p for p in files("rocket_sym.data").iterdir() if p.name.endswith(".toml")):
        doc = validate_document(load_rocket(path))
        documents[path.name] = doc
        pages.append(render_markdown(doc))
    write_file(out / "validation.md", "\n".join(pages))
    write_file(out / "validation.json", json_text(documents, indent=2, ensure_ascii=False) + "\n")
    lines = ["Every error source of `assess` for each example rocket, with the linear theory and with the "
             "fuller planar model (exact angles, drag, pitch damping, gravity, burnout, variable mass; "
             "`docs/full_model.md`), and the effect of restoring each of the report's assumptions alone:", ""]
    worst = {}
    for name, doc in documents.items():
        flown = [s for s in doc["sources"].values() if s["fuller_minus_linear_percent"] is not None]
        if flown:
            worst[name] = max(abs(s["fuller_minus_linear_percent"]) for s in flown)
        missing = f"; {len(doc['notes'])} notes on fuller-model data not given" if doc["notes"] else ""
        lines.append(f"- `{name}`: {doc['verdict']}; largest angle of attack "
                     f"{doc['largest_angle_of_attack_rad']:.3g} rad{missing} (see validation.md).")
    status = (f"{len(documents)} rockets; the linear theory within {max(worst.values()):.1f} % of the fuller "
              "model on every source flown" if worst else f"{len(documents)} rockets, no source flown")
    return PartResult("The linear theory against the fuller model", ["validation.md", "validation.json"],
                      "\n".join(lines), status=status)


def parts():
    """The numeric parts, in the order of the index."""

    return [Part("tables", _tables), Part("figures", _figures), Part("examples", _examples),
            Part("fits", _fits), Part("validation", _validation)]
