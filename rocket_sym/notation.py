"""Names, order, units, meanings and bounds of the case inputs and of the rocket file's fields.

One SymPy-free table read by every layer that shows or checks them: the API's validation
(:mod:`rocket_sym.numeric.api`, the planar registration's bounds in :mod:`rocket_sym.codegen.models`),
the command line's help (:mod:`rocket_sym.cli`), the generated C's bounds table, comments and README
(:mod:`rocket_sym.codegen.c_solver`) and the rocket-file reader (:mod:`rocket_sym.numeric.rocket`).
Each entry names the SymPy quantity it stands for (:data:`rocket_sym.symbolic.quantities.Q`), and
``tests/test_notation.py`` checks each rocket field's pint dimension against that quantity's dimension.
Imports nothing but the standard library.

Examples
--------
>>> [c.name for c in CASE_INPUTS]
['K', 'J', 'B', 'tau1', 'theta1', 'thetadot1', 'length']
>>> CASE["tau1"].describe()
'dimensionless launch time, eq. (24); 0.1 to 10'
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["CaseInput", "CASE_INPUTS", "CASE_INPUT_NAMES", "CASE", "Field", "ROCKET_FIELDS",
           "LAUNCH_FIELDS", "DISTURBANCE_FIELDS", "AIRCRAFT_FIELDS", "FULL_MODEL_FIELDS", "FIELD_TABLES",
           "FIELD_RELATIONS",
           "PRIMARY_INPUTS",
           "UnitCase", "UNIT_CASES"]


@dataclass(frozen=True)
class CaseInput:
    """One input of the report's dimensionless case (an argument of ``drift_ratio`` and the C solver).

    The rows of :data:`CASE_INPUTS`: :func:`rocket_sym.numeric.api.validate` refuses values against
    ``positive``, ``low`` and ``high`` with their ``why_*`` in the message, and the generated C checks the same
    bounds and prints ``meaning`` in its comments.

    Parameters
    ----------
    name : str
        The argument's name.
    quantity : str
        Name of the SymPy quantity it is (:data:`rocket_sym.symbolic.quantities.Q`).
    unit : str
        Its unit in words (``"1"``, ``"rad"``, ``"lambda/(2 pi)"``).
    meaning : str
        What it is, with its equation (ASCII: it goes into C comments too).
    report_range : str
        The values the report's tables use ("" when it has no grid of them).
    positive : bool
        True when the value must be > 0 (the model has no meaning otherwise).
    why_positive : str
        Why (the message says it).
    low, high : float or None
        The accepted closed range (None: unbounded).
    why_low, why_high : str
        Why values beyond each bound are refused (the message says it).
    """

    name: str
    quantity: str
    unit: str
    meaning: str
    report_range: str
    positive: bool
    why_positive: str
    low: float | None
    high: float | None
    why_low: str
    why_high: str

    def describe(self) -> str:
        """Meaning and accepted range in one line (the C comments and README).

        Returns
        -------
        str

        Examples
        --------
        >>> CASE["K"].describe()
        'coupling parameter, eq. (17); 0 to 2'
        """
        return self.meaning + (f"; {self.range_text()}" if self.range_text() else "")

    def range_text(self) -> str:
        """The accepted range in words (``"0 to 2"``, ``"> 0"``, ``""`` when unbounded).

        Returns
        -------
        str
        """
        if self.low is not None and self.high is not None:
            return f"{self.low:g} to {self.high:g}"
        return "> 0" if self.positive else ""


_ACCURACY = "beyond it the integrator's accuracy is not established (the report's grid reaches K = .20, J = .50)"
_TAU1_ACCURACY = ("outside 0.1 to 10 the integrator's accuracy is not established (docs/numerics.md; the report's "
                  "grid is .5 to 3)")

CASE_INPUTS = (
    CaseInput("K", "K", "1", "coupling parameter, eq. (17)", "0 to .20", False, "", 0.0, 2.0,
              "K of (17) is proportional to the lift slope C_Nα > 0", _ACCURACY),
    CaseInput("J", "J", "1", "jet damping parameter, eq. (18)", "0 to .50", False, "", 0.0, 2.0,
              "J of (18) is proportional to μ r_e² >= 0", _ACCURACY),
    CaseInput("B", "B", "1", "thrust moment bias parameter, eq. (19)", "0 or 1", False, "", None, None, "", ""),
    CaseInput("tau1", "tau1", "1", "dimensionless launch time, eq. (24)", ".5 to 3", True, "the launch time of (24)",
              0.1, 10.0, _TAU1_ACCURACY, _TAU1_ACCURACY),
    CaseInput("theta1", "theta1", "rad", "initial yaw angle", "0 or 1", False, "", None, None, "", ""),
    CaseInput("thetadot1", "thetadot1", "1", "initial dimensionless yaw rate d theta/d tau, eq. (25)", "0 or 1",
              False, "", None, None, "", ""),
    CaseInput("length", "ell", "lambda/(2 pi)", "distance flown x - x1", "36 (5.73 yaw cycles)", True,
              "the distance x - x1 flown", None, None, "", ""),
)
"""The case inputs, in the order of the public API and of the generated C."""

CASE_INPUT_NAMES = tuple(c.name for c in CASE_INPUTS)
"""Their names, in order."""

CASE = {c.name: c for c in CASE_INPUTS}
"""The case inputs by name."""


@dataclass(frozen=True)
class Field:
    """One field of the rocket description file.

    The rows of :data:`FIELD_TABLES`: the reader (:mod:`rocket_sym.numeric.rocket`) refuses a value of
    another ``dimension``, converts it to a float in ``si_unit``, then checks its magnitude, ``sign`` and
    ``limit``; the parse, dimension and sign messages name the field, ``kind`` and ``example``, the
    magnitude and limit messages the field, the range or limit and why.

    Parameters
    ----------
    key : str
        Name in the TOML table.
    symbol : str
        The report's notation.
    quantity : str
        Name of the SymPy quantity it is (:data:`rocket_sym.symbolic.quantities.Q`).
    dimension : str
        pint dimensionality (``"[mass]"``; ``""`` for dimensionless).
    si_unit : str
        Unit of the SI float stored (``"kg"``, ``"1/rad"``, ``"rad"``, ``""``).
    kind : str
        What the quantity is, for messages ("a force").
    example : str
        A valid value, for messages.
    required : bool
        Whether the field must be present.
    sign : str
        ``"positive"``, ``"nonnegative"``, ``"nonpositive"`` or ``"any"``.
    why : str
        Why the sign matters, added to the message when it is wrong.
    limit : float or None
        Hard limit: the largest |value| (in ``si_unit``) for which the report's linear theory, and any model
        of rocket-sym, means anything; beyond it the value is refused, not warned about (the soft limits,
        checks of the report's assumptions that warn with numbers, are :mod:`rocket_sym.numeric.budget`'s).
    why_limit : str
        Why, for the message.
    """

    key: str
    symbol: str
    quantity: str
    dimension: str
    si_unit: str
    kind: str
    example: str
    required: bool
    sign: str
    why: str
    limit: float | None = None
    why_limit: str = ""


def _field(key, symbol, quantity, dimension, si_unit, kind, example, *, required=True, sign="positive", why="",
           limit=None, why_limit=""):
    return Field(key, symbol, quantity, dimension, si_unit, kind, example, required, sign, why, limit, why_limit)


_MISALIGNMENT = dict(limit=0.2, why_limit="a misalignment of 0.2 rad (11°) makes a side force of a fifth of the "
                                          "thrust; every model here is linear in the misalignment, and real ones "
                                          "are below 0.01 rad")
_LARGE_ANGLE = dict(limit=1.0, why_limit="the forces are linear in the angle of attack only for small angles "
                                         "(assumption 3): at 1 rad sin α departs from α by 16 % and the flow "
                                         "has long separated")
_VARIATION = dict(limit=1.0, why_limit="a 1σ relative variation of 100 % makes the quantity negative one round "
                                       "in six; the report's first-order propagation (34)-(42) needs it small")
_DIVE = dict(limit=1.5707963267948966, why_limit="90° is a vertical dive and −90° a vertical climb; beyond them the "
                                                  "aircraft is inverted")


_ANGLE = dict(dimension="", si_unit="rad", kind="an angle (a bare number is radians)")
_RATIO = dict(dimension="", si_unit="", kind="a dimensionless ratio")
_OPTIONAL = dict(required=False, sign="nonnegative")

ROCKET_FIELDS = (
    _field("mass", "M", "M", "[mass]", "kg", "a mass", '"18.5 lb"'),
    _field("transverse_inertia", "I", "I", "[mass]*[length]**2", "kg*m**2",
           "a moment of inertia (mass × length²)", '"0.75 slug*ft**2"'),
    _field("length", "L", "L", "[length]", "m", "a length", '"4.2 ft"'),
    _field("reference_area", "A", "A", "[length]**2", "m**2", "an area", '"0.04125 ft**2"'),
    _field("reference_diameter", "D", "D", "[length]", "m", "a length", '"2.75 in"'),
    _field("thrust", "T", "T", "[mass]*[length]/[time]**2", "N", "a force", '"1300 lbf"'),
    _field("CN_alpha", "C_Nα", "C_N_alpha", "", "1/rad",
           "a coefficient per radian (bare number or e.g. \"0.14/deg\")", "8.0", sign="nonnegative"),
    _field("CM_alpha", "C_Mα", "C_M_alpha", "", "1/rad",
           "a coefficient per radian (bare number or e.g. \"0.1/deg\")", "6.0", required=False,
           why="C_Mα <= 0 is statically unstable in the report's sign convention, which rocket-sym uses: C_Mα "
               "> 0 for a stable rocket, the restoring moment −C_Mα ρ_a V² A D α/2 about the centre of mass with "
               "the arm D; the aerospace convention writes the same rocket with C_mα < 0, so give its magnitude "
               "(referred to the centre of mass and D), or rocket.static_margin in calibres; an unstable rocket "
               "has no yaw wavelength (5) and the model does not apply"),
    _field("static_margin", "h", "h_s", "", "", "a number of calibres (centre of pressure behind the centre of "
           "mass, in units of D)", "1.5", required=False),
    _field("mass_flow_rate", "μ", "mu", "[mass]/[time]", "kg/s", "a mass flow rate", '"5.5 lb/s"', **_OPTIONAL),
    _field("jet_exit_distance", "R_e", "R_e", "[length]", "m", "a length (centre of mass back to where the "
           "nozzle stops guiding the gas)", '"2.0 ft"', **_OPTIONAL),
    _field("burning_surface_gyration_radius", "R_B", "R_B", "[length]", "m", "a length (radius of gyration of "
           "the burning surface about the centre of mass)", '"0.8 ft"', **_OPTIONAL),
    _field("jet_damping_radius", "r_e", "r_e", "[length]", "m", "a length", '"1.83 ft"', **_OPTIONAL),
    _field("thrust_offset", "ε", "epsilon", "", "", "a dimensionless ratio (moment arm / L)", "0.0005",
           required=False, sign="any", limit=0.2,
           why_limit="ε is the thrust line's moment arm over the length L: 0.2 is a misalignment of 0.2 rad acting "
                     "over the whole length, and every model here is linear in it (real rockets: 1e-4 to 1e-3)"),
    # The rolling rocket (rocket_sym.symbolic.rolling): the trim is a property of the rocket as built (a fin
    # misalignment, a bent body), like the thrust offset, so it belongs in [rocket]; so does the roll inertia.
    _field("trim_angle", "δ_t", "delta_t", example='"0.002 rad"', **_OPTIONAL, **_ANGLE, **_MISALIGNMENT),
    _field("axial_inertia", "I_x", "I_x", "[mass]*[length]**2", "kg*m**2", "a moment of inertia (mass × length²)",
           '"0.005 slug*ft**2"', **_OPTIONAL),
    _field("thrust_misalignment_angle", "δ_T", "delta_T", "", "rad", "an angle (a bare number is radians)",
           '"0.1 deg"', required=False, sign="any", **_MISALIGNMENT),
    _field("nozzle_exit_distance", "l_N", "l_N", "[length]", "m", "a length (centre of mass back to the "
           "nozzle exit)", '"2.0 ft"', required=False),
    _field("burn_time", "t_b", "t_b", "[time]", "s", "a time (from launch to burnout)", '"1.5 s"', required=False),
    _field("propellant_mass", "m_p", "m_p", "[mass]", "kg", "a mass", '"8.7 lb"', required=False),
)
"""Fields of ``[rocket]`` (``name`` is a free text field besides these)."""

LAUNCH_FIELDS = (
    _field("speed", "V₁", "V_1", "[length]/[time]", "m/s", "a speed", '"450 knot"', required=False),
    _field("air_density", "ρ_a", "rho_a", "[mass]/[length]**3", "kg/m**3", "a density", '"0.0020 slug/ft**3"',
           required=False),
    _field("altitude", "h_a", "h_alt", "[length]", "m", "an altitude above mean sea level", '"3000 ft"',
           required=False, sign="any"),
    _field("air_temperature", "T_a", "T_air", "[temperature]", "K", "a temperature in kelvin", '"268 K"',
           required=False),
    _field("dive_angle", "δ", "delta", "", "rad", "an angle below the horizon, negative for a climb (a bare number is "
           "radians)",
           '"30 deg"', required=False, sign="any", **_DIVE),
)
"""Fields of ``[launch]``: ``air_density`` or ``altitude`` (or both); the standard atmosphere supplies the rest
(:mod:`rocket_sym.numeric.atmosphere`)."""

DISTURBANCE_FIELDS = (
    _field("aircraft_angle_of_attack", "α_A", "alpha_A", example='"0.04 rad"', **_OPTIONAL, **_ANGLE, **_LARGE_ANGLE),
    _field("weight_factor_variation", "ΔW′/W′", "dW_over_W", example="0.10", **_OPTIONAL, **_RATIO, **_VARIATION),
    _field("air_density_variation", "Δρ_a/ρ_a", "drho_over_rho", example="0.0", **_OPTIONAL, **_RATIO, **_VARIATION),
    _field("aircraft_speed_variation", "ΔV_A/V_A", "dV_A_over_V_A", example="0.05", **_OPTIONAL, **_RATIO, **_VARIATION),
    _field("cross_flow_angle", "θ_F", "theta_F", example='"0.1 rad"', **_OPTIONAL, **_ANGLE, **_LARGE_ANGLE),
    _field("cross_flow_distance", "C", "C", dimension="[length]", si_unit="m", kind="a length",
           example='"12 ft"', required=False),
    _field("launch_speed_variation", "ΔV₁/V₁", "dV1_over_V1", example="0.10", **_OPTIONAL, **_RATIO, **_VARIATION),
    _field("gust_speed", "v", "v", dimension="[length]/[time]", si_unit="m/s", kind="a speed",
           example='"10 ft/s"', **_OPTIONAL),
    _field("gust_length", "G", "G", dimension="[length]", si_unit="m", kind="a length", example='"20 ft"',
           **_OPTIONAL),
    _field("roll_rate", "Ω", "Omega", dimension="1/[time]", si_unit="rad/s", kind="an angular rate",
           example='"12 rev/s"', **_OPTIONAL),
    _field("initial_yaw_rate", "(dθ/dt)₁", "thetadot_t1", dimension="1/[time]", si_unit="rad/s",
           kind="an angular rate", example='"0.05 rad/s"', **_OPTIONAL),
)
"""Fields of ``[disturbances]``; each one present adds its error source to ``rocket-sym assess``."""

AIRCRAFT_FIELDS = (
    _field("weight", "W", "W", "[mass]*[length]/[time]**2", "N", "a force (the gross weight)", '"12000 lbf"'),
    _field("wing_area", "S", "S", "[length]**2", "m**2", "an area", '"300 ft**2"'),
    _field("CN_alpha", "C_Nα_A", "C_N_alpha_A", "", "1/rad", "a lift coefficient per radian", "4.5"),
    _field("dive_angle", "δ", "delta", "", "rad", "an angle (deprecated here: launch.dive_angle is its place)",
           '"30 deg"', required=False, sign="any", **_DIVE),
    _field("acceleration", "a", "a", "[length]/[time]**2", "m/s**2",
           "an acceleration normal to the flight path, pull-out positive (\"2 * gravity\" or \"20 ft/s**2\"; "
           "pint's g is the gram)", '"0 ft/s**2"', sign="any"),
    _field("speed", "V_A", "V_A", "[length]/[time]", "m/s", "a speed", '"450 knot"'),
)
"""Fields of ``[aircraft]`` (optional table; all its fields required when present, the dive angle in
``[launch]``): α_A by (32)-(33), and the launch speed V₁ defaults to V_A."""

FULL_MODEL_FIELDS = (
    _field("drag_coefficient", "C_D", "C_D", example="0.35", **_OPTIONAL, **_RATIO, limit=2.0,
           why_limit="C_D on the body's cross-section A: a flat plate across the flow has 1.2, a hollow hemisphere "
                     "1.4, a finned rocket 0.2 to 1 through the transonic rise; beyond 2 the drag stops the rocket "
                     "within a few drag lengths 2M/(ρ_a A C_D)"),
    _field("pitch_damping", "C_mq + C_mα̇", "C_M_q", "", "1/rad",
           "a coefficient per radian per unit q D/(2V), negative = damping", "-20.0", required=False,
           sign="nonpositive",
           why="negative = damping, the sign of every finned rocket's; a positive C_mq + C_mα̇ feeds the yaw (a "
               "dynamically unstable rocket), which the report's theory and rocket-sym do not model"),
    _field("burn_time", "t_b", "t_b", "[time]", "s", "a time (deprecated here: rocket.burn_time is its place)",
           '"1.5 s"', required=False),
    _field("propellant_mass", "m_p", "m_p", "[mass]", "kg", "a mass (deprecated here: rocket.propellant_mass is "
           "its place)", '"8 lb"', **_OPTIONAL),
    _field("burnout_inertia", "I_b", "I_b", "[mass]*[length]**2", "kg*m**2", "a moment of inertia (mass × length²)",
           '"0.6 slug*ft**2"', required=False),
    _field("dive_angle", "δ", "delta", "", "rad", "an angle (deprecated here: launch.dive_angle is its place)",
           '"30 deg"', required=False, sign="any", **_DIVE),
    _field("gravity", "g", "g", "[length]/[time]**2", "m/s**2", "an acceleration", '"9.80665 m/s**2"', **_OPTIONAL,
           limit=30.0, why_limit="the surface gravity of the Earth is 9.78-9.83 m/s² (Jupiter's cloud tops: 24.8); "
                                 "the fuller model's gravity is one uniform field"),
)
"""Fields of ``[full_model]`` (optional; and ``thrust_curve``, a .eng/.rse file beside the rocket file): the data
of the fuller model (:mod:`rocket_sym.numeric.full_rocket`) that the report's assumptions 2-7 leave out."""

FIELD_RELATIONS = (
    ("rocket.nozzle_exit_distance", "rocket.length", 1.0, "the nozzle exit lies within the rocket"),
    ("rocket.jet_exit_distance", "rocket.length", 1.0, "R_e is measured from the centre of mass within the rocket"),
    ("rocket.jet_damping_radius", "rocket.length", 1.0, "r_e² = R_e² − R_B² with R_e within the rocket"),
    ("rocket.reference_diameter", "rocket.length", 1.0, "a rocket longer than wide: the model is a slender body's"),
    ("rocket.axial_inertia", "rocket.transverse_inertia", 2.0,
     "for any rigid body of revolution I_x <= I_y + I_z = 2 I (perpendicular axes)"),
)
"""Hard limits between fields: ``(field, other, factor, why)``, the field must be <= factor × the other (SI)."""

FIELD_TABLES = {"rocket": ROCKET_FIELDS, "launch": LAUNCH_FIELDS, "disturbances": DISTURBANCE_FIELDS,
                "aircraft": AIRCRAFT_FIELDS, "full_model": FULL_MODEL_FIELDS}
"""The rocket file's tables and their fields."""

PRIMARY_INPUTS = ("M", "I", "L", "A", "D", "T", "C_N_alpha", "C_M_alpha", "mu", "r_e", "epsilon", "rho_a", "V_1")
"""Names (in :mod:`rocket_sym.symbolic.quantities`) of the physical inputs the parameters depend on, in the
argument order of every generated parameter function (NumPy and C)."""


@dataclass(frozen=True)
class UnitCase:
    """One of the report's three unit disturbance cases (the ``case`` column of ``tables --format csv``).

    The rows of :data:`UNIT_CASES`, read by the tables (:mod:`rocket_sym.report.tables`) and by ``assess``
    (:func:`rocket_sym.numeric.assessment.drift_ratios`), whose error sources scale a case by the size of
    their disturbance (the motion is linear in B, θ₁ and θ̇₁).

    Parameters
    ----------
    name : str
        ``"yaw_angle"``, ``"yaw_rate"`` or ``"off_axis_thrust"``.
    equation : str
        The id of its initial-value set in :func:`rocket_sym.symbolic.initial.initial_condition_sets`
        (``"26"``, ``"27"``, ``"off_axis_thrust"``); ``tests/test_notation.py`` checks the inputs
        against that derived set.
    inputs : dict
        ``B``, ``theta1`` and ``thetadot1`` of the case (y₁ = ẏ₁ = 0 by the choice of axes).
    words : str
        The case in words.
    title : str
        The column title of the report's tables.
    """

    name: str
    equation: str
    inputs: dict
    words: str
    title: str


UNIT_CASES = {
    c.name: c for c in (
        UnitCase("yaw_angle", "26", {"B": 0.0, "theta1": 1.0, "thetadot1": 0.0},
                 "initial yaw angle θ₁ = 1 (weathercocking)", "B = 0, θ1 = 1.0"),
        UnitCase("yaw_rate", "27", {"B": 0.0, "theta1": 0.0, "thetadot1": 1.0},
                 "initial yaw rate θ̇₁ = 1", "B = 0, θ̇1 = 1.0"),
        UnitCase("off_axis_thrust", "off_axis_thrust", {"B": 1.0, "theta1": 0.0, "thetadot1": 0.0},
                 "off-axis thrust B = 1", "B = 1.0, θ1 = θ̇1 = 0"),
    )
}
"""The three unit cases by name, in the order of the tables' columns."""
