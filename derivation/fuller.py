"""The report's (1)-(3), as printed, recovered as the limit of the fuller planar equations.

Not a section of the report: the report only recommends "more accurate equations of motion accounting for
mass, thrust, and moment of inertia variations, as well as for aerodynamic drag and damping"
(Conclusions).  :mod:`rocket_sym.symbolic.full` derives them from the same forces before linearisation;
here each printed equation (1), (2), (3) is compared with the limit of the fuller one (small angles; no
drag, damping or gravity; constant mass, thrust and coefficients), whose steps show the fuller equation
first.  (3) keeps the transcription's T_e L for TεL, so it is found as the same erratum as in
:mod:`derivation.equations_of_motion`.

Examples
--------
>>> [p.id for p in printed_equations()]
['full_limit_1', 'full_limit_2', 'full_limit_3']
"""

from __future__ import annotations

from dataclasses import replace

from derivation import equations_of_motion
from derivation.printed import Section
from rocket_sym.symbolic.full import derive_full

__all__ = ["TITLE", "printed_equations", "derived_equations", "SECTION"]

TITLE = "The fuller planar equations (Conclusions: drag, damping, mass, thrust and inertia variations)"


def printed_equations():
    """(1)-(3) as printed, each to be compared with the fuller model's limit.

    Returns
    -------
    tuple of PrintedEquation
    """
    out = []
    for printed in equations_of_motion.SECTION.printed():
        key = f"full_limit_{printed.id}"
        out.append(replace(printed, id=key, title=f"({printed.id}) as the limit of the fuller equations",
                           note=(printed.note + "; " if printed.note else "")
                           + "compared with the fuller equation restored to assumptions 2-7 and linearised",
                           derived_id=key))
    return tuple(out)


def derived_equations():
    """The fuller model's records (:func:`rocket_sym.symbolic.full.derive_full`)."""
    return derive_full()


SECTION = Section(__name__, TITLE, printed_equations, derived_equations)
