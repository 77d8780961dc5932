"""Results unchanged by refactoring: the command line's outputs and the C program against recordings.

The recordings in ``tests/data/recorded/`` were made by ``tests/record_outputs.py`` before the
structure of issue 9 was changed (``tables --format csv``, ``derive --format json``,
``assess --format json`` for every file in ``examples/``, and the generated C program ``drift_ratio``
on a few cases and bad inputs).  The comparison is of the text, so every float is compared exactly
(its shortest repr in the CSV and JSON, 17 significant digits from the C program): the refactoring
builds the same CasADi graphs, evaluated by the same compiled code, so nothing may move, not even the
last bit.  A change meant to alter a result re-records in its own commit and says why.
"""

import difflib
import json
import shutil

import pytest
from codegen_c_support import compiler
from record_outputs import C_CASES, RECORDED, build_c_program, c_program_outputs

from rocket_sym.cli import main

EXAMPLES = sorted(p.name[len("assess-"):-len(".json")] for p in RECORDED.glob("assess-*.json"))


def _stdout(capsys, *args):
    assert main(list(args)) == 0
    return capsys.readouterr().out


def _same_text(actual: str, recorded: str, what: str) -> None:
    if actual != recorded:
        diff = "".join(list(difflib.unified_diff(recorded.splitlines(True), actual.splitlines(True),
                                                 "recorded", "now"))[:40])
        pytest.fail(f"{what} differs from the recording:\n{diff}")


def test_tables_csv_unchanged(capsys):
    _same_text(_stdout(capsys, "tables", "--format", "csv"), (RECORDED / "tables.csv").read_text(),
               "tables --format csv")


def test_derive_json_unchanged(capsys):
    actual = _stdout(capsys, "derive", "--format", "json")
    recorded = (RECORDED / "derive.json").read_text()
    assert json.loads(actual) == json.loads(recorded)
    _same_text(actual, recorded, "derive --format json")


def test_every_example_is_recorded():
    from importlib.resources import files

    packaged = sorted(p.name[:-len(".toml")] for p in files("rocket_sym.data").iterdir()
                      if p.name.endswith(".toml"))
    assert EXAMPLES == packaged


@pytest.mark.parametrize("example", EXAMPLES)
def test_assess_json_unchanged(capsys, example):
    from importlib.resources import files

    path = files("rocket_sym.data") / f"{example}.toml"
    _same_text(_stdout(capsys, "assess", str(path), "--format", "json"),
               (RECORDED / f"assess-{example}.json").read_text(), f"assess {example}.toml --format json")


def test_c_program_outputs_unchanged(tmp_path):
    compiler()
    if shutil.which("make") is None:
        pytest.skip("no make on PATH: the generated Makefile cannot be run")
    recorded = json.loads((RECORDED / "c_program.json").read_text())
    assert [tuple(r["args"]) for r in recorded] == list(C_CASES)
    actual = c_program_outputs(build_c_program(tmp_path / "c"))
    for now, then in zip(actual, recorded):
        assert now == then, f"drift_ratio {' '.join(then['args'])}: recorded {then}, now {now}"
