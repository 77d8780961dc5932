"""``rocket-sym reproduce``: one command writes the whole reproduction with an index that links it all."""

import csv
import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from rocket_sym.markdown import row_cells
from rocket_sym.report.figure_catalog import FIGURES
from rocket_sym.commands.latex import ENGINES, compile_pdf, tex_engine


@pytest.fixture(scope="module")
def report_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("report") / "rocket-sym-report"
    result = subprocess.run([sys.executable, "-m", "rocket_sym.cli", "reproduce", "--out", str(out), "--pdf"],
                            capture_output=True, text=True, timeout=900)
    assert result.returncode == 0, result.stderr
    return out, result.stderr


def test_everything_is_written(report_dir):
    out, _ = report_dir
    for name in ("index.md", "derivation.md", "derivation.json", "derivation.tex", "tables.md", "tables.csv",
                 "tables.json", "tables.tex", "examples.md", "examples.json", "fits.md", "fits.json",
                 "validation.md", "validation.json", "conclusions.md", "conclusions.json", "linear_band.json",
                 "figures/linear_within_5_percent.png"):
        assert (out / name).stat().st_size > 0, name
    assert len(list((out / "figures").glob("fig*.png"))) == 13
    conclusions = json.loads((out / "conclusions.json").read_text())
    assert conclusions["assumptions"].startswith("assumption 1 (planar motion")
    assert "Rests on assumption 1" in (out / "conclusions.md").read_text()


def test_index_links_resolve_and_show_the_figures_inline(report_dir):
    out, _ = report_dir
    index = (out / "index.md").read_text()
    targets = re.findall(r"\]\(([^)#]+)\)", index)
    assert targets
    missing = [t for t in targets if not (out / t).exists()]
    assert not missing
    from rocket_sym.report.rolling import FIGURE_STEMS

    # figures 1-13, the (28)-(30) error plots, the rolling rocket's, where the linear theory is within 5 %
    assert index.count("![") == 17 + len(FIGURE_STEMS)


def test_index_reports_what_matched_from_the_computation(report_dir):
    out, _ = report_dir
    index = (out / "index.md").read_text()
    rows = list(csv.DictReader((out / "tables.csv").open()))
    assert len(rows) == 288
    matched = sum(r["agreement"] == "match" for r in rows)
    assert f"**{matched} match at the printed precision**" in index
    errata = [e for e in json.loads((out / "derivation.json").read_text())["equations"]
              if e["status"] == "erratum"]
    assert errata
    for e in errata:
        assert f"({e['id']})" in index


def test_progress_is_shown(report_dir):
    _, stderr = report_dir
    for part in ("derivation", "tables", "figures", "examples", "fits"):
        assert f"rocket-sym reproduce: {part} done" in stderr


def test_out_that_is_a_file_is_refused(tmp_path):
    target = tmp_path / "file"
    target.write_text("x")
    result = subprocess.run([sys.executable, "-m", "rocket_sym.cli", "reproduce", "--out", str(target)],
                            capture_output=True, text=True)
    assert result.returncode == 2
    assert "--out" in result.stderr and "not a directory" in result.stderr
    assert "Traceback" not in result.stderr


@pytest.mark.parametrize("command", ["reproduce", "figures"])
def test_out_that_cannot_be_created_is_refused(command):
    result = subprocess.run([sys.executable, "-m", "rocket_sym.cli", command, "--out", "/proc/rocket-sym/x"],
                            capture_output=True, text=True)
    assert result.returncode == 2
    assert "--out: cannot create '/proc/rocket-sym/x'" in result.stderr
    assert "Traceback" not in result.stderr


def _markdown_tables(text):
    """(line number, lines) of each Markdown table: a run of lines starting with '|'."""
    block, start = [], 0
    for number, line in enumerate([*text.splitlines(), ""], 1):
        if line.startswith("|"):
            if not block:
                start = number
            block.append(line)
        elif block:
            yield start, block
            block = []


def test_every_markdown_table_has_whole_rows(report_dir):
    out, _ = report_dir
    pages = sorted(out.rglob("*.md"))
    assert {p.name for p in pages} >= {"index.md", "derivation.md", "tables.md", "examples.md", "fits.md"}
    checked = 0
    for page in pages:
        for start, block in _markdown_tables(page.read_text(encoding="utf-8")):
            assert len(block) >= 2 and set(block[1].replace("|", "").strip()) <= set("-: "), (page, start)
            header = row_cells(block[0])
            for offset, line in enumerate(block):
                assert row_cells(line) == header, f"{page.name}:{start + offset}: {line[:120]}"
            checked += 1
    assert checked > 30


def test_every_figure_has_a_caption_and_the_notes_of_docs_figures(report_dir):
    out, _ = report_dir
    index = (out / "index.md").read_text(encoding="utf-8")
    lines = index.splitlines()
    images = [i for i, line in enumerate(lines) if line.startswith("![")]
    for i in images:
        assert lines[i + 1] == "" and lines[i + 2].startswith("**"), lines[i:i + 3]
    for spec in FIGURES.values():
        assert f"![{spec.stem}](figures/{spec.stem}.png)\n\n{spec.commentary()}" in index
    for key in ("28", "29", "30"):
        assert f"![fit{key}](figures/fit{key}.png)\n\n**Errors of ({key})**" in index


def test_figure_notes_are_those_of_docs_figures():
    """One source: the commentary under each figure in docs/figures.md is the catalog's."""
    page = re.sub(r"\s+", " ", (Path(__file__).resolve().parents[1] / "docs" / "figures.md").read_text())
    for spec in FIGURES.values():
        assert re.sub(r"\s+", " ", spec.commentary()) in page, spec.number


def test_errata_link_to_their_sections(report_dir):
    out, _ = report_dir
    index = (out / "index.md").read_text(encoding="utf-8")
    derivation = (out / "derivation.md").read_text(encoding="utf-8")
    assert "## Contents" in derivation
    errata = [e for e in json.loads((out / "derivation.json").read_text())["equations"]
              if e["status"] == "erratum"]
    for e in errata:
        assert f"[({e['id']})](derivation.md#eq-{e['id']})" in index
        assert f'<a id="eq-{e["id"]}"></a>' in derivation


def test_tables_13_to_24_have_no_empty_printed_columns(report_dir):
    out, _ = report_dir
    text = (out / "tables.md").read_text(encoding="utf-8")
    assert text.count("are not in the transcription") == 1
    section = text[text.index("## Table 13:"):]
    assert "printed" not in section and "—" not in section


@pytest.mark.parametrize("name", ["tables.tex", "derivation.tex"])
def test_latex_documents_are_standalone(report_dir, name, tmp_path):
    out, stderr = report_dir
    text = (out / name).read_text(encoding="utf-8")
    assert "\\documentclass" in text and text.rstrip().endswith("\\end{document}")
    for environment in set(re.findall(r"\\begin\{(\w+)\}", text)):  # balanced, even without TeX
        assert text.count(f"\\begin{{{environment}}}") == text.count(f"\\end{{{environment}}}"), environment
    assert text.count("{") - text.count("\\{") == text.count("}") - text.count("\\}")
    if tex_engine() is None:
        assert "--pdf: no TeX engine found" in stderr
        pytest.skip(f"no TeX engine ({', '.join(ENGINES)}) on this machine: {name} not compiled")
    copy = tmp_path / name
    copy.write_text(text, encoding="utf-8")
    assert compile_pdf(copy).stat().st_size > 0
    assert (out / name).with_suffix(".pdf").is_file()  # reproduce --pdf compiled it too
