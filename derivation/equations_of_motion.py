"""The report's section "The equations of motion": (1), (2), (3) as printed.

(3) carries the OCR's ``T_e L`` for TεL.

Examples
--------
>>> [p.id for p in SECTION.printed()]
['1', '2', '3']
"""

from __future__ import annotations

import sympy as sp

from derivation.printed import PrintedEquation, Section
from derivation.printed_symbols import P
from rocket_sym.symbolic.quantities import S, t, theta_t, x_t, y_t

__all__ = ["SECTION"]


def _printed() -> tuple[PrintedEquation, ...]:
    """Equations (1)-(3) as printed."""
    V, M, T, I = S.V, S.M, S.T, S.I
    ydot = sp.Derivative(y_t, t)
    alpha = theta_t - ydot / V
    return (
        PrintedEquation(
            "1", "x-equation, integrated",
            r"V = \frac{dx}{dt} = \frac{Tt}{M}",
            (V, sp.Derivative(x_t, t), T * t / M),
            "a chain: V = dx/dt = Tt/M"),
        PrintedEquation(
            "2", "y-equation",
            r"M \frac{d^2y}{dt^2} = T\theta + \frac{C_{N\alpha} \rho_a V^2 A}{2} "
            r"\left(\theta - \frac{1}{V} \frac{dy}{dt} \right)",
            (M * sp.Derivative(y_t, (t, 2)), T * theta_t + S.C_N_alpha * S.rho_a * V**2 * S.A / 2 * alpha)),
        PrintedEquation(
            "3", "θ-equation",
            r"I \frac{d^2\theta}{dt^2} + \mu r_e^2 \frac{d\theta}{dt} + \frac{C_{M\alpha} \rho_a V^2 AD}{2} "
            r"\left(\theta - \frac{1}{V} \frac{dy}{dt} \right) = T_e L",
            (I * sp.Derivative(theta_t, (t, 2)) + S.mu * S.r_e**2 * sp.Derivative(theta_t, t)
             + S.C_M_alpha * S.rho_a * V**2 * S.A * S.D / 2 * alpha,
             P.T_e * S.L),
            "the right side is transcribed as printed, T_e L"),
    )


SECTION = Section(__name__, "The equations of motion", _printed)
