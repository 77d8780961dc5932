"""Every quantity of NOL BRR 103, declared once.

Each :class:`Quantity` carries its SymPy symbol, the report's notation, LaTeX, its SI dimension
(a ``sympy.physics.units`` :class:`~sympy.physics.units.Dimension`), a description and where the
report introduces it.  Everything else in :mod:`rocket_sym` refers to these objects; nothing
re-declares a symbol.

Angles (θ, α, ε, θ_F, …) and aerodynamic coefficients are declared with ``Dimension(1)`` rather than
SI's ``angle``: SI treats angle as a base dimension, which would make ``T θ`` (thrust times an angle)
incommensurable with ``M d²y/dt²`` in equation (2).

Physical magnitudes are ``positive=True`` so that roots of products simplify; signed quantities
(θ, y, ε, B, …) are ``real=True``.

Examples
--------
>>> from rocket_sym.symbolic.quantities import Q
>>> Q.lambda_.notation
'λ'
>>> str(Q.k.dimension)
'Dimension(time**(-4))'
"""

from __future__ import annotations

from dataclasses import dataclass
from types import SimpleNamespace

import sympy as sp
from sympy.physics.units import Dimension, length, mass, temperature, time
from sympy.printing.latex import LatexPrinter

__all__ = [
    "Quantity",
    "QUANTITIES",
    "Q",
    "S",
    "DIMENSIONLESS",
    "t",
    "tau",
    "x_t",
    "y_t",
    "theta_t",
    "x_tau",
    "y_tau",
    "theta_tau",
    "z_t",
    "theta_z_t",
    "phi_t",
    "Omega_t",
    "z_tau",
    "theta_z_tau",
    "phi_tau",
    "omega_tau",
    "zeta_tau",
    "vartheta_tau",
    "FUNCTION_DIMENSIONS",
    "VARIABLE_DIMENSIONS",
    "symbol_dimensions",
    "latex",
]

DIMENSIONLESS = Dimension(1)
force = mass * length / time**2


@dataclass(frozen=True)
class Quantity:
    """One quantity of the report.

    Parameters
    ----------
    name : str
        Python identifier used throughout rocket-sym (``"C_N_alpha"``, ``"tau1"``).
    symbol : sympy.Symbol
        The SymPy symbol (with assumptions) that stands for the quantity.
    notation : str
        The report's notation in Unicode (``"C_Nα"``).
    latex : str
        LaTeX for rendering.
    dimension : sympy.physics.units.Dimension
        SI dimension; ``Dimension(1)`` for dimensionless quantities and angles.
    description : str
        What the quantity is, in the report's words where possible.
    introduced : str
        Where the report introduces it (``"List of symbols"``, ``"eq. (17)"``).
    """

    name: str
    symbol: sp.Symbol
    notation: str
    latex: str
    dimension: Dimension
    description: str
    introduced: str

    @property
    def is_dimensionless(self) -> bool:
        """True when the quantity has dimension 1."""
        return self.dimension == DIMENSIONLESS


def _q(name, notation, latex, dimension, description, introduced, *, sign="positive"):
    assumptions = {"positive": True} if sign == "positive" else {"real": True}
    return Quantity(
        name=name,
        symbol=sp.Symbol(name, **assumptions),
        notation=notation,
        latex=latex,
        dimension=dimension,
        description=description,
        introduced=introduced,
    )


LOS = "List of symbols"
ROLLING = "The rolling rocket (rocket_sym.symbolic.rolling)"

_DECLARED = [
    # --- the rocket and its flight (list of symbols, p. iv-v) ---
    _q("T", "T", "T", force, "thrust force (constant)", LOS),
    _q("epsilon", "ε", r"\epsilon", DIMENSIONLESS,
       "ratio of the moment arm of the thrust about the centre of mass to the length of the rocket",
       LOS, sign="real"),
    _q("L", "L", "L", length, "length of the rocket", LOS),
    _q("C_M_alpha", "C_Mα", r"C_{M_\alpha}", DIMENSIONLESS,
       "aerodynamic moment coefficient per radian angle of attack (positive = statically stable)", LOS),
    _q("C_N_alpha", "C_Nα", r"C_{N_\alpha}", DIMENSIONLESS,
       "aerodynamic lift coefficient per radian angle of attack", LOS),
    _q("rho_a", "ρ_a", r"\rho_a", mass / length**3, "air density", LOS),
    _q("V", "V", "V", length / time, "flight speed of the rocket", LOS),
    _q("A", "A", "A", length**2, "reference area for aerodynamic forces", LOS),
    _q("D", "D", "D", length, "reference moment arm for aerodynamic moments (diameter)", LOS),
    _q("alpha", "α", r"\alpha", DIMENSIONLESS,
       "angle of attack, from the velocity vector to the rocket's axis, radians", LOS, sign="real"),
    _q("R", "R", "R", length,
       "distance of a propellant element dm from the centre of mass (jet damping)", "The forces acting"),
    _q("R_e", "R_e", "R_e", length,
       "distance from the centre of mass back to where the nozzle stops guiding the gas flow", LOS),
    _q("R_B", "R_B", "R_B", length,
       "radius of gyration of the burning surface about the centre of mass", LOS),
    _q("r_e", "r_e", "r_e", length, "jet-damping radius, r_e² = R_e² − R_B²", LOS),
    _q("mu", "μ", r"\mu", mass / time, "mass flow rate through the nozzle", LOS),
    _q("M", "M", "M", mass, "mass of the rocket", LOS),
    _q("I", "I", "I", mass * length**2,
       "moment of inertia about a transverse axis through the centre of mass", LOS),
    _q("lambda_", "λ", r"\lambda", length, "yaw wavelength", "eq. (5)"),
    _q("omega", "ω", r"\omega", time**-1,
       "yaw angular frequency [C_Mα ρ_a V² A D/(2I)]^(1/2) of the frozen-coefficient eq. (4)", "eq. (4)"),
    _q("k", "k", "k", time**-4, "substitution (2πT/(λM))², eq. (8)", "eq. (8)"),
    _q("K", "K", "K", DIMENSIONLESS, "coupling parameter between the y and θ equations", "eq. (17)"),
    _q("J", "J", "J", DIMENSIONLESS, "jet damping parameter", "eq. (18)"),
    _q("B", "B", "B", DIMENSIONLESS, "thrust moment bias parameter", "eq. (19)", sign="real"),
    _q("Omega", "Ω", r"\Omega", time**-1, "rolling angular velocity about the longitudinal axis", LOS),
    # --- the forces and moments of "The forces acting" ---
    _q("N", "N", "N", force, "aerodynamic lift (normal force), y-component", "The forces acting",
       sign="real"),
    _q("T_y", "T_y", "T_y", force, "y-component of the thrust", "The forces acting", sign="real"),
    _q("M_alpha", "M_α", r"M_\alpha", force * length, "static aerodynamic moment",
       "The forces acting", sign="real"),
    _q("M_J", "M_J", "M_J", force * length, "jet-damping moment", "The forces acting", sign="real"),
    _q("M_T", "M_T", "M_T", force * length, "thrust-offset moment TεL", "The forces acting",
       sign="real"),
    # --- initial conditions (subscript 1) ---
    _q("V_1", "V₁", "V_1", length / time, "launching speed of the rocket", "eq. (24)"),
    _q("t_1", "t₁", "t_1", time, "time of launch (V = V₁)", "eq. (23)"),
    _q("tau1", "τ₁", r"\tau_1", DIMENSIONLESS, "dimensionless time at launch", "eq. (24)"),
    _q("theta1", "θ₁", r"\theta_1", DIMENSIONLESS, "initial yaw angle, radians", "eq. (26)", sign="real"),
    _q("thetadot1", "θ̇₁", r"\dot{\theta}_1", DIMENSIONLESS,
       "initial dimensionless yaw rate dθ/dτ", "eq. (25)", sign="real"),
    _q("y1", "y₁", "y_1", DIMENSIONLESS, "initial lateral displacement, units of λ/2π", "eq. (26)",
       sign="real"),
    _q("ydot1", "ẏ₁", r"\dot{y}_1", DIMENSIONLESS, "initial dimensionless lateral velocity dy/dτ",
       "eq. (26)", sign="real"),
    _q("thetadot_t1", "(dθ/dt)₁", r"\left.\frac{d\theta}{dt}\right|_1", time**-1,
       "initial physical yaw rate", "eq. (25)", sign="real"),
    _q("ydot_t1", "(dy/dt)₁", r"\left.\frac{dy}{dt}\right|_1", length / time,
       "initial lateral velocity", "Computations performed", sign="real"),
    # --- the aircraft and disturbances (list of symbols, p. vi; eqs. (31)-(43)) ---
    _q("m_mils", "m", "m", DIMENSIONLESS, "dispersion in mils", LOS, sign="real"),
    _q("alpha_A", "α_A", r"\alpha_A", DIMENSIONLESS, "angle of attack of the airplane, radians", LOS),
    _q("Delta_alpha_A", "Δα_A", r"\Delta\alpha_A", DIMENSIONLESS,
       "variation in the airplane's angle of attack from a standard angle, radians", LOS, sign="real"),
    _q("W", "W", "W", force, "gross weight of the attacking aircraft", LOS),
    _q("W_prime", "W′", "W'", force, "effective weight W(cos δ + a/g)", "eq. (33)"),
    _q("delta", "δ", r"\delta", DIMENSIONLESS, "dive angle of the attacking aircraft", LOS, sign="real"),
    _q("V_A", "V_A", "V_A", length / time, "speed of the airplane", LOS),
    _q("S", "S", "S", length**2, "reference area of the airplane", LOS),
    _q("C_N_alpha_A", "C_Nα_A", r"C_{N_{\alpha_A}}", DIMENSIONLESS,
       "lift coefficient per radian of the airplane", "eq. (32)"),
    _q("a", "a", "a", length / time**2, "acceleration of the airplane", LOS, sign="real"),
    _q("g", "g", "g", length / time**2, "acceleration of gravity", LOS),
    _q("v", "v", "v", length / time, "lateral flow velocity of an atmospheric gust", LOS),
    _q("G", "G", "G", length, "distance through an atmospheric gust", LOS),
    _q("theta_F", "θ_F", r"\theta_F", DIMENSIONLESS, "effective angle of cross flow, radians", "eq. (36)"),
    _q("C", "C", "C", length,
       "distance the rocket must gain on the aircraft to escape the cross flow", "eq. (38)"),
    _q("Delta_t", "Δt", r"\Delta t", time, "time to escape the cross flow", "eq. (38)"),
    _q("y_over_x", "y/x", "y/x", DIMENSIONLESS,
       "lateral drift as a fraction of range at x − x₁ = 36", "Results of computations", sign="real"),
    _q("dW_over_W", "ΔW′/W′", r"\Delta W'/W'", DIMENSIONLESS, "relative variation of W′", "eq. (34)",
       sign="real"),
    _q("drho_over_rho", "Δρ_a/ρ_a", r"\Delta\rho_a/\rho_a", DIMENSIONLESS,
       "relative variation of the air density", "eq. (34)", sign="real"),
    _q("dV_A_over_V_A", "ΔV_A/V_A", r"\Delta V_A/V_A", DIMENSIONLESS,
       "relative variation of the airplane's speed", "eq. (34)", sign="real"),
    _q("dV1_over_V1", "ΔV₁/V₁", r"\Delta V_1/V_1", DIMENSIONLESS,
       "relative uncertainty of the launching speed", "eq. (42)", sign="real"),
    # --- interpretation of results: roll, resonance, weathercocking, cross flow (added for (31)-(43)) ---
    _q("H_T", "H", "H", force * length * time,
       "angular impulse of the thrust moment in the yaw plane", "Off-axis thrust", sign="real"),
    _q("t_ref", "t_r", "t_r", time,
       "time over which the thrust moment acts, against which the roll is compared", "Off-axis thrust"),
    _q("roll_reduction", "R_Ω", r"R_\Omega", DIMENSIONLESS,
       "reduction of the off-axis-thrust error by roll: unrolled over rolled angular impulse",
       "Off-axis thrust"),
    _q("ell", "x − x₁", r"x - x_1", DIMENSIONLESS, "distance flown from launch, units of λ/2π",
       "Computations performed"),
    _q("t_flight", "t − t₁", r"t - t_1", time, "time flown from launch", "Computations performed"),
    _q("psi", "ψ", r"\psi", DIMENSIONLESS,
       "direction of the impact point from the rocket's pointing direction, radians", "eq. (31)",
       sign="real"),
    _q("L_A", "L_A", "L_A", force, "lift of the airplane", "eq. (32)"),
    _q("thetaddot_t1", "(d²θ/dt²)₁", r"\left.\frac{d^2\theta}{dt^2}\right|_1", time**-2,
       "initial yaw acceleration", "eq. (36)", sign="real"),
    _q("deviation_mils", "deviation", r"\text{deviation}", DIMENSIONLESS,
       "deviation (constant sight correction) in mils", "eq. (41)", sign="real"),
    _q("e_V", "d ln(τ₁² y/x)/d ln τ₁", r"\frac{d \ln(\tau_1^2 y/x)}{d \ln \tau_1}", DIMENSIONLESS,
       "elasticity of the cross-flow deviation with respect to the launching speed (slope of figure 13)",
       "eq. (42)", sign="real"),
    # --- the rolling rocket: two planes, roll, gyroscopic coupling, trim (rocket_sym.symbolic.rolling) ---
    _q("I_x", "I_x", "I_x", mass * length**2,
       "moment of inertia about the longitudinal (roll) axis", ROLLING),
    _q("Omega_dot", "Ω̇", r"\dot{\Omega}", time**-2,
       "roll acceleration dΩ/dt, constant (rifled launcher, canted vanes)", ROLLING, sign="real"),
    _q("Omega_1", "Ω₁", r"\Omega_1", time**-1, "roll rate at launch", ROLLING, sign="real"),
    _q("phi", "φ", r"\phi", DIMENSIONLESS,
       "roll angle: direction of the body-fixed thrust offset, from the +y plane toward +z, radians",
       ROLLING, sign="real"),
    _q("phi1", "φ₁", r"\phi_1", DIMENSIONLESS, "roll angle at launch (the roll phase), radians", ROLLING,
       sign="real"),
    _q("omega_hat", "ω̂", r"\hat{\omega}", DIMENSIONLESS, "dimensionless roll rate Ω k^(-1/4) = dφ/dτ",
       ROLLING, sign="real"),
    _q("omega_hat_1", "ω̂₁", r"\hat{\omega}_1", DIMENSIONLESS, "dimensionless roll rate at launch",
       ROLLING, sign="real"),
    _q("a_Omega", "â", r"\hat{a}", DIMENSIONLESS,
       "dimensionless roll acceleration dω̂/dτ = Ω̇ k^(-1/2) (per unit τ²)", ROLLING, sign="real"),
    _q("sigma", "σ", r"\sigma", DIMENSIONLESS, "axial-to-transverse inertia ratio I_x/I", ROLLING),
    _q("delta_t", "δ_t", r"\delta_t", DIMENSIONLESS,
       "trim angle (tilt of the aerodynamic axis from the thrust axis), component in the body direction "
       "of the thrust offset, radians", ROLLING, sign="real"),
    _q("delta_q", "δ_q", r"\delta_q", DIMENSIONLESS,
       "trim angle component 90° ahead of the thrust offset in the direction of roll, radians", ROLLING,
       sign="real"),
    _q("M_y", "M_y", "M_y", force * length, "sum of the moments turning the nose toward +y", ROLLING,
       sign="real"),
    _q("M_z", "M_z", "M_z", force * length, "sum of the moments turning the nose toward +z", ROLLING,
       sign="real"),
    _q("X_roll", "X", "X", DIMENSIONLESS,
       "angular impulse of a rolling moment in units of M_T/Ω (planar component or magnitude)", ROLLING),
    _q("p_X", "p(X)", "p(X)", DIMENSIONLESS, "probability density of X over a random time", ROLLING),
    _q("P_X", "P(X)", "P(X)", DIMENSIONLESS, "probability that the impulse is at most X", ROLLING),
    # --- the fuller planar model (beyond assumptions 2-7; rocket_sym.symbolic.full) ---
    _q("C_D", "C_D", "C_D", DIMENSIONLESS, "drag coefficient (axial force along the flight path)",
       "Conclusions (drag)", sign="real"),
    _q("C_M_q", "C_mq + C_mα̇", r"C_{m_q} + C_{m_{\dot\alpha}}", DIMENSIONLESS,
       "pitch-damping moment coefficient per unit of q D/(2V), negative = damping (aeroballistic sign)",
       "Conclusions (damping)", sign="real"),
    _q("Ma", "Ma", r"\mathrm{Ma}", DIMENSIONLESS, "Mach number V/a", "fuller model"),
    _q("a_s", "a", "a_s", length / time, "speed of sound", "fuller model"),
    _q("gamma", "γ", r"\gamma", DIMENSIONLESS, "flight-path angle from the x-axis, radians", "fuller model",
       sign="real"),
    _q("vx", "ẋ", r"\dot{x}", length / time, "velocity component along x", "fuller model", sign="real"),
    _q("vy", "ẏ", r"\dot{y}", length / time, "velocity component along y", "fuller model", sign="real"),
    _q("q", "q", "q", time**-1, "pitch (yaw-plane) angular velocity dθ/dt", "fuller model", sign="real"),
    _q("m", "m", "m", mass, "mass of the rocket at time t (M at launch)", "fuller model"),
    _q("eta", "η", r"\eta", time / length,
       "mass flow per unit thrust μ/T, the inverse of the effective exhaust velocity", "fuller model",
       sign="real"),
    _q("kappa_I", "κ", r"\kappa", length**2,
       "transverse inertia lost per unit mass of propellant burnt, dI/dm", "fuller model", sign="real"),
    _q("s_m", "s_m", "s_m", DIMENSIONLESS,
       "1 when the mass varies with the propellant burnt, 0 for constant mass (assumption 5)",
       "fuller model", sign="real"),
    _q("t_b", "t_b", "t_b", time, "burning time, from launch to burnout", "fuller model"),
    _q("m_p", "m_p", "m_p", mass, "mass of the propellant burnt from launch to burnout", "fuller model"),
    _q("I_b", "I_b", "I_b", mass * length**2, "transverse inertia at burnout", "fuller model"),
    *(_q(f"dC_{key}_dMa", f"d{name}/dMa", rf"\frac{{d {tex}}}{{d \mathrm{{Ma}}}}", DIMENSIONLESS,
         f"slope of {name} with the Mach number on one segment of a table", "fuller model", sign="real")
      for key, name, tex in (("N", "C_Nα", r"C_{N_\alpha}"), ("M", "C_Mα", r"C_{M_\alpha}"), ("D", "C_D", "C_D"))),
    _q("C_Ma", "C(Ma)", r"C(\mathrm{Ma})", DIMENSIONLESS, "a coefficient (C_Nα, C_Mα or C_D) at the Mach number Ma",
       "fuller model", sign="real"),
    _q("Ma_k", "Ma_k", r"\mathrm{Ma}_k", DIMENSIONLESS, "Mach number of a table's point k", "fuller model"),
    _q("Ma_k1", "Ma_k+1", r"\mathrm{Ma}_{k+1}", DIMENSIONLESS, "Mach number of a table's point k + 1",
       "fuller model"),
    _q("C_k", "C_k", "C_k", DIMENSIONLESS, "a coefficient's value at a table's point k", "fuller model", sign="real"),
    _q("C_k1", "C_k+1", "C_{k+1}", DIMENSIONLESS, "a coefficient's value at a table's point k + 1", "fuller model",
       sign="real"),
    _q("C_0", "C_0", "C_0", DIMENSIONLESS, "a coefficient's segment line extended to Ma = 0", "fuller model",
       sign="real"),
    _q("dC_dMa", "dC/dMa", r"\frac{dC}{d\mathrm{Ma}}", DIMENSIONLESS, "a coefficient's slope on a table's segment",
       "fuller model", sign="real"),
    # --- the standard atmosphere at launch (ISA troposphere and lower stratosphere; symbolic/atmosphere.py) ---
    _q("h_alt", "h_a", "h_a", length, "altitude of the launch above mean sea level", "Atmosphere", sign="real"),
    _q("T_air", "T_a", "T_a", temperature, "air temperature at launch", "Atmosphere"),
    _q("p_air", "p_a", "p_a", mass / (length * time**2), "air pressure at launch", "Atmosphere"),
    _q("T_0", "T_0", "T_0", temperature, "ISA sea-level temperature, 288.15 K", "Atmosphere"),
    _q("p_0", "p_0", "p_0", mass / (length * time**2), "ISA sea-level pressure, 101325 Pa", "Atmosphere"),
    _q("L_T", "L_T", "L_T", temperature / length, "ISA temperature lapse rate of the troposphere, 0.0065 K/m",
       "Atmosphere"),
    _q("R_air", "R_a", "R_a", length**2 / (time**2 * temperature), "specific gas constant of dry air, 287.05287 J/(kg K)",
       "Atmosphere"),
    _q("g_0", "g_0", "g_0", length / time**2, "standard gravity of the ISA, 9.80665 m/s²", "Atmosphere"),
    _q("gamma_air", "γ_a", r"\gamma_a", DIMENSIONLESS, "ratio of specific heats of air, 1.4", "Atmosphere"),
    _q("h_11", "h_11", "h_{11}", length, "ISA tropopause altitude, 11000 m", "Atmosphere"),
    # --- beyond the report: the cross flow and the gust as forcing terms of (21)-(22) (issue 11) ---
    _q("w", "w", "w", length / time,
       "lateral velocity of the air (cross flow or gust) where the rocket is", "Forcing by the air",
       sign="real"),
    _q("w_hat", "ŵ", r"\hat{w}", DIMENSIONLESS,
       "dimensionless lateral air velocity, w in units of (λ/2π) k^(1/4)", "Forcing by the air",
       sign="real"),
    _q("tau_w", "τ_w", r"\tau_w", DIMENSIONLESS,
       "τ at which the rocket leaves the cross flow or the gust", "Forcing by the air"),
    _q("ell_w", "ℓ_w", r"\ell_w", DIMENSIONLESS,
       "distance x − x₁ flown in the cross flow or the gust, units of λ/2π", "Forcing by the air"),
    _q("y_over_x_w", "(y/x)_w", r"(y/x)_w", DIMENSIONLESS,
       "y/(x − x₁) at x − x₁ = 36 for ŵ = 1 over the window", "Forcing by the air", sign="real"),
    # --- alternative inputs of the rocket file (issue 11) ---
    _q("delta_T", "δ_T", r"\delta_T", DIMENSIONLESS,
       "thrust misalignment: angle between the thrust line and the rocket's axis, radians", "Rocket file",
       sign="real"),
    _q("l_N", "l_N", "l_N", length,
       "distance from the centre of mass back to the nozzle exit, where the misaligned thrust acts",
       "Rocket file"),
    _q("h_s", "h", "h", DIMENSIONLESS,
       "static margin: centre of pressure behind the centre of mass, in calibres of D", "Rocket file"),
    # --- burnout (issue 11; t_b, m_p and γ are the fuller model's, above) ---
    _q("tau_b", "τ_b", r"\tau_b", DIMENSIONLESS, "τ at burnout", "Burnout"),
    _q("ell_b", "ℓ_b", r"\ell_b", DIMENSIONLESS, "distance x − x₁ flown to burnout, units of λ/2π", "Burnout"),
    _q("V_b", "V_b", "V_b", length / time, "speed at burnout", "Burnout"),
    _q("f_b", "f_b", "f_b", DIMENSIONLESS, "fraction of the mass burnt by burnout", "Burnout"),
    _q("ydot", "ẏ", r"\dot{y}", DIMENSIONLESS, "dimensionless lateral velocity dy/dτ", "eq. (26)", sign="real"),
    _q("dy_over_x_w_dtau1", "d(y/x)_w/dτ₁", r"\frac{d (y/x)_w}{d\tau_1}", DIMENSIONLESS,
       "slope of (y/x)_w with τ₁ at a fixed window Δτ", "Forcing by the air", sign="real"),
    _q("e_V_w", "e_V,w", r"e_{V,w}", DIMENSIONLESS,
       "elasticity of the windowed cross-flow deviation with respect to the launching speed",
       "Forcing by the air", sign="real"),
]

QUANTITIES: dict[str, Quantity] = {q.name: q for q in _DECLARED}
"""All declared quantities by name."""

Q = SimpleNamespace(**QUANTITIES)
"""Attribute access to :data:`QUANTITIES` (``Q.K``, ``Q.lambda_``)."""

S = SimpleNamespace(**{name: q.symbol for name, q in QUANTITIES.items()})
"""Attribute access to the declared symbols (``S.K``, ``S.lambda_``)."""

# Independent variables and the unknown functions of the equations of motion.
t = sp.Symbol("t", positive=True)
"""Time t, from the instant the (constant-thrust) rocket would have had zero speed (eq. (1))."""
tau = sp.Symbol("tau", positive=True)
"""Dimensionless time τ = k^(1/4) t, eq. (9)."""

x_t = sp.Function("x", real=True)(t)
y_t = sp.Function("y", real=True)(t)
theta_t = sp.Function("theta", real=True)(t)
"""Physical coordinates x(t), y(t) (length) and yaw angle θ(t) (radians)."""

x_tau = sp.Function("xp", real=True)(tau)
y_tau = sp.Function("yp", real=True)(tau)
theta_tau = sp.Function("Theta", real=True)(tau)
"""Dimensionless x′(τ) = 2πx/λ, y′(τ) = 2πy/λ (eqs. (12)-(13)) and θ as a function of τ."""

z_t = sp.Function("z", real=True)(t)
theta_z_t = sp.Function("theta_z", real=True)(t)
phi_t = sp.Function("roll_angle", real=True)(t)
Omega_t = sp.Function("roll_rate", real=True)(t)
"""The rolling rocket's second plane: z(t) (length), yaw angle θ_z(t) toward +z, roll angle φ(t), roll
rate Ω(t) (rad/s)."""

z_tau = sp.Function("zp", real=True)(tau)
theta_z_tau = sp.Function("Theta_z", real=True)(tau)
phi_tau = sp.Function("Phi", real=True)(tau)
omega_tau = sp.Function("omega_r", real=True)(tau)
"""z′(τ) = 2πz/λ, θ_z(τ), φ(τ) and the dimensionless roll rate ω̂(τ) = Ω k^(-1/4)."""

zeta_tau = sp.Function("zeta")(tau)
vartheta_tau = sp.Function("vartheta")(tau)
"""Complex lateral displacement ζ = y′ + i z′ and complex yaw angle θ̃ = θ + i θ_z (inertial frame)."""

FUNCTION_DIMENSIONS: dict[sp.Expr, Dimension] = {
    x_t: length,
    y_t: length,
    theta_t: DIMENSIONLESS,
    x_tau: DIMENSIONLESS,
    y_tau: DIMENSIONLESS,
    theta_tau: DIMENSIONLESS,
    z_t: length,
    theta_z_t: DIMENSIONLESS,
    phi_t: DIMENSIONLESS,
    Omega_t: time**-1,
    z_tau: DIMENSIONLESS,
    theta_z_tau: DIMENSIONLESS,
    phi_tau: DIMENSIONLESS,
    omega_tau: DIMENSIONLESS,
    zeta_tau: DIMENSIONLESS,
    vartheta_tau: DIMENSIONLESS,
}
"""Dimension of each unknown function (its derivatives divide by the variable's dimension)."""

VARIABLE_DIMENSIONS: dict[sp.Symbol, Dimension] = {t: time, tau: DIMENSIONLESS}

LATEX_NAMES: dict[sp.Symbol, str] = {q.symbol: q.latex for q in _DECLARED}
LATEX_NAMES[tau] = r"\tau"

FUNCTION_LATEX: dict[str, str] = {"x": "x", "y": "y", "theta": r"\theta", "xp": "x'", "yp": "y'",
                                  "Theta": r"\theta", "z": "z", "theta_z": r"\theta_z", "roll_angle": r"\phi",
                                  "roll_rate": r"\Omega", "zp": "z'", "Theta_z": r"\theta_z", "Phi": r"\phi",
                                  "omega_r": r"\hat{\omega}", "zeta": r"\zeta", "vartheta": r"\tilde{\theta}"}
"""LaTeX of the unknown functions, by function name."""


class _ReportLatexPrinter(LatexPrinter):
    """LaTeX in the report's notation: declared symbol names and the unknown functions' names."""

    def _print_Function(self, expr, exp=None):
        name = FUNCTION_LATEX.get(expr.func.__name__)
        if name is None:
            return super()._print_Function(expr, exp)
        return name if exp is None else f"{name}^{{{exp}}}"

    def _print_Derivative(self, expr):
        function, *variables = expr.args
        name = FUNCTION_LATEX.get(getattr(function.func, "__name__", ""))
        if name is None:
            return super()._print_Derivative(expr)
        order = sum(n for _, n in variables)
        var = self._print(variables[0][0])
        if order == 1:
            return rf"\frac{{d {name}}}{{d {var}}}"
        return rf"\frac{{d^{{{order}}} {name}}}{{d {var}^{{{order}}}}}"


def symbol_dimensions() -> dict[sp.Symbol, Dimension]:
    """Map every declared symbol (and t, τ) to its dimension.

    Returns
    -------
    dict
        ``{sympy.Symbol: Dimension}`` for all of :data:`QUANTITIES` and the independent variables.
    """
    dims = {q.symbol: q.dimension for q in _DECLARED}
    dims.update(VARIABLE_DIMENSIONS)
    return dims


def latex(expr, names: dict | None = None) -> str:
    """Render a SymPy expression with the report's notation.

    Parameters
    ----------
    expr : sympy.Basic
        Expression or equation built from the declared quantities.
    names : dict, optional
        Extra ``{symbol: LaTeX}`` for symbols not declared here (the printed-only symbols of
        :mod:`derivation`).

    Returns
    -------
    str
        LaTeX, with ``lambda_`` shown as ``\\lambda``, ``C_N_alpha`` as ``C_{N_\\alpha}`` and so on.
    """
    symbol_names = {**LATEX_NAMES, **(names or {})}
    return _ReportLatexPrinter({"symbol_names": symbol_names}).doprint(expr)
