"""Every registered model's integrator, generated once, cached on disk and compiled to C when possible.

* :func:`generated` -- the model's ``start``, ``chunk``, ``span`` and ``observe``
  (:func:`rocket_sym.codegen.flight.library_functions`), from the disk cache; a hit deserialises them
  and imports neither SymPy nor the symbolic model.
* :func:`compiled` -- one kind of composed function at one step count: the generic ``advance`` and
  ``span``, or a read-out the model registers (the planar ``drift_ratio`` and ``sensitivities``),
  compiled by CasADi's C generation into a shared library in the same cache entry when a C compiler
  works, else run on CasADi's virtual machine with a one-line notice (once per process).

The cache entry of a model is keyed by the model's name, the generation options and (through
:func:`rocket_sym.codegen.cache.model_key`) the source of the model's modules, of this generator and of
every module they import, and the versions involved (:func:`entry_key`), so a changed model or generator
is regenerated, never read stale, and an edit elsewhere recompiles nothing.

Examples
--------
>>> sorted(generated("planar"))
['chunk', 'observe', 'span', 'start']
>>> compiled("planar", "advance", 64).function.name_out()
['tau_end', 'y_end', 'ydot_end', 'theta_end', 'thetadot_end']
"""

from __future__ import annotations

import os
import sys
from contextlib import nullcontext
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import casadi

from rocket_sym.codegen import cache as disk
from rocket_sym.codegen.flight import FUNCTION_NAMES, advance_function
from rocket_sym.codegen.imports import module_file
from rocket_sym.codegen.models import model, model_system, resolve, source_files
from rocket_sym.codegen.progress import first_use
from rocket_sym.codegen.scheme import CHUNK

__all__ = ["OPTIONS", "Compiled", "entry_key", "generated", "compiled", "builder", "notice", "GENERIC_KINDS"]

OPTIONS = {"chunk": CHUNK, "flags": ["-O2", "-fno-math-errno"], "format": 2}
"""Generation options (part of every model's cache key).  ``-fno-math-errno`` lets the compiler emit
the ``sqrt`` instruction without a branch to libm for errno (the results are the same IEEE square
roots)."""


def _span(functions, n_steps, name):
    f = functions["span"]
    return casadi.Function(name, f.sx_in(), f.call(f.sx_in()), f.name_in(), f.name_out())


GENERIC_KINDS = {"advance": advance_function, "span": _span}
"""Kinds every model has: kind -> ``builder(functions, n_steps, name)``."""


def entry_key(name: str) -> str:
    """The cache key of model ``name``: its modules, this generator and what they import, options, versions.

    Parameters
    ----------
    name : str
        A registered model, a key of :data:`rocket_sym.codegen.models.MODELS` (its references are read,
        not imported).

    Returns
    -------
    str
        :func:`rocket_sym.codegen.cache.model_key` of the model's :func:`~rocket_sym.codegen.models.source_files`
        and this module (their import closure: an edit to a module neither imports leaves the key unchanged).

    Examples
    --------
    >>> entry_key("planar") == entry_key("planar") != entry_key("rolling")
    True
    """
    return disk.model_key(extra_files=[*source_files(name), module_file(__name__)],
                          options={**OPTIONS, "model": name})


def _entry(name: str) -> Path:
    """The cache directory of model ``name`` (created)."""
    return disk.entry_dir(entry_key(name))


@cache
def generated(name: str) -> dict[str, casadi.Function]:
    """Model ``name``'s four generated SX functions, from the disk cache (generated on a miss).

    Parameters
    ----------
    name : str
        The model's key in :data:`rocket_sym.codegen.models.MODELS`.

    Returns
    -------
    dict of str to casadi.Function
        ``start``, ``chunk``, ``span``, ``observe``.

    Examples
    --------
    >>> generated("planar")["span"].name_in()
    ['tau_start', 'distance']
    """
    directory = _entry(name)
    functions = {n: disk.load_function(directory / f"{n}.casadi") for n in FUNCTION_NAMES}
    if any(f is None for f in functions.values()):
        from rocket_sym.codegen.flight import library_functions

        with first_use(f"generating the {name} model's integrator from the SymPy model"):
            functions = library_functions(model_system(name))
            for n, f in functions.items():
                disk.save_function(f, directory / f"{n}.casadi")
    return functions


def builder(name: str, kind: str):
    """The builder of one kind of composed function of model ``name``.

    Parameters
    ----------
    name : str
        A registered model.
    kind : str
        ``advance``, ``span`` or one of the model's registered read-outs.

    Returns
    -------
    callable
        ``builder(functions, n_steps, function_name) -> casadi.Function``.

    Examples
    --------
    >>> builder("planar", "drift_ratio").__name__
    'drift_ratio_function'
    """
    if kind in GENERIC_KINDS:
        return GENERIC_KINDS[kind]
    readouts = model(name).readouts
    if kind not in readouts:
        raise ValueError(f"model {name} has no kind {kind!r} (it has {sorted({*GENERIC_KINDS, *readouts})})")
    return resolve(readouts[kind])


@dataclass(frozen=True)
class Compiled:
    """A ready-to-evaluate single-case function for one step count.

    Attributes
    ----------
    function : casadi.Function
        The single-case function (scalar inputs and outputs).
    n_steps : int
        Its RK8 step count.
    compiled : bool
        True when it runs from a C library compiled into the cache, False on CasADi's virtual machine.
    """

    function: casadi.Function
    n_steps: int
    compiled: bool


@cache
def compiled(name: str, kind: str, n_steps: int) -> Compiled:
    """Model ``name``'s function ``kind`` at ``n_steps`` steps, compiled to C and cached on disk.

    Parameters
    ----------
    name : str
        A registered model.
    kind : str
        See :func:`builder`.
    n_steps : int
        RK8 steps (a positive multiple of ``CHUNK``; unused by ``span``, pass 0).

    Returns
    -------
    Compiled
        The function and how it runs.

    Examples
    --------
    >>> compiled("planar", "drift_ratio", 64).function.name_in()[:3]
    ['K', 'J', 'B']
    """
    function_name = f"{kind}_{n_steps}"
    directory = _entry(name)
    library = directory / f"{function_name}.so"
    loaded = disk.load_library(function_name, library)  # verified (owner, mode, SHA-256) before dlopen
    if loaded is not None:
        return Compiled(loaded, n_steps, True)
    function = builder(name, kind)(generated(name), n_steps, function_name)
    what = f"the {name} {kind.replace('_', ' ')} function" if kind == "span" else \
        f"the {name} {kind.replace('_', ' ')} integrator ({n_steps} steps)"
    # Without a compiler there is nothing slow to announce: the one-line fallback notice below says it all.
    announce = first_use(f"compiling {what} to C") if disk.find_compiler() else nullcontext()
    with announce:
        error = _compile(function, directory, library)
    if error is None:
        loaded = disk.load_library(function_name, library)
        if loaded is not None:
            return Compiled(loaded, n_steps, True)
        error = "the compiled library could not be loaded"
    notice(error.strip().splitlines()[0] if error.strip() else "unknown error")
    return Compiled(function, n_steps, False)


def _compile(function, directory: Path, library: Path) -> str | None:
    compiler = disk.find_compiler()
    if compiler is None:
        return "no C compiler found (set CC)"
    stem = f"{function.name()}_{os.getpid()}"
    source = directory / f"{stem}.c"
    try:
        generator = casadi.CodeGenerator(stem, {"with_header": False})
        generator.add(function)
        generator.generate(str(directory) + os.sep)
        return disk.compile_shared_library(source, library, compiler, OPTIONS["flags"])
    except RuntimeError as err:
        return str(err)
    finally:
        source.unlink(missing_ok=True)


@cache
def notice(reason: str) -> None:
    """Say once per process and reason that C compilation is unavailable (to standard error).

    Parameters
    ----------
    reason : str
        The first line of the compiler's or CasADi's message.
    """
    print(f"rocket-sym: C compilation unavailable ({reason}); using CasADi's virtual machine (slower)",
          file=sys.stderr)
