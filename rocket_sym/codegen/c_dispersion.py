"""C target ``dispersion``: the dispersion and deviation formulas (31)-(43), one C function each.

The formulas are the :class:`~rocket_sym.symbolic.derived.Derived` records of
:func:`rocket_sym.symbolic.dispersion.derive_dispersion`, each solved for the quantity it gives
(``Derived.solved``) and printed by SymPy's C99 printer.  The drift ratio y/x enters as an argument
(``y_over_x``, from the ``solver`` target or a table); the other arguments follow the order in which
:mod:`rocket_sym.symbolic.quantities` declares them.  Angles are radians, results in mils are
1000 × radians, as in the report.

Examples
--------
>>> from rocket_sym.codegen.c_target import CContext
>>> code = emit(CContext("rs_", "0" * 64, "0.1.0"))
>>> r = code.routines[0]
>>> r.name, [a.name for a in r.arguments], r.result.name
('eq31', ['y_over_x', 'Delta_alpha_A'], 'm_mils')
"""

from __future__ import annotations

from rocket_sym.codegen.c_formulas import formula_emitter, formula_routine
from rocket_sym.codegen.names import function_name

__all__ = ["emit", "NAME", "EQUATIONS"]

NAME = "dispersion"

EQUATIONS = ("31", "32", "33", "34", "35", "36", "37", "38", "39", "40", "41",
             "cross_flow_dispersion_general", "42", "43")
"""Ids of the :func:`~rocket_sym.symbolic.dispersion.derive_dispersion` records generated, in order."""


def _routines():
    """The :class:`~rocket_sym.codegen.c_printer.CRoutine` of each record of :data:`EQUATIONS`."""
    from rocket_sym.symbolic.dispersion import derive_dispersion
    from rocket_sym.symbolic.quantities import QUANTITIES

    order = ("y_over_x", *(n for n in QUANTITIES if n != "y_over_x"))
    records = derive_dispersion()
    routines = []
    for key in EQUATIONS:
        record = records[key]
        equation = f"eq. ({key})" if key.isdigit() else "the variation of eq. (41) with V_1, before (42)"
        routines.append(formula_routine(function_name(key), record.solved(), order, record.solve_for.name,
                                        record.title, equation))
    return routines


emit = formula_emitter(
    NAME, _routines, "Dispersion formulas (eqs. (31)-(43))",
    "Dispersions m and deviations in mils (1000 x radians), and the intermediate quantities of the "
    "report's interpretation of results. `y_over_x` is the drift ratio y/x of the case (yaw angle, "
    "eq. (26), for (31) and (35); yaw rate, eq. (27), for (41)-(43)), e.g. from the solver. Other "
    "arguments are SI values, angles in radians.")
"""Emitter of the ``dispersion`` target, ``emit(context) -> TargetCode``."""
