"""The rolling rocket: two-plane linear equations derived from the same forces as (1)-(3).

The report's plane is the real axis of a complex plane normal to the launch direction x: the lateral
displacement is ζ = y + i z and the yaw angle θ̃ = θ + i θ_z (θ turns the nose toward +y as in the report,
θ_z toward +z), both in the inertial (non-rolling) axes of the report.  The rocket rolls about its axis
at Ω(t) (positive from +y toward +z); its roll angle φ(t) is the direction, from the +y plane toward +z,
of everything fixed in the body:

* the thrust offset εL (its moment TεL, (19), turns the nose toward e^{iφ});
* an optional trim asymmetry: the aerodynamic axis tilted from the thrust axis by the small body-fixed
  angle δ̃ = δ_t + i δ_q (δ_t in the direction of the thrust offset, δ_q 90° ahead in roll).  The lift and
  the static moment are the report's, linear in the angle between the velocity and the *aerodynamic* axis,
  α − δ̃ e^{iφ} (assumption 3).  So the trim gives a lift term as well as the moment ∝ V²δ: a fin
  misalignment or a bent body acts at the fins' centre of pressure, where both come from the same local
  angle of attack.  A pure couple (a moment without a force) would be a different asymmetry: it differs by
  the term K τ² δ̃ e^{iφ} in (15), nothing at K = 0 but not negligible otherwise (at K = .05, τ₁ = 1 without
  roll the trim gives y/x = 1.17 δ̃ against 2.04 δ̃ for a couple; ``tests/test_symbolic_rolling.py``).

The steps, each checked by SymPy:

1. ``rolling_angular_momentum``: the axis e(θ, θ_z), the angular velocity Ω e + e × ė (exact for a unit
   vector fixed in the body), H = I_x Ω e + I e × ė; the axial component of dH/dt is I_x dΩ/dt (a roll
   torque along the axis only changes Ω), the transverse part, to first order, gives the gyroscopic term:
   I θ̈ = M_y − I_x Ω θ̇_z, I θ̈_z = M_z + I_x Ω θ̇.
2. ``rolling_y_equation`` / ``rolling_theta_equation``: the forces of :mod:`rocket_sym.symbolic.forces` in
   each plane (the z plane by axial symmetry), the thrust moment T εL e^{iφ}, the trim; (1) for V.
3. The change of variables of (9)-(13) (:func:`~rocket_sym.symbolic.scaling.to_dimensionless`) with
   z′ = 2πz/λ, Ω = k^(1/4) ω̂ (``roll_rate_dimensionless``, the factor of (25)), dΩ/dt = k^(1/2) â
   (``roll_acceleration_dimensionless``), I_x = σ I (``inertia_ratio``), and K, J, B recognised through
   their definitions (17)-(19) (never retyped).
4. ``rolling_15``, ``rolling_16``, ``rolling_22``: the complex forms, checked term by term against the two
   real planes; (21)-(22) are the planar equations with J → J − iσω̂ and B → (B + τ² δ̃) e^{iφ} (resp.
   B e^{iφ}: in the (22) form the trim's lift and moment cancel).
5. ``roll_angle``: φ = φ₁ + ∫ω̂ dτ = φ₁ + ω̂₁(τ − τ₁) + â(τ − τ₁)²/2 (dφ/dτ = ω̂, dω̂/dτ = â).
6. ``rolling_reduction``: at Ω = 0 (any σ), no trim and φ₁ = 0 the real parts are (21)-(22) exactly and
   the z plane is homogeneous with zero initial values.

:func:`rolling_system` is the real first-order system, registered as ``"rolling"`` in
:data:`rocket_sym.codegen.models.MODELS` (states ``y, ydot, theta, thetadot`` = the real parts, as in the
planar model, ``y_im, ydot_im, theta_im, thetadot_im`` = the imaginary parts z′, ż′, θ_z, θ̇_z, then
``phi`` and ``omega_hat``; parameters K, J, B, â, σ, δ_t, δ_q): with φ and ω̂ as states its right side
needs no launch time.

Assumptions of the report kept: 2 (no drag, damping or Magnus force), 3 (linear aerodynamics), 4, 5, 6, 7;
assumption 1 (planar yaw) is the one dropped.  The roll rate is prescribed (constant roll acceleration: the
roll torque and roll damping are not modelled beyond it).
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp
from sympy.core.function import AppliedUndef

from rocket_sym.symbolic.derived import Derived, Step, solve_unique
from rocket_sym.symbolic.dimensionless import derive_dimensionless, first_order_system
from rocket_sym.symbolic.forces import forces
from rocket_sym.symbolic.initial import derive_initial
from rocket_sym.symbolic.linearise import linearise
from rocket_sym.symbolic.motion import speed
from rocket_sym.symbolic.quantities import (Omega_t, S, omega_tau, phi_t, phi_tau, t, tau, theta_t, theta_tau,
                                            theta_z_t, theta_z_tau, vartheta_tau, y_t, y_tau, z_t, z_tau,
                                            zeta_tau)
from rocket_sym.symbolic.scaling import derive_scaling, to_dimensionless
from rocket_sym.symbolic.system import FirstOrderSystem
from rocket_sym.symbolic.yaw import yaw_wavelength

__all__ = ["derive_rolling", "rolling_system", "ROLLING_ORDER", "SECTION", "MODEL_NAME"]

MODEL_NAME = "rolling"
"""The model's registration name (:data:`rocket_sym.codegen.models.MODELS`)."""

SECTION = "The rolling rocket (two planes)"

ROLLING_ORDER = (
    "rolling_angular_momentum", "rolling_y_equation", "rolling_theta_equation",
    "roll_rate_dimensionless", "roll_acceleration_dimensionless", "inertia_ratio",
    "rolling_15", "rolling_16", "rolling_22", "roll_angle", "rolling_reduction",
)
"""Ids of :func:`derive_rolling`, in order."""

_I = sp.I


def _plane_z(expr):
    """The same expression in the z plane (axial symmetry: θ → θ_z, y → z)."""
    return expr.subs({theta_t: theta_z_t, y_t: z_t}, simultaneous=True)


def _linear_in_angles(expr):
    """First order in θ, θ_z and their derivatives (Ω is not small)."""
    nodes = {}
    for f in (theta_t, theta_z_t):
        for order in (2, 1):
            nodes[sp.diff(f, t, order)] = sp.Dummy()
        nodes[f] = sp.Dummy()
    small = list(nodes.values())
    linear = linearise(expr.xreplace(nodes), small)
    return sp.expand(linear.xreplace({v: k for k, v in nodes.items()}))


def _solve_linear(equation, target):
    """Solve an equation linear in ``target`` (a derivative): no ``solve``, whose trigonometric
    simplification of the roll terms costs tens of seconds."""
    dummy = sp.Dummy("target")
    residual = sp.expand((equation.lhs - equation.rhs).xreplace({target: dummy}))
    slope = sp.diff(residual, dummy)
    if slope == 0 or sp.diff(slope, dummy) != 0:
        raise ArithmeticError(f"not linear in {target}: {equation}")
    return sp.expand(-residual.subs(dummy, 0) / slope)


def _check_zero(expr, what):
    if sp.simplify(sp.expand(expr)) != 0:
        raise ArithmeticError(f"{what}: residual {expr}")


def _angular_momentum() -> tuple[Derived, sp.Expr, sp.Expr]:
    """Euler's equations of the axisymmetric rolling body, linearised: returns the record and Γ_y-plane,
    Γ_z-plane (the moments that turn the nose toward +y and +z, as functions of the motion)."""
    th, thz, Omega = theta_t, theta_z_t, Omega_t
    e = sp.Matrix([sp.cos(th) * sp.cos(thz), sp.sin(th) * sp.cos(thz), sp.sin(thz)])
    if sp.simplify(e.dot(e)) != 1:
        raise ArithmeticError("axis direction is not a unit vector")
    edot = e.diff(t)
    H = S.I_x * Omega * e + S.I * e.cross(edot)
    dH = H.diff(t)
    axial = sp.simplify(e.dot(dH))
    if sp.simplify(axial - S.I_x * sp.diff(Omega, t)) != 0:
        raise ArithmeticError(f"axial component of dH/dt is {axial}, not I_x dΩ/dt")
    transverse = dH - axial * e
    # The moment that turns the nose toward +y is about +z; toward +z, about −y.
    toward_y = _linear_in_angles(transverse[2])
    toward_z = _linear_in_angles(-transverse[1])
    gyro_y = sp.expand(toward_y - S.I * sp.diff(th, t, 2))
    gyro_z = sp.expand(toward_z - S.I * sp.diff(thz, t, 2))
    if sp.expand(gyro_y - S.I_x * Omega * sp.diff(thz, t)) != 0 or \
            sp.expand(gyro_z + S.I_x * Omega * sp.diff(th, t)) != 0:
        raise ArithmeticError(f"gyroscopic terms {gyro_y}, {gyro_z}")
    record = Derived(
        "rolling_angular_momentum", "Angular momentum of the rolling rocket (gyroscopic term)",
        sp.Eq(sp.Matrix([toward_y, toward_z]), sp.Matrix([S.M_y, S.M_z]), evaluate=False),
        sp.diff(th, t, 2),
        (Step("axis direction from the two yaw angles", sp.Eq(sp.Symbol(r"\mathbf{e}"), e, evaluate=False)),
         Step("angular momentum: roll Ω about the axis (inertia I_x), transverse rate e × ė (inertia I)",
              sp.Eq(sp.Symbol(r"\mathbf{H}"), H.applyfunc(_linear_in_angles), evaluate=False)),
         Step("axial component of dH/dt: a roll torque along the axis only changes Ω",
              sp.Eq(sp.Symbol(r"\mathbf{e}\cdot\dot{\mathbf{H}}"), axial)),
         Step("transverse dH/dt to first order: the moments toward +y (about +z) and +z (about −y)",
              sp.Eq(sp.Matrix([toward_y, toward_z]), sp.Matrix([S.M_y, S.M_z]), evaluate=False))),
        SECTION)
    return record, toward_y, toward_z


def _dimensional() -> tuple[dict[str, Derived], dict]:
    f = forces()
    record, euler_y, euler_z = _angular_momentum()
    per_alpha_moment = sp.simplify(f.static_moment / f.alpha)
    per_alpha_lift = sp.simplify(f.lift / f.alpha)
    trim = sp.expand_complex((S.delta_t + _I * S.delta_q) * sp.exp(_I * phi_t))
    trim_y, trim_z = sp.re(trim), sp.im(trim)
    offset = sp.expand_complex(f.thrust_offset_moment * sp.exp(_I * phi_t))
    offset_y, offset_z = sp.re(offset), sp.im(offset)
    alpha_y, alpha_z = f.alpha, _plane_z(f.alpha)
    moment_y = per_alpha_moment * (alpha_y - trim_y) + f.jet_damping_moment + offset_y
    moment_z = per_alpha_moment * (alpha_z - trim_z) + _plane_z(f.jet_damping_moment) + offset_z
    newton_y = f.thrust_y + per_alpha_lift * (alpha_y - trim_y)
    newton_z = _plane_z(f.thrust_y) + per_alpha_lift * (alpha_z - trim_z)
    y_eq = sp.Eq(S.M * sp.Matrix([sp.diff(y_t, t, 2), sp.diff(z_t, t, 2)]), sp.Matrix([newton_y, newton_z]),
                 evaluate=False)
    theta_eq = sp.Eq(sp.Matrix([euler_y, euler_z]), sp.Matrix([moment_y, moment_z]), evaluate=False)
    out = {record.id: record}
    out["rolling_y_equation"] = Derived(
        "rolling_y_equation", "y- and z-equations of the rolling rocket", y_eq, sp.diff(y_t, t, 2),
        (Step("the aerodynamic axis tilted by the body-fixed trim δ̃ e^{iφ}: in the y and z planes",
              sp.Eq(sp.Matrix([sp.Symbol(r"\delta_y"), sp.Symbol(r"\delta_z")]), sp.Matrix([trim_y, trim_z]),
                    evaluate=False)),
         Step("(2) in each plane: thrust along the body axis, lift of the angle α − δ to the aerodynamic "
              "axis (the z plane by axial symmetry)", y_eq)),
        SECTION)
    out["rolling_theta_equation"] = Derived(
        "rolling_theta_equation", "θ- and θ_z-equations of the rolling rocket", theta_eq, sp.diff(theta_t, t, 2),
        (Step("the thrust moment TεL fixed in the body turns the nose toward e^{iφ}",
              sp.Eq(sp.Matrix([sp.Symbol("M_{Ty}"), sp.Symbol("M_{Tz}")]), sp.Matrix([offset_y, offset_z]),
                    evaluate=False)),
         Step("(3) in each plane with the gyroscopic term of the angular momentum: static moment of α − δ, "
              "jet damping, thrust moment", theta_eq)),
        SECTION)
    equations = {"newton": (newton_y / S.M, newton_z / S.M), "euler": (euler_y, euler_z),
                 "moments": (moment_y, moment_z)}
    return out, equations


def _scale() -> dict:
    c = S.k ** sp.Rational(1, 4)
    unit = S.lambda_ / (2 * sp.pi)
    return {z_t: (z_tau.func, unit), theta_z_t: (theta_z_tau.func, 1), phi_t: (phi_tau.func, 1),
            Omega_t: (omega_tau.func, c)}


@lru_cache(maxsize=None)
def _derive() -> tuple[dict[str, Derived], FirstOrderSystem]:
    out, eqs = _dimensional()
    scaling = derive_scaling()
    k_lambda = scaling["8"].equation.rhs
    V = speed()
    extra = _scale()

    # Dimensionless groups: the roll rate and acceleration by the change of variables, I_x by σ.
    roll_rate = sp.Eq(S.omega_hat, S.Omega * S.k ** sp.Rational(-1, 4))
    physical = sp.simplify(roll_rate.rhs.subs(S.k, k_lambda))
    factor25 = sp.diff(derive_initial()["25"].equation.rhs, S.thetadot_t1)
    if sp.simplify(physical / S.Omega - factor25) != 0:
        raise ArithmeticError("ω̂ = Ω k^(-1/4) is not Ω times the factor of (25)")
    phi_eq = to_dimensionless(sp.Eq(sp.diff(phi_t, t), Omega_t), extra)
    omega_eq = to_dimensionless(sp.Eq(sp.diff(Omega_t, t), S.Omega_dot), extra)
    dphi = sp.diff(phi_tau, tau)
    domega = sp.diff(omega_tau, tau)
    dphi_value = solve_unique(phi_eq, dphi)
    domega_value = solve_unique(omega_eq, domega)
    a_definition = sp.Eq(S.a_Omega, domega_value)
    out["roll_rate_dimensionless"] = Derived(
        "roll_rate_dimensionless", "Dimensionless roll rate", sp.Eq(S.omega_hat, physical), S.omega_hat,
        (Step("Ω(t) = k^(1/4) ω̂(τ) with τ = k^(1/4) t (9): dφ/dt = Ω becomes", phi_eq),
         Step("dφ/dτ = ω̂", sp.Eq(dphi, dphi_value)),
         Step("ω̂ = Ω k^(-1/4)", roll_rate),
         Step("k from (8): the same factor as θ̇₁ of (25)", sp.Eq(S.omega_hat, physical))),
        SECTION)
    a_physical = sp.simplify(a_definition.rhs.subs(S.k, k_lambda))
    out["roll_acceleration_dimensionless"] = Derived(
        "roll_acceleration_dimensionless", "Dimensionless roll acceleration (per unit τ²)",
        sp.Eq(S.a_Omega, a_physical), S.a_Omega,
        (Step("dΩ/dt = Ω̇ (constant) in τ", omega_eq),
         Step("dω̂/dτ = Ω̇ k^(-1/2), called â", a_definition),
         Step("k from (8)", sp.Eq(S.a_Omega, a_physical))),
        SECTION)
    out["inertia_ratio"] = Derived(
        "inertia_ratio", "Axial-to-transverse inertia ratio", sp.Eq(S.sigma, S.I_x / S.I), S.sigma,
        (Step("I_x/I appears in the gyroscopic term divided by I", sp.Eq(S.sigma, S.I_x / S.I)),), SECTION)

    # The change of variables in the four plane equations.
    second = {"y": sp.diff(y_tau, tau, 2), "z": sp.diff(z_tau, tau, 2),
              "theta": sp.diff(theta_tau, tau, 2), "theta_z": sp.diff(theta_z_tau, tau, 2)}
    K_lambda = scaling["17"].steps[0].expr.rhs
    J_lambda, B_lambda = scaling["18"].equation.rhs, scaling["19"].equation.rhs
    by_parameter = {
        S.C_N_alpha: solve_unique(sp.Eq(S.K, K_lambda), S.C_N_alpha),
        S.mu: solve_unique(sp.Eq(S.J, J_lambda), S.mu),
        S.epsilon: solve_unique(sp.Eq(S.B, B_lambda), S.epsilon),
        S.I_x: solve_unique(out["inertia_ratio"].equation, S.I_x),
        S.Omega_dot: solve_unique(a_definition, S.Omega_dot),
    }

    C_M_alpha = solve_unique(sp.Eq(S.lambda_, yaw_wavelength()), S.C_M_alpha)

    def dimensionless(lhs, rhs, target):
        eq = to_dimensionless(sp.Eq(lhs, rhs.subs(S.V, V)), extra)
        solved = _solve_linear(eq, target)
        # With positive symbols the roots split and the products cancel on expansion (no simplify).
        return sp.expand(sp.expand(solved.subs(by_parameter)).subs(S.k, k_lambda).subs(S.C_M_alpha, C_M_alpha))

    newton_y, newton_z = eqs["newton"]
    euler_y, euler_z = eqs["euler"]
    moment_y, moment_z = eqs["moments"]
    y_acc = dimensionless(sp.diff(y_t, t, 2), newton_y, second["y"])
    z_acc = dimensionless(sp.diff(z_t, t, 2), newton_z, second["z"])
    # Euler: I θ̈ + (gyroscopic) = moments, divided by I.
    theta_acc = dimensionless(euler_y / S.I, moment_y / S.I, second["theta"])
    theta_z_acc = dimensionless(euler_z / S.I, moment_z / S.I, second["theta_z"])
    allowed = {S.K, S.J, S.B, S.sigma, S.delta_t, S.delta_q, tau}
    for name, expr in (("y", y_acc), ("z", z_acc), ("θ", theta_acc), ("θ_z", theta_z_acc)):
        stray = expr.free_symbols - allowed
        if stray:
            raise ArithmeticError(f"rolling {name}-equation still depends on {stray}")

    # The complex forms: the planar (15), (21), (22) with the new terms, checked against the two planes.
    planar = derive_scaling()["15"].equation, derive_dimensionless()["21"].equation, \
        derive_dimensionless()["22"].equation
    to_complex = {theta_tau: vartheta_tau, y_tau: zeta_tau}
    rolled_B = S.B * sp.exp(_I * phi_tau)
    trim = (S.delta_t + _I * S.delta_q) * sp.exp(_I * phi_tau)
    gyro_J = S.J - _I * S.sigma * omega_tau

    def complex_form(eq, subs, add=0):
        e = eq.subs(to_complex, simultaneous=True).subs(subs, simultaneous=True)
        return sp.Eq(e.lhs, e.rhs + add)

    c15 = complex_form(planar[0], {}, -S.K * tau**2 * trim)
    c21 = complex_form(planar[1], {S.J: gyro_J, S.B: (S.B + tau**2 * (S.delta_t + _I * S.delta_q))
                                   * sp.exp(_I * phi_tau)})
    c22 = complex_form(planar[2], {S.J: gyro_J, S.B: rolled_B})
    split = {vartheta_tau: theta_tau + _I * theta_z_tau, zeta_tau: y_tau + _I * z_tau}
    real_nodes = {}
    for f in (y_tau, z_tau, theta_tau, theta_z_tau, phi_tau, omega_tau):
        for order in (2, 1):
            real_nodes[sp.diff(f, tau, order)] = sp.Dummy(real=True)
        real_nodes[f] = sp.Dummy(real=True)

    def parts(eq):
        residual = (eq.lhs - eq.rhs).subs(split).doit().xreplace(real_nodes)
        residual = sp.expand_complex(sp.expand(residual))
        return sp.re(residual), sp.im(residual)

    def plane(target, value):
        return sp.expand(sp.expand(target - value).xreplace(real_nodes))

    # Each complex equation: its real and imaginary parts are the two planes' equations (checked), and
    # its record shows those two, then the complex form.
    for key, title, eq, number, unknown, planes, words in (
            ("rolling_15", "Complex y-equation (15) of the rolling rocket", c15, "15", zeta_tau,
             (("y", y_acc, "the y and z equations divided by M, V = Tt/M, τ = k^(1/4)t, z′ = 2πz/λ, K from (17): "
                           "y plane"), ("z", z_acc, "z plane")),
             "ζ = y′ + i z′, θ̃ = θ + iθ_z: (15) with the trim's lift −Kτ² δ̃ e^{iφ} (checked against both planes)"),
            ("rolling_16", "Complex θ-equation (21) of the rolling rocket", c21, "21", vartheta_tau,
             (("theta", theta_acc, "the θ and θ_z equations divided by I, in τ; J, B from (18), (19), I_x = σI, "
                                   "Ω = k^(1/4)ω̂: θ plane"), ("theta_z", theta_z_acc, "θ_z plane")),
             "complex: (21) with J → J − iσω̂ (gyroscopic) and B → (B + τ²δ̃) e^{iφ} (rolling thrust moment and "
             "trim moment; checked against both planes)")):
        for part, (name, acceleration, _) in zip(parts(eq), planes):  # real part: the first plane
            _check_zero(part - plane(second[name], acceleration), f"complex ({number}), {name} plane")
        out[key] = Derived(key, title, eq, sp.diff(unknown, tau, 2),
                           (*(Step(step, sp.Eq(second[name], acceleration)) for name, acceleration, step in planes),
                            Step(words, eq)), SECTION)
    # (22) from (15) and (21), as for the planar equations: τ dζ/dτ from (21) into (15).
    zeta_dot = sp.diff(zeta_tau, tau)
    from_21 = _solve_linear(c21, zeta_dot)
    substituted = sp.expand(c15.rhs.subs(zeta_dot, from_21))
    _check_zero(substituted - sp.expand(c22.rhs), "complex (22) from (15) and (21)")
    out["rolling_22"] = Derived(
        "rolling_22", "Complex y-equation (22) of the rolling rocket", c22, sp.diff(zeta_tau, tau, 2),
        (Step("τ dζ/dτ from the complex (21)", sp.Eq(tau * zeta_dot, sp.expand(tau * from_21))),
         Step("substitute in the complex (15): the trim's lift and moment cancel", sp.Eq(c22.lhs, substituted)),
         Step("collect: (22) with J → J − iσω̂ and B → B e^{iφ}", c22)),
        SECTION)

    # The roll angle along the flight.
    s = sp.Symbol("s", positive=True)
    omega_of_tau = S.omega_hat_1 + sp.integrate(domega_value.subs(by_parameter).subs(S.k, k_lambda)
                                                .subs(tau, s), (s, S.tau1, tau))
    omega_of_tau = sp.simplify(omega_of_tau)
    phi_of_tau = sp.expand(S.phi1 + sp.integrate(omega_of_tau.subs(tau, s), (s, S.tau1, tau)))
    flown = tau - S.tau1
    arranged = S.phi1 + S.omega_hat_1 * flown + S.a_Omega * flown**2 / 2
    _check_zero(phi_of_tau - arranged, "roll angle")
    phi_of_tau = arranged
    out["roll_angle"] = Derived(
        "roll_angle", "Roll angle along the flight", sp.Eq(phi_tau, phi_of_tau), phi_tau,
        (Step("dω̂/dτ = â from ω̂(τ₁) = ω̂₁", sp.Eq(omega_tau, omega_of_tau)),
         Step("φ = φ₁ + ∫ω̂ dτ from τ₁ (φ₁: the roll phase at launch)", sp.Eq(phi_tau, phi_of_tau))),
        SECTION)

    # The real first-order system.
    planar_system = first_order_system()
    y, yd, th, thd = planar_system.states
    # The z plane is the imaginary part: y_im = Im ζ = z′ (the generator reserves the name z).
    z, zd, thz, thzd = sp.symbols("y_im ydot_im theta_im thetadot_im", real=True)
    phi, omega = S.phi, S.omega_hat
    as_states = {sp.diff(y_tau, tau): yd, y_tau: y, sp.diff(z_tau, tau): zd, z_tau: z,
                 sp.diff(theta_tau, tau): thd, theta_tau: th, sp.diff(theta_z_tau, tau): thzd,
                 theta_z_tau: thz, phi_tau: phi, omega_tau: omega}

    def state_form(expr):
        return sp.expand(expr.xreplace(as_states))

    rhs = (yd, state_form(y_acc), thd, state_form(theta_acc), zd, state_form(z_acc), thzd,
           state_form(theta_z_acc), state_form(dphi_value), state_form(domega_value.subs(by_parameter)))
    states = (y, yd, th, thd, z, zd, thz, thzd, phi, omega)
    for expr in rhs:
        if expr.atoms(AppliedUndef, sp.Derivative) or expr.has(S.k):
            raise ArithmeticError(f"rolling right-hand side not in the states: {expr}")
    system = FirstOrderSystem(MODEL_NAME, tau, states,
                              (S.K, S.J, S.B, S.a_Omega, S.sigma, S.delta_t, S.delta_q), rhs, planar_system.x)

    # Ω = 0: the real parts are (21)-(22) exactly.
    no_roll = {S.a_Omega: 0, S.delta_t: 0, S.delta_q: 0, omega: 0, phi: 0}
    reduced = tuple(sp.expand(e.subs(no_roll)) for e in rhs[:4])
    if any(sp.expand(a - b) != 0 for a, b in zip(reduced, planar_system.rhs)):
        raise ArithmeticError(f"rolling system at Ω = 0 is not (21)-(22): {reduced} vs {planar_system.rhs}")
    z_block = [sp.expand(e.subs(no_roll)) for e in rhs[4:8]]
    if any(e.subs({y: 0, yd: 0, th: 0, thd: 0}) != e for e in z_block) or \
            any(e.subs({z: 0, zd: 0, thz: 0, thzd: 0}) != 0 for e in z_block):
        raise ArithmeticError("at Ω = 0 the z plane does not decouple homogeneously")
    real_21 = sp.Eq(c21.lhs, c21.rhs).subs({omega_tau: 0, phi_tau: 0, S.delta_t: 0, S.delta_q: 0})
    real_22 = sp.Eq(c22.lhs, c22.rhs).subs({omega_tau: 0, phi_tau: 0})
    back = {vartheta_tau: theta_tau, zeta_tau: y_tau}
    if real_21.subs(back) != planar[1] or real_22.subs(back) != planar[2]:
        raise ArithmeticError("complex (21)-(22) at Ω = 0 do not reduce to (21)-(22)")
    out["rolling_reduction"] = Derived(
        "rolling_reduction", "No roll: the report's (21)-(22)",
        sp.Eq(sp.Matrix([real_21.lhs, real_22.lhs]).subs(back), sp.Matrix([real_21.rhs, real_22.rhs]).subs(back),
              evaluate=False),
        sp.Matrix([sp.diff(theta_tau, tau, 2), sp.diff(y_tau, tau, 2)]),
        (Step("ω̂ ≡ 0 (Ω₁ = Ω̇ = 0, any σ), δ̃ = 0, φ₁ = 0 in the complex (21)", real_21),
         Step("and in the complex (22)", real_22),
         Step("the y-plane rows of the first-order system equal those of (21)-(22); the z plane is "
              "homogeneous with z₁ = ż₁ = θ_z₁ = θ̇_z₁ = 0, so ζ = y",
              sp.Eq(sp.Matrix(reduced), sp.Matrix(planar_system.rhs), evaluate=False))),
        SECTION)
    return {key: out[key] for key in ROLLING_ORDER}, system


def derive_rolling() -> dict[str, Derived]:
    """The rolling rocket's derivation as :class:`Derived` records, keyed by :data:`ROLLING_ORDER`.

    Examples
    --------
    >>> from rocket_sym.symbolic.rolling import derive_rolling
    >>> derive_rolling()["roll_angle"].equation.rhs
    a_Omega*(tau - tau1)**2/2 + omega_hat_1*(tau - tau1) + phi1
    """
    return dict(_derive()[0])


def rolling_system() -> FirstOrderSystem:
    """The rolling rocket as a real first-order system d/dτ(state) = rhs(τ, state; parameters).

    Returns
    -------
    FirstOrderSystem
        Named ``"rolling"``; states ``y, ydot, theta, thetadot, y_im, ydot_im, theta_im, thetadot_im, phi,
        omega_hat`` (real and imaginary parts of ζ, ζ′, θ̃, θ̃′, then φ and ω̂); parameters
        ``K, J, B, a_Omega, sigma, delta_t, delta_q``.

    Examples
    --------
    >>> from rocket_sym.symbolic.rolling import rolling_system
    >>> system = rolling_system()
    >>> [str(s) for s in system.parameters]
    ['K', 'J', 'B', 'a_Omega', 'sigma', 'delta_t', 'delta_q']
    >>> system.rhs[8], system.rhs[9]
    (omega_hat, a_Omega)
    """
    return _derive()[1]
