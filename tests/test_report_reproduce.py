"""``rocket-sym reproduce``: one command writes the whole reproduction with an index that links it all."""

import csv
import json
import re
import subprocess
import sys

import pytest


@pytest.fixture(scope="module")
def report_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("report") / "rocket-sym-report"
    result = subprocess.run([sys.executable, "-m", "rocket_sym.cli", "reproduce", "--out", str(out)],
                            capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr
    return out, result.stderr


def test_everything_is_written(report_dir):
    out, _ = report_dir
    for name in ("index.md", "derivation.md", "derivation.json", "tables.md", "tables.csv", "tables.json",
                 "tables.tex", "examples.md", "examples.json", "fits.md", "fits.json", "validation.md",
                 "validation.json"):
        assert (out / name).stat().st_size > 0, name
    assert len(list((out / "figures").glob("fig*.png"))) == 13


def test_index_links_resolve_and_show_the_figures_inline(report_dir):
    out, _ = report_dir
    index = (out / "index.md").read_text()
    targets = re.findall(r"\]\(([^)#]+)\)", index)
    assert targets
    missing = [t for t in targets if not (out / t).exists()]
    assert not missing
    from rocket_sym.report.rolling import FIGURE_STEMS

    assert index.count("![") == 13 + len(FIGURE_STEMS)  # figures 1-13 and the rolling rocket's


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
