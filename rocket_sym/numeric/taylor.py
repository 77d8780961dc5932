"""The Taylor kernel at run time: compiled once per instruction-set level into the disk cache, loaded with ctypes.

The C of :mod:`rocket_sym.codegen.taylor_c` (the Taylor-series integrator of (20)-(22), structure of
arrays) is generated on a cache miss only; the cache entry keeps its source and one shared library per
instruction-set level, so a cache directory shared between machines never hands a library to a CPU
that cannot run it:

* ``x86-64-v4`` (AVX-512: 16 cases per block, 512-bit vectors), ``x86-64-v3`` (AVX2 and FMA),
  ``x86-64-v2`` (SSE4.2) and ``generic`` (the compiler's default target; other architectures), each
  built with ``-O3 -fno-math-errno -fno-trapping-math`` and ``-march=<level>`` (no ``-ffast-math``:
  IEEE arithmetic, with fused multiply-adds where the level has them);
* :func:`cpu_level` reads the CPU's flags (``/proc/cpuinfo``) and :func:`kernel` loads the library of
  the best level the CPU supports (``$ROCKET_SYM_ISA`` may ask for a lower one), compiling it on first
  use; a level the compiler refuses falls back to the next lower one.

Without a working C compiler the same step program runs as generated NumPy
(:mod:`rocket_sym.codegen.taylor_numpy`, vectorised over cases), with a one-line notice.

:func:`evaluate` runs a batch: inputs as 1-D float arrays of the batch's length or of length one
(read with stride 0, never broadcast in memory); batches from ``PARALLEL_MIN_CASES`` cases are cut
into one contiguous part per thread (:func:`rocket_sym.numeric.batch.threads`; ctypes releases the
GIL during the call).

Examples
--------
>>> import numpy as np
>>> k = kernel()
>>> v = evaluate(k, [np.array([0.05]), np.zeros(1), np.zeros(1), np.array([1.0]), np.ones(1),
...                  np.zeros(1), np.array([36.0])])
>>> round(float(v[0]), 3)  # Table 2, K = .05, tau1 = 1, theta1 = 1
0.332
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
from rocket_sym.numeric.batch import threads

__all__ = ["LEVELS", "FLAGS", "PARALLEL_MIN_CASES", "OUTPUTS", "cpu_level", "Kernel", "kernel", "evaluate",
           "TooLong", "Invalid"]

PREFIX = "rs_taylor_"

COMMON_FLAGS = ("-O3", "-fno-math-errno", "-fno-trapping-math")
"""Flags of every level.  ``-fno-trapping-math`` lets the compiler evaluate both sides of the step
grid's select without a branch (it is what lets the lane loop vectorise below AVX-512); the results
are the IEEE operations either way."""

FLAGS = {
    "x86-64-v4": ("-march=x86-64-v4", "-mprefer-vector-width=512", "-DRS_LANES=16"),
    "x86-64-v3": ("-march=x86-64-v3", "-DRS_LANES=8"),
    "x86-64-v2": ("-march=x86-64-v2", "-DRS_LANES=8"),
    "generic": ("-DRS_LANES=8",),
}
"""Extra compiler flags per instruction-set level (cases per block chosen by measurement)."""

LEVELS = ("x86-64-v4", "x86-64-v3", "x86-64-v2", "generic")
"""The levels, best first."""

_REQUIRES = {
    "x86-64-v4": {"avx512f", "avx512bw", "avx512cd", "avx512dq", "avx512vl"},
    "x86-64-v3": {"avx", "avx2", "bmi1", "bmi2", "f16c", "fma", "abm", "movbe", "xsave"},
    "x86-64-v2": {"cx16", "lahf_lm", "popcnt", "sse4_1", "sse4_2", "ssse3"},
}
"""CPU flags (as ``/proc/cpuinfo`` names them) each level needs on top of the one below."""

PARALLEL_MIN_CASES = 4096
"""Batches from this size on are shared out among threads; below, one thread is faster."""

_FORMAT = 3
"""Version of the cache entry's layout (part of its key)."""

OUTPUTS = {"drift_ratio": ("y_over_x",), "sensitivities": ("y_over_x", "d_tau1", "d_K", "d_J", "d_B")}
"""The kernels of a library and their outputs, in order."""


class TooLong(Exception):
    """Raised by :func:`evaluate` for a case whose flight needs more steps than the kernel's limit."""

    def __init__(self, index: int):
        super().__init__(index)
        self.index = index


def cpu_level(flags=None) -> str:
    """The best instruction-set level of this CPU.

    Parameters
    ----------
    flags : iterable of str, optional
        CPU flags; read from ``/proc/cpuinfo`` when omitted (``generic`` when unreadable or not x86-64).

    Returns
    -------
    str
        One of :data:`LEVELS`.

    Examples
    --------
    >>> cpu_level({"sse4_1"})
    'generic'
    >>> cpu_level(set().union(*_REQUIRES.values()))
    'x86-64-v4'
    """
    if flags is None:
        if platform.machine().lower() not in {"x86_64", "amd64"}:
            return "generic"
        flags = set()
        try:
            with open("/proc/cpuinfo") as handle:
                for line in handle:
                    if line.startswith("flags"):
                        flags = set(line.split(":", 1)[1].split())
                        break
        except OSError:
            return "generic"
    flags = set(flags)
    best = "generic"
    for level in ("x86-64-v2", "x86-64-v3", "x86-64-v4"):
        if not _REQUIRES[level] <= flags:
            break
        best = level
    return best


@dataclass(frozen=True)
class Kernel:
    """A loaded Taylor kernel.

    Attributes
    ----------
    level : str
        The instruction-set level of the library, or ``"numpy"`` for the NumPy fallback.
    lanes : int
        Cases per block (1 for NumPy).
    order : int
        Order of the series of each step.
    function : object
        The ctypes functions ``{kind: f(first, n, in, stride, out)}`` of :data:`OUTPUTS`, or the
        generated NumPy module.
    steps : object
        The ctypes function ``steps(tau1, length)``, or the NumPy module's ``steps``.
    max_steps : int
        The most steps of a flight the kernels take (longer flights are refused, :class:`TooLong`).
    first_invalid : object
        The ctypes function ``first_invalid(first, n, in, stride, low, high)`` (None for NumPy).
    """

    level: str
    lanes: int
    order: int
    function: object
    steps: object
    max_steps: int
    first_invalid: object = None

    @property
    def compiled(self) -> bool:
        """True for a compiled library, False for the NumPy fallback."""
        return self.level != "numpy"

    def step_count(self, tau1: float, length: float) -> int:
        """The number of Taylor steps of one flight (-1 when it is invalid)."""
        if self.compiled:
            return int(self.steps(float(tau1), float(length)))
        return int(self.steps(np.asarray(float(tau1)), np.asarray(float(length))))


def _entry() -> Path:
    key = disk.model_key(extra_files=[__file__], options={"taylor": _FORMAT, "common": COMMON_FLAGS,
                                                          "levels": FLAGS})
    return disk.entry_dir(key)


def _compile(directory: Path, library: Path, compiler: str, flags) -> str | None:
    """Compile the generated kernel source into the cache artifact ``library``; an error message or None."""
    from rocket_sym.codegen.taylor_c import kernel_source

    source = directory / f"taylor_kernel_{os.getpid()}.c"
    try:
        disk.atomic_write_bytes(source, kernel_source(PREFIX).encode())
        return disk.compile_shared_library(source, library, compiler, flags)
    except OSError as err:
        return str(err)
    finally:
        source.unlink(missing_ok=True)


def _load_library(lib, level: str) -> Kernel:
    functions = {}
    for kind in OUTPUTS:
        function = getattr(lib, f"{PREFIX}{kind}")
        function.restype = ctypes.c_longlong
        function.argtypes = [ctypes.c_longlong, ctypes.c_longlong, ctypes.c_void_p, ctypes.c_void_p,
                             ctypes.c_void_p]
        functions[kind] = function
    steps = getattr(lib, f"{PREFIX}steps")
    steps.restype = ctypes.c_longlong
    steps.argtypes = [ctypes.c_double, ctypes.c_double]
    lanes, order = getattr(lib, f"{PREFIX}lanes"), getattr(lib, f"{PREFIX}order")
    max_steps = getattr(lib, f"{PREFIX}max_steps")
    max_steps.restype = ctypes.c_longlong
    first_invalid = getattr(lib, f"{PREFIX}first_invalid")
    first_invalid.restype = ctypes.c_longlong
    first_invalid.argtypes = [ctypes.c_longlong, ctypes.c_longlong, ctypes.c_void_p, ctypes.c_void_p,
                              ctypes.c_void_p, ctypes.c_void_p]
    return Kernel(level, int(lanes()), int(order()), functions, steps, int(max_steps()), first_invalid)


def _numpy_kernel(directory: Path) -> Kernel:
    path = directory / "taylor_numpy.py"
    name = f"rocket_sym_generated_taylor_{directory.name[:12]}"
    for attempt in range(2):
        module = disk.load_module(path, name) if not attempt else None  # verified (owner, mode, SHA-256)
        if module is None:
            from rocket_sym.codegen.taylor_numpy import module_source

            disk.write_bytes(path, module_source().encode())
            module = disk.load_module(path, name)
        if module is not None and all(hasattr(module, f) for f in (*OUTPUTS, "steps")):
            return Kernel("numpy", 1, int(module.ORDER), module, module.steps, int(module.MAX_STEPS))
    raise RuntimeError(f"the generated NumPy Taylor module {path} cannot be loaded")


@cache
def kernel(level: str | None = None) -> Kernel:
    """The Taylor kernel for this CPU, from the disk cache (generated and compiled on a miss).

    Parameters
    ----------
    level : str, optional
        An instruction-set level of :data:`LEVELS`, or ``"numpy"``; by default ``$ROCKET_SYM_ISA`` if
        set, else :func:`cpu_level`.  A level above the CPU's is refused (its library would crash).

    Returns
    -------
    Kernel

    Examples
    --------
    >>> kernel().level in LEVELS + ("numpy",)
    True
    """
    level = level or os.environ.get("ROCKET_SYM_ISA") or cpu_level()
    if level != "numpy" and level not in LEVELS:
        raise ValueError(f"unknown instruction-set level {level!r}; expected one of {LEVELS + ('numpy',)}")
    directory = _entry()
    if level == "numpy":
        return _numpy_kernel(directory)
    best = cpu_level()
    if LEVELS.index(level) < LEVELS.index(best):
        raise ValueError(f"this CPU runs {best} at best, not {level}")
    compiler = disk.find_compiler()
    errors = []
    for candidate in LEVELS[LEVELS.index(level):]:
        library = directory / f"taylor_{candidate}.so"
        lib = disk.load_ctypes_library(library)  # verified (owner, mode, SHA-256) before dlopen
        if lib is None and compiler is not None:
            error = _compile(directory, library, compiler, (*COMMON_FLAGS, *FLAGS[candidate]))
            if error:
                errors.append(f"{candidate}: {error.splitlines()[0]}")
                continue
            lib = disk.load_ctypes_library(library)
        if lib is not None:
            try:
                return _load_library(lib, candidate)
            except AttributeError as err:
                errors.append(f"{candidate}: {err}")
    _notice(errors[0] if errors else "no C compiler found (set CC)")
    return _numpy_kernel(directory)


@cache
def _notice(reason: str) -> None:
    print(f"rocket-sym: C compilation unavailable ({reason}); using the NumPy Taylor integrator (slower)",
          file=sys.stderr)


def _run(function, check, pointers, strides, outputs, bounds, start: int, stop: int) -> int:
    """One part of a batch: its cases checked (when ``check``: -1 - the first invalid index), then integrated."""
    if check is not None:
        bad = check(start, stop - start, pointers, strides, *bounds)
        if bad:
            return -bad
    return int(function(start, stop - start, pointers, strides, outputs))


class Invalid(Exception):
    """Raised by :func:`evaluate` (with ``bounds``) for a case with an input outside them or not finite."""

    def __init__(self, index: int):
        super().__init__(index)
        self.index = index


def evaluate(k: Kernel, inputs, n: int | None = None, parallel: bool = True,
             kind: str = "drift_ratio", bounds=None) -> np.ndarray:
    """y/(x − x₁) (or it and its derivatives) of a batch of cases.

    Parameters
    ----------
    k : Kernel
        From :func:`kernel`.
    inputs : sequence of numpy.ndarray
        ``K, J, B, tau1, theta1, thetadot1, length``: contiguous 1-D float64 arrays, each of length
        ``n`` or 1 (one value for every case), valid (see :func:`rocket_sym.numeric.api.validate`)
        unless ``bounds`` is given.
    n : int, optional
        The batch size (the longest input's length by default).
    parallel : bool
        Share batches of ``PARALLEL_MIN_CASES`` cases or more out among :func:`threads` threads.
    kind : {"drift_ratio", "sensitivities"}
        Which kernel (:data:`OUTPUTS`).
    bounds : tuple of numpy.ndarray, optional
        ``(low, high)``, one float64 value per input: the compiled kernel first checks every case
        (finite, within ``[low, high]``) in the same pass over the parts (no copy, no NumPy reduction).

    Returns
    -------
    numpy.ndarray
        ``n`` values of ``y_over_x`` for ``"drift_ratio"``; ``(5, n)`` (``y_over_x, d_tau1, d_K, d_J,
        d_B``) for ``"sensitivities"``.

    Raises
    ------
    TooLong
        With the index of a case whose flight needs more steps than the kernel takes.
    Invalid
        With the index of the first case outside ``bounds`` (compiled kernels only).
    """
    n = max(a.size for a in inputs) if n is None else n
    out = np.empty((len(OUTPUTS[kind]), n))
    result = out[0] if kind == "drift_ratio" else out
    if n == 0:
        return result
    if not k.compiled:
        columns = [np.broadcast_to(a, (n,)) for a in inputs]
        counts = k.steps(columns[3], columns[6])
        bad = np.flatnonzero(counts > k.function.MAX_STEPS)
        if bad.size:
            raise TooLong(int(bad[0]))
        for start in range(0, n, 4096):
            stop = min(n, start + 4096)
            out[:, start:stop] = getattr(k.function, kind)(*(c[start:stop] for c in columns))
        return result
    for a in inputs:
        if a.dtype != np.float64 or a.ndim != 1 or not a.flags.c_contiguous or a.size not in (1, n):
            raise ValueError("inputs must be contiguous 1-D float64 arrays of length n or 1")
    pointers = (ctypes.c_void_p * len(inputs))(*[a.ctypes.data for a in inputs])
    strides = (ctypes.c_longlong * len(inputs))(*[0 if a.size == 1 else 1 for a in inputs])
    outputs = (ctypes.c_void_p * len(out))(*[row.ctypes.data for row in out])
    check = None if bounds is None else k.first_invalid
    limits = () if bounds is None else tuple(b.ctypes.data for b in bounds)
    function = k.function[kind]
    parts = threads() if parallel and n >= PARALLEL_MIN_CASES else 1
    if parts == 1:
        status = [_run(function, check, pointers, strides, outputs, limits, 0, n)]
    else:
        size = -(-n // parts // k.lanes) * k.lanes
        ranges = [(start, min(n, start + size)) for start in range(0, n, size)]
        with ThreadPoolExecutor(max_workers=len(ranges)) as pool:
            status = list(pool.map(lambda b: _run(function, check, pointers, strides, outputs, limits, *b),
                                   ranges))
    if any(status):
        invalid = [-s for s in status if s < 0]
        if invalid:
            raise Invalid(min(invalid) - 1)
        raise TooLong(min(s for s in status if s > 0) - 1)
    return result
