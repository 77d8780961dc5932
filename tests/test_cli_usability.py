"""The command line finished: described, helped, quiet on request, one rule for every --out, and a first
use that says what it is doing."""

from __future__ import annotations

import argparse
import io
import os
import subprocess
import sys
import threading
from pathlib import Path

import pytest

from rocket_sym.cli import build_parser, main
from rocket_sym.codegen import progress
from rocket_sym.errors import InputError
from rocket_sym.outdir import MARKER, check_output_directory, record_output

ROOT = Path(__file__).resolve().parent.parent


def _subparsers():
    parser = build_parser()
    action = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    return action.choices


def test_every_command_has_a_description_and_every_option_help():
    commands = _subparsers()
    assert {"reproduce", "derive", "tables", "trajectory", "examples", "fits", "figures", "convert", "assess",
            "codegen"} <= set(commands)
    for name, sub in commands.items():
        assert sub.description and len(sub.description) > 40, name
        for action in sub._actions:
            assert action.help, f"{name} {action.option_strings or action.dest} has no help"
            if action.default not in (None, False, argparse.SUPPRESS) and action.option_strings \
                    and not action.required and action.dest != "help":
                assert "default" in action.help, f"{name} {action.option_strings}: default not documented"


def test_default_figures_directory_is_documented():
    assert "default ./rocket-sym-figures" in _subparsers()["figures"].format_help()


@pytest.mark.parametrize("command", ["reproduce", "figures", "codegen"])
def test_every_out_refuses_a_directory_of_other_files(command, tmp_path, capsys):
    (tmp_path / "thesis.tex").write_text("mine")
    assert main([command, "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert f"rocket-sym {command}: error: --out: directory" in err
    assert "'thesis.tex'" in err and "--force" in err
    assert (tmp_path / "thesis.tex").read_text() == "mine"
    assert "--force" in _subparsers()[command].format_help()


def test_previous_output_is_recognised_and_edits_are_not_overwritten(tmp_path):
    (tmp_path / "figures").mkdir()
    (tmp_path / "figures" / "fig01.png").write_bytes(b"one")
    (tmp_path / "index.md").write_text("# index")
    record_output(tmp_path, "reproduce", ["index.md", "figures/fig01.png"])
    assert (tmp_path / MARKER).is_file()
    check_output_directory(tmp_path, "reproduce")  # its own, unchanged: accepted
    with pytest.raises(InputError, match="rocket-sym figures"):
        check_output_directory(tmp_path, "figures")  # another command's output is not this one's
    (tmp_path / "index.md").write_text("# my notes")  # an edit is protected
    with pytest.raises(InputError, match="'index.md'"):
        check_output_directory(tmp_path, "reproduce")
    check_output_directory(tmp_path, "reproduce", force=True)


def test_first_use_notice_and_progress():
    stream = io.StringIO()
    release = threading.Event()
    with progress.first_use("generating a model", stream=stream, environ={}, tick=0.01):
        # Wait for the ticker's dots (a progress indication), not for a time.
        for _ in range(1000):
            if stream.getvalue().endswith("...."):
                break
            release.wait(0.01)
        with progress.first_use("compiling it", stream=stream, environ={}, tick=0.01):
            pass
    lines = stream.getvalue().splitlines()
    assert lines[0].startswith("rocket-sym: generating a model") and lines[0].endswith("....")
    assert lines[1].startswith("rocket-sym: compiling it ...") and lines[1].endswith("s)")
    assert lines[-1].endswith("s)") and "generating a model" in lines[-1]
    quiet = io.StringIO()
    with progress.first_use("generating a model", stream=quiet, environ={progress.QUIET_ENV: "1"}):
        pass
    assert quiet.getvalue() == ""


@pytest.mark.parametrize("quiet", [False, True])
def test_cold_cache_says_what_it_is_doing(quiet, tmp_path):
    env = {**os.environ, "ROCKET_SYM_CACHE_DIR": str(tmp_path / "cache"), "PYTHONPATH": str(ROOT)}
    env.pop(progress.QUIET_ENV, None)
    args = [sys.executable, "-m", "rocket_sym.cli", *(["--quiet"] if quiet else []), "convert",
            str(ROOT / "examples" / "generic.toml"), "--format", "json"]
    done = subprocess.run(args, capture_output=True, text=True, env=env, timeout=600)
    assert done.returncode == 0, done.stderr
    if quiet:
        assert done.stderr == ""
    else:
        first = done.stderr.splitlines()[0]
        assert first.startswith("rocket-sym: generating the parameters formulas from the SymPy model "
                                f"(first use; cached in {tmp_path / 'cache'} for next time) ...")
        assert " done (" in done.stderr


def test_quiet_option_sets_the_environment_for_the_notices(monkeypatch, capsys):
    monkeypatch.setenv(progress.QUIET_ENV, "0")  # recorded, so the value main() sets is undone after
    assert main(["tables", "--quiet", "--format", "csv"]) == 0
    assert progress.quiet()
    assert capsys.readouterr().out.startswith("table,K,J")


def test_quiet_silences_the_progress_of_reproduce_and_notes(monkeypatch, capsys):
    from rocket_sym.commands.reproduce import _progress

    monkeypatch.setenv(progress.QUIET_ENV, "0")  # recorded, so the value main() sets is undone after
    _progress("tables ...")
    assert capsys.readouterr().err == "rocket-sym reproduce: tables ...\n"
    assert main(["--quiet", "trajectory", "--K", "0", "--J", "0", "--B", "0", "--tau1", "1", "--points",
                 "2", "--format", "json"]) == 0
    captured = capsys.readouterr()
    assert captured.err == "" and '"note": "every disturbance' in captured.out
    _progress("tables ...")
    assert capsys.readouterr().err == ""
