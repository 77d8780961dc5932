"""The report's sections "Computations performed" and "Results of computations": (23)-(27), as printed.

With the unnumbered results: τ₁ from the launching speed, the lateral-velocity condition
θ₁ = −(dy/dt)₁/V₁ and the "standard input" yaw rate below (25).  Values at launch ("|₁") of derivatives
are :class:`sympy.Subs` at t = t₁ or τ = τ₁; (dθ/dt)₁, (dy/dt)₁, θ̇₁, ẏ₁ are the declared launch
quantities.

Examples
--------
The numbered ones among them (the others have descriptive ids):

>>> [p.id for p in SECTION.printed() if p.id.isdigit()]
['23', '24', '25', '26', '27']
"""

from __future__ import annotations

import sympy as sp

from derivation.printed import HALF, QUARTER, PrintedEquation, Section
from derivation.printed_symbols import P
from rocket_sym.symbolic.quantities import S, t, tau, theta_tau, x_t, x_tau

__all__ = ["SECTION"]


def _printed() -> tuple[PrintedEquation, ...]:
    """Equations (23)-(27) and the unnumbered initial-condition results as printed."""
    M, T, I, k, lam = S.M, S.T, S.I, S.k, S.lambda_
    unit = lam / (2 * sp.pi)
    at_t1 = lambda e: sp.Subs(e, t, S.t_1)  # noqa: E731 - "|₁" in physical time
    at_tau1 = lambda e: sp.Subs(e, tau, S.tau1)  # noqa: E731 - "|₁" in τ
    states = sp.Matrix([S.theta1, S.thetadot1, S.ydot1, S.y1])
    return (
        PrintedEquation(
            "23", "Launching speed and τ₁",
            r"V_1 = \left. \frac{dx}{dt} \right|_1 = \frac{\lambda}{2\pi} \left. \frac{dx'}{dt} \right|_1 = "
            r"\frac{\lambda}{2\pi} k^{1/4} \left. \frac{dx'}{d\tau} \right|_1 = \frac{\lambda}{2\pi} k^{1/4} \tau_1",
            (S.V_1, at_t1(sp.Derivative(x_t, t)), unit * at_t1(sp.Derivative(P.xp_t, t)),
             unit * k**QUARTER * at_tau1(sp.Derivative(x_tau, tau)), unit * k**QUARTER * S.tau1),
            "a chain of five members; x′ in the third is a function of t"),
        PrintedEquation(
            "24", "Launching speed from τ₁",
            r"V_1 = \left(\frac{\lambda}{2\pi} \frac{T}{M} \right)^{1/2} \tau_1",
            (S.V_1, (lam / (2 * sp.pi) * T / M)**HALF * S.tau1)),
        PrintedEquation(
            "tau1", "τ₁ from the launching speed",
            r"\text{When } \tau = \tau_1 = \left(\frac{2\pi M}{\lambda T} \right)^{1/2} V_1,",
            (S.tau1, (2 * sp.pi * M / (lam * T))**HALF * S.V_1),
            "the members from τ₁ on ('When τ = τ₁ = ...' states the launch instant)"),
        PrintedEquation(
            "25", "Initial yaw rate, dimensionless",
            r"\dot{\theta}_1 = \left. \frac{d\theta}{d\tau} \right|_1 = k^{-1/4} \left. \frac{d\theta}{dt} "
            r"\right|_1 = \left(\frac{\lambda M}{2\pi T} \right)^{1/2} \left. \frac{d\theta}{dt} \right|_1",
            (S.thetadot1, at_tau1(sp.Derivative(theta_tau, tau)), k**-QUARTER * S.thetadot_t1,
             (lam * M / (2 * sp.pi * T))**HALF * S.thetadot_t1)),
        PrintedEquation(
            "lateral_velocity", "Lateral launch velocity as an initial yaw angle",
            r"\theta_1 = \left. \frac{-dy}{dt} \right|_1 / V_1",
            (S.theta1, -S.ydot_t1 / S.V_1)),
        PrintedEquation(
            "26", "Initial-condition set (26)",
            r"\theta_1 = 1 \quad \dot{\theta}_1, \dot{y}_1, \text{ and } y_1 = 0",
            (states, sp.Matrix([1, 0, 0, 0])), "a set of values: (θ₁, θ̇₁, ẏ₁, y₁)"),
        PrintedEquation(
            "27", "Initial-condition set (27)",
            r"\text{and } \dot{\theta}_1 = 1 \quad \theta_1, \dot{y}_1, \text{ and } y_1 = 0",
            (states, sp.Matrix([0, 1, 0, 0])), "a set of values: (θ₁, θ̇₁, ẏ₁, y₁)"),
        PrintedEquation(
            "standard_input", "The standard input yaw rate",
            r"\left(\frac{\lambda M}{2\pi I}\right)^{1/2} \frac{d\theta}{dt} \Big|_1 = 1.0",
            ((lam * M / (2 * sp.pi * I))**HALF * S.thetadot_t1, sp.Integer(1)),
            "stands under 'Results of computations'; the printed 1.0 is the exact unit input"),
    )


SECTION = Section(__name__, "Computations performed", _printed)
