"""The fuller planar equations: the report's forces before linearisation, without assumptions 2-7.

The report closes by recommending "more accurate equations of motion accounting for mass, thrust, and
moment of inertia variations, as well as for aerodynamic drag and damping".  This module derives them from
the same force model as (1)-(3) (:mod:`rocket_sym.symbolic.forces`), in the yaw plane (assumption 1 kept),
in inertial axes x, y fixed in the air, with t counted from launch:

* exact angles: the flight-path angle γ = atan(ẏ/ẋ), the angle of attack α = θ − γ, V = (ẋ² + ẏ²)^(1/2);
  the speed is not assumed along x, the thrust acts along the body axis (T cos θ, T sin θ);
* lift N = C_Nα(Ma) ρ_a V² A α / 2 perpendicular to the flight path, drag C_D(Ma) ρ_a V² A / 2 along it
  (assumption 2 dropped), both still linear in α (the first half of assumption 3);
* the static moment C_Mα(Ma) ρ_a V² A D α / 2 and the aerodynamic pitch damping
  (C_mq + C_mα̇) ρ_a V² A D (D θ̇ / 2V) / 2 (assumption 2);
* coefficients as functions of the Mach number Ma = V/a (assumption 3's constancy dropped); the tables
  become interpolants at generation time (:func:`specialise`);
* the thrust a function T(t) (assumption 4), zero after burnout (assumption 7);
* the mass m(t), ṁ = −s_m μ(t) with the propellant flow μ(t) (η T(t) while the motor burns, η = μ/T the
  mass flow per unit thrust), and the transverse inertia I(m) = I − κ (M − m) (assumption 5); the
  jet-damping moment η T(t) r_e² θ̇ follows the thrust (assumption 6);
* gravity in the yaw plane for a dive at angle δ below the horizon, the plane vertical and y up:
  g (sin δ, −cos δ).

Newton's law for the variable-mass body takes the thrust as the momentum of the exhaust, and the moment
equation is the report's: the flow μ enters at R_B and leaves at R_e, which gives I θ̈ = moments − μ r_e² θ̇
(the report's derivation, :mod:`rocket_sym.symbolic.forces`).

:func:`derive_full` returns the equations and their linear limit as :class:`Derived` records; the limit
(small angles; no drag, damping or gravity; constant mass, thrust and coefficients) is checked equal to
(1), (2), (3) of :mod:`rocket_sym.symbolic.motion`.  :func:`full_system` gives the first-order system
in time or in range, :func:`specialise` replaces the coefficient and thrust functions by constants or
interpolants of tables.

Examples
--------
>>> from rocket_sym.symbolic.full import full_system
>>> [str(s) for s in full_system("time").states]
['x', 'y', 'vx', 'vy', 'theta', 'q', 'm']
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp
from sympy.physics.units import Dimension, length, mass, time

from rocket_sym.symbolic.derived import Derived, Step, solve_unique
from rocket_sym.symbolic.dimensions import check_equation
from rocket_sym.symbolic.forces import forces
from rocket_sym.symbolic.linearise import linearise
from rocket_sym.symbolic.motion import derive_motion
from rocket_sym.symbolic.quantities import FUNCTION_LATEX, S, t, theta_t, x_t, y_t

__all__ = ["FullSystem", "generator_system", "derive_mach_table", "mach_table_formulas", "MACH_TABLE_ORDER", "GENERATOR_PARAMETERS", "GENERATOR_STATES", "derive_full", "full_system", "specialise", "check_units", "FUNCTIONS", "STATES",
           "PARAMETERS", "FORMS", "linear_limit"]

SECTION = "The fuller planar equations (beyond assumptions 2-7)"

m_t = sp.Function("m", positive=True)(t)
"""The mass m(t)."""

thrust_of = sp.Function("T_t", real=True)
C_N_of = sp.Function("C_N_alpha_Ma", real=True)
C_M_of = sp.Function("C_M_alpha_Ma", real=True)
C_D_of = sp.Function("C_D_Ma", real=True)
mass_flow_of = sp.Function("mu_t", real=True)

FUNCTIONS = {"thrust": thrust_of, "mass_flow": mass_flow_of, "C_N_alpha": C_N_of, "C_M_alpha": C_M_of,
             "C_D": C_D_of}
"""The functions supplied at generation time: T(t), the propellant flow μ(t) that the mass loses, and the
coefficients of the Mach number."""

FUNCTION_LATEX.update({"m": "m", "T_t": "T", "C_N_alpha_Ma": r"C_{N_\alpha}", "C_M_alpha_Ma": r"C_{M_\alpha}",
                       "C_D_Ma": "C_D", "mu_t": r"\mu"})

_DIMENSIONLESS = Dimension(1)
_FORCE = mass * length / time**2
_FUNCTION_DIMENSIONS = {m_t: mass, thrust_of(t): _FORCE, mass_flow_of(t): mass / time, C_N_of(S.Ma): _DIMENSIONLESS,
                        C_M_of(S.Ma): _DIMENSIONLESS, C_D_of(S.Ma): _DIMENSIONLESS}

STATES = {"time": ("x", "y", "vx", "vy", "theta", "q", "m"),
          "range": ("t", "y", "vx", "vy", "theta", "q", "m")}
"""State names of the two forms, in order."""

PARAMETERS = ("rho_a", "A", "D", "L", "epsilon", "C_N_alpha", "C_M_alpha", "C_D", "C_M_q", "M", "I",
              "kappa_I", "eta", "r_e", "g", "delta", "a_s", "s_m", "T", "t_b")
"""Parameter names (declared quantities) of the first-order systems, in order."""

FORMS = ("time", "range")


def _check_same(a, b, what):
    if sp.simplify(a - b) != 0:
        raise ArithmeticError(f"{what}: {a} differs from {b}")


@dataclass(frozen=True)
class FullSystem:
    """The fuller equations in first-order form, before the functions T(t), μ(t), C(Ma) are chosen.

    Not yet the generator's :class:`~rocket_sym.symbolic.system.FirstOrderSystem`: its right-hand side
    still holds the functions of :data:`FUNCTIONS` (:func:`specialise` replaces them by constants or
    tables; :func:`generator_system` by the linear pieces the generator integrates).

    Attributes
    ----------
    independent : sympy.Symbol
        t or x.
    states, parameters : tuple of sympy.Symbol
    rhs : tuple of sympy.Expr
        d/d(independent) of each state.
    x : sympy.Expr
        The independent variable itself (the flight is measured on it).
    """

    independent: sp.Symbol
    states: tuple
    parameters: tuple
    rhs: tuple
    x: sp.Expr


@dataclass(frozen=True)
class _Exact:
    """The exact equations in x(t), y(t), θ(t), m(t) (each ``lhs = rhs``)."""

    speed: sp.Expr
    path_angle: sp.Expr
    alpha: sp.Expr
    force_x: sp.Expr
    force_y: sp.Expr
    moment: sp.Expr
    inertia: sp.Expr
    mass_rate: sp.Expr


@lru_cache(maxsize=None)
def _derive() -> tuple[dict[str, Derived], _Exact]:
    xdot, ydot, thetadot = sp.diff(x_t, t), sp.diff(y_t, t), sp.diff(theta_t, t)
    V = sp.sqrt(xdot**2 + ydot**2)
    gamma = sp.atan(ydot / xdot)
    alpha = theta_t - gamma
    mach = V / S.a_s
    thrust = thrust_of(t)
    qA = S.rho_a * V**2 * S.A / 2

    # The linear forces' magnitudes, before linearisation, with Mach-dependent coefficients.
    lift = C_N_of(mach) * qA * alpha
    drag = C_D_of(mach) * qA
    static = C_M_of(mach) * qA * S.D * alpha
    damping = S.C_M_q * qA * S.D * (S.D * thetadot / (2 * V))
    jet = S.eta * thrust * S.r_e**2 * thetadot
    offset = thrust * S.epsilon * S.L
    # Directions: along the path (cos γ, sin γ); the lift turned +90° from it toward positive y.
    force_x = (thrust * sp.cos(theta_t) - drag * sp.cos(gamma) - lift * sp.sin(gamma)
               + m_t * S.g * sp.sin(S.delta))
    force_y = (thrust * sp.sin(theta_t) - drag * sp.sin(gamma) + lift * sp.cos(gamma)
               - m_t * S.g * sp.cos(S.delta))
    moment = -static + damping - jet + offset
    inertia = S.I - S.kappa_I * (S.M - m_t)
    mass_rate = -S.s_m * mass_flow_of(t)
    exact = _Exact(V, gamma, alpha, force_x, force_y, moment, inertia, mass_rate)

    # The same building blocks as forces.py: its linearised α, lift, moment and jet damping come back.
    f = forces()
    small = [theta_t, ydot, thetadot]
    along_x = {xdot: S.V}
    constant = {C_N_of(mach): S.C_N_alpha, C_M_of(mach): S.C_M_alpha}
    _check_same(linearise(alpha.subs(along_x), small), f.alpha, "angle of attack")
    _check_same(linearise((lift * sp.cos(gamma)).subs(constant).subs(along_x), small), f.lift, "lift")
    _check_same(linearise((-static).subs(constant).subs(along_x), small), f.static_moment, "static moment")
    _check_same((-jet).subs({S.eta: S.mu / S.T, thrust: S.T}), f.jet_damping_moment, "jet damping")

    out: dict[str, Derived] = {}
    angle_steps = (Step("flight speed", sp.Eq(S.V, V)),
                   Step("flight-path angle from the x-axis", sp.Eq(S.gamma, gamma)),
                   Step("Mach number", sp.Eq(S.Ma, mach)))
    out["full_alpha"] = Derived("full_alpha", "Angle of attack, exact", sp.Eq(S.alpha, alpha), S.alpha,
                                angle_steps, SECTION)
    newton_x = sp.Eq(m_t * sp.diff(x_t, t, 2), force_x)
    newton_y = sp.Eq(m_t * sp.diff(y_t, t, 2), force_y)
    force_steps = (
        Step("lift, linear in α, coefficient of Ma, perpendicular to the path", sp.Eq(S.N, lift)),
        Step("drag along the path (assumption 2 dropped)", sp.Eq(sp.Symbol("D_a"), drag)),
        Step("thrust T(t) along the body axis, gravity g(sin δ, −cos δ)", newton_x))
    out["full_x"] = Derived("full_x", "x-equation, exact", newton_x, sp.diff(x_t, t, 2), force_steps, SECTION)
    out["full_y"] = Derived("full_y", "y-equation, exact", newton_y, sp.diff(y_t, t, 2),
                            (Step("y-components of the same forces", newton_y),), SECTION)
    euler = sp.Eq(inertia * sp.diff(theta_t, t, 2), moment)
    out["full_theta"] = Derived(
        "full_theta", "θ-equation, exact", euler, sp.diff(theta_t, t, 2),
        (Step("static moment with C_Mα(Ma)", sp.Eq(S.M_alpha, static)),
         Step("aerodynamic pitch damping, (C_mq + C_mα̇) per unit q D/(2V)", sp.Eq(sp.Symbol("M_q"), damping)),
         Step("jet damping with the mass flow μ = η T(t)", sp.Eq(S.M_J, jet)),
         Step("inertia falling with the propellant burnt", sp.Eq(S.I, inertia)),
         Step("I(m) d²θ/dt² = sum of the moments", euler)),
        SECTION)
    out["full_mass"] = Derived("full_mass", "Mass flow", sp.Eq(sp.diff(m_t, t), mass_rate), sp.diff(m_t, t),
                               (Step("the propellant flow μ(t) leaves the rocket (s_m = 0: constant mass)",
                                     sp.Eq(sp.diff(m_t, t), mass_rate)),), SECTION)

    # The linear limit, recovered symbolically, compared with (1)-(3).
    motion = derive_motion()
    lim_x = sp.Eq(S.M * sp.diff(x_t, t, 2), linearise(linear_limit(force_x).subs(along_x), small))
    speed_function = sp.Function("V")
    solution = sp.dsolve(sp.Eq(S.M * sp.diff(speed_function(t), t), lim_x.rhs), speed_function(t),
                         ics={speed_function(0): 0})
    eq1 = sp.Eq(sp.diff(x_t, t), solution.rhs)
    _check_same(eq1.rhs, motion["1"].equation.rhs, "(1) as the limit")
    lim_y_rhs = linearise(linear_limit(force_y).subs(along_x), small)
    eq2 = sp.Eq(S.M * sp.diff(y_t, t, 2), lim_y_rhs)
    _check_same(eq2.rhs, motion["2"].equation.rhs, "(2) as the limit")
    lim_moment = linearise(linear_limit(moment).subs(along_x), small)
    rhs3 = S.T * S.epsilon * S.L
    eq3 = sp.Eq(S.I * sp.diff(theta_t, t, 2) - (lim_moment - rhs3), rhs3)
    d3 = motion["3"].equation
    _check_same(eq3.lhs - eq3.rhs, d3.lhs - d3.rhs, "(3) as the limit")
    eq3 = sp.Eq(sp.expand(eq3.lhs), eq3.rhs)
    limit_text = ("assumptions 2-7 restored: C_D = 0, C_mq + C_mα̇ = 0, g = 0, T(t) = T, m = M (s_m = 0), "
                  "η T = μ, coefficients constant")
    out["full_limit_1"] = Derived(
        "full_limit_1", "(1) as the limit of the fuller x-equation", eq1, sp.diff(x_t, t),
        (Step("fuller x-equation", newton_x), Step(limit_text, sp.Eq(S.M * sp.diff(x_t, t, 2),
                                                                     linear_limit(force_x))),
         Step("first order in θ, dy/dt, dθ/dt, dx/dt = V", lim_x),
         Step("integrate with V = 0 at t = 0", eq1)), SECTION)
    out["full_limit_2"] = Derived(
        "full_limit_2", "(2) as the limit of the fuller y-equation", eq2, sp.diff(y_t, t, 2),
        (Step("fuller y-equation", newton_y),
         Step(limit_text, sp.Eq(S.M * sp.diff(y_t, t, 2), linear_limit(force_y))),
         Step("first order in θ, dy/dt, dθ/dt, dx/dt = V", eq2)), SECTION)
    out["full_limit_3"] = Derived(
        "full_limit_3", "(3) as the limit of the fuller θ-equation", eq3, sp.diff(theta_t, t, 2),
        (Step("fuller θ-equation", euler),
         Step(limit_text, sp.Eq(S.I * sp.diff(theta_t, t, 2), linear_limit(moment))),
         Step("first order in θ, dy/dt, dθ/dt, dx/dt = V; collect", eq3)), SECTION)
    return out, exact


def linear_limit(expr: sp.Basic) -> sp.Basic:
    """Restore the report's assumptions 2-7 in an expression of the fuller equations.

    C_D(Ma) → 0, C_mq + C_mα̇ → 0, g → 0, T(t) → T, m(t) → M, η → μ/T, C_Nα(Ma) → C_Nα and
    C_Mα(Ma) → C_Mα (whatever their argument).

    Parameters
    ----------
    expr : sympy.Basic
        An expression of the fuller equations (a force, a moment, an equation of motion).

    Returns
    -------
    sympy.Basic
        ``expr`` with those replacements; to first order in θ, dy/dt and dθ/dt, with dx/dt = V, it is
        the report's counterpart (the ``full_limit_*`` derivations check this for (1)-(3)).

    Examples
    --------
    >>> linear_limit(C_D_of(S.Ma) + thrust_of(t) * S.eta)
    mu
    """
    constant = {C_D_of: sp.Integer(0), C_N_of: S.C_N_alpha, C_M_of: S.C_M_alpha, thrust_of: S.T}
    replaced = expr.replace(lambda node: isinstance(node, sp.Function) and node.func in constant,
                            lambda node: constant[node.func])
    return replaced.subs({S.C_M_q: 0, S.g: 0, m_t: S.M, S.eta: S.mu / S.T})


def derive_full() -> dict[str, Derived]:
    """The fuller equations and their linear limits as :class:`Derived` records.

    Returns
    -------
    dict of str to Derived
        ``full_alpha``, ``full_x``, ``full_y``, ``full_theta``, ``full_mass`` and ``full_limit_1``,
        ``full_limit_2``, ``full_limit_3`` (equal to (1), (2), (3), checked when derived).

    Examples
    --------
    >>> from rocket_sym.symbolic.full import derive_full
    >>> derive_full()["full_limit_1"].equation.rhs
    T*t/M
    """
    return dict(_derive()[0])


def check_units() -> dict:
    """The dimension check of every fuller equation, term by term.

    Returns
    -------
    dict of str to DimensionCheck
        One entry per record of :func:`derive_full`.

    Examples
    --------
    >>> all(c.consistent for c in check_units().values())
    True
    """
    functions = dict(_FUNCTION_DIMENSIONS)
    checks = {}
    for key, d in derive_full().items():
        eq = d.equation
        expanded = eq.lhs.atoms(sp.Function) | eq.rhs.atoms(sp.Function)
        extra = {f: dim for f, dim in functions.items()}
        for node in expanded:
            if node.func in (C_N_of, C_M_of, C_D_of):
                extra[node] = _DIMENSIONLESS
            elif node.func is thrust_of:
                extra[node] = _FORCE
            elif node.func is mass_flow_of:
                extra[node] = mass / time
        checks[key] = check_equation(eq, functions=extra)
    return checks


@lru_cache(maxsize=None)
def full_system(form: str = "time") -> FullSystem:
    """The fuller equations as a first-order system, in time or in range.

    Parameters
    ----------
    form : {"time", "range"}
        ``"time"``: independent t (from launch), states x, y, ẋ, ẏ, θ, q = θ̇, m.  ``"range"``: independent
        x (d/dx = (1/ẋ) d/dt, ẋ > 0 along the flight), states t, y, ẋ, ẏ, θ, q, m.  In both, ``x`` of the
        system is its own independent variable (the flight is measured on it).

    Returns
    -------
    FullSystem
        Its ``rhs`` contains the functions of :data:`FUNCTIONS` (T(t), C_Nα(Ma), C_Mα(Ma), C_D(Ma)),
        replaced by :func:`specialise` before code generation.

    Examples
    --------
    >>> system = full_system("range")
    >>> str(system.independent), system.rhs[0]
    ('x', 1/vx)
    """
    if form not in FORMS:
        raise ValueError(f"form must be one of {FORMS}, got {form!r}")
    _, exact = _derive()
    x, y, vx, vy, theta, q, m = (S.vx if n == "vx" else S.vy if n == "vy" else S.q if n == "q"
                                 else S.m if n == "m" else sp.Symbol(n, real=True) for n in STATES["time"])
    states_of = {sp.diff(x_t, t): vx, sp.diff(y_t, t): vy, sp.diff(theta_t, t): q,
                 theta_t: theta, m_t: m, x_t: x, y_t: y}

    def plain(expr):
        return expr.subs(states_of, simultaneous=True)

    speed = sp.sqrt(vx**2 + vy**2)
    # cos γ = ẋ/V, sin γ = ẏ/V for ẋ > 0: fewer transcendental functions in the generated code.
    gamma = plain(exact.path_angle)
    directions = {sp.cos(gamma): vx / speed, sp.sin(gamma): vy / speed}
    force_x = plain(exact.force_x).subs(directions)
    force_y = plain(exact.force_y).subs(directions)
    if force_x.has(sp.atan(vy / vx)) and (force_x.has(sp.cos(gamma)) or force_x.has(sp.sin(gamma))):
        raise ArithmeticError("the path-angle directions were not replaced by ẋ/V, ẏ/V")
    moment = plain(exact.moment)
    inertia = plain(exact.inertia)
    rates = (vx, vy, force_x / m, force_y / m, q, moment / inertia, plain(exact.mass_rate))
    parameters = tuple(getattr(S, n) for n in PARAMETERS)
    if form == "time":
        return FullSystem(t, (x, y, vx, vy, theta, q, m), parameters, rates, t)
    x_range = sp.Symbol("x", real=True)
    tt = sp.Symbol("t", real=True)
    in_range = tuple(sp.Integer(1) / vx if i == 0 else r / vx for i, r in enumerate(rates))
    in_range = tuple(r.subs({t: tt, x: x_range}) for r in in_range)
    return FullSystem(x_range, (tt, y, vx, vy, theta, q, m), parameters, in_range, x_range)


def _linear_table(argument, points, values, outside):
    """A piecewise-linear interpolant of a table as a SymPy Piecewise (exact in the table's floats)."""
    pieces = []
    xs = [sp.Float(v, 17) for v in points]
    ys = [sp.Float(v, 17) for v in values]
    if outside == "clamp":
        pieces.append((ys[0], argument < xs[0]))
    else:
        pieces.append((sp.Integer(0), argument < xs[0]))
    for (x0, y0), (x1, y1) in zip(zip(xs, ys), zip(xs[1:], ys[1:])):
        pieces.append((y0 + (y1 - y0) * (argument - x0) / (x1 - x0), argument <= x1))
    pieces.append((ys[-1] if outside == "clamp" else sp.Integer(0), True))
    return sp.Piecewise(*pieces)


def specialise(system: FullSystem, thrust=None, C_N_alpha=None, C_M_alpha=None, C_D=None,
               mass_flow=None):
    """Replace T(t) and the coefficient functions by constants or interpolants of tables.

    Parameters
    ----------
    system : FullSystem
        From :func:`full_system`.
    thrust : tuple of (tuple, tuple), optional
        ``(times, thrusts)`` in s (from launch) and N: a piecewise-linear curve, zero outside it.  When
        omitted, the constant thrust ``T`` until the burning time ``t_b`` (a parameter; infinite: the
        report's assumption 7), then zero.
    C_N_alpha, C_M_alpha, C_D : tuple of (tuple, tuple), optional
        ``(mach_numbers, values)``: piecewise linear in Ma, held at the end values outside the table.
        When omitted, the constant parameter of the same name.
    mass_flow : tuple of (tuple, tuple), optional
        ``(times, flows)`` in s and kg/s, zero outside: the propellant flow the mass loses.  When
        omitted, η times the thrust function.

    Returns
    -------
    FullSystem
        With the same states and parameters and a right-hand side free of undefined functions.

    Examples
    --------
    >>> s = specialise(full_system("time"))
    >>> any(isinstance(f, sp.core.function.AppliedUndef) for e in s.rhs for f in e.atoms(sp.Function))
    False
    """
    def replace(function, table, constant, outside):
        def value(argument):
            if table is None:
                return constant(argument)
            return _linear_table(argument, table[0], table[1], outside)
        return function, value

    rules = [
        replace(C_N_of, C_N_alpha, lambda a: S.C_N_alpha, "clamp"),
        replace(C_M_of, C_M_alpha, lambda a: S.C_M_alpha, "clamp"),
        replace(C_D_of, C_D, lambda a: S.C_D, "clamp"),
        replace(thrust_of, thrust, lambda a: sp.Piecewise((S.T, a < S.t_b), (0, True)), "zero"),
    ]
    thrust_value = rules[-1][1]
    rules.append(replace(mass_flow_of, mass_flow, lambda a: S.eta * thrust_value(a), "zero"))
    rhs = []
    for expr in system.rhs:
        for function, value in rules:
            expr = expr.replace(lambda node, f=function: isinstance(node, sp.Function) and node.func is f,
                                lambda node, v=value: v(node.args[0]))
        rhs.append(expr)
    return FullSystem(system.independent, system.states, system.parameters, tuple(rhs), system.x)


MACH_TABLE_ORDER = ("mach_segment",)
"""Ids of :func:`derive_mach_table`."""


@lru_cache(maxsize=None)
def _mach_segment():
    """A table's piecewise-linear interpolant on one segment, collected in Ma: C₀ + (dC/dMa) Ma."""
    between = S.C_k + (S.C_k1 - S.C_k) * (S.Ma - S.Ma_k) / (S.Ma_k1 - S.Ma_k)
    slope = sp.simplify(sp.diff(between, S.Ma))
    intercept = sp.factor(sp.simplify(between.subs(S.Ma, 0)))
    line = S.C_0 + S.dC_dMa * S.Ma
    if sp.simplify(between - line.subs({S.C_0: intercept, S.dC_dMa: slope})) != 0:
        raise ArithmeticError("the segment's line is not the interpolant")
    return between, intercept, slope, line


def derive_mach_table() -> dict[str, Derived]:
    """How a Mach-number table enters the generated integrator: one segment at a time, linear in Ma.

    Between two points of a table the coefficient is C_k + (C_{k+1} − C_k)(Ma − Ma_k)/(Ma_{k+1} − Ma_k),
    which is C₀ + (dC/dMa) Ma: the generator's system (:func:`generator_system`) takes C₀ and dC/dMa of
    each coefficient as parameters, and the integrator (:mod:`rocket_sym.numeric.full`) ends a piece of
    flight where Ma crosses a point of the table, so that no step straddles a kink.

    Returns
    -------
    dict of str to Derived
        ``mach_segment``.

    Examples
    --------
    >>> derive_mach_table()["mach_segment"].equation.rhs
    C_0 + Ma*dC_dMa
    """
    between, intercept, slope, line = _mach_segment()
    eq = sp.Eq(S.C_Ma, line)
    return {"mach_segment": Derived(
        "mach_segment", "A Mach-number table on one segment, as the integrator takes it", eq, S.C_Ma,
        (Step("linear between the table's points k and k + 1 (held at the end values outside the table)",
              sp.Eq(S.C_Ma, between)),
         Step("its slope", sp.Eq(S.dC_dMa, slope)),
         Step("its line extended to Ma = 0", sp.Eq(S.C_0, intercept)),
         Step("collected in Ma: the parameters C₀, dC/dMa of one piece of the generated integrator", eq)),
        SECTION)}


def mach_table_formulas() -> list:
    """``mach_segment_intercept`` (C₀) and ``mach_segment_slope`` (dC/dMa) of a segment, for generation.

    Returns
    -------
    list of rocket_sym.symbolic.formulas.FormulaRecord
        Both of the arguments ``(C_k, C_k1, Ma_k, Ma_k1)``.

    Examples
    --------
    >>> [r.name for r in mach_table_formulas()]
    ['mach_segment_intercept', 'mach_segment_slope']
    """
    from rocket_sym.symbolic.formulas import FormulaRecord
    from rocket_sym.symbolic.quantities import latex

    _, intercept, slope, _ = _mach_segment()
    arguments = (S.C_k, S.C_k1, S.Ma_k, S.Ma_k1)
    return [FormulaRecord("mach_segment_intercept", arguments, intercept, "C₀ of a table's segment (mach_segment).",
                          latex(sp.Eq(S.C_0, intercept))),
            FormulaRecord("mach_segment_slope", arguments, slope, "dC/dMa of a table's segment (mach_segment).",
                          latex(sp.Eq(S.dC_dMa, slope)))]


GENERATOR_PARAMETERS = ("rho_a", "A", "D", "L", "epsilon", "C_N_alpha", "C_M_alpha", "C_D", "dC_N_dMa", "dC_M_dMa",
                        "dC_D_dMa", "a_s", "C_M_q", "M", "I", "kappa_I", "eta", "r_e", "g", "delta", "s_m", "T0", "T1",
                        "mu0", "mu1", "omega_s")
"""Parameters of the generator's form (:func:`generator_system`), in order."""

GENERATOR_STATES = ("downrange", "y", "vx", "vy", "theta", "q", "m")
"""States of the generator's form: ``downrange`` is x (``x`` names the generator's own range)."""


@lru_cache(maxsize=None)
def generator_system():
    """The fuller model as the generator's :class:`~rocket_sym.symbolic.system.FirstOrderSystem` ``"full"``.

    One piece of a flight between two breakpoints of the thrust: there T(t) = T₀ + T₁ t and the propellant
    flow μ(t) = μ₀ + μ₁ t are linear (every piece of a piecewise-linear curve; the constant thrust before
    and after burnout), and each coefficient is linear in the Mach number V/a_s, C₀ + (dC/dMa) Ma (one
    segment of a table, :func:`derive_mach_table`; dC/dMa = 0 for a constant).  The time is scaled, τ = ω_s t, by a rate ω_s at least
    the yaw frequency over the piece, τ = 1 + ω_s t (τ > 0 from launch), so that the yaw phase advances by
    at most about one radian per unit of τ and the generator's step rule in ξ = x + 2τ with x = τ serves
    every rocket; a piece of Δt seconds is a ``distance`` of ω_s Δt.

    Returns
    -------
    rocket_sym.symbolic.system.FirstOrderSystem

    Examples
    --------
    >>> generator_system().state_names[:3]
    ('downrange', 'y', 'vx')
    """
    from rocket_sym.symbolic.quantities import tau
    from rocket_sym.symbolic.system import FirstOrderSystem as GeneratorSystem

    time_form = full_system("time")
    T0, T1, mu0, mu1 = sp.symbols("T0 T1 mu0 mu1", real=True)
    omega_s = sp.Symbol("omega_s", positive=True)
    # On one segment of a Mach table each coefficient is C₀ + (dC/dMa) Ma (derive_mach_table); without a
    # table dC/dMa = 0 and C₀ is the constant.
    pieces = {thrust_of: lambda a: T0 + T1 * a, mass_flow_of: lambda a: mu0 + mu1 * a,
              C_N_of: lambda a: S.C_N_alpha + S.dC_N_dMa * a, C_M_of: lambda a: S.C_M_alpha + S.dC_M_dMa * a,
              C_D_of: lambda a: S.C_D + S.dC_D_dMa * a}
    states = tuple(sp.Symbol(n, real=True) for n in GENERATOR_STATES)
    rename = dict(zip(time_form.states, states))
    rhs = []
    for expr in time_form.rhs:
        expr = expr.replace(lambda n: isinstance(n, sp.Function) and n.func in pieces,
                            lambda n: pieces[n.func](n.args[0]))
        rhs.append((expr.subs(rename, simultaneous=True) / omega_s).subs(t, (tau - 1) / omega_s))
    named = {**{n: getattr(S, n) for n in (*PARAMETERS, "dC_N_dMa", "dC_M_dMa", "dC_D_dMa")},
             "T0": T0, "T1": T1, "mu0": mu0, "mu1": mu1, "omega_s": omega_s}
    parameters = tuple(named[n] for n in GENERATOR_PARAMETERS)
    return GeneratorSystem("full", tau, states, parameters, tuple(rhs), tau)
