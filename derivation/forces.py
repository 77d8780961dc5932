"""The report's section "The forces acting", as printed.

The thrust offset (printed "eL", an OCR slip for εL), the static aerodynamic moment, the angle of attack,
the lift, the thrust's y-component and the jet-damping moment.  The element momentum
"dm R² dθ/(e dt)" is garbled beyond a faithful transcription and is not checked.

Examples
--------
>>> [p.id for p in SECTION.printed()][:2]
['thrust_offset_moment', 'static_moment']
"""

from __future__ import annotations

import sympy as sp

from derivation.printed import PrintedEquation, Section
from derivation.printed_symbols import P
from rocket_sym.symbolic.quantities import S, t, theta_t, y_t

__all__ = ["SECTION"]


def _printed() -> tuple[PrintedEquation, ...]:
    """The force and moment expressions as printed, in the report's order."""
    V, rho, A = S.V, S.rho_a, S.A
    ydot = sp.Derivative(y_t, t)
    thetadot = sp.Derivative(theta_t, t)
    return (
        PrintedEquation(
            "thrust_offset_moment", "Thrust-offset moment",
            r"\text{shifted laterally away from the center of mass of the rocket by a small amount } eL"
            r"\text{, giving rise to a constant overturning moment}",
            (S.M_T, S.T * P.e * S.L),
            "the moment of the thrust T about the centre of mass at the printed offset eL"),
        PrintedEquation(
            "static_moment", "Static aerodynamic moment",
            r"\frac{C_{M\alpha} \rho_a V^2 A D \alpha}{2}",
            (S.M_alpha, S.C_M_alpha * rho * V**2 * A * S.D * S.alpha / 2),
            "'The (static) aerodynamic moment is': its magnitude M_α"),
        PrintedEquation(
            "angle_of_attack", "Angle of attack",
            r"\alpha = \theta - \frac{1}{V} \frac{dy}{dt}",
            (S.alpha, theta_t - ydot / V)),
        PrintedEquation(
            "lift", "Aerodynamic lift (normal force)",
            r"\frac{C_{N\alpha} \rho_a V^2 A}{2} \left(\theta - \frac{1}{V} \frac{dy}{dt} \right)",
            (S.N, S.C_N_alpha * rho * V**2 * A / 2 * (theta_t - ydot / V)),
            "'The aerodynamic lift (normal force) is': N"),
        PrintedEquation(
            "thrust_y", "y-component of the thrust",
            r"T\theta",
            (S.T_y, S.T * theta_t),
            "'The y-component of the thrust is': T_y"),
        PrintedEquation(
            "jet_damping_moment", "Jet-damping moment",
            r"\mu(R_e^2 - R_B^2) \frac{d\theta}{dt}, \text{ or since } r_e^2 = (R_e^2 - R_B^2), "
            r"\text{ the jet damping moment is } \mu r_e^2 \frac{d\theta}{dt}",
            (S.M_J, S.mu * (S.R_e**2 - S.R_B**2) * thetadot, S.mu * S.r_e**2 * thetadot),
            "a chain: M_J = μ(R_e² − R_B²) dθ/dt = μ r_e² dθ/dt"),
    )


SECTION = Section(__name__, "The forces acting", _printed)
