"""A model's structure-of-arrays RK8 kernel at run time: compiled per instruction-set level, loaded with ctypes.

The C of :mod:`rocket_sym.codegen.rk8_c` (the generator's RK8 scheme, printed from the model's SymPy
right-hand side with the case index innermost) is generated on a cache miss only; the cache entry keeps
one shared library per instruction-set level, built and chosen as the Taylor kernel's
(:mod:`rocket_sym.numeric.taylor`: its :data:`~rocket_sym.numeric.taylor.LEVELS`, flags, but :data:`LANES`
cases per block, and :func:`~rocket_sym.numeric.taylor.requested_level`: ``$ROCKET_SYM_ISA`` may ask for
a lower level, or ``numpy`` for none, the CasADi path).  On x86-64 levels the library is first built with ``RS_VECTOR_MATH`` (the right-hand side's
``sin``, ``cos``, ``atan`` from glibc's vector library, so that the lanes stay in vector registers); where
that build fails (no libmvec) the level is built without it.

:func:`advance` is :func:`rocket_sym.numeric.advance.advance` (the same validation, step rule and groups
of step counts) with each group run by the kernel instead of CasADi's mapped function: the same scheme, so
the two agree to rounding (about 1e-14 of each state's size; the order of the operations and fused
multiply-adds change the last bits).  Without a working C compiler it is ``advance`` itself, with a
one-line notice.

Examples
--------
Any registered model has one; the planar model's, against its CasADi integrator:

>>> start = {"y": 0.0, "ydot": 0.0, "theta": 0.0, "thetadot": 1.0}
>>> fast = advance("planar", {"K": 0.1, "J": 0.2, "B": 0.0}, 0.5, start, 36.0)["y"]
>>> abs(fast - generic.advance("planar", {"K": 0.1, "J": 0.2, "B": 0.0}, 0.5, start, 36.0)["y"]) < 1e-12 * abs(fast)
True
"""

from __future__ import annotations

import ctypes
import os
import platform
import sys
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import numpy as np

from rocket_sym.codegen import cache as disk
from rocket_sym.codegen.imports import module_file
from rocket_sym.codegen.models import source_files
from rocket_sym.numeric import advance as generic
from rocket_sym.numeric.batch import threads
from rocket_sym.numeric.taylor import COMMON_FLAGS, FLAGS, first_library, levels_from, requested_level

__all__ = ["Kernel", "kernel", "advance", "LANES", "PARALLEL_MIN_WORK", "VECTOR_FUNCTIONS", "VECTOR_MATH_FLAGS"]

_FORMAT = 1
"""Version of the cache entry's layout (part of its key)."""

LANES = 8
"""Cases per block at every level: at x86-64-v4 one 512-bit vector (16 lanes, the Taylor kernel's, were no
faster here, measured with ``benchmarks/full_model.py``, and cost twice as much for a batch of one)."""

PARALLEL_MIN_WORK = 2**15
"""Batches of at least this many case-steps (cases times ``n_steps``, some milliseconds) are shared out
among threads; a fuller flight's case costs hundreds of times a Taylor case, so far fewer cases than the
Taylor kernel's threshold repay starting a thread."""

VECTOR_FUNCTIONS = ("sin", "cos", "atan", "tan", "exp", "log")
"""Functions of ``<math.h>`` taken from glibc's vector library (libmvec) under ``RS_VECTOR_MATH``, when the
right-hand side calls them."""

VECTOR_MATH_FLAGS = ("-DRS_VECTOR_MATH", *(f"-fno-builtin-{f}" for f in VECTOR_FUNCTIONS), "-Wl,-z,defs")
"""Extra flags of a build with vector math.  ``-fno-builtin-*`` keeps GCC from fusing ``sin`` and ``cos``
of one angle into a scalar ``sincos`` (which would stop the lane loop vectorising); ``-z defs`` makes the
link fail, rather than the load, where libm does not bring libmvec."""


@dataclass(frozen=True)
class Kernel:
    """A loaded RK8 kernel of one model.

    Attributes
    ----------
    model : str
        The registered model.
    level : str
        The instruction-set level of the library (:data:`rocket_sym.numeric.taylor.LEVELS`).
    vector_math : bool
        Whether it was built with ``RS_VECTOR_MATH`` (with GCC: glibc's vector elementary functions).
    lanes : int
        Cases per block.
    function : object
        The ctypes function ``advance(first, n, in, stride, out)``.
    """

    model: str
    level: str
    vector_math: bool
    lanes: int
    function: object

    def evaluate(self, columns, parallel: bool = True) -> np.ndarray:
        """The outputs (``tau_end`` and the states) of a batch, ``(1 + n_states, n)``.

        Parameters
        ----------
        columns : sequence of numpy.ndarray
            The kernel's inputs (:func:`rocket_sym.codegen.rk8_c.kernel_signature`): 1-D float arrays of
            length ``n`` or 1 (one value for every case, read with stride 0).
        parallel : bool
            Share batches of ``PARALLEL_MIN_WORK`` case-steps or more out among threads.

        Returns
        -------
        numpy.ndarray
        """
        columns = [np.ascontiguousarray(c, dtype=np.float64).reshape(-1) for c in columns]
        n = max(c.size for c in columns)
        wrong = [i for i, c in enumerate(columns) if c.size not in (1, n)]
        if wrong:
            # The C reads n values of every column of stride 1: a shorter one would be read past its end.
            raise ValueError(f"column {wrong[0]} of the {self.model} RK8 kernel has {columns[wrong[0]].size} "
                             f"values; every column must have {n} (the batch) or 1")
        n_states = len(columns) - len(generic.names(self.model)[0]) - 3
        out = np.empty((1 + n_states, n))
        if n == 0:
            return out
        pointers = (ctypes.c_void_p * len(columns))(*[c.ctypes.data for c in columns])
        strides = (ctypes.c_longlong * len(columns))(*[0 if c.size == 1 else 1 for c in columns])
        outputs = (ctypes.c_void_p * len(out))(*[row.ctypes.data for row in out])
        parts = threads() if parallel and n * float(np.max(columns[-1])) >= PARALLEL_MIN_WORK else 1
        size = -(-n // parts // self.lanes) * self.lanes
        ranges = [(start, min(n, start + size) - start) for start in range(0, n, size)]
        if len(ranges) == 1:
            self.function(0, n, pointers, strides, outputs)
        else:
            with ThreadPoolExecutor(max_workers=len(ranges)) as pool:
                list(pool.map(lambda r: self.function(r[0], r[1], pointers, strides, outputs), ranges))
        return out


def _entry(model: str) -> Path:
    key = disk.model_key(extra_files=[__file__, module_file("rocket_sym.codegen.rk8_c"), *source_files(model)],
                         options={"rk8_kernel": _FORMAT, "model": model, "common": COMMON_FLAGS, "levels": FLAGS,
                                  "lanes": LANES, "vector": VECTOR_MATH_FLAGS})
    return disk.entry_dir(key)


def _prefix(model: str) -> str:
    return f"rs_{model}_"


@cache
def _source(model: str) -> str:
    """The generated C source of ``model``'s kernel (one SymPy generation per process, whatever the builds)."""
    from rocket_sym.codegen.models import model_system
    from rocket_sym.codegen.rk8_c import kernel_source

    return kernel_source(model_system(model), _prefix(model), vector_functions=VECTOR_FUNCTIONS)


def _compile(model: str, directory: Path, library: Path, compiler: str, flags) -> str | None:
    """Compile the generated kernel source into the cache artifact ``library``; an error message or None."""
    source = directory / f"rk8_kernel_{os.getpid()}.c"
    try:
        text = _source(model)
        disk.atomic_write_bytes(source, text.encode())
        return disk.compile_shared_library(source, library, compiler, flags)
    except OSError as err:
        return str(err)
    finally:
        source.unlink(missing_ok=True)


def _builds(level: str):
    """``(name, flags, vector_math)`` of the builds to try for ``level``, best first."""
    base = (*COMMON_FLAGS, *(f for f in FLAGS[level] if not f.startswith("-DRS_LANES=")), f"-DRS_LANES={LANES}")
    if level != "generic" and platform.system() == "Linux":
        yield f"{level}-vector", (*base, *VECTOR_MATH_FLAGS), True
    yield level, base, False


def _load(model: str, lib, level: str, vector_math: bool) -> Kernel:
    function = getattr(lib, f"{_prefix(model)}advance")
    function.restype = None
    function.argtypes = [ctypes.c_longlong, ctypes.c_longlong, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p]
    lanes = getattr(lib, f"{_prefix(model)}lanes")
    return Kernel(model, level, vector_math, int(lanes()), function)


@cache
def kernel(model: str, level: str | None = None) -> Kernel | None:
    """Model ``model``'s RK8 kernel for this CPU, from the disk cache (generated and compiled on a miss).

    Parameters
    ----------
    model : str
        A registered model.
    level : str, optional
        An instruction-set level of :data:`~rocket_sym.numeric.taylor.LEVELS`; by default
        :func:`~rocket_sym.numeric.taylor.requested_level` (``$ROCKET_SYM_ISA`` or the CPU's best; ``numpy``:
        none, the CasADi path).  A level
        above the CPU's is refused (its library would crash).

    Returns
    -------
    Kernel or None
        None where no library can be built or loaded (no C compiler): the caller falls back to CasADi.

    Examples
    --------
    >>> k = kernel("full")
    >>> k is None or k.lanes == LANES
    True
    """
    level = level or requested_level()
    if level == "numpy":
        _notice("ROCKET_SYM_ISA=numpy asks for no compiled kernel")
        return None
    directory = _entry(model)
    builds = [(name, f"rk8_{name}.so", flags, (candidate, vector_math))
              for candidate in levels_from(level) for name, flags, vector_math in _builds(candidate)]
    found, errors = first_library(directory, builds,
                                  lambda library, compiler, flags: _compile(model, directory, library, compiler,
                                                                            flags),
                                  lambda lib, extra: _load(model, lib, *extra))
    if found is None:
        _notice(errors[-1] if errors else "no C compiler found (set CC)")
    return found


@cache
def _notice(reason: str) -> None:
    print(f"rocket-sym: C compilation of the RK8 kernel unavailable ({reason}); using CasADi's integrator "
          "(slower)", file=sys.stderr)


def advance(model: str, parameters, tau_start, state, distance) -> dict:
    """:func:`rocket_sym.numeric.advance.advance`, each group of step counts run by the model's kernel.

    Parameters
    ----------
    model, parameters, tau_start, state, distance
        As for :func:`rocket_sym.numeric.advance.advance`.

    Returns
    -------
    dict of str to numpy.ndarray or float
        As :func:`rocket_sym.numeric.advance.advance` (the CasADi path when there is no kernel).

    Raises
    ------
    InputError
        As :func:`rocket_sym.numeric.advance.advance`.
    """
    k = kernel(model)
    if k is None:
        return generic.advance(model, parameters, tau_start, state, distance)
    return generic.advance_with(model, parameters, tau_start, state, distance,
                                lambda n_steps, columns: k.evaluate([*columns, np.array([float(n_steps)])]))
