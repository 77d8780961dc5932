"""The fuller planar model's right-hand sides as CasADi functions, generated from :mod:`rocket_sym.symbolic.full`.

The tables (a thrust curve, Mach-number tables of C_Nα, C_Mα, C_D) are plain tuples of floats here; they
become piecewise-linear interpolants in the SymPy expressions (:func:`rocket_sym.symbolic.full.specialise`)
before translation, so each distinct set of tables is one generated function (memoised per process).

Examples
--------
>>> f = full_rhs("time")
>>> f.name_in()
['t', 'z', 'p']
>>> len(full_parameter_names())
20
"""

from __future__ import annotations

from functools import lru_cache

import casadi

from rocket_sym.codegen.rhs import rhs_function

__all__ = ["full_rhs", "full_parameter_names", "full_state_names"]


def _tables(value):
    if value is None:
        return None
    points, values = value
    return tuple(float(v) for v in points), tuple(float(v) for v in values)


@lru_cache(maxsize=32)
def _generated(form, thrust, C_N_alpha, C_M_alpha, C_D, mass_flow) -> casadi.Function:
    from rocket_sym.symbolic.full import full_system, specialise

    system = specialise(full_system(form), thrust=thrust, C_N_alpha=C_N_alpha, C_M_alpha=C_M_alpha, C_D=C_D,
                        mass_flow=mass_flow)
    f = rhs_function(system)
    names = [system.independent.name, "z", "p"]
    return casadi.Function("full_rhs_" + form, f.sx_in(), f.call(f.sx_in()), names, ["dz"])


def full_rhs(form: str, thrust=None, C_N_alpha=None, C_M_alpha=None, C_D=None, mass_flow=None) -> casadi.Function:
    """``rhs(s, z, p) -> dz/ds`` of the fuller model, in time (``s = t``) or in range (``s = x``).

    Parameters
    ----------
    form : {"time", "range"}
        See :func:`rocket_sym.symbolic.full.full_system`.
    thrust : tuple of (sequence, sequence), optional
        ``(times_s, thrusts_N)``, piecewise linear from launch, zero outside; without it the constant
        thrust parameter ``T`` until ``t_b``.
    C_N_alpha, C_M_alpha, C_D : tuple of (sequence, sequence), optional
        ``(mach_numbers, values)`` tables; without them the constant parameters.
    mass_flow : tuple of (sequence, sequence), optional
        ``(times_s, flows_kg_per_s)``, the propellant flow the mass loses; without it η times the thrust.

    Returns
    -------
    casadi.Function
        SX function; states in :func:`full_state_names` order, parameters in :func:`full_parameter_names`.
    """
    return _generated(form, _tables(thrust), _tables(C_N_alpha), _tables(C_M_alpha), _tables(C_D),
                      _tables(mass_flow))


def full_parameter_names() -> tuple[str, ...]:
    """Names of the entries of ``p``, in order (:data:`rocket_sym.symbolic.full.PARAMETERS`)."""
    from rocket_sym.symbolic.full import PARAMETERS

    return tuple(PARAMETERS)


def full_state_names(form: str) -> tuple[str, ...]:
    """Names of the entries of ``z`` in the given form (:data:`rocket_sym.symbolic.full.STATES`)."""
    from rocket_sym.symbolic.full import STATES

    return tuple(STATES[form])
