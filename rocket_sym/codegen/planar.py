"""Read-outs of the planar model (20)-(22): the report's case and its drift ratio y/(x − x₁).

The report's case is ``K, J, B, tau1, theta1, thetadot1, length`` with ``y1 = ydot1 = 0`` (its choice
of axes, (25)); the drift ratio is ``y / (x − x₁)`` at ``x − x₁ = length``.  Both are compositions of
the generic functions of :mod:`rocket_sym.codegen.flight`, registered for the planar model in
:data:`rocket_sym.codegen.models.MODELS`.

Examples
--------
>>> from rocket_sym.codegen.flight import library_functions
>>> from rocket_sym.codegen.models import model_system
>>> f = drift_ratio_function(library_functions(model_system("planar")), 64)
>>> round(float(f(0.05, 0.0, 0.0, 1.0, 1.0, 0.0, 36.0)), 3)  # Table 2, theta1 = 1, tau1 = 1
0.332
"""

from __future__ import annotations

import casadi

from rocket_sym.notation import CASE_INPUT_NAMES
from rocket_sym.codegen.flight import end_state, forward_derivatives

__all__ = ["CASE_INPUTS", "SENSITIVITY_INPUTS", "case_start", "drift_ratio_function", "sensitivity_function"]

CASE_INPUTS = CASE_INPUT_NAMES
"""Inputs of one trajectory, in the order of the public API and of the generated C (:mod:`rocket_sym.notation`)."""

SENSITIVITY_INPUTS = ("tau1", "K", "J", "B")
"""The inputs :func:`sensitivity_function` differentiates with respect to, in its output order."""


def _start_arguments(K, J, B, tau1, theta1, thetadot1, length):
    # start(K, J, B, tau_start, y, ydot, theta, thetadot, distance): the report's axes, y1 = ydot1 = 0.
    return [K, J, B, tau1, 0, 0, theta1, thetadot1, length]


def case_start(functions) -> casadi.Function:
    """``start(K, J, B, tau1, theta1, thetadot1, length, n_steps) -> w`` as one SX function.

    The generic ``start`` with ``y = ydot = 0`` substituted (for the C solver, whose driver takes the
    report's case).

    Parameters
    ----------
    functions : dict of str to casadi.Function
        The planar model's generated functions.

    Returns
    -------
    casadi.Function
        SX function named ``start``.

    Examples
    --------
    >>> from rocket_sym.codegen.kernels import generated
    >>> case_start(generated("planar")).name_in()[-2:]
    ['length', 'n_steps']
    """
    case = [casadi.SX.sym(n) for n in CASE_INPUTS]
    n_steps = casadi.SX.sym("n_steps")
    w0 = functions["start"](*_start_arguments(*case), n_steps)
    return casadi.Function("start", [*case, n_steps], [w0], [*CASE_INPUTS, "n_steps"], ["w"])


def drift_ratio_function(functions, n_steps: int, name: str = "drift_ratio") -> casadi.Function:
    """``drift_ratio(K, J, B, tau1, theta1, thetadot1, length) -> y_over_x`` at ``n_steps`` steps.

    Parameters
    ----------
    functions : dict of str to casadi.Function
        The planar model's generated functions (``start``, ``chunk``).
    n_steps : int
        RK8 steps, a positive multiple of ``CHUNK``.
    name : str
        Name of the returned function.

    Returns
    -------
    casadi.Function
        MX function of the seven scalars of :data:`CASE_INPUTS` with the output ``y_over_x``,
        ``y / (x - x1)`` at ``x - x1 = length``.

    Examples
    --------
    >>> from rocket_sym.codegen.kernels import generated
    >>> drift_ratio_function(generated("planar"), 64).name_out()
    ['y_over_x']
    """
    case = [casadi.MX.sym(n) for n in CASE_INPUTS]
    w_end = end_state(functions, _start_arguments(*case), n_steps)
    return casadi.Function(name, case, [w_end[0] / case[-1]], list(CASE_INPUTS), ["y_over_x"])


def sensitivity_function(functions, n_steps: int, name: str = "sensitivities") -> casadi.Function:
    """``y_over_x`` and its derivatives with respect to tau1, K, J and B, by forward AD.

    Parameters
    ----------
    functions, n_steps, name
        As for :func:`drift_ratio_function`.

    Returns
    -------
    casadi.Function
        Inputs as :data:`CASE_INPUTS`; outputs ``y_over_x, d_tau1, d_K, d_J, d_B``
        (:func:`rocket_sym.codegen.flight.forward_derivatives`).

    Examples
    --------
    >>> from rocket_sym.codegen.kernels import generated
    >>> sensitivity_function(generated("planar"), 64).name_out()
    ['y_over_x', 'd_tau1', 'd_K', 'd_J', 'd_B']
    """
    return forward_derivatives(drift_ratio_function(functions, n_steps), SENSITIVITY_INPUTS, name)
