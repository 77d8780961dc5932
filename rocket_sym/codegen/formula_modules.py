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

__all__ = ["parameters_module", "dispersion_module", "burnout_module", "rocket_options_module", "fuller_module",
           "PARAMETER_FUNCTIONS", "WINDOW_FUNCTIONS"]

WINDOW_FUNCTIONS = ("cross_flow_w_hat", "cross_flow_window_length", "gust_w_hat", "gust_window_length",
                    "cross_flow_deviation_window", "cross_flow_dispersion_window", "gust_dispersion_window",
                    "e_V_window")
"""The windowed flows' functions of the dispersion module (:data:`rocket_sym.symbolic.formulas.WINDOW_FORMULAS`)."""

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
        ``time_of_tau(tau, k)``, ``angle_of_attack(theta, ydot, tau)`` and :data:`WINDOW_FUNCTIONS`; keyword arguments named after
        the report's symbols (SI, angles in radians, results in mils where the formula gives mils).
    """
    return cached_numpy_module("dispersion", _dispersion,
                               expected=("eq31", "eq43", "roll_reduction", "e_V", "time_of_tau", "angle_of_attack",
                                         *WINDOW_FUNCTIONS))


def _burnout():
    from rocket_sym.symbolic.formulas import burnout_formulas

    return _formulas(burnout_formulas(), str)


def _rocket_options():
    from rocket_sym.symbolic.formulas import rocket_option_formulas

    return _formulas(rocket_option_formulas(), str)


def burnout_module():
    """The generated NumPy module of :func:`rocket_sym.symbolic.formulas.burnout_formulas` (one function per id)."""
    return cached_numpy_module("burnout", _burnout,
                               expected=("burnout_tau", "burnout_distance", "burnout_speed", "burnt_mass_fraction",
                                         "flight_path_angle"))


def rocket_options_module():
    """The generated NumPy module of :func:`rocket_sym.symbolic.formulas.rocket_option_formulas`:
    ``epsilon_from_misalignment(L, delta_T, l_N)``, ``C_M_alpha_from_margin(C_N_alpha, h_s)``."""
    return cached_numpy_module("rocket_options", _rocket_options,
                               expected=("epsilon_from_misalignment", "C_M_alpha_from_margin"))


FULLER_FUNCTIONS = ("isa_temperature", "isa_density", "isa_altitude", "isa_stratosphere_density",
                    "isa_stratosphere_altitude", "speed_of_sound", "mach_segment_intercept", "mach_segment_slope")
"""Functions of :func:`fuller_module`."""


def _fuller():
    from rocket_sym.symbolic.atmosphere import atmosphere_formulas
    from rocket_sym.symbolic.full import mach_table_formulas

    return _formulas([*atmosphere_formulas(), *mach_table_formulas()], str)


def fuller_module():
    """The generated NumPy module of the fuller model's inputs: the standard atmosphere and a Mach table's segment.

    Returns
    -------
    types.ModuleType
        :func:`rocket_sym.symbolic.atmosphere.atmosphere_formulas` (``isa_temperature(h_alt)``,
        ``isa_density(h_alt)``, ``isa_altitude(rho_a)``, the stratosphere's two, ``speed_of_sound(T_air)``;
        SI) and :func:`rocket_sym.symbolic.full.mach_table_formulas` (``mach_segment_intercept``,
        ``mach_segment_slope`` of ``C_k, C_k1, Ma_k, Ma_k1``).
    """
    return cached_numpy_module("fuller", _fuller, expected=FULLER_FUNCTIONS)
