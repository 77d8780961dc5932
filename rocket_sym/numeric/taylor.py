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
from rocket_sym.errors import InputError
from rocket_sym.numeric.batch import threads
from rocket_sym.numeric.input_limits import echoed

__all__ = ["LEVELS", "FLAGS", "PARALLEL_MIN_CASES", "OUTPUTS", "FAMILIES", "Family", "cpu_level", "Kernel",
           "kernel", "evaluate", "TooLong", "Invalid"]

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

_FORMAT = 4
"""Version of the cache entry's layout (part of its key)."""

OUTPUTS = {"drift_ratio": ("y_over_x",), "sensitivities": ("y_over_x", "d_tau1", "d_K", "d_J", "d_B"),
           "rolling_drift": ("y_over_x", "z_over_x")}
"""Each kernel's outputs, in order."""


@dataclass(frozen=True)
class Family:
    """The kernels of one library: what they integrate, their symbols' prefix and their inputs.

    The values of :data:`FAMILIES`; :func:`kernel` generates, compiles and loads a family's library
    from them on a cache miss.

    Attributes
    ----------
    prefix : str
        Of the exported C symbols (:data:`PREFIX`, ``"rs_rolling_"``).
    stem : str
        Of the files in the cache entry (``<stem>_<level>.so``, ``<stem>_numpy.py``).
    kinds : tuple of str
        Its kernels (keys of :data:`OUTPUTS`).
    n_inputs : int
        Inputs of one case.
    blended : bool
        Whether ``steps`` takes a blend per case (``steps(tau1, length, blend)``).
    specs, options : str
        ``"module:function"`` of the kernel specifications and of the generation options
        (:func:`rocket_sym.codegen.taylor_c.kernel_source`'s keywords); imported on a cache miss only.
    """

    prefix: str
    stem: str
    kinds: tuple
    n_inputs: int
    blended: bool
    specs: str
    options: str


FAMILIES = {
    "planar": Family(PREFIX, "taylor", ("drift_ratio", "sensitivities"), 7, False,
                     "rocket_sym.numeric.taylor:_planar_specs", "rocket_sym.numeric.taylor:_planar_options"),
    "rolling": Family("rs_rolling_", "taylor_rolling", ("rolling_drift",), 15, True,
                      "rocket_sym.numeric.taylor:_rolling_specs", "rocket_sym.codegen.taylor_rolling:kernel_options"),
}
"""The libraries of Taylor kernels: the planar model (20)-(22) and the rolling rocket's two planes
(:mod:`rocket_sym.codegen.taylor_rolling`)."""


def _planar_specs():
    from rocket_sym.codegen.taylor import drift_ratio_spec, sensitivity_spec

    return (drift_ratio_spec(), sensitivity_spec())


def _planar_options():
    return {}


def _rolling_specs():
    from rocket_sym.codegen.taylor_rolling import rolling_drift_spec

    return (rolling_drift_spec(),)


def _generation(family: Family):
    """The kernel specifications and options of ``family`` (imports SymPy: on a cache miss only)."""
    from importlib import import_module

    def resolve(reference):
        module, _, name = reference.partition(":")
        return getattr(import_module(module), name)

    return resolve(family.specs)(), resolve(family.options)()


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


def requested_level() -> str:
    """The instruction-set level to run: ``$ROCKET_SYM_ISA`` if set, else :func:`cpu_level`.

    Read by every compiled kernel (the Taylor kernels here, the RK8 kernels of
    :mod:`rocket_sym.numeric.rk8_kernel`), so a value means the same to all of them.

    Returns
    -------
    str
        One of :data:`LEVELS`, or ``"numpy"`` (no compiled kernel: the generated NumPy code, or CasADi
        for the RK8 kernels).

    Raises
    ------
    InputError
        ``$ROCKET_SYM_ISA`` names no level, or one above this CPU's (its library would crash).

    Examples
    --------
    >>> requested_level() in LEVELS + ("numpy",)
    True
    """
    wanted = os.environ.get("ROCKET_SYM_ISA", "").strip()
    if not wanted:
        return cpu_level()
    expected = ", ".join(LEVELS + ("numpy",))
    if wanted != "numpy" and wanted not in LEVELS:
        raise InputError(f"ROCKET_SYM_ISA = {echoed(wanted)!r} is not an instruction-set level; expected one of {expected} "
                         "(or unset: the CPU's best)")
    if wanted != "numpy" and LEVELS.index(wanted) < LEVELS.index(cpu_level()):
        raise InputError(f"ROCKET_SYM_ISA = {wanted!r}: this CPU runs {cpu_level()} at best; expected that level "
                         "or a lower one, or numpy")
    return wanted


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
    family : str
        The key of :data:`FAMILIES` whose kernels these are.
    """

    level: str
    lanes: int
    order: int
    function: object
    steps: object
    max_steps: int
    first_invalid: object = None
    family: str = "planar"

    @property
    def compiled(self) -> bool:
        """True for a compiled library, False for the NumPy fallback."""
        return self.level != "numpy"

    def step_count(self, tau1: float, length: float, blend: float | None = None) -> int:
        """The number of Taylor steps of one flight (-1 when it is invalid); ``blend`` for a blended family."""
        args = (tau1, length) if blend is None else (tau1, length, blend)
        if self.compiled:
            return int(self.steps(*map(float, args)))
        return int(self.steps(*(np.asarray(float(a)) for a in args)))


def _entry() -> Path:
    key = disk.model_key(extra_files=[__file__], options={"taylor": _FORMAT, "common": COMMON_FLAGS,
                                                          "levels": FLAGS})
    return disk.entry_dir(key)


def _compile(directory: Path, library: Path, compiler: str, flags, family: str = "planar") -> str | None:
    """Compile the generated kernel source into the cache artifact ``library``; an error message or None."""
    from rocket_sym.codegen.taylor_c import kernel_source

    f = FAMILIES[family]
    source = directory / f"{f.stem}_kernel_{os.getpid()}.c"
    try:
        specs, options = _generation(f)
        disk.atomic_write_bytes(source, kernel_source(f.prefix, specs=specs, **options).encode())
        return disk.compile_shared_library(source, library, compiler, flags)
    except OSError as err:
        return str(err)
    finally:
        source.unlink(missing_ok=True)


def _load_library(lib, level: str, family: str = "planar") -> Kernel:
    f = FAMILIES[family]
    functions = {}
    for kind in f.kinds:
        function = getattr(lib, f"{f.prefix}{kind}")
        function.restype = ctypes.c_longlong
        function.argtypes = [ctypes.c_longlong, ctypes.c_longlong, ctypes.c_void_p, ctypes.c_void_p,
                             ctypes.c_void_p]
        functions[kind] = function
    steps = getattr(lib, f"{f.prefix}steps")
    steps.restype = ctypes.c_longlong
    steps.argtypes = [ctypes.c_double] * (3 if f.blended else 2)
    lanes, order = getattr(lib, f"{f.prefix}lanes"), getattr(lib, f"{f.prefix}order")
    max_steps = getattr(lib, f"{f.prefix}max_steps")
    max_steps.restype = ctypes.c_longlong
    first_invalid = getattr(lib, f"{f.prefix}first_invalid")
    first_invalid.restype = ctypes.c_longlong
    first_invalid.argtypes = [ctypes.c_longlong, ctypes.c_longlong, ctypes.c_void_p, ctypes.c_void_p,
                              ctypes.c_void_p, ctypes.c_void_p]
    return Kernel(level, int(lanes()), int(order()), functions, steps, int(max_steps()), first_invalid, family)


def _numpy_kernel(directory: Path, family: str = "planar") -> Kernel:
    f = FAMILIES[family]
    path = directory / f"{f.stem}_numpy.py"
    name = f"rocket_sym_generated_{f.stem}_{directory.name[:12]}"
    for attempt in range(2):
        module = disk.load_module(path, name) if not attempt else None  # verified (owner, mode, SHA-256)
        if module is None:
            from rocket_sym.codegen.taylor_numpy import module_source

            specs, options = _generation(f)
            disk.write_bytes(path, module_source(specs=specs, **options).encode())
            module = disk.load_module(path, name)
        if module is not None and all(hasattr(module, n) for n in (*f.kinds, "steps", "step_counts")):
            return Kernel("numpy", 1, int(module.ORDER), module, module.steps, int(module.MAX_STEPS), None, family)
    raise RuntimeError(f"the generated NumPy Taylor module {path} cannot be loaded")


@cache
def kernel(level: str | None = None, family: str = "planar") -> Kernel:
    """The Taylor kernel for this CPU, from the disk cache (generated and compiled on a miss).

    Parameters
    ----------
    level : str, optional
        An instruction-set level of :data:`LEVELS`, or ``"numpy"``; by default ``$ROCKET_SYM_ISA`` if
        set, else :func:`cpu_level`.  A level above the CPU's is refused (its library would crash).
    family : str
        A key of :data:`FAMILIES`: ``"planar"`` (``drift_ratio``, ``sensitivities``) or ``"rolling"``.

    Returns
    -------
    Kernel

    Examples
    --------
    >>> kernel().level in LEVELS + ("numpy",)
    True
    """
    level = level or requested_level()
    if family not in FAMILIES:
        raise ValueError(f"unknown kernel family {family!r}; expected one of {tuple(FAMILIES)}")
    directory = _entry()
    if level == "numpy":
        return _numpy_kernel(directory, family)
    builds = [(candidate, f"{FAMILIES[family].stem}_{candidate}.so", (*COMMON_FLAGS, *FLAGS[candidate]), candidate)
              for candidate in levels_from(level)]
    found, errors = first_library(directory, builds,
                                  lambda library, compiler, flags: _compile(directory, library, compiler, flags,
                                                                            family),
                                  lambda lib, candidate: _load_library(lib, candidate, family))
    if found is not None:
        return found
    _notice(errors[0] if errors else "no C compiler found (set CC)")
    return _numpy_kernel(directory, family)


def levels_from(level: str) -> tuple:
    """The instruction-set levels to try from ``level`` down, best first.

    Parameters
    ----------
    level : str
        One of :data:`LEVELS`.

    Returns
    -------
    tuple of str
        ``level`` and each below it: the libraries :func:`kernel` tries in turn.

    Raises
    ------
    ValueError
        An unknown level, or one above this CPU's (its library would crash).

    Examples
    --------
    >>> levels_from("generic")
    ('generic',)
    """
    if level not in LEVELS:
        raise ValueError(f"unknown instruction-set level {level!r}; expected one of {LEVELS + ('numpy',)}")
    best = cpu_level()
    if LEVELS.index(level) < LEVELS.index(best):
        raise ValueError(f"this CPU runs {best} at best, not {level}")
    return LEVELS[LEVELS.index(level):]


def first_library(directory: Path, builds, compile_one, load_one):
    """The first of ``builds`` whose library loads from the cache entry, compiling it on a miss.

    Shared by the Taylor kernels and the RK8 kernels (:mod:`rocket_sym.numeric.rk8_kernel`): each library is
    verified (owner, mode, SHA-256) before it is loaded; one that fails to compile or to load is passed over.

    Parameters
    ----------
    directory : pathlib.Path
        The cache entry.
    builds : iterable of (str, str, tuple, object)
        ``(label, file name, compiler flags, what load_one needs)``, best first.
    compile_one : callable
        ``compile_one(library, compiler, flags)``: an error message, or None once ``library`` is built.
    load_one : callable
        ``load_one(lib, extra)``: the kernel from a loaded library (AttributeError: a symbol is missing).

    Returns
    -------
    kernel : object or None
        The first that loads; None when none does.
    errors : list of str
        ``"label: message"`` of each build passed over.
    """
    compiler = disk.find_compiler()
    errors = []
    for label, name, flags, extra in builds:
        library = directory / name
        lib = disk.load_ctypes_library(library)
        if lib is None and compiler is not None:
            error = compile_one(library, compiler, flags)
            if error:
                errors.append(f"{label}: {error.splitlines()[0]}")
                continue
            lib = disk.load_ctypes_library(library)
        if lib is not None:
            try:
                return load_one(lib, extra), errors
            except AttributeError as err:
                errors.append(f"{label}: {err}")
    return None, errors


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
        ``K, J, B, tau1, theta1, thetadot1, length`` (the rolling family:
        :data:`rocket_sym.codegen.taylor_rolling.ROLLING_INPUTS`): contiguous 1-D float64 arrays, each of
        length ``n`` or 1 (one value for every case), valid (see :func:`rocket_sym.numeric.api.validate`)
        unless ``bounds`` is given.
    n : int, optional
        The batch size (the longest input's length by default).
    parallel : bool
        Share batches of ``PARALLEL_MIN_CASES`` cases or more out among :func:`threads` threads.
    kind : {"drift_ratio", "sensitivities", "rolling_drift"}
        Which kernel (:data:`OUTPUTS`), one of the kernel's family.
    bounds : tuple of numpy.ndarray, optional
        ``(low, high)``, one float64 value per input: the compiled kernel first checks every case
        (finite, within ``[low, high]``) in the same pass over the parts (no copy, no NumPy reduction).

    Returns
    -------
    numpy.ndarray
        ``n`` values of ``y_over_x`` for ``"drift_ratio"``; ``(5, n)`` (``y_over_x, d_tau1, d_K, d_J,
        d_B``) for ``"sensitivities"``; ``(2, n)`` (``y_over_x, z_over_x``) for ``"rolling_drift"``.

    Raises
    ------
    TooLong
        With the index of a case whose flight needs more steps than the kernel takes.
    Invalid
        With the index of the first case outside ``bounds`` (compiled kernels only).
    """
    n = max(a.size for a in inputs) if n is None else n
    if kind not in FAMILIES[k.family].kinds:
        raise ValueError(f"the {k.family} kernels are {FAMILIES[k.family].kinds}, not {kind!r}")
    if len(inputs) != FAMILIES[k.family].n_inputs:
        raise ValueError(f"the {k.family} kernels take {FAMILIES[k.family].n_inputs} inputs, got {len(inputs)}")
    out = np.empty((len(OUTPUTS[kind]), n))
    result = out[0] if kind == "drift_ratio" else out
    if n == 0:
        return result
    if not k.compiled:
        columns = [np.broadcast_to(a, (n,)) for a in inputs]
        counts = k.function.step_counts(*columns)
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
