"""C target ``dispersion``: the dispersion and deviation formulas (31)-(43), one C function each.

The formulas are the :class:`~rocket_sym.symbolic.derived.Derived` records of
:func:`rocket_sym.symbolic.dispersion.derive_dispersion`, each solved for the quantity it gives
(``Derived.solved``) and printed by SymPy's C99 printer; which records, and their argument order, are
those of the manifest (:func:`rocket_sym.codegen.manifest.entries` ``(c_target="dispersion")``).  The drift
ratio y/x enters as the first argument (``y_over_x``, from the ``solver`` target or a table); the other
arguments follow the order in which :mod:`rocket_sym.symbolic.quantities` declares them.  Angles are radians, results in mils are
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

from rocket_sym.codegen import manifest
from rocket_sym.codegen.c_formulas import formula_emitter, formula_routine

__all__ = ["emit", "NAME"]

NAME = "dispersion"


def _routines():
    """The :class:`~rocket_sym.codegen.c_printer.CRoutine` of each manifest entry of this target."""
    from rocket_sym.symbolic.dispersion import derive_dispersion
    from rocket_sym.symbolic.quantities import QUANTITIES

    records = derive_dispersion()
    routines = []
    for f in manifest.entries(c_target=NAME):
        record = records[f.record]
        expression = record.solved()
        order = manifest.argument_order(f, (), [s.name for s in expression.free_symbols], tuple(QUANTITIES))
        routines.append(formula_routine(f.c.name, expression, order, f.c.result or record.solve_for.name,
                                        f.c.title or record.title, f.c.equation))
    return routines


emit = formula_emitter(
    NAME, _routines, "Dispersion formulas (eqs. (31)-(43))",
    "Dispersions m and deviations in mils (1000 x radians), and the intermediate quantities of the "
    "report's interpretation of results. `y_over_x` is the drift ratio y/x of the case (yaw angle, "
    "eq. (26), for (31) and (35); yaw rate, eq. (27), for (41)-(43)), e.g. from the solver. Other "
    "arguments are SI values, angles in radians.")
"""Emitter of the ``dispersion`` target, ``emit(context) -> TargetCode``."""
