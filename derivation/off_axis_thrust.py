"""The report's "Off-axis thrust" argument for roll, in words: the one claim that can be written as an equation.

"... the maximum possible value of the integral is 2/Ω times the magnitude of the thrust moment, and ...
the value can range from zero to this maximum, with a most probable value, if the length of the time
interval is random, of 1/Ω times the thrust moment."  Written as H = M_T/Ω (``roll_most_probable``) and
compared with the most probable value of the derived distribution (``roll_impulse_mode`` of
:mod:`rocket_sym.symbolic.roll_impulse`): the arcsine law makes M_T/Ω the mean (and the median) but the
least probable value; the most probable are 0 and 2M_T/Ω.  The check records it as an erratum of
interpretation.

Examples
--------
>>> [p.id for p in SECTION.printed()]
['roll_most_probable']
"""

from __future__ import annotations

from derivation.printed import PrintedEquation, Section
from rocket_sym.symbolic.quantities import S

__all__ = ["SECTION"]


def _printed() -> tuple[PrintedEquation, ...]:
    """The words "a most probable value ... of 1/Ω times the thrust moment" as an equation."""
    return (
        PrintedEquation(
            "roll_most_probable", "Most probable angular impulse of a rolling thrust moment (in words)",
            r"H = \frac{1}{\Omega} M_T \quad \text{(a most probable value, if the length of the time interval "
            r"is random)}",
            (S.H_T, S.M_T / S.Omega), derived_id="roll_impulse_mode",
            note="stated in words; the arcsine law (roll_impulse_distribution) makes M_T/Ω the mean and the "
                 "median, and the least probable value, of the planar impulse; its most probable values are "
                 "0 and 2M_T/Ω, and 2M_T/Ω is the most probable magnitude in two planes "
                 "(roll_impulse_magnitude)"),
    )


SECTION = Section(__name__, "Interpretation of results: off-axis thrust", _printed)
