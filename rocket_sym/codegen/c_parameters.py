"""C target ``parameters``: physical rocket data -> λ, k, K, J, B, τ₁ and the θ̇₁ factor.

The formulas are :func:`rocket_sym.symbolic.parameters.parameter_definitions` (equations (5), (8),
(17), (18), (19), (24) and (25), written in the primary physical quantities), printed by SymPy's C99
printer.  Every function takes SI values (kg, m, s, N; angles and coefficients per radian) of only the
quantities its formula contains, in the order of
:data:`rocket_sym.symbolic.parameters.PRIMARY_INPUTS`.  Which functions, their C names, results and
titles: :func:`rocket_sym.codegen.manifest.entries` ``(c_target="parameters")``.

Examples
--------
>>> from rocket_sym.codegen.c_target import CContext
>>> code = emit(CContext("rs_", "0" * 64, "0.1.0"))
>>> [r.name for r in code.routines]
['lambda', 'k', 'K', 'J', 'B', 'tau1', 'thetadot_factor']
>>> [a.name for a in code.routines[2].arguments]
['M', 'I', 'A', 'D', 'C_N_alpha', 'C_M_alpha', 'rho_a']
"""

from __future__ import annotations

from rocket_sym.codegen import manifest
from rocket_sym.codegen.c_formulas import formula_emitter, formula_routine
from rocket_sym.codegen.c_printer import CResult, si_unit

__all__ = ["emit", "NAME"]

NAME = "parameters"


def _routines():
    """The :class:`~rocket_sym.codegen.c_printer.CRoutine` of each manifest entry of this target."""
    from rocket_sym.symbolic.parameters import PRIMARY_INPUTS, parameter_definitions
    from rocket_sym.symbolic.quantities import Q

    definitions = parameter_definitions()
    factor = CResult("thetadot_factor", si_unit(Q.thetadot1.dimension / Q.thetadot_t1.dimension),
                     "thetadot1 / (dtheta/dt)_1, the factor of equation (25)")
    return [formula_routine(f.c.name, definitions[f.record], PRIMARY_INPUTS, f.c.result or factor, f.c.title,
                            f.c.equation)
            for f in manifest.entries(c_target=NAME)]


emit = formula_emitter(
    NAME, _routines, "Dimensionless parameters (eqs. (5), (8), (17)-(19), (24), (25))",
    "Physical rocket data to the report's dimensionless parameters. Arguments are SI values (kg, m, s; "
    "angles in radians, coefficients per radian); each function takes only the quantities its formula "
    "contains.")
"""Emitter of the ``parameters`` target, ``emit(context) -> TargetCode``."""
