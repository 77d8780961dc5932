"""The planar model's integrator (20)-(22): the names the API, the C target and the studies use.

The scheme (RK8 in ξ = x + 2τ, the step rule) is :mod:`rocket_sym.codegen.scheme`; the generated
functions and their compiled kernels are the planar model's entry of the generic generator
(:mod:`rocket_sym.codegen.flight`, :mod:`rocket_sym.codegen.kernels`), its read-outs
(``drift_ratio``, ``sensitivities``) :mod:`rocket_sym.codegen.planar`.  This module names them for
the planar model and evaluates; it builds nothing itself.

The step rule is the planar registration's, :data:`rocket_sym.codegen.scheme.STEP_RULE`
(``steps_per_xi`` and ``steps_for_span`` are those of :mod:`rocket_sym.codegen.scheme`).

Examples
--------
>>> steps_for_span(span_of(0.5, 36.0), 0.5), steps_for_span(span_of(0.5, 3600.0), 0.5)
(64, 4608)
>>> steps_for_span(span_of(0.1, 36.0), 0.1), steps_for_span(span_of(0.5, 36.0))
(88, 88)
>>> sorted(generated())
['chunk', 'observe', 'span', 'start']
>>> f = drift_ratio_function(steps_for_span(span_of(1.0, 36.0), 1.0))
>>> f.name_in()
['K', 'J', 'B', 'tau1', 'theta1', 'thetadot1', 'length']
>>> round(float(f(0.05, 0.0, 0.0, 1.0, 1.0, 0.0, 36.0)), 3)  # Table 2, theta1 = 1, tau1 = 1
0.332
"""

from __future__ import annotations

from functools import partial

import casadi

from rocket_sym.codegen import flight, kernels, planar
from rocket_sym.codegen.kernels import Compiled
from rocket_sym.codegen.models import MODELS
from rocket_sym.codegen.scheme import CHUNK, STEP_RULE, steps_for_span, steps_per_xi
from rocket_sym.numeric.advance import spans
from rocket_sym.numeric.batch import THREAD_MIN_CASES, mapped, threads

__all__ = [
    "MODEL", "STATE_LAYOUT", "CASE_INPUTS", "STEPS_PER_XI", "CORE_STEPS_PER_XI", "CORE_TAU1_MIN",
    "CORE_TAU1_MAX", "BUCKET", "MIN_STEPS", "MAX_STEPS", "CHUNK", "K_MAX", "J_MAX", "steps_per_xi",
    "steps_for_span", "span_of", "library_functions", "compose", "drift_ratio_function",
    "sensitivity_function", "SENSITIVITY_INPUTS", "generated", "Compiled", "compiled_drift_ratio",
    "batch_function", "threads", "THREAD_MIN_CASES",
]

MODEL = "planar"
"""The registration name of the report's planar model."""

STATE_LAYOUT = flight.layout(("y", "ydot", "theta", "thetadot"), ("K", "J", "B"))
"""Entries of the state vector ``w`` that the generated ``chunk`` function advances."""

CASE_INPUTS = planar.CASE_INPUTS
SENSITIVITY_INPUTS = planar.SENSITIVITY_INPUTS

STEPS_PER_XI = STEP_RULE.steps_per_xi
CORE_STEPS_PER_XI = STEP_RULE.core_steps_per_xi
CORE_TAU1_MIN, CORE_TAU1_MAX = STEP_RULE.core_tau1
BUCKET = STEP_RULE.bucket
MIN_STEPS = STEP_RULE.min_steps
MAX_STEPS = STEP_RULE.max_steps

K_MAX = MODELS[MODEL].bounds["K"].high
"""Largest K accepted (the planar registration's bound, :data:`rocket_sym.codegen.models.MODELS`)."""

J_MAX = MODELS[MODEL].bounds["J"].high
"""Largest J accepted."""

compose = planar.drift_ratio_function
"""``compose(functions, n_steps)``: the planar ``drift_ratio`` (:func:`rocket_sym.codegen.planar.drift_ratio_function`)."""

sensitivity_function = planar.sensitivity_function
"""``sensitivity_function(functions, n_steps)``: its derivatives (:func:`rocket_sym.codegen.planar.sensitivity_function`)."""

generated = partial(kernels.generated, MODEL)
"""``generated()``: the planar model's cached ``start``, ``chunk``, ``span``, ``observe``."""


def span_of(tau1, length):
    """Return ``xi_end - xi1`` for flights starting at ``tau1`` and flying ``length``.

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
    return spans(MODEL, tau1, length)


def library_functions(system=None) -> dict[str, casadi.Function]:
    """Generate ``start``, ``chunk``, ``span`` and ``observe`` (:func:`rocket_sym.codegen.flight.library_functions`).

    Parameters
    ----------
    system : FirstOrderSystem, optional
        The planar model's own when omitted.

    Returns
    -------
    dict of str to casadi.Function

    Examples
    --------
    >>> sorted(library_functions())
    ['chunk', 'observe', 'span', 'start']
    """
    from rocket_sym.codegen.models import model_system

    return flight.library_functions(model_system(MODEL) if system is None else system)


def drift_ratio_function(n_steps: int, system=None) -> casadi.Function:
    """The single-case ``drift_ratio`` built from freshly generated SX functions (for standalone C).

    ``drift_ratio_function(n).generate("drift_ratio.c")`` gives code that needs only libm; the step
    count is fixed per generated function (choose it with ``steps_for_span(span_of(tau1, length),
    tau1)`` for the largest flight the C code must serve).

    Parameters
    ----------
    n_steps : int
        RK8 steps, a positive multiple of ``CHUNK``.
    system : FirstOrderSystem, optional
        The model (the planar model's when omitted).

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


def compiled_drift_ratio(n_steps: int, kind: str = "drift_ratio") -> Compiled:
    """The planar ``kind`` at ``n_steps`` steps, compiled and cached (:func:`rocket_sym.codegen.kernels.compiled`).

    Parameters
    ----------
    n_steps : int
        From :func:`steps_for_span` (0 for ``span``).
    kind : {"drift_ratio", "sensitivities", "advance", "span"}
        The function.

    Returns
    -------
    Compiled

    Examples
    --------
    >>> compiled_drift_ratio(64).function.name_in()[:3]
    ['K', 'J', 'B']
    """
    return kernels.compiled(MODEL, kind, n_steps)


def batch_function(n_steps: int, n_cases: int, kind: str = "drift_ratio") -> casadi.Function:
    """The planar ``kind`` for ``n_cases`` cases at ``n_steps`` steps, mapped over threads.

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
