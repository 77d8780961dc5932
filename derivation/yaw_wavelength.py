"""The report's section "The yaw wavelength": (4) and (5) as printed.

Examples
--------
>>> [p.id for p in SECTION.printed()]
['4', '5']
"""

from __future__ import annotations

import sympy as sp

from derivation.printed import PrintedEquation, Section
from rocket_sym.symbolic.quantities import S, t, theta_t

__all__ = ["SECTION"]


def _printed() -> tuple[PrintedEquation, ...]:
    """Equations (4) and (5) as printed."""
    return (
        PrintedEquation(
            "4", "Simplified yaw equation",
            r"I \frac{d^2\theta}{dt^2} + \frac{C_{M\alpha} \rho_a V^2 AD}{2} \theta = 0",
            (S.I * sp.Derivative(theta_t, (t, 2)) + S.C_M_alpha * S.rho_a * S.V**2 * S.A * S.D / 2 * theta_t,
             sp.Integer(0))),
        PrintedEquation(
            "5", "Yaw wavelength",
            r"\lambda = 2\pi \left[\frac{2I}{C_{M\alpha} \rho_a AD} \right]^{1/2}",
            (S.lambda_, 2 * sp.pi * sp.sqrt(2 * S.I / (S.C_M_alpha * S.rho_a * S.A * S.D)))),
    )


SECTION = Section(__name__, "The yaw wavelength", _printed)
