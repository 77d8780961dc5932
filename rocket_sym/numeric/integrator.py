"""The fixed-step integrator of equations (20)-(22), built from the generated right-hand side.

**Variable.** The flight from ``tau1`` to ``tau_end`` (where ``x - x1 = length``, equation (20)) is
integrated in the blended variable ``xi = x(tau) + 2 tau`` (see
:func:`rocket_sym.codegen.rhs.kinematics_functions`), with ``d z/d xi = (d z/d tau) (d tau/d xi)``.
Each trajectory is mapped onto ``s in [0, 1]``, ``xi = xi1 + s (xi_end - xi1)``, so one grid of
``n_steps`` equal steps serves a whole batch.

**Method.** Fixed-step explicit Runge-Kutta of order 8 (DOP853's 8th-order solution,
:mod:`rocket_sym.numeric.rk8`).

**Step count.** The yaw phase advances by at most about one radian per unit of ``xi``, so the error of
a trajectory is governed by the step in ``xi``: :func:`steps_for_span` takes
:func:`steps_per_xi` steps per unit of ``xi_end - xi1`` (at least ``MIN_STEPS``) and rounds up to a
bucket (a multiple of ``CHUNK`` times a power of two, at most ``1/BUCKET`` more steps than needed).
The density depends on the launch time: ``CORE_STEPS_PER_XI`` for ``CORE_TAU1_MIN <= tau1 <=
CORE_TAU1_MAX``, where the error of a uniform grid is smallest, ``STEPS_PER_XI`` outside (the error
at small ``tau1`` comes from the start of the flight, at large ``tau1`` from the faster yaw phase per
unit of ``xi``).  Longer flights (more yaw cycles) get proportionally more steps; the relative error
is at most about 5e-10 in the core range and within 1e-9 over the tested range, tau1 from 0.1 to 10
and up to 100 yaw cycles (``docs/numerics.md``).

**Generated functions.** :func:`library_functions` generates, from the SymPy model, four SX functions:
``start`` (initial state vector from the case), ``chunk`` (``CHUNK`` RK8 steps), ``span``
(``xi_end - xi1``) and ``observe`` (``tau, x, x - x1, y, theta`` of a state vector), cached on disk by :func:`generated`.  The state
vector ``w`` is ``[y, ydot, theta, thetadot, xi, h, K, J, B]``: carrying ``h`` and the parameters
along makes ``chunk`` a function of one argument, which ``mapaccum`` repeats.  :func:`compose`
assembles them into ``drift_ratio(K, J, B, tau1, theta1, thetadot1, length) -> y_over_x`` for a fixed
step count; :func:`drift_ratio_function` does it for the generated SX functions, ready for
``Function.generate`` (standalone C).  :func:`compiled_drift_ratio` compiles it, once per step count,
into a shared library in the disk cache when a C compiler works (else CasADi's virtual machine, with a
one-line notice); :func:`batch_function` maps it over a batch and over threads, and
:func:`rocket_sym.numeric.batch.evaluate` evaluates it on NumPy arrays, in chunks for large batches.

Examples
--------
>>> f = drift_ratio_function(steps_for_span(span_of(1.0, 36.0), 1.0))
>>> f.name_in()
['K', 'J', 'B', 'tau1', 'theta1', 'thetadot1', 'length']
>>> round(float(f(0.05, 0.0, 0.0, 1.0, 1.0, 0.0, 36.0)), 3)  # Table 2, theta1 = 1, tau1 = 1
0.332
"""

from __future__ import annotations

import math
import os
import sys
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import casadi
import numpy as np

from rocket_sym.codegen import cache as disk
from rocket_sym.codegen.progress import first_use
from rocket_sym.numeric.batch import THREAD_MIN_CASES, evaluate, mapped, threads

__all__ = [
    "STATE_LAYOUT",
    "CASE_INPUTS",
    "STEPS_PER_XI",
    "CORE_STEPS_PER_XI",
    "CORE_TAU1_MIN",
    "CORE_TAU1_MAX",
    "BUCKET",
    "MIN_STEPS",
    "MAX_STEPS",
    "CHUNK",
    "steps_per_xi",
    "steps_for_span",
    "span_of",
    "library_functions",
    "compose",
    "drift_ratio_function",
    "sensitivity_function",
    "SENSITIVITY_INPUTS",
    "generated",
    "Compiled",
    "compiled_drift_ratio",
    "batch_function",
    "threads",
    "THREAD_MIN_CASES",
]

STATE_LAYOUT = ("y", "ydot", "theta", "thetadot", "xi", "h", "K", "J", "B")
"""Entries of the state vector ``w`` that the generated ``chunk`` function advances."""

CASE_INPUTS = ("K", "J", "B", "tau1", "theta1", "thetadot1", "length")
"""Inputs of one trajectory, in the order of the public API and of the generated C."""

STEPS_PER_XI = 1.6
"""Steps per unit of the integration variable xi outside the core range of ``tau1`` (and for any ``tau1``
when it is not given); see ``docs/numerics.md`` for the study behind it."""

CORE_STEPS_PER_XI = 1.2
"""Steps per unit of xi for ``CORE_TAU1_MIN <= tau1 <= CORE_TAU1_MAX`` (relative error <= 5e-10 there)."""

CORE_TAU1_MIN = 0.3
"""Smallest ``tau1`` integrated at ``CORE_STEPS_PER_XI``."""

CORE_TAU1_MAX = 4.0
"""Largest ``tau1`` integrated at ``CORE_STEPS_PER_XI``."""

BUCKET = 8
"""Step counts are rounded up to a multiple of ``CHUNK * 2**k``, ``2**k <= needed / (BUCKET * CHUNK)``."""

MIN_STEPS = 16
"""Fewest steps of any trajectory."""

MAX_STEPS = 2**22
"""Most steps of any trajectory (about 2.6e6 units of xi, some 4e5 yaw cycles); longer flights are refused."""

K_MAX = 2.0
"""Largest K accepted: up to here the fixed step count keeps 1e-9 (measured against ``solve_ivp``,
tau1 0.1 to 10, the three disturbance cases); at K = 5 errors reach 5e-9 and near K = 12 the explicit
scheme goes unstable. The report's grid reaches K = .20."""

J_MAX = 2.0
"""Largest J accepted, for the same reason (J = 5 gives 1.3e-8 at tau1 = 0.3); the report's grid reaches
J = .50, "perhaps twice as large as might be expected in practice"."""

CHUNK = 4
"""RK8 steps per call of the generated ``chunk`` function; step counts are multiples of it."""

_OPTIONS = {"chunk": CHUNK, "flags": ["-O2", "-fno-math-errno"], "layout": STATE_LAYOUT, "format": 1}
"""Generation options (part of the cache key).  ``-fno-math-errno`` lets the compiler emit the ``sqrt``
instruction without a branch to libm for errno (the results are the same IEEE square roots)."""


def steps_per_xi(tau1=None):
    """Return the step density (RK8 steps per unit of ``xi``) for flights launched at ``tau1``.

    Parameters
    ----------
    tau1 : array_like, optional
        Dimensionless launch time (24).  When omitted, the density that serves every ``tau1``.

    Returns
    -------
    float or numpy.ndarray
        ``CORE_STEPS_PER_XI`` where ``CORE_TAU1_MIN <= tau1 <= CORE_TAU1_MAX``, else ``STEPS_PER_XI``.

    Examples
    --------
    >>> float(steps_per_xi(0.1)), float(steps_per_xi(1.0)), steps_per_xi()
    (1.6, 1.2, 1.6)
    """
    if tau1 is None:
        return STEPS_PER_XI
    tau1 = np.asarray(tau1, float)
    return np.where((tau1 >= CORE_TAU1_MIN) & (tau1 <= CORE_TAU1_MAX), CORE_STEPS_PER_XI, STEPS_PER_XI)


def steps_for_span(span, tau1=None):
    """Return the bucketed number of RK8 steps for flights whose ``xi`` grows by ``span``.

    Parameters
    ----------
    span : float or array_like
        ``xi_end - xi1`` (from :func:`span_of`).
    tau1 : float or array_like, optional
        The flights' launch times (broadcast with ``span``), which choose the step density
        (:func:`steps_per_xi`); when omitted, ``STEPS_PER_XI``, enough for any ``tau1``.

    Returns
    -------
    int or numpy.ndarray of int
        ``needed = max(MIN_STEPS, ceil(steps_per_xi(tau1) * span))`` rounded up to a multiple of
        ``CHUNK * 2**k``, where ``2**k`` is the largest power of two not above
        ``needed / (BUCKET CHUNK)`` (so at most ``1/BUCKET`` more steps than needed, and few
        distinct counts).

    Examples
    --------
    >>> steps_for_span(span_of(0.5, 36.0), 0.5), steps_for_span(span_of(0.5, 3600.0), 0.5)
    (64, 4608)
    >>> steps_for_span(span_of(0.1, 36.0), 0.1), steps_for_span(span_of(0.5, 36.0))
    (88, 88)
    """
    span = np.asarray(span, float)
    needed = np.maximum(MIN_STEPS, np.ceil(steps_per_xi(tau1) * span))
    quantum = CHUNK * 2.0 ** np.maximum(0, np.floor(np.log2(needed / (BUCKET * CHUNK))))
    steps = (np.ceil(needed / quantum) * quantum).astype(np.int64)
    return int(steps) if steps.ndim == 0 else steps


def span_of(tau1, length):
    """Return ``xi_end - xi1`` for flights starting at ``tau1`` and flying ``length`` (NumPy arrays).

    Parameters
    ----------
    tau1 : array_like
        Dimensionless launch time (24).
    length : array_like
        ``x - x1`` at the end, in units of ``lambda / 2 pi``.

    Returns
    -------
    numpy.ndarray
        The span of the integration variable, broadcast shape of the inputs.

    Examples
    --------
    >>> round(float(span_of(1.0, 36.0)), 6)
    51.088007
    """
    tau1, length = np.broadcast_arrays(np.asarray(tau1, float), np.asarray(length, float))
    n = tau1.size
    if n == 0:
        return np.zeros(tau1.shape)
    # About 0.1 us per case, mostly CasADi's per-call overhead: two threads were slower than one (1e6 cases).
    flat = evaluate(compiled_drift_ratio(0, "span").function, [tau1, length], threaded=False)
    return flat.reshape(tau1.shape)


def library_functions(system=None) -> dict[str, casadi.Function]:
    """Generate the SX functions ``start``, ``chunk``, ``span`` and ``observe`` from the model.

    Parameters
    ----------
    system : FirstOrderSystem, optional
        The first-order system of (20)-(22); the model's own
        (:func:`rocket_sym.symbolic.dimensionless.first_order_system`) when omitted.

    Returns
    -------
    dict of str to casadi.Function
        ``start(K, J, B, tau1, theta1, thetadot1, length, n_steps) -> w``,
        ``chunk(w) -> w`` (``CHUNK`` steps), ``span(tau1, length) -> span`` and
        ``observe(w, tau1) -> (tau, x, distance, y, theta)``.

    Examples
    --------
    >>> sorted(library_functions())
    ['chunk', 'observe', 'span', 'start']
    """
    from rocket_sym.codegen.rhs import kinematics_functions, rhs_function
    from rocket_sym.numeric.rk8 import rk8_step

    rhs = rhs_function(system)
    kin = kinematics_functions(system)
    n_z, n_p = rhs.size1_in(1), rhs.size1_in(2)
    if (n_z, n_p) != (4, 3):
        raise ValueError(f"expected 4 states and 3 parameters, the model has {n_z} and {n_p}")

    xi, z, p = casadi.SX.sym("xi"), casadi.SX.sym("z", n_z), casadi.SX.sym("p", n_p)
    tau = kin.tau_of_xi(xi)
    # dz/dxi = (dz/dtau)(tau(xi)) * dtau/dxi; the factor is folded into the RK coefficients.
    f_tau = casadi.Function("f_tau", [xi, z, p], [rhs(tau, z, p)], ["xi", "z", "p"], ["dz"])
    dtau_dxi = casadi.Function("dtau_dxi", [xi], [kin.dtau_dxi(tau)], ["xi"], ["dtau_dxi"])
    step = rk8_step(f_tau, n_z, scale=dtau_dxi)

    w = casadi.SX.sym("w", len(STATE_LAYOUT))
    z_c, xi_c, h, p_c = w[0:4], w[4], w[5], w[6:9]
    for _ in range(CHUNK):
        z_c = step(xi_c, z_c, h, p_c)
        xi_c = xi_c + h
    chunk = casadi.Function("chunk", [w], [casadi.vertcat(z_c, xi_c, h, p_c)], ["w"], ["w_next"], {"cse": True})

    case = {name: casadi.SX.sym(name) for name in CASE_INPUTS}
    n_steps = casadi.SX.sym("n_steps")
    tau1, length = case["tau1"], case["length"]
    xi1 = kin.xi_of_tau(tau1)
    xi_end = kin.xi_of_tau(kin.tau_of_x(kin.x_of_tau(tau1) + length))
    w0 = casadi.vertcat(0, 0, case["theta1"], case["thetadot1"], xi1, (xi_end - xi1) / n_steps,
                        case["K"], case["J"], case["B"])
    start = casadi.Function("start", [*case.values(), n_steps], [w0], [*CASE_INPUTS, "n_steps"], ["w"])
    span = casadi.Function("span", [tau1, length], [xi_end - xi1], ["tau1", "length"], ["span"])

    tau_w = kin.tau_of_xi(w[4])
    x_w = kin.x_of_tau(tau_w)
    observe = casadi.Function(
        "observe", [w, tau1], [tau_w, x_w, x_w - kin.x_of_tau(tau1), w[0], w[2]],
        ["w", "tau1"], ["tau", "x", "distance", "y", "theta"],
    )
    return {"start": start, "chunk": chunk, "span": span, "observe": observe}


def compose(functions, n_steps: int, name: str = "drift_ratio") -> casadi.Function:
    """Assemble ``drift_ratio(K, J, B, tau1, theta1, thetadot1, length) -> y_over_x`` for one case.

    Parameters
    ----------
    functions : dict of str to casadi.Function
        ``start`` and ``chunk``, as returned by :func:`generated` or :func:`library_functions`.
    n_steps : int
        RK8 steps, a multiple of ``CHUNK`` (use :func:`steps_for_span`).
    name : str
        Name of the returned function.

    Returns
    -------
    casadi.Function
        MX function of the seven scalars of :data:`CASE_INPUTS` with the output ``y_over_x``,
        ``y / (x - x1)`` at ``x - x1 = length``.

    Examples
    --------
    >>> compose(generated(), 64).name_out()
    ['y_over_x']
    """
    if n_steps <= 0 or n_steps % CHUNK:
        raise ValueError(f"n_steps must be a positive multiple of {CHUNK}, got {n_steps}")
    case = [casadi.MX.sym(n) for n in CASE_INPUTS]
    w0 = functions["start"](*case, n_steps)
    w_end = functions["chunk"].fold(n_steps // CHUNK)(w0)  # mapaccum keeping only the last state
    return casadi.Function(name, case, [w_end[0] / case[-1]], list(CASE_INPUTS), ["y_over_x"])


SENSITIVITY_INPUTS = ("tau1", "K", "J", "B")
"""The inputs :func:`sensitivity_function` differentiates with respect to, in its output order."""


def sensitivity_function(functions, n_steps: int, name: str = "sensitivities") -> casadi.Function:
    """``y_over_x`` and its derivatives with respect to tau1, K, J and B, by forward AD.

    Parameters
    ----------
    functions : dict of str to casadi.Function
        ``start`` and ``chunk`` (see :func:`compose`).
    n_steps : int
        RK8 steps, a positive multiple of ``CHUNK``.
    name : str
        Name of the returned function.

    Returns
    -------
    casadi.Function
        Inputs as :data:`CASE_INPUTS`; outputs ``y_over_x, d_tau1, d_K, d_J, d_B``: four forward
        directional derivatives (``casadi.jtimes`` with unit seeds) of the discrete solution.

    Examples
    --------
    >>> sensitivity_function(generated(), 64).name_out()
    ['y_over_x', 'd_tau1', 'd_K', 'd_J', 'd_B']
    """
    value = compose(functions, n_steps)
    case = {n: casadi.MX.sym(n) for n in CASE_INPUTS}
    y_over_x = value(*case.values())
    wrt = casadi.vertcat(*[case[n] for n in SENSITIVITY_INPUTS])
    seeds = casadi.DM.eye(len(SENSITIVITY_INPUTS))
    derivatives = casadi.jtimes(y_over_x, wrt, seeds, False)
    outputs = [y_over_x] + [derivatives[:, i] for i in range(len(SENSITIVITY_INPUTS))]
    return casadi.Function(name, list(case.values()), outputs, list(CASE_INPUTS),
                           ["y_over_x"] + [f"d_{n}" for n in SENSITIVITY_INPUTS])


def _span_builder(functions, n_steps, name):
    return casadi.Function(name, functions["span"].sx_in(), functions["span"].call(functions["span"].sx_in()),
                           functions["span"].name_in(), functions["span"].name_out())


_BUILDERS = {"drift_ratio": compose, "sensitivities": sensitivity_function, "span": _span_builder}
"""Kinds of batch function -> builder from the generated functions and a step count."""


def drift_ratio_function(n_steps: int, system=None) -> casadi.Function:
    """The single-case function ``drift_ratio`` built from freshly generated SX functions.

    For standalone C: ``drift_ratio_function(n).generate("drift_ratio.c")`` gives code that needs only
    libm.  The step count is fixed per generated function (``mapaccum`` needs it at build time); choose
    it with ``steps_for_span(span_of(tau1, length), tau1)`` for the largest flight the C code must serve
    (without ``tau1``, a density that serves any launch time), or
    generate several functions for ranges of ``length``.

    Parameters
    ----------
    n_steps : int
        RK8 steps, a positive multiple of ``CHUNK``.
    system : FirstOrderSystem, optional
        The model (its own when omitted).

    Returns
    -------
    casadi.Function
        Inputs ``K, J, B, tau1, theta1, thetadot1, length``; output ``y_over_x``.

    Examples
    --------
    >>> drift_ratio_function(64).n_in()
    7
    """
    return compose(library_functions(system), n_steps)


_NAMES = ("start", "chunk", "span", "observe")


def _entry() -> Path:
    key = disk.model_key(extra_files=[__file__, Path(__file__).with_name("rk8.py")], options=_OPTIONS)
    return disk.entry_dir(key)


@cache
def generated() -> dict[str, casadi.Function]:
    """The functions of :func:`library_functions`, from the disk cache (generated on a miss).

    A cache hit deserialises them and imports neither SymPy nor the symbolic model.

    Returns
    -------
    dict of str to casadi.Function
        ``start``, ``chunk``, ``span``, ``observe``.

    Examples
    --------
    >>> sorted(generated())
    ['chunk', 'observe', 'span', 'start']
    """
    directory = _entry()
    functions = {n: disk.load_function(directory / f"{n}.casadi") for n in _NAMES}
    if any(f is None for f in functions.values()):
        with first_use("generating the trajectory integrator from the SymPy model"):
            functions = library_functions()
            for n, f in functions.items():
                disk.save_function(f, directory / f"{n}.casadi")
    return functions


@dataclass(frozen=True)
class Compiled:
    """A ready-to-evaluate ``drift_ratio`` function for one step count.

    Attributes
    ----------
    function : casadi.Function
        Single-case ``drift_ratio(K, J, B, tau1, theta1, thetadot1, length) -> y_over_x``.
    n_steps : int
        Its RK8 step count.
    compiled : bool
        True when it runs from a C library compiled into the cache, False on CasADi's virtual machine.
    """

    function: casadi.Function
    n_steps: int
    compiled: bool


@cache
def compiled_drift_ratio(n_steps: int, kind: str = "drift_ratio") -> Compiled:
    """``drift_ratio`` at ``n_steps`` steps, compiled to C and cached on disk (one library per count).

    When no C compiler works the function runs on CasADi's virtual machine and a one-line notice goes
    to standard error, once per process.

    Parameters
    ----------
    n_steps : int
        From :func:`steps_for_span`.
    kind : {"drift_ratio", "sensitivities", "span"}
        The value alone (:func:`compose`), with its derivatives (:func:`sensitivity_function`), or the
        ``span`` function of :func:`library_functions` (``n_steps`` unused, pass 0).

    Returns
    -------
    Compiled
        The function and how it runs.

    Examples
    --------
    >>> compiled_drift_ratio(64).function.name_in()[:3]
    ['K', 'J', 'B']
    """
    name = f"{kind}_{n_steps}"
    directory = _entry()
    library = directory / f"{name}.so"
    if library.exists():
        try:
            return Compiled(casadi.external(name, str(library)), n_steps, True)
        except RuntimeError:
            library.unlink(missing_ok=True)
    function = _BUILDERS[kind](generated(), n_steps, name)
    what = "the span function" if kind == "span" else f"the {kind.replace('_', ' ')} integrator ({n_steps} steps)"
    with first_use(f"compiling {what} to C"):
        error = _compile(function, directory, library)
    if error is None:
        try:
            return Compiled(casadi.external(name, str(library)), n_steps, True)
        except RuntimeError as err:
            error = str(err)
    _notice(error.strip().splitlines()[0] if error.strip() else "unknown error")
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
        return disk.compile_shared_library(source, library, compiler, _OPTIONS["flags"])
    except RuntimeError as err:
        return str(err)
    finally:
        source.unlink(missing_ok=True)


@cache
def _notice(reason: str) -> None:
    print(f"rocket-sym: C compilation unavailable ({reason}); using CasADi's virtual machine (slower)",
          file=sys.stderr)


def batch_function(n_steps: int, n_cases: int, kind: str = "drift_ratio") -> casadi.Function:
    """``drift_ratio`` for ``n_cases`` cases at ``n_steps`` steps, mapped over threads.

    Parameters
    ----------
    n_steps : int
        From :func:`steps_for_span`.
    n_cases : int
        Batch size.
    kind : {"drift_ratio", "sensitivities"}
        See :func:`compiled_drift_ratio`.

    Returns
    -------
    casadi.Function
        Takes seven ``1 x n_cases`` rows, returns ``y_over_x`` (and the derivatives), ``1 x n_cases``.

    Examples
    --------
    >>> batch_function(64, 3).size_out(0)
    (1, 3)
    """
    return mapped(compiled_drift_ratio(n_steps, kind).function, n_cases)
