"""The report's section "Transformation of equations into dimensionless form": (6)-(22) as printed.

Includes "Transformations" (6)-(19), the list of symbols' definition of k, and (20)-(22) after the
primes are dropped (x, y then mean x′, y′ and a dot is d/dτ).  (6) prints C_N and (7) C_M; (19) carries
the OCR's T_e.  (10) and (11) are operator identities: they are applied to θ.

Examples
--------
>>> [p.id for p in SECTION.printed()][:3]
['6', '7', '8']
"""

from __future__ import annotations

import sympy as sp

from derivation.printed import HALF, QUARTER, PrintedEquation, Section
from derivation.printed_symbols import P
from rocket_sym.symbolic.quantities import S, t, tau, theta_t, theta_tau, x_t, x_tau, y_t, y_tau

__all__ = ["SECTION"]


def _printed() -> tuple[PrintedEquation, ...]:
    """Equations (6)-(22) and the list of symbols' k, as printed."""
    M, T, I, k, lam = S.M, S.T, S.I, S.k, S.lambda_
    rho, A, D = S.rho_a, S.A, S.D
    ydot_t = sp.Derivative(y_t, t)
    alpha_t = theta_t - M / (T * t) * ydot_t
    dy, ddy = sp.Derivative(y_tau, tau), sp.Derivative(y_tau, (tau, 2))
    dth, ddth = sp.Derivative(theta_tau, tau), sp.Derivative(theta_tau, (tau, 2))
    line_10_11 = (r"\frac{d}{dt} = \frac{d\tau d}{dt d\tau} = k^{1/4} \frac{d}{d\tau}, \text{ and } "
                  r"\frac{d^2}{dt^2} = k^{1/2} \frac{d^2}{d\tau^2}")
    line_12_13 = r"y' = \frac{2\pi y}{\lambda}, \text{ and } x' = \frac{2\pi x}{\lambda}"
    return (
        PrintedEquation(
            "6", "y-equation with V = Tt/M, divided by M",
            r"\frac{d^2y}{dt^2} = \frac{T}{M} \theta + \frac{C_N \rho_a A}{2M} \frac{T^2}{M^2} t^2 "
            r"\left(\theta - \frac{M}{Tt} \frac{dy}{dt} \right)",
            (sp.Derivative(y_t, (t, 2)), T / M * theta_t + P.C_N * rho * A / (2 * M) * T**2 / M**2 * t**2 * alpha_t),
            "C_N transcribed as printed"),
        PrintedEquation(
            "7", "θ-equation with V = Tt/M, divided by I",
            r"\frac{d^2\theta}{dt^2} - \frac{\mu r_e^2}{I} \frac{d\theta}{dt} + \frac{C_M \rho_a AD}{2I} "
            r"\frac{T^2}{M^2} t^2 \left(\theta - \frac{M}{Tt} \frac{dy}{dt} \right) = \frac{T\epsilon L}{I}",
            (sp.Derivative(theta_t, (t, 2)) - S.mu * S.r_e**2 / I * sp.Derivative(theta_t, t)
             + P.C_M * rho * A * D / (2 * I) * T**2 / M**2 * t**2 * alpha_t,
             T * S.epsilon * S.L / I),
            "C_M and the sign of the jet-damping term transcribed as printed"),
        PrintedEquation(
            "8", "The substitution k",
            r"k = \left(\frac{2\pi T}{\lambda M} \right)^2",
            (k, (2 * sp.pi * T / (lam * M))**2)),
        PrintedEquation(
            "k", "k in the list of symbols",
            r"k = \frac{C_{M\alpha} \rho_a A D}{2I} \frac{T^2}{M^2} = \left(\frac{2\pi T}{\lambda M}\right)^2",
            (k, S.C_M_alpha * rho * A * D / (2 * I) * T**2 / M**2, (2 * sp.pi * T / (lam * M))**2),
            "the list of symbols' definition, compared with (8)", derived_id="8"),
        PrintedEquation(
            "9", "Dimensionless time",
            r"\tau = k^{1/4}t",
            (tau, k**QUARTER * t)),
        PrintedEquation(
            "10", "Chain rule, first derivative", line_10_11,
            (sp.Derivative(theta_t, t), sp.Derivative(P.tau_t, t) * dth, k**QUARTER * dth),
            "operator identity applied to θ; the OCR's 'dτ d/(dt dτ)' read as (dτ/dt)(d/dτ)"),
        PrintedEquation(
            "11", "Chain rule, second derivative", line_10_11,
            (sp.Derivative(theta_t, (t, 2)), k**HALF * ddth),
            "operator identity applied to θ"),
        PrintedEquation("12", "Dimensionless y", line_12_13, (y_tau, 2 * sp.pi * y_t / lam),
                        "printed on one line with (13)"),
        PrintedEquation("13", "Dimensionless x", line_12_13, (x_tau, 2 * sp.pi * x_t / lam),
                        "printed on one line with (12)"),
        PrintedEquation(
            "14", "x-equation, dimensionless", r"\frac{dx'}{d\tau} = \tau",
            (sp.Derivative(x_tau, tau), tau)),
        PrintedEquation(
            "15", "y-equation, dimensionless",
            r"\text{Equation (6) becomes } \frac{d^2 y'}{d\tau^2} = \theta + K(\tau^2 \theta - \tau "
            r"\frac{dy'}{d\tau})",
            (ddy, theta_tau + S.K * (tau**2 * theta_tau - tau * dy))),
        PrintedEquation(
            "16", "θ-equation, dimensionless",
            r"\text{Equation (7) becomes } \frac{d^2 \theta}{d\tau^2} + J \frac{d\theta}{d\tau} = "
            r"-\tau^2 \theta + \tau \frac{dy'}{d\tau} + B",
            (ddth + S.J * dth, -tau**2 * theta_tau + tau * dy + S.B)),
        PrintedEquation(
            "17", "Coupling parameter K",
            r"K = \frac{C_{N\alpha}}{M} \left[\frac{\rho_a AI}{2 DC_{M\alpha}} \right]^{1/2},",
            (S.K, S.C_N_alpha / M * (rho * A * I / (2 * D * S.C_M_alpha))**HALF)),
        PrintedEquation(
            "18", "Jet damping parameter J",
            r"J = \frac{\mu r_e^2 k^{-1/4}}{I} = \frac{\mu r_e^2}{I} \left(\frac{\lambda M}{2\pi T} "
            r"\right)^{1/2}, \text{ and}",
            (S.J, S.mu * S.r_e**2 * k**-QUARTER / I, S.mu * S.r_e**2 / I * (lam * M / (2 * sp.pi * T))**HALF)),
        PrintedEquation(
            "19", "Thrust moment bias parameter B",
            r"B = \frac{T_e L k^{-1/2}}{I} = \frac{\epsilon L \lambda M}{2\pi I}",
            (S.B, P.T_e * S.L * k**-HALF / I, S.epsilon * S.L * lam * M / (2 * sp.pi * I)),
            "the first member transcribed as printed, T_e"),
        PrintedEquation(
            "20", "x as a function of τ", r"x = \tau^2/2.",
            (x_tau, tau**2 / 2), "primes dropped: x is x′"),
        PrintedEquation(
            "21", "θ-equation",
            r"\ddot{\theta} + J\dot{\theta} = -\tau^2 \theta + \tau \dot{y} + B",
            (ddth + S.J * dth, -tau**2 * theta_tau + tau * dy + S.B), "primes dropped; a dot is d/dτ"),
        PrintedEquation(
            "22", "y-equation",
            r"\text{and } \ddot{y} = \theta - K(\ddot{\theta} + J\dot{\theta} - B)",
            (ddy, theta_tau - S.K * (ddth + S.J * dth - S.B)), "primes dropped; a dot is d/dτ"),
    )


SECTION = Section(__name__, "Transformation of equations into dimensionless form", _printed)
