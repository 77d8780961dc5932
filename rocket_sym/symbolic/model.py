"""The whole derivation, in the report's order.

:func:`derive_all` collects every :class:`~rocket_sym.symbolic.derived.Derived` equation: the forces,
(1)-(27) and the unnumbered results, keyed by id.  Later sections (the dispersion formulas (31)-(43))
add themselves here, then the distribution of a rolling moment's impulse and the two-plane rolling rocket
(:mod:`rocket_sym.symbolic.roll_impulse`, :mod:`rocket_sym.symbolic.rolling`), and beyond the report the
cross flow and the gust as forcing terms (:mod:`rocket_sym.symbolic.forcing`), burnout, the rocket-file
inputs, a Mach table's segment and the standard atmosphere (:mod:`rocket_sym.symbolic.atmosphere`).
"""

from __future__ import annotations

from functools import lru_cache

from rocket_sym.symbolic.atmosphere import ATMOSPHERE_ORDER, derive_atmosphere
from rocket_sym.symbolic.burnout import BURNOUT_ORDER, derive_burnout
from rocket_sym.errors import DerivationError
from rocket_sym.symbolic.derived import Derived
from rocket_sym.symbolic.dimensionless import derive_dimensionless
from rocket_sym.symbolic.dispersion import DISPERSION_ORDER, derive_dispersion
from rocket_sym.symbolic.forces import derive_forces
from rocket_sym.symbolic.forcing import FORCING_ORDER, derive_forcing
from rocket_sym.symbolic.full import MACH_TABLE_ORDER, derive_mach_table
from rocket_sym.symbolic.initial import derive_initial
from rocket_sym.symbolic.inputs import INPUT_ORDER, derive_inputs
from rocket_sym.symbolic.motion import derive_motion
from rocket_sym.symbolic.roll_impulse import ROLL_IMPULSE_ORDER, derive_roll_impulse
from rocket_sym.symbolic.rolling import ROLLING_ORDER, derive_rolling
from rocket_sym.symbolic.scaling import derive_scaling
from rocket_sym.symbolic.yaw import derive_yaw

__all__ = ["derive_all", "REPORT_ORDER"]

REPORT_ORDER = (
    "angle_of_attack", "static_moment", "lift", "thrust_y", "jet_damping_moment",
    "thrust_offset_moment",
    "1", "2", "3", "4", "5", "6", "7", "8", "9", "10", "11", "12", "13", "14", "15", "16", "17", "18",
    "19", "20", "21", "22", "23", "24", "tau1", "25", "lateral_velocity", "26", "27", "standard_input",
    *DISPERSION_ORDER, *ROLL_IMPULSE_ORDER, *ROLLING_ORDER, *FORCING_ORDER, *BURNOUT_ORDER, *INPUT_ORDER,
    *MACH_TABLE_ORDER, *ATMOSPHERE_ORDER,
)
"""Ids of the derived equations in the order the report presents them."""


@lru_cache(maxsize=None)
def _collect() -> dict[str, Derived]:
    found: dict[str, Derived] = {}
    for part in (derive_forces, derive_motion, derive_yaw, derive_scaling, derive_dimensionless,
                 derive_initial, derive_dispersion, derive_roll_impulse, derive_rolling, derive_forcing,
                 derive_burnout, derive_inputs, derive_mach_table, derive_atmosphere):
        found.update(part())
    missing = set(REPORT_ORDER) - set(found)
    extra = set(found) - set(REPORT_ORDER)
    if missing or extra:
        raise DerivationError(f"derivation ids out of step: missing {missing}, unlisted {extra}")
    return {key: found[key] for key in REPORT_ORDER}


def derive_all() -> dict[str, Derived]:
    """Every derived equation, keyed by id, in the report's order.

    Returns
    -------
    dict of str to Derived

    Examples
    --------
    >>> from rocket_sym.symbolic.model import derive_all
    >>> list(derive_all())[6:9]
    ['1', '2', '3']
    """
    return dict(_collect())
