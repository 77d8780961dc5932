"""The registry of the report's sections, in the report's order.

Each entry is a section module following the interface described in :mod:`derivation`.  To add a
section (e.g. ``derivation.interpretation`` for (31)-(43)), import it here and append it to
:data:`SECTIONS`; nothing else needs to change.

Examples
--------
>>> [s.TITLE for s in SECTIONS][:2]
['The forces acting', 'The equations of motion']
"""

from __future__ import annotations

from functools import lru_cache

from derivation import (computations, empirical, equations_of_motion, forces, interpretation, transformations,
                        yaw_wavelength)
from derivation.check import EquationCheck, check_section

__all__ = ["SECTIONS", "check_all"]

SECTIONS = (
    forces,
    equations_of_motion,
    yaw_wavelength,
    transformations,
    computations,
    empirical,
    interpretation,
)
"""The section modules, in the report's order."""


@lru_cache(maxsize=None)
def check_all() -> tuple[EquationCheck, ...]:
    """Check every printed equation of every registered section, in the report's order.

    Returns
    -------
    tuple of EquationCheck
    """
    return tuple(c for module in SECTIONS for c in check_section(module))
