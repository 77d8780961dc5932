"""Every numeric option of every command, given a negative value (also in exponent form) and nan/inf.

argparse reads ``-1e308`` or ``-inf`` after an option as another option ("expected one argument");
:func:`rocket_sym.cli.join_negative_numbers` makes both ``--opt -1e308`` and ``--opt=-1e308`` values.
Each case must then exit 0 with a result, or 2 with a message naming the option, within seconds.
"""

from __future__ import annotations

import pytest

from rocket_sym.cli import build_parser, join_negative_numbers, main

GENERIC = "rocket_sym/data/generic.toml"
LINEAR = ["--K", ".1", "--J", "0", "--B", "1", "--tau1", "1", "--points", "3", "--format", "json"]
BASE = {
    "tables": ["tables", "--format", "csv"],
    "trajectory": ["trajectory", *LINEAR, "--roll-rate", "2"],
    "convert": ["convert", GENERIC, "--format", "json"],
    "montecarlo": ["montecarlo", GENERIC, "--samples", "50", "--sobol-samples", "0", "--format", "json"],
}
"""Arguments that make each command run (the roll options need --roll-rate)."""

FULL_ONLY = {"--range", "--time"}  # options of trajectory --model full
VALID_NEGATIVE = {("trajectory", "--B"), ("trajectory", "--theta1"), ("trajectory", "--thetadot1"),
                  ("trajectory", "--roll-rate"), ("trajectory", "--roll-acceleration"),
                  ("trajectory", "--roll-phase"), ("trajectory", "--trim"), ("convert", "--B")}
"""(command, option) where -1 is a meaningful value (a direction or a sign): it must succeed."""


def numeric_options():
    """(command, option) for every option whose value is converted by the command line's number types."""
    parser = build_parser()
    (sub,) = [a for a in parser._actions if a.dest == "command"]
    for name, command in sub.choices.items():
        for action in command._actions:
            if action.option_strings and getattr(action.type, "__name__", "").startswith("--"):
                yield name, action.option_strings[0]


OPTIONS = sorted(numeric_options())


def test_every_command_with_numbers_is_covered():
    assert {c for c, _ in OPTIONS} == set(BASE), "a command with numeric options has no base arguments here"
    assert len(OPTIONS) >= 20


def _run(capsys, command, option, value, joined):
    base = (["trajectory", "--model", "full", GENERIC, "--format", "json"] if option in FULL_ONLY
            else BASE[command])
    argv = [*base, f"{option}={value}"] if joined else [*base, option, value]
    try:
        status = main(argv)
    except SystemExit as exit_:  # argparse's own refusals
        status = exit_.code
    return status, capsys.readouterr().err


@pytest.mark.parametrize("joined", [False, True], ids=["separate", "joined"])
@pytest.mark.parametrize("value", ["-1", "-1e308", "nan", "inf", "-inf"])
@pytest.mark.parametrize("command, option", OPTIONS, ids=[f"{c}{o}" for c, o in OPTIONS])
def test_numeric_option(capsys, command, option, value, joined):
    status, err = _run(capsys, command, option, value, joined)
    assert "expected one argument" not in err, err
    assert "Traceback" not in err
    if value == "-1" and (command, option) in VALID_NEGATIVE:
        assert status == 0, err
        return
    assert status == 2, (status, err)
    name = option.lstrip("-")
    assert name in err or name.replace("-", "_") in err, f"the message does not name {option}: {err}"


def test_join_keeps_other_tokens():
    argv = ["trajectory", "--format", "json", "--K", "-1e-3", "--model=full", "-q", "--tau1", "2"]
    assert join_negative_numbers(argv) == ["trajectory", "--format", "json", "--K=-1e-3", "--model=full", "-q",
                                           "--tau1", "2"]


@pytest.mark.parametrize("option", [["--points", "4"], ["--points", "361"], ["--length", "36"], ["--trim", "0"],
                                    ["--roll-rate", "1"], ["--roll-acceleration", "0"], ["--inertia-ratio", "0.1"]])
def test_full_model_refuses_the_linear_only_options_even_at_their_defaults(option, capsys):
    # Found by review: --points, --length, --roll-* and --trim were accepted and ignored by --model full.
    assert main(["trajectory", "--model", "full", GENERIC, "--time", "1", *option]) == 2
    err = capsys.readouterr().err
    assert f"{option[0]} is an option of the linear and rolling models; --model full " in err
    assert "Traceback" not in err
