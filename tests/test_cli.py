"""The command line's own contract: exit codes and messages for bad invocations (docs/contracts.md)."""

import subprocess
import sys

import pytest

from rocket_sym.cli import COMMANDS, build_parser


def run_cli(*args):
    return subprocess.run([sys.executable, "-m", "rocket_sym.cli", *args], capture_output=True, text=True)


def test_every_contract_command_is_registered():
    contract = {"reproduce", "derive", "tables", "trajectory", "examples", "fits", "figures", "convert",
                "assess", "codegen"}
    assert set(COMMANDS) == contract
    parser = build_parser()
    for name in contract:
        assert name in parser.format_help()


@pytest.mark.parametrize("args, needle", [
    (["no-such-command"], "invalid choice: 'no-such-command'"),
    (["tables", "--format", "xml"], "argument --format: invalid choice: 'xml'"),
    (["tables", "--lenght", "36"], "unrecognized arguments: --lenght"),
    (["trajectory", "--K", "0.05"], "the following arguments are required"),
    (["trajectory", "--K", "fast", "--J", "0", "--B", "0", "--tau1", "1"], "--K must be a number, got 'fast'"),
    ([], "the following arguments are required: COMMAND"),
])
def test_bad_invocation_exits_2_with_message_and_no_traceback(args, needle):
    result = run_cli(*args)
    assert result.returncode == 2, result.stderr
    assert needle in result.stderr
    assert "Traceback" not in result.stderr


def test_version():
    result = run_cli("--version")
    assert result.returncode == 0
    assert result.stdout.startswith("rocket-sym")
