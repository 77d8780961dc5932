"""The registry of the report's sections, in the report's order.

Each entry is the :class:`~derivation.printed.Section` record (``SECTION``) of a section module, described
in :mod:`derivation`.  To add a section (e.g. ``derivation.interpretation`` for (31)-(43)), import its
module here and append its ``SECTION`` to :data:`SECTIONS`; nothing else needs to change.

Examples
--------
>>> [s.title for s in SECTIONS][:2]
['The forces acting', 'The equations of motion']
"""

from __future__ import annotations

from functools import lru_cache

from derivation import (computations, empirical, equations_of_motion, forces, fuller, interpretation,
                        off_axis_thrust, transformations, yaw_wavelength)
from derivation.check import EquationCheck, check_section

__all__ = ["SECTIONS", "check_all"]

SECTIONS = tuple(module.SECTION for module in (
    forces,
    equations_of_motion,
    yaw_wavelength,
    transformations,
    computations,
    empirical,
    off_axis_thrust,
    interpretation,
    fuller,
))
"""The sections, in the report's order."""


@lru_cache(maxsize=None)
def check_all() -> tuple[EquationCheck, ...]:
    """Check every printed equation of every registered section, in the report's order.

    Returns
    -------
    tuple of EquationCheck
    """
    return tuple(c for section in SECTIONS for c in check_section(section))
