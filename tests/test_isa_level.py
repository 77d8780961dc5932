"""``$ROCKET_SYM_ISA`` means the same to every compiled kernel, and a bad value is an input error.

Found by review: ``ROCKET_SYM_ISA=bogus`` was ignored by the fuller model's RK8 kernel and a traceback
(exit 1) from the Taylor kernel; ``numpy`` still ran the RK8 kernel compiled.
"""

import os
import subprocess
import sys
from importlib.resources import files

import pytest

from rocket_sym.errors import InputError
from rocket_sym.numeric import rk8_kernel, taylor

ROCKET = str(files("rocket_sym.data") / "generic.toml")


@pytest.mark.parametrize("value", ["bogus", "x86-64-v9", "NUMPY"])
def test_an_unknown_level_is_refused_naming_the_variable(value, monkeypatch):
    monkeypatch.setenv("ROCKET_SYM_ISA", value)
    with pytest.raises(InputError, match=f"ROCKET_SYM_ISA = '{value}' is not an instruction-set level; expected "
                                         "one of x86-64-v4, x86-64-v3, x86-64-v2, generic, numpy"):
        taylor.requested_level()


def test_a_level_above_the_cpus_is_refused(monkeypatch):
    best = taylor.cpu_level()
    above = taylor.LEVELS[: taylor.LEVELS.index(best)]
    if not above:
        pytest.skip("this CPU runs the highest level")
    monkeypatch.setenv("ROCKET_SYM_ISA", above[0])
    with pytest.raises(InputError, match=f"this CPU runs {best} at best"):
        taylor.requested_level()


def test_unset_or_empty_is_the_cpus_best_and_numpy_means_no_compiled_rk8(monkeypatch):
    monkeypatch.delenv("ROCKET_SYM_ISA", raising=False)
    assert taylor.requested_level() == taylor.cpu_level()
    monkeypatch.setenv("ROCKET_SYM_ISA", " ")
    assert taylor.requested_level() == taylor.cpu_level()
    monkeypatch.setenv("ROCKET_SYM_ISA", "numpy")
    rk8_kernel.kernel.cache_clear()
    try:
        assert rk8_kernel.kernel("full") is None
    finally:
        rk8_kernel.kernel.cache_clear()


_LINEAR = ["trajectory", "--K", "0.1", "--J", "0.1", "--B", "0", "--tau1", "1", "--theta1", "1", "--thetadot1", "0"]


# The linear trajectory runs the CasADi RK8, which compiles its own C: it used to ignore the variable.
@pytest.mark.parametrize("command", [["validate", ROCKET], ["trajectory", "--model", "full", ROCKET], _LINEAR,
                                     [*_LINEAR, "--roll-rate", "2"]])
def test_the_command_line_exits_2_without_a_traceback(command):
    done = subprocess.run([sys.executable, "-m", "rocket_sym.cli", *command], capture_output=True, text=True,
                          env={**os.environ, "ROCKET_SYM_ISA": "bogus"}, timeout=120)
    assert done.returncode == 2, done.stderr
    assert "ROCKET_SYM_ISA = 'bogus'" in done.stderr and "Traceback" not in done.stderr
