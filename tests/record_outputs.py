"""Record the outputs that must not change under refactoring (issue 9, "results unchanged").

Run from a source checkout, with the package on ``PYTHONPATH``::

    python tests/record_outputs.py

It writes ``tests/data/recorded/``: ``tables.csv`` (``tables --format csv``), ``derive.json``
(``derive --format json``), ``assess-<example>.json`` (``assess --format json`` for every file in
``examples/``) and ``c_program.json`` (the generated C program ``drift_ratio`` on :data:`C_CASES`:
standard output, standard error and exit status).  ``tests/test_recorded_outputs.py`` compares the
current outputs with these files.  A change that alters a result on purpose re-runs this script in
its own commit, saying why.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RECORDED = Path(__file__).resolve().parent / "data" / "recorded"

C_CASES = (
    ("0.05", "0", "0", "1", "1", "0", "36"),        # Table 2, theta1 = 1
    ("0.2", "0.1", "1", "2", "0", "0", "36"),       # Table 8, off-axis thrust
    ("0", "0", "0", "0.5", "0", "1", "36"),         # Table 1, yaw rate
    ("0.1", "0.5", "0.3", "3", "0.2", "-0.4", "36"),
    ("0", "0", "0", "0.1", "0", "1", "36"),         # small tau1 (outside the core step density)
    ("2", "2", "1", "10", "1", "1", "200"),         # the largest K and J, a long flight
    ("0.1", "0.5", "1", "0.5", "0", "0", "3600"),   # 100 wavelengths
    ("0.05", "0", "0", "1", "1", "0", "1e-3"),      # a very short flight
    ("-1", "0", "0", "1", "0", "0", "36"),          # bad: K < 0
    ("0", "-1", "0", "1", "0", "0", "36"),          # bad: J < 0
    ("3", "0", "0", "1", "0", "0", "36"),           # bad: K > 2
    ("0", "0", "0", "0", "0", "0", "36"),           # bad: tau1 = 0
    ("0", "0", "0", "1", "0", "0", "0"),            # bad: length = 0
    ("0", "0", "0", "1", "0", "0", "1e300"),        # bad: too long a flight
    ("0", "0", "nan", "1", "0", "0", "36"),         # bad: not finite
    ("0", "0", "x", "1", "0", "0", "36"),           # bad: not a number
    ("0", "0", "0", "1", "0", "0"),                 # bad: six arguments
)
"""Argument lists of the C program ``drift_ratio``: printed cases, extremes and bad input."""


def cli(*args: str) -> str:
    """Standard output of ``python -m rocket_sym.cli ARGS`` (which must succeed)."""
    done = subprocess.run([sys.executable, "-m", "rocket_sym.cli", *args], capture_output=True, text=True,
                          cwd=ROOT, check=True)
    return done.stdout


def c_program_outputs(program: Path) -> list[dict]:
    """Run ``program`` on every case of :data:`C_CASES`: arguments, stdout, stderr, exit status."""
    runs = []
    for case in C_CASES:
        done = subprocess.run([str(program), *case], capture_output=True, text=True, timeout=120)
        runs.append({"args": list(case), "stdout": done.stdout, "stderr": done.stderr,
                     "returncode": done.returncode})
    return runs


def build_c_program(out: Path) -> Path:
    """``rocket-sym codegen --out OUT`` and ``make -C OUT``; the path of ``drift_ratio``."""
    cli("codegen", "--out", str(out))
    subprocess.run(["make", "-s", "-C", str(out)], check=True, capture_output=True)
    return out / "drift_ratio"


def main() -> None:
    """Write every recording."""
    RECORDED.mkdir(parents=True, exist_ok=True)
    (RECORDED / "tables.csv").write_text(cli("tables", "--format", "csv"))
    (RECORDED / "derive.json").write_text(cli("derive", "--format", "json"))
    for example in sorted((ROOT / "examples").glob("*.toml")):
        (RECORDED / f"assess-{example.stem}.json").write_text(cli("assess", str(example), "--format", "json"))
    if shutil.which("make") is None:
        raise SystemExit("make is needed to record the C program's outputs")
    with tempfile.TemporaryDirectory() as tmp:
        runs = c_program_outputs(build_c_program(Path(tmp) / "c"))
    (RECORDED / "c_program.json").write_text(json.dumps(runs, indent=1) + "\n")


if __name__ == "__main__":
    main()
