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

from derivation import (computations, empirical, equations_of_motion, forces, fuller, interpretation,
                        transformations, yaw_wavelength)

__all__ = ["SECTIONS"]

SECTIONS = (
    forces,
    equations_of_motion,
    yaw_wavelength,
    transformations,
    computations,
    empirical,
    interpretation,
    fuller,
)
"""The section modules, in the report's order."""
