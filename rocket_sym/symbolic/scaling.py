"""The transformation to dimensionless form, equations (6)-(19).

1. (1) is substituted for V in (2) and (3); (2) is divided by M and (3) by I: equations (6), (7).
2. The coefficient of t²θ in (7) is k; eliminating C_Mα with (5) gives (8).
3. τ = k^(1/4) t (9); by the chain rule d/dt = k^(1/4) d/dτ and d²/dt² = k^(1/2) d²/dτ² (10), (11);
   y′ = 2πy/λ, x′ = 2πx/λ (12), (13).
4. The change of variables is applied to the differential equations themselves (the unknown functions are
   replaced by functions of τ(t) and differentiated), giving (14), (15), (16).
5. The coefficients that come out are collected and shown equal to the definitions (17), (18), (19).
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from rocket_sym.errors import DerivationError
from rocket_sym.symbolic.derived import Derived, Step, solve_unique
from rocket_sym.symbolic.motion import derive_motion, speed
from rocket_sym.symbolic.quantities import S, t, tau, theta_t, theta_tau, x_t, x_tau, y_t, y_tau
from rocket_sym.symbolic.yaw import yaw_wavelength

__all__ = ["derive_scaling", "to_dimensionless", "k_definition", "eliminate_C_M_alpha"]

SECTION = "Transformation of equations into dimensionless form"


def _time_scale() -> sp.Expr:
    return S.k ** sp.Rational(1, 4)


def to_dimensionless(expr: sp.Basic, extra: dict | None = None) -> sp.Basic:
    """Apply τ = k^(1/4) t and (12)-(13) to an expression in x(t), y(t), θ(t) and their derivatives.

    The unknown functions are replaced by x(t) = (λ/2π) x′(τ(t)), y(t) = (λ/2π) y′(τ(t)),
    θ(t) = θ(τ(t)), derivatives are evaluated by the chain rule, and t is finally written as τ k^(-1/4).

    Parameters
    ----------
    expr : sympy.Basic
        Expression or equation in the physical variables.
    extra : dict, optional
        Further unknown functions of t, ``{f(t): (g, scale)}``: f(t) is replaced by scale × g(τ(t)) (the
        rolling rocket's z(t) = (λ/2π) z′(τ), Ω(t) = k^(1/4) ω̂(τ); :mod:`rocket_sym.symbolic.rolling`).

    Returns
    -------
    sympy.Basic
        The same expression in x′(τ), y′(τ), θ(τ).

    Examples
    --------
    >>> import sympy as sp
    >>> from rocket_sym.symbolic.quantities import t, theta_t
    >>> to_dimensionless(sp.diff(theta_t, t, 2))
    sqrt(k)*Derivative(Theta(tau), (tau, 2))
    """
    c = _time_scale()
    unit = S.lambda_ / (2 * sp.pi)
    mapping = {
        x_t: unit * x_tau.func(c * t),
        y_t: unit * y_tau.func(c * t),
        theta_t: theta_tau.func(c * t),
    }
    for function, (head, scale) in (extra or {}).items():
        mapping[function] = scale * head(c * t)
    replaced = expr.subs(mapping, simultaneous=True).doit()
    return replaced.subs(t, tau / c).doit()


def eliminate_C_M_alpha(expr: sp.Basic) -> sp.Basic:
    """Replace C_Mα by its value from (5), so that λ appears instead.

    Parameters
    ----------
    expr : sympy.Basic
        An expression in C_Mα.
    """
    C_M = solve_unique(sp.Eq(S.lambda_, yaw_wavelength()), S.C_M_alpha)
    return sp.simplify(expr.subs(S.C_M_alpha, C_M))


def _divide_terms(expr: sp.Expr, divisor: sp.Expr) -> sp.Expr:
    return sp.Add(*[term / divisor for term in sp.Add.make_args(expr)])


def _coefficient(expr: sp.Expr, factor: sp.Expr) -> sp.Expr:
    """Coefficient of ``factor`` (a product of τ powers and a function or derivative) in ``expr``."""
    powers = sp.Mul.make_args(factor)
    function = [p for p in powers if p.has(sp.Function) or isinstance(p, sp.Derivative)]
    rest = sp.Mul(*[p for p in powers if p not in function])
    c = sp.expand(expr).coeff(function[0]) if function else sp.expand(expr)
    degree = sp.degree(rest, tau) if rest != 1 else 0
    return sp.expand(c).coeff(tau, degree) if degree else sp.expand(c).subs(tau, 0)


@lru_cache(maxsize=None)
def _derive() -> tuple[dict[str, Derived], sp.Expr]:
    motion = derive_motion()
    V = speed()
    M, I = S.M, S.I
    out: dict[str, Derived] = {}

    # (6)
    e2 = motion["2"].equation
    e2_v = sp.Eq(e2.lhs, e2.rhs.subs(S.V, V))
    eq6 = sp.Eq(sp.diff(y_t, t, 2), _divide_terms(e2_v.rhs, M))
    out["6"] = Derived("6", "y-equation with V = Tt/M, divided by M", eq6, sp.diff(y_t, t, 2),
                       (Step("substitute V = Tt/M (1) in (2)", e2_v), Step("divide by M", eq6)),
                       SECTION)

    # (7)
    e3 = motion["3"].equation
    e3_v = sp.Eq(e3.lhs.subs(S.V, V), e3.rhs)
    eq7 = sp.Eq(_divide_terms(e3_v.lhs, I), e3_v.rhs / I)
    out["7"] = Derived("7", "θ-equation with V = Tt/M, divided by I", eq7, sp.diff(theta_t, t, 2),
                       (Step("substitute V = Tt/M (1) in (3)", e3_v), Step("divide by I", eq7)),
                       SECTION)

    # k: the coefficient of t²θ in (7).  (8): eliminate C_Mα with (5).
    k_raw = sp.expand(eq7.lhs).coeff(theta_t).coeff(t, 2)
    k_lambda = sp.factor(eliminate_C_M_alpha(k_raw))
    out["8"] = Derived(
        "8", "The substitution k", sp.Eq(S.k, k_lambda), S.k,
        (Step("coefficient of t²θ in (7)", sp.Eq(S.k, k_raw)),
         Step("eliminate C_Mα with (5)", sp.Eq(S.k, k_lambda))),
        SECTION)

    # (9)-(13)
    c = _time_scale()
    out["9"] = Derived("9", "Dimensionless time", sp.Eq(tau, c * t), tau, (), SECTION)
    for number, order in (("10", 1), ("11", 2)):
        chain = to_dimensionless(sp.diff(theta_t, t, order))
        out[number] = Derived(
            number, f"Chain rule, order {order}", sp.Eq(sp.diff(theta_t, t, order), chain),
            sp.diff(theta_t, t, order),
            (Step("θ(t) = θ(τ(t)) with τ = k^(1/4) t, differentiate", sp.Eq(sp.diff(theta_t, t, order),
                                                                            chain)),),
            SECTION)
    out["12"] = Derived("12", "Dimensionless y", sp.Eq(y_tau, 2 * sp.pi * y_t / S.lambda_), y_tau, (),
                        SECTION)
    out["13"] = Derived("13", "Dimensionless x", sp.Eq(x_tau, 2 * sp.pi * x_t / S.lambda_), x_tau, (),
                        SECTION)

    def k_substituted(expr):
        return sp.expand(eliminate_C_M_alpha(expr.subs(S.k, k_lambda)))

    # (14)
    e1 = to_dimensionless(motion["1"].equation)
    xdot = sp.diff(x_tau, tau)
    s14 = solve_unique(e1, xdot)
    eq14 = sp.Eq(xdot, k_substituted(s14))
    out["14"] = Derived("14", "x-equation, dimensionless", eq14, xdot,
                        (Step("change of variables in (1)", e1),
                         Step("solve for dx′/dτ", sp.Eq(xdot, s14)),
                         Step("substitute k (8)", eq14)),
                        "Transformations")

    # (15)
    ydot, yddot = sp.diff(y_tau, tau), sp.diff(y_tau, tau, 2)
    e6 = to_dimensionless(eq6)
    s15 = k_substituted(solve_unique(e6, yddot))
    K_theta = _coefficient(s15, tau**2 * theta_tau)
    K_ydot = -_coefficient(s15, tau * ydot)
    unit_theta = _coefficient(s15, theta_tau)
    if sp.simplify(K_theta - K_ydot) != 0 or unit_theta != 1:
        raise DerivationError(f"(15): coefficients {K_theta}, {K_ydot}, {unit_theta} not of the form K")
    eq15 = sp.Eq(yddot, theta_tau + S.K * (tau**2 * theta_tau - tau * ydot))
    if sp.expand(s15 - eq15.rhs.subs(S.K, K_theta)) != 0:
        raise DerivationError("(15) does not collect into θ + K(τ²θ − τ dy′/dτ)")
    out["15"] = Derived(
        "15", "y-equation, dimensionless", eq15, yddot,
        (Step("change of variables in (6)", e6),
         Step("solve for d²y′/dτ², substitute k (8)", sp.Eq(yddot, s15)),
         Step("the coefficients of τ²θ and −τ dy′/dτ are equal: call them K",
              sp.Eq(S.K, K_theta)),
         Step("collect", eq15)),
        "Transformations")

    # (16)
    thdot, thddot = sp.diff(theta_tau, tau), sp.diff(theta_tau, tau, 2)
    e7 = to_dimensionless(eq7)
    s16_k = sp.expand(solve_unique(e7, thddot))
    s16 = k_substituted(s16_k)
    J_k = -_coefficient(s16_k, thdot)
    B_k = sp.expand(s16_k).subs({thdot: 0, theta_tau: 0, ydot: 0})
    checks = (_coefficient(s16, tau**2 * theta_tau), _coefficient(s16, tau * ydot))
    if checks != (-1, 1):
        raise DerivationError(f"(16): coefficients of τ²θ and τ dy′/dτ are {checks}, not (−1, 1)")
    eq16 = sp.Eq(thddot + S.J * thdot, -tau**2 * theta_tau + tau * ydot + S.B)
    if k_substituted(solve_unique(eq16, thddot).subs({S.J: J_k, S.B: B_k}) - s16_k) != 0:
        raise DerivationError("(16) does not collect into the form with J and B")
    out["16"] = Derived(
        "16", "θ-equation, dimensionless", eq16, thddot,
        (Step("change of variables in (7)", e7),
         Step("solve for d²θ/dτ²", sp.Eq(thddot, s16_k)),
         Step("substitute k (8) and C_Mα from (5): the coefficients of τ²θ and τ dy′/dτ become −1 "
              "and 1",
              sp.Eq(thddot, s16)),
         Step("call the coefficient of −dθ/dτ J and the constant B", eq16)),
        "Transformations")

    # (17)-(19): the collected coefficients as the report defines them.
    for key, title, symbol, collected, where, substitution, what in (
            ("17", "Coupling parameter K", S.K, K_theta, "coefficient collected in (15)", (S.lambda_, yaw_wavelength()),
             "substitute λ (5)"),
            ("18", "Jet damping parameter J", S.J, J_k, "coefficient collected in (16)", (S.k, k_lambda),
             "substitute k (8)"),
            ("19", "Thrust moment bias parameter B", S.B, B_k, "constant collected in (16)", (S.k, k_lambda),
             "substitute k (8)")):
        value = sp.simplify(collected.subs(*substitution))
        out[key] = Derived(key, title, sp.Eq(symbol, value), symbol,
                           (Step(where, sp.Eq(symbol, collected)), Step(what, sp.Eq(symbol, value))),
                           "Transformations")
    return out, k_raw


def derive_scaling() -> dict[str, Derived]:
    """Equations (6) to (19) as :class:`Derived` records.

    Examples
    --------
    >>> from rocket_sym.symbolic.scaling import derive_scaling
    >>> derive_scaling()["14"].equation
    Eq(Derivative(xp(tau), tau), tau)
    """
    return dict(_derive()[0])


def k_definition() -> sp.Expr:
    """k as the list of symbols defines it: C_Mα ρ_a A D T² / (2 I M²), the coefficient of t²θ in (7)."""
    return _derive()[1]
