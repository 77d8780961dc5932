"""The report's section "Interpretation of results": (31)-(43) as printed.

Weathercocking errors (31)-(35) and errors arising from initial yaw rate (36)-(43).  The off-axis-thrust
and roll argument of the same section is in words only (no printed equation); its derivation is
``roll_angular_impulse``, ``roll_reduction`` and ``off_axis_thrust_rolled`` in
:mod:`rocket_sym.symbolic.dispersion`.

Transcription notes (the printed forms below are as the copy prints them; the check finds what differs):

* (34) writes ΔV/V for the airplane's speed, which (32) and (35) call V_A;
* (35) prints "Δρα/ρα" (OCR) where (34) has Δρ_a/ρ_a;
* (36) prints ρ_α (OCR) for the air density ρ_a, and carries a minus sign that (37) drops "without regard
  to sign";
* the equation after (38), "Analogous to equation (37), dθ/dt|₁ = ...", has no number in this copy; by
  its place between (38) and (40) it is (39), and it has that id here.

Examples
--------
The unnumbered equation after (38), numbered by its place:

>>> equation = SECTION.printed()[8]
>>> equation.id, equation.note
('39', 'unnumbered in this copy ("Analogous to equation (37), ..."); (39) by its place')
"""

from __future__ import annotations

import sympy as sp

from derivation.printed import HALF, PrintedEquation, Section
from derivation.printed_symbols import P
from rocket_sym.symbolic.quantities import S

__all__ = ["SECTION"]


def _printed() -> tuple[PrintedEquation, ...]:
    """Equations (31)-(43) as printed."""
    m, y_x = S.m_mils, S.y_over_x
    lam, tau1, theta_F = S.lambda_, S.tau1, S.theta_F
    cross_flow_root = (4 * sp.pi * S.C / lam) ** HALF
    return (
        PrintedEquation(
            "31", "Weathercocking dispersion",
            r"m = 1,000(1 - \frac{y}{x})\Delta\alpha_A",
            (m, 1000 * (1 - y_x) * S.Delta_alpha_A)),
        PrintedEquation(
            "32", "Angle of attack of the airplane",
            r"\alpha_A = \frac{2W'}{\rho_a V_A^2 C_{N\alpha_A} S}",
            (S.alpha_A, 2 * S.W_prime / (S.rho_a * S.V_A**2 * S.C_N_alpha_A * S.S))),
        PrintedEquation(
            "33", "Effective weight",
            r"W' = W(\cos\delta + \frac{a}{g})",
            (S.W_prime, S.W * (sp.cos(S.delta) + S.a / S.g))),
        PrintedEquation(
            "34", "Logarithmic differentiation of (32)",
            r"\frac{\Delta\alpha_A}{\alpha_A} = \frac{\Delta W'}{W'} - \frac{\Delta\rho_a}{\rho_a} - \frac{2\Delta V}{V}",
            (S.Delta_alpha_A / S.alpha_A, S.dW_over_W - S.drho_over_rho - 2 * P.dV_over_V),
            note="ΔV/V read as one printed symbol: the report's V here is the airplane's speed"),
        PrintedEquation(
            "35", "Weathercocking dispersion from the flight conditions",
            r"m = 1,000(1 - \frac{y}{x})\alpha_A(\frac{\Delta W'}{W'} - \frac{\Delta\rho\alpha}{\rho\alpha} "
            r"- \frac{2\Delta V_A}{V_A})",
            (m, 1000 * (1 - y_x) * S.alpha_A
             * (S.dW_over_W - P.drho_alpha_over_rho_alpha - 2 * S.dV_A_over_V_A)),
            note="the OCR's Δρα/ρα kept as one printed symbol"),
        PrintedEquation(
            "36", "Initial yaw acceleration in a cross flow",
            r"\left. \frac{d^2\theta}{dt^2} \right|_1 = - \frac{C_{M_\alpha} \rho_\alpha V_1^2 AD}{2I} \theta_F",
            (S.thetaddot_t1, -S.C_M_alpha * P.rho_alpha * S.V_1**2 * S.A * S.D / (2 * S.I) * theta_F),
            note="the OCR's ρ_α kept as a printed symbol"),
        PrintedEquation(
            "37", "Initial yaw acceleration with λ (without regard to sign)",
            r"\left. \frac{d^2\theta}{dt^2} \right|_1 = \left(\frac{2\pi}{\lambda} \right)^2 V_1^2 \theta_F",
            (S.thetaddot_t1, (2 * sp.pi / lam) ** 2 * S.V_1**2 * theta_F)),
        PrintedEquation(
            "38", "Time to escape the cross flow",
            r"\Delta t = \left(\frac{2CM}{T}\right)^{1/2}",
            (S.Delta_t, (2 * S.C * S.M / S.T) ** HALF)),
        PrintedEquation(
            "39", "Initial yaw rate from a cross flow",
            r"\frac{d\theta}{dt}_1 = \left(\frac{2\pi}{\lambda}\right)^2 \left(\frac{2CM}{T}\right)^{1/2} "
            r"V_1^2 \theta_F",
            (S.thetadot_t1, (2 * sp.pi / lam) ** 2 * (2 * S.C * S.M / S.T) ** HALF * S.V_1**2 * theta_F),
            note="unnumbered in this copy (\"Analogous to equation (37), ...\"); (39) by its place"),
        PrintedEquation(
            "40", "Dimensionless initial yaw rate from a cross flow",
            r"\dot{\theta}_1 = \left(\frac{4\pi C}{\lambda}\right)^{1/2} \theta_F \tau_1^2",
            (S.thetadot1, cross_flow_root * theta_F * tau1**2)),
        PrintedEquation(
            "41", "Deviation due to cross flow",
            r"\text{deviation (mils)} = 1,000(y/x) \left(\frac{4\pi C}{\lambda}\right)^{1/2} \theta_F \tau_1^2",
            (S.deviation_mils, 1000 * y_x * cross_flow_root * theta_F * tau1**2)),
        PrintedEquation(
            "42", "Cross-flow dispersion",
            r"m = 1,000 \theta_F \tau_1^2 (y/x) \left(\frac{4\pi C}{\lambda} \right)^{1/2} \frac{\Delta V_1}{V_1}",
            (m, 1000 * theta_F * tau1**2 * y_x * cross_flow_root * S.dV1_over_V1)),
        PrintedEquation(
            "43", "Dispersion due to an atmospheric gust",
            r"m = 1,000 \frac{y}{x} \left(\frac{2\pi}{\lambda} \right)^{3/2} \left(\frac{M}{T} \right)^{1/2} vG",
            (m, 1000 * y_x * (2 * sp.pi / lam) ** sp.Rational(3, 2) * (S.M / S.T) ** HALF * S.v * S.G)),
    )


SECTION = Section(__name__, "Interpretation of results", _printed)
