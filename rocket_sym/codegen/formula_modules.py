"""The generated NumPy modules of the derived formulas the numeric side evaluates (cached on disk).

:func:`parameters_module` prints :func:`rocket_sym.symbolic.formulas.parameter_formulas` and
:func:`dispersion_module` :func:`rocket_sym.symbolic.formulas.dispersion_formulas` through
:func:`rocket_sym.codegen.numpy_module.cached_numpy_module`: a warm cache loads them without importing
SymPy or the symbolic model.

Examples
--------
>>> sorted(n for n in ("K", "V_1_for_tau1") if hasattr(parameters_module(), n))
['K', 'V_1_for_tau1']
"""

from __future__ import annotations

from rocket_sym.codegen.names import function_name
from rocket_sym.codegen.numpy_module import Formula, cached_numpy_module

__all__ = ["parameters_module", "dispersion_module", "PARAMETER_FUNCTIONS"]

PARAMETER_FUNCTIONS = ("lambda_", "k", "K", "J", "B", "tau1", "thetadot_factor", "V_1_for_tau1", "epsilon_for_B")
"""Functions the parameters module must define (an entry lacking one is regenerated)."""


def _formulas(records, rename):
    return [Formula(rename(r.name), r.arguments, r.expression, r.doc, r.text) for r in records]


def _parameters():
    from rocket_sym.symbolic.formulas import parameter_formulas

    return _formulas(parameter_formulas(), str)


def _dispersion():
    from rocket_sym.symbolic.formulas import dispersion_formulas

    return _formulas(dispersion_formulas(), function_name)


def parameters_module():
    """The generated NumPy module of the parameter formulas.

    Returns
    -------
    types.ModuleType
        Functions ``lambda_``, ``k``, ``K``, ``J``, ``B``, ``tau1``, ``thetadot_factor`` of the
        arguments :data:`rocket_sym.notation.PRIMARY_INPUTS` (SI), and ``V_1_for_tau1`` (``tau1`` in
        place of ``V_1``), ``epsilon_for_B`` (``B`` in place of ``epsilon``).
    """
    return cached_numpy_module("parameters", _parameters, expected=PARAMETER_FUNCTIONS)


def dispersion_module():
    """The generated NumPy module of the dispersion formulas.

    Returns
    -------
    types.ModuleType
        One function per id of :data:`rocket_sym.symbolic.dispersion.DISPERSION_ORDER` (named by
        :func:`rocket_sym.codegen.names.function_name`), plus ``e_V(tau1, y_over_x, dy_over_x_dtau1)``,
        ``time_of_tau(tau, k)`` and ``angle_of_attack(theta, ydot, tau)``; keyword arguments named after
        the report's symbols (SI, angles in radians, results in mils where the formula gives mils).
    """
    return cached_numpy_module("dispersion", _dispersion,
                               expected=("eq31", "eq43", "roll_reduction", "e_V", "time_of_tau", "angle_of_attack"))
