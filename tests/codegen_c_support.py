"""Helpers of the tests that build the generated C (tests/test_codegen_c_*.py): compiler, make, harness."""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import pytest


def compiler() -> str:
    """The system C compiler (``$CC``, ``cc``, ``gcc`` or ``clang``), or skip the test with the reason."""
    for name in (os.environ.get("CC"), "cc", "gcc", "clang"):
        if name and shutil.which(name):
            return shutil.which(name)
    pytest.skip("no C compiler on PATH (looked for $CC, cc, gcc, clang): the generated C cannot be built")


def make(directory: Path, *args: str) -> subprocess.CompletedProcess:
    """Run ``make -C directory`` with the system compiler; skip when ``make`` is absent."""
    cc = compiler()
    if shutil.which("make") is None:
        pytest.skip("no make on PATH: the generated Makefile cannot be run")
    done = subprocess.run(["make", "-C", str(directory), f"CC={cc}", *args], capture_output=True,
                          text=True, timeout=300)
    assert done.returncode == 0, f"make failed:\n{done.stdout}\n{done.stderr}"
    return done


def compile_program(source: Path, directory: Path, library: str, output: Path, flags=("-O2",)) -> Path:
    """Compile ``source`` against the generated header and static library in ``directory``."""
    cc = compiler()
    command = [cc, "-std=c99", *flags, "-I", str(directory), str(source), str(directory / library),
               "-lm", "-o", str(output)]
    done = subprocess.run(command, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, f"{' '.join(command)} failed:\n{done.stderr}"
    return output


def run_lines(program: Path, lines) -> list[str]:
    """Feed ``lines`` to ``program`` on standard input; return its output lines."""
    done = subprocess.run([str(program)], input="\n".join(lines) + "\n", capture_output=True, text=True,
                          timeout=300)
    assert done.returncode == 0, done.stderr
    return done.stdout.split()


def formula_harness(routines, prefix: str, header: str) -> str:
    """C source reading ``name v1 ... vn`` lines and printing the generated function's value (%.17g)."""
    cases = []
    for r in routines:
        call = ", ".join(f"v[{i}]" for i in range(len(r.arguments)))
        cases.append(f'        if (strcmp(name, "{r.name}") == 0) {{ printf("%.17g\\n", {prefix}{r.name}({call})); '
                     "continue; }")
    return f"""#include <stdio.h>
#include <string.h>
#include "{header}"
int main(void)
{{
    char name[64];
    double v[16];
    int n, i;
    while (scanf("%63s %d", name, &n) == 2) {{
        for (i = 0; i < n; ++i) if (scanf("%lf", &v[i]) != 1) return 3;
{chr(10).join(cases)}
        return 4;
    }}
    return 0;
}}
"""
