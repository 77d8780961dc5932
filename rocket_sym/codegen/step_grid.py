"""The change of variable of every step grid: x(τ) of a model, ξ = x + blend τ and their inverses (SymPy).

The RK8's CasADi functions (:func:`rocket_sym.codegen.rhs.kinematics_functions`), its structure-of-arrays C
kernel (:mod:`rocket_sym.codegen.rk8_c`) and the Taylor kernels (:mod:`rocket_sym.codegen.taylor_c`,
:mod:`~rocket_sym.codegen.taylor_numpy`, :mod:`~rocket_sym.codegen.taylor_rolling`) all print the expressions of
:func:`change_of_variable`, solved here once: why ξ makes the step count uniform in τ₁ is told in
:func:`~rocket_sym.codegen.rhs.kinematics_functions`.

Examples
--------
>>> g = step_grid()
>>> g.xi_of_tau, g.tau_of_x
(tau**2/2 + 2*tau, sqrt(2)*sqrt(value))
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

__all__ = ["StepGrid", "change_of_variable", "step_grid", "blended_grid"]


@dataclass(frozen=True)
class StepGrid:
    """The change of variable of the step grid, SymPy expressions (solved at generation time).

    Attributes
    ----------
    tau : sympy.Symbol
        The independent variable τ.
    x_of_tau, xi_of_tau : sympy.Expr
        x(τ) (20) and ξ = x + BLEND τ.
    tau_of_x, tau_of_xi : sympy.Expr
        Their positive inverses, in the symbol ``value``.
    value : sympy.Symbol
        The argument of the inverses.
    blend : sympy.Symbol or None
        For :func:`blended_grid`, the symbol ``blend`` of ξ = x + blend τ (a value per case); None when
        the blend is the model's fixed ``BLEND``.
    """

    tau: sp.Symbol
    x_of_tau: sp.Expr
    xi_of_tau: sp.Expr
    tau_of_x: sp.Expr
    tau_of_xi: sp.Expr
    value: sp.Symbol
    blend: object = None


def change_of_variable(system, blend) -> StepGrid:
    """x(τ) of ``system``, ξ = x + ``blend`` τ, and their inverses, the positive root of each.

    Parameters
    ----------
    system : FirstOrderSystem
        A model's first-order system (:class:`rocket_sym.symbolic.system.FirstOrderSystem`): its
        ``independent`` symbol τ and its ``x`` expression.
    blend : float or sympy.Symbol
        The model's fixed ``BLEND`` (:mod:`rocket_sym.codegen.scheme`), or a positive symbol for a blend
        given per case.

    Returns
    -------
    StepGrid
        ``blend`` is the symbol, or None for a number.

    Raises
    ------
    ValueError
        When x = value or ξ = value has not exactly one positive root τ (checked at value = 7/3, and
        blend = 3 for a symbol).

    Examples
    --------
    >>> from rocket_sym.codegen.rhs import model_system
    >>> change_of_variable(model_system(), 2).tau_of_xi
    sqrt(2*value + 4) - 2
    """
    tau = system.independent
    x_expr = sp.sympify(system.x, strict=True)
    xi_expr = x_expr + blend * tau
    value = sp.Symbol("value", positive=True)
    symbolic = isinstance(blend, sp.Symbol)
    at = {value: sp.Rational(7, 3), **({blend: 3} if symbolic else {})}

    def positive_root(expr):
        roots = [r for r in sp.solve(sp.Eq(expr, value), tau) if r.subs(at).is_positive]
        if len(roots) != 1:
            raise ValueError(f"expected one positive root of {expr} = value for {tau}, got {roots}")
        return roots[0]

    return StepGrid(tau, x_expr, xi_expr, positive_root(x_expr), positive_root(xi_expr), value,
                    blend if symbolic else None)


@lru_cache(maxsize=None)
def step_grid() -> StepGrid:
    """The planar model's x(τ), the blended ξ(τ) and their inverses (the RK8's change of variable).

    Returns
    -------
    StepGrid
        With the fixed ``BLEND`` of :mod:`rocket_sym.codegen.scheme` (``blend`` is None), derived once per
        process.

    Examples
    --------
    >>> g = step_grid()
    >>> g.xi_of_tau
    tau**2/2 + 2*tau
    >>> g.tau_of_xi
    sqrt(2*value + 4) - 2
    """
    from rocket_sym.codegen.rhs import model_system
    from rocket_sym.codegen.scheme import BLEND

    return change_of_variable(model_system(), BLEND)


@lru_cache(maxsize=None)
def blended_grid() -> StepGrid:
    """The step grid of :func:`step_grid` with the blend a symbol: ξ = x + blend τ, blend > 0 per case.

    A model with a motion faster than the yaw (the rolling model's roll and nutation) takes its steps equal
    in ξ with a larger blend: a step of Δξ then advances the phase of a rotation at ω per unit τ by at most
    ω Δξ / blend (:mod:`rocket_sym.codegen.taylor_rolling`).

    Returns
    -------
    StepGrid
        ``blend`` the symbol ``blend``; ``x_of_tau`` and ``tau_of_x`` as in :func:`step_grid`.

    Examples
    --------
    >>> g = blended_grid()
    >>> g.xi_of_tau
    blend*tau + tau**2/2
    >>> g.tau_of_xi
    -blend + sqrt(blend**2 + 2*value)
    """
    from rocket_sym.codegen.rhs import model_system

    return change_of_variable(model_system(), sp.Symbol("blend", positive=True))
