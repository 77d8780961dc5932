"""The physical-data boundary: a rocket description file (TOML) read with pint into SI floats.

The file has three tables (schema in ``docs/contracts.md``; every field in ``docs/rocket-file.md``), and
optionally ``[aircraft]`` (α_A by (32)-(33)); alternative forms (static margin, misalignment angle,
propellant mass) and renamed fields are resolved by :mod:`rocket_sym.numeric.rocket_options`:

* ``[rocket]``: mass M, transverse inertia I, length L, reference area A and diameter D, thrust T,
  C_Nα and C_Mα (per radian), optionally the mass flow rate μ with either the jet-damping radius r_e
  (``jet_damping_radius``) or R_e and R_B (``jet_exit_distance``, ``burning_surface_gyration_radius``; r_e² =
  R_e² − R_B²), the thrust offset ε (``thrust_offset``, moment arm / L), the burn time, and for the rolling
  rocket the trim angle δ_t (``trim_angle``: the aerodynamic axis tilted from the thrust axis by a fin
  misalignment or a bent body; a property of the rocket as built, like ε, so it belongs here) and the roll
  inertia I_x (``axial_inertia``, for the gyroscopic term);
* ``[full_model]`` (optional): the fuller model's data (drag, pitch damping, ..., a thrust curve);
* ``[launch]``: launching speed V₁ and air density ρ_a;
* ``[disturbances]`` (optional): the error sources of equations (31)-(43) and the roll rate Ω;
* ``[uncertainty]`` (optional): one standard deviation of uncertain inputs, for ``rocket-sym montecarlo``
  (checked here, read by :mod:`rocket_sym.numeric.uncertainty`).

Every dimensional value is a string with its unit (``"18.5 lb"``, ``"1300 lbf"``, ``"450 knot"``),
parsed by pint and converted once to SI; a bare number is accepted only for dimensionless values, and for
angles it means radians.  Mind that pint's ``lb`` is the pound-mass (``lbf`` is the pound-force).  Without
``mass_flow_rate`` there is no jet damping (μ = 0, so J = 0); without ``thrust_offset`` ε = 0 (B = 0).

Every problem raises :class:`rocket_sym.errors.InputError` naming the field (``rocket.thrust``), the value
and what was expected; a typo in a field name is answered with the closest valid name.

Examples
--------
>>> rocket = rocket_from_dict({
...     "rocket": {"mass": "18.5 lb", "transverse_inertia": "0.75 slug*ft**2", "length": "4.2 ft",
...                "reference_area": "0.04125 ft**2", "reference_diameter": "2.75 in",
...                "thrust": "1300 lbf", "CN_alpha": 8.0, "CM_alpha": 6.0},
...     "launch": {"speed": "450 knot", "air_density": "0.0020 slug/ft**3"}})
>>> round(rocket.mass, 4), round(rocket.thrust, 1), rocket.mass_flow_rate
(8.3915, 5782.7, 0.0)
"""

from __future__ import annotations

import dataclasses
import difflib
import math
import tokenize
import tomllib
from dataclasses import dataclass, field, replace
from functools import cache
from pathlib import Path

from rocket_sym.errors import InputError
from rocket_sym.notation import AIRCRAFT_FIELDS, DISTURBANCE_FIELDS, FIELD_TABLES, LAUNCH_FIELDS, \
    ROCKET_FIELDS, Field
from rocket_sym.numeric.input_limits import MAX_NAME_CHARS, check_limit, check_magnitude, check_quantity_text, \
    check_relations, echoed, plain_text, read_rocket_text
from rocket_sym.numeric.rocket_options import Aircraft, relocate, renamed, resolve

__all__ = [
    "Field",
    "ROCKET_FIELDS",
    "LAUNCH_FIELDS",
    "DISTURBANCE_FIELDS",
    "AIRCRAFT_FIELDS",
    "Rocket",
    "Launch",
    "Disturbances",
    "unit_registry",
    "load_rocket",
    "rocket_from_dict",
]


@cache
def unit_registry():
    """The one pint registry of rocket-sym (created on first use, never modified afterwards).

    ``rev`` is defined as an alias of ``revolution`` (``"12 rev/s"``).  pint's parsed definitions (pickles)
    are cached in ``<rocket-sym cache>/pint-<version>``, a sealed folder (built privately, given a SHA-256
    manifest, renamed into place, verified before pint reads it: :mod:`rocket_sym.codegen.safe_store`);
    it saves about 0.2 s a run.  Where the cache cannot be used, the registry is built without one.

    Returns
    -------
    pint.UnitRegistry

    Examples
    --------
    >>> unit_registry().Quantity("12 rev/s").m_as("rad/s") > 75
    True
    """
    import pint

    from rocket_sym.codegen.cache import sealed_folder

    try:
        registry = sealed_folder(f"pint-{pint.__version__}", lambda folder: pint.UnitRegistry(cache_folder=folder))
    except OSError:
        registry = pint.UnitRegistry()
    registry.define("rev = revolution")
    return registry


_HINTS = {
    "[mass]*[length]/[time]**2": " (pint's lb is the pound-mass; the pound-force is lbf)",
    "[mass]": " (lb is the pound-mass; slug and kg work too)",
    "[mass]*[length]**2": " (e.g. slug*ft**2, lb*ft**2 or kg*m**2)",
    "[mass]/[length]**3": " (e.g. slug/ft**3 or kg/m**3)",
    "1/[time]": " (e.g. rev/s, rad/s, rpm)",
    "[temperature]": " (in kelvin, e.g. \"288.15 K\": pint does not multiply offset units such as degC)",
}


@dataclass(frozen=True)
class Rocket:
    """A rocket's physical data in SI (floats), as understood from its description file.

    Parameters
    ----------
    name : str
        ``rocket.name``, free text (default: the file's name); the ``rocket`` of assess, convert, validate.
    mass : float
        M, kg.
    transverse_inertia : float
        I, kg m², about a transverse axis through the centre of mass.
    length : float
        L, m.
    reference_area : float
        A, m².
    reference_diameter : float
        D, m.
    thrust : float
        T, N.
    CN_alpha, CM_alpha : float
        C_Nα and C_Mα, per radian (C_Mα > 0: statically stable).
    mass_flow_rate : float
        μ, kg/s (0 without jet damping).
    jet_damping_radius : float
        r_e, m, with r_e² = R_e² − R_B² (0 when not given).
    thrust_offset : float
        ε, thrust moment arm / L (0 when not given).
    launch : Launch
    disturbances : Disturbances
    given : dict
        ``{"rocket.mass": "18.5 lb", ...}``: each input as written, for the echo.
    jet_exit_distance, burning_surface_gyration_radius : float or None
        R_e and R_B, m, when given.
    static_margin, thrust_misalignment_angle, nozzle_exit_distance, propellant_mass : float or None
        The alternative forms, when given (C_Mα and ε are then computed from them).
    burn_time : float or None
        t_b, s, from launch to burnout (given, or propellant_mass / mass_flow_rate); None: not given.
    aircraft : Aircraft or None
        The ``[aircraft]`` table.
    notices : tuple of str
        Remarks on the file (old field names read).
    origin : dict
        ``{"rocket.CM_alpha": "(from static_margin ...)", ...}``: values computed from another form.
    uncertainty_table : dict
        The ``[uncertainty]`` table as written (``{"rocket.mass": "1 %", ...}``, dotted keys flattened),
        already checked; :func:`rocket_sym.numeric.uncertainty.uncertainty_of` reads it.
    trim_angle : float
        δ_t, rad: the tilt of the aerodynamic axis from the thrust axis (fin misalignment, a bent body),
        fixed in the body; it rotates with roll (:mod:`rocket_sym.symbolic.rolling`).  0 when not given.
    axial_inertia : float
        I_x, kg m², about the roll axis (the gyroscopic term σ = I_x/I); 0 when not given.
    full_model : dict
        The ``[full_model]`` scalars in SI.
    thrust_curve : str or None
        The thrust curve's file, beside the rocket file.
    mach_table : rocket_sym.numeric.mach_table.MachTable or None
        ``[full_model.mach_table]``, checked.
    """

    name: str
    mass: float
    transverse_inertia: float
    length: float
    reference_area: float
    reference_diameter: float
    thrust: float
    CN_alpha: float
    CM_alpha: float
    mass_flow_rate: float
    jet_damping_radius: float
    thrust_offset: float
    launch: "Launch"
    disturbances: "Disturbances"
    given: dict
    jet_exit_distance: float | None = None
    burning_surface_gyration_radius: float | None = None
    static_margin: float | None = None
    thrust_misalignment_angle: float | None = None
    nozzle_exit_distance: float | None = None
    burn_time: float | None = None
    propellant_mass: float | None = None
    aircraft: Aircraft | None = None
    notices: tuple = ()
    origin: dict | None = None
    uncertainty_table: dict = field(default_factory=dict)
    trim_angle: float = 0.0
    axial_inertia: float = 0.0
    full_model: dict = field(default_factory=dict)
    thrust_curve: str | None = None
    mach_table: object = None

    def __repr__(self) -> str:
        shown = []
        for key, item in self.to_dict().items():
            if key.startswith("disturbances."):
                continue
            unit = "" if item["unit"] in ("1", "") else f" {item['unit']}"
            shown.append(f"{item['symbol']} = {item['value']:.6g}{unit}")
        disturbances = sum(k.startswith("disturbances.") for k in self.to_dict())
        return f"Rocket({self.name!r}: {', '.join(shown)}; {disturbances} disturbance(s))"

    def _repr_markdown_(self) -> str:
        from rocket_sym.markdown import table

        return f"**{self.name}** (SI, as understood from the input)\n\n" + table(
            ["field", "symbol", "value", "unit", "given"],
            [[key, item["symbol"], f"{item['value']:.6g}", item["unit"], item["given"]]
             for key, item in self.to_dict().items()])

    def symbol_values(self) -> dict[str, float]:
        """The SI values by symbol name of :mod:`rocket_sym.symbolic.quantities` (``PRIMARY_INPUTS``).

        Returns
        -------
        dict of str to float
            ``{"M": ..., "I": ..., "L": ..., "A": ..., "D": ..., "T": ..., "C_N_alpha": ...,
            "C_M_alpha": ..., "mu": ..., "r_e": ..., "epsilon": ..., "rho_a": ..., "V_1": ...}``.
        """
        return {
            "M": self.mass, "I": self.transverse_inertia, "L": self.length, "A": self.reference_area,
            "D": self.reference_diameter, "T": self.thrust, "C_N_alpha": self.CN_alpha,
            "C_M_alpha": self.CM_alpha, "mu": self.mass_flow_rate, "r_e": self.jet_damping_radius,
            "epsilon": self.thrust_offset, "rho_a": self.launch.air_density, "V_1": self.launch.speed,
        }

    def symbol_fields(self) -> dict[str, tuple[str, ...]]:
        """The fields of the description file behind each symbol of :meth:`symbol_values`.

        Returns
        -------
        dict of str to tuple of str
            ``{"M": ("rocket.mass",), ..., "r_e": ("rocket.jet_exit_distance",
            "rocket.burning_surface_gyration_radius"), ...}`` (r_e from R_e and R_B when they were given).
        """
        radius = (("rocket.jet_exit_distance", "rocket.burning_surface_gyration_radius")
                  if "rocket.jet_exit_distance" in self.given else ("rocket.jet_damping_radius",))
        return {"M": ("rocket.mass",), "I": ("rocket.transverse_inertia",), "L": ("rocket.length",),
                "A": ("rocket.reference_area",), "D": ("rocket.reference_diameter",),
                "T": ("rocket.thrust",), "C_N_alpha": ("rocket.CN_alpha",), "C_M_alpha": ("rocket.CM_alpha",),
                "mu": ("rocket.mass_flow_rate",), "r_e": radius, "epsilon": ("rocket.thrust_offset",),
                "rho_a": ("launch.air_density",), "V_1": ("launch.speed",)}

    def to_dict(self) -> dict:
        """Every input in SI: ``{"rocket.mass": {"value": 8.39, "unit": "kg", "symbol": "M",
        "given": "18.5 lb"}, ...}``; fields not given are absent except the derived r_e.

        Returns
        -------
        dict
        """
        out = {}
        origin = self.origin or {}
        for prefix, table, obj in (("rocket", ROCKET_FIELDS, self), ("launch", LAUNCH_FIELDS, self.launch),
                                   ("disturbances", DISTURBANCE_FIELDS, self.disturbances),
                                   ("aircraft", AIRCRAFT_FIELDS, self.aircraft)):
            for f in table:
                key = f"{prefix}.{f.key}"
                if key in origin and key not in self.given:
                    given = origin[key]
                elif f.key in _DERIVED_OR_DEFAULTED and prefix == "rocket":
                    given = self.given.get(key, _DERIVED_OR_DEFAULTED[f.key](self.given))
                elif key in self.given:
                    given = self.given[key]
                else:
                    continue
                out[key] = {"value": getattr(obj, f.key), "unit": f.si_unit or "1", "symbol": f.symbol,
                            "given": given}
        return out


def _r_e_origin(given: dict) -> str:
    return "(from R_e² − R_B²)" if "rocket.jet_exit_distance" in given else "(not given: 0)"


_DERIVED_OR_DEFAULTED = {
    "mass_flow_rate": lambda given: "(not given: 0, no jet damping)",
    "jet_damping_radius": _r_e_origin,
    "thrust_offset": lambda given: "(not given: 0, no thrust offset)",
}
"""Fields always echoed, with where their value came from when the file does not give them."""


@dataclass(frozen=True)
class Launch:
    """Launch conditions in SI.

    Parameters
    ----------
    speed : float
        V₁, m/s.
    air_density : float
        ρ_a, kg/m³ (given, or the standard atmosphere's at ``altitude``).
    altitude : float or None
        h_a, m above mean sea level, when given (:mod:`rocket_sym.numeric.atmosphere`).
    air_temperature : float or None
        T_a, K, when given (the speed of sound then comes from it).
    air_density_from_altitude : bool
        True when the file gives the altitude and not the density.
        ρ_a, kg/m³.
    dive_angle : float or None
        δ, rad below the horizon (the aircraft's (32)-(33) and the fuller model's gravity); None: not given.
    """

    speed: float
    air_density: float
    altitude: float | None = None
    air_temperature: float | None = None
    air_density_from_altitude: bool = False
    dive_angle: float | None = None


@dataclass(frozen=True)
class Disturbances:
    """The disturbances of (31)-(43) in SI; ``None`` where not given.

    Parameters
    ----------
    aircraft_angle_of_attack : float or None
        α_A, rad.
    weight_factor_variation, air_density_variation, aircraft_speed_variation : float or None
        ΔW′/W′, Δρ_a/ρ_a, ΔV_A/V_A.
    cross_flow_angle : float or None
        θ_F, rad.
    cross_flow_distance : float or None
        C, m.
    launch_speed_variation : float or None
        ΔV₁/V₁.
    gust_speed : float or None
        v, m/s.
    gust_length : float or None
        G, m.
    roll_rate : float or None
        Ω, rad/s.
    initial_yaw_rate : float or None
        (dθ/dt)₁, rad/s, e.g. from a yawing airplane at firing.
    """

    aircraft_angle_of_attack: float | None = None
    weight_factor_variation: float | None = None
    air_density_variation: float | None = None
    aircraft_speed_variation: float | None = None
    cross_flow_angle: float | None = None
    cross_flow_distance: float | None = None
    launch_speed_variation: float | None = None
    gust_speed: float | None = None
    gust_length: float | None = None
    roll_rate: float | None = None
    initial_yaw_rate: float | None = None


def _unknown(kind: str, prefix: str, name: str, valid) -> InputError:
    """``unknown field 'rocket.trust'; did you mean 'rocket.thrust'?`` (closest name by difflib)."""
    close = difflib.get_close_matches(name, list(valid), n=1, cutoff=0.6)
    hint = (f"; did you mean {prefix + close[0]!r}?" if close
            else f"; valid names: {', '.join(prefix + v for v in valid)}")
    return InputError(f"unknown {kind} {echoed(prefix + name, 60)!r}{hint}")


_PARSE_ERRORS = (ArithmeticError, AssertionError, AttributeError, LookupError, SyntaxError, TypeError,
                 ValueError, tokenize.TokenError)
"""What pint's expression parser raises on nonsense ("fast": UndefinedUnitError, an AttributeError;
"(": TokenError; "1/0": ZeroDivisionError; "**": AssertionError; "": ValueError)."""


def quantity_of(where: str, raw: str, expected: str):
    """``raw`` as a pint quantity (text limits checked first), or an InputError naming ``where``, ``expected``."""
    check_quantity_text(where, raw)
    registry = unit_registry()
    try:
        quantity = registry.Quantity(raw)
    except _PARSE_ERRORS as err:
        raise InputError(f"{where} = {raw!r} is not a quantity pint understands ({err}); {expected}") from None
    return quantity if isinstance(quantity, registry.Quantity) else registry.Quantity(quantity)


def _parse(f: Field, where: str, raw):
    """Convert one raw TOML value to an SI float, or raise InputError."""
    expected = f"{where} must be {f.kind}, e.g. {f.key} = {f.example}"
    if isinstance(raw, bool) or not isinstance(raw, (str, int, float)):
        raise InputError(f"{where} = {raw!r} is not a quantity; {expected}")
    if isinstance(raw, (int, float)):
        if f.dimension:
            raise InputError(f"{where} = {raw!r} has no unit; {expected} (a string with its unit)")
        value = float(raw)
    else:
        registry = unit_registry()
        quantity = quantity_of(where, raw, expected)
        if quantity.dimensionality != registry.get_dimensionality(f.dimension or "[]"):
            got = str(quantity.dimensionality) if quantity.dimensionality else "dimensionless"
            raise InputError(f"{where} = {raw!r} has dimension {got}; {f.key} must be {f.kind} "
                             f"({f.dimension or 'dimensionless'}){_HINTS.get(f.dimension, '')}, "
                             f"e.g. {f.example}")
        try:
            value = float(quantity.m_as(f.si_unit or "dimensionless"))
        except (ArithmeticError, TypeError, ValueError) as err:
            raise InputError(f"{where} = {raw!r} is not a real quantity ({err}); {expected}") from None
    if not math.isfinite(value):
        raise InputError(f"{where} = {raw!r} is not finite; {expected}")
    check_magnitude(where, raw, value, f.si_unit)
    if f.sign == "positive" and value <= 0:
        because = f" ({f.why})" if f.why else ""
        raise InputError(f"{where} = {raw!r} must be > 0{because}; {expected}")
    if f.sign == "nonnegative" and value < 0:
        raise InputError(f"{where} = {raw!r} must be >= 0; {expected}")
    if f.sign == "nonpositive" and value > 0:
        raise InputError(f"{where} = {raw!r} must be <= 0 ({f.why}); {expected}")
    check_limit(where, raw, value, f)
    return value


def _table(data: dict, name: str, required: bool, given_notices: list) -> tuple[dict[str, float], dict[str, str]]:
    raw = data.get(name)
    if raw is None:
        if required:
            raise InputError(f"missing table [{name}]")
        return {}, {}
    if not isinstance(raw, dict):
        raise InputError(f"{name} must be a table [{name}], got {raw!r}")
    raw, notices = renamed(name, raw)
    given_notices.extend(notices)
    known = {f.key: f for f in FIELD_TABLES[name]}
    extra = {"rocket": ("name",), "full_model": ("thrust_curve", "mach_table")}.get(name, ())
    for key in raw:
        if key not in known and key not in extra:
            raise _unknown("field", f"{name}.", key, [*known, *extra])
    values, given = {}, {}
    for key, f in known.items():
        where = f"{name}.{key}"
        if key not in raw:
            if f.required:
                raise InputError(f"missing field {where} ({f.symbol}): expected {f.kind}, "
                                 f"e.g. {key} = {f.example}")
            continue
        values[key] = _parse(f, where, raw[key])
        given[where] = raw[key] if isinstance(raw[key], str) else repr(raw[key])
    return values, given


def _jet_damping_radius(values: dict[str, float]) -> float:
    """r_e from the given radii; r_e² = R_e² − R_B² (list of symbols)."""
    direct = values.get("jet_damping_radius")
    R_e, R_B = values.get("jet_exit_distance"), values.get("burning_surface_gyration_radius")
    if direct is not None:
        if R_e is not None or R_B is not None:
            raise InputError("rocket.jet_damping_radius (r_e) given together with rocket.jet_exit_distance/"
                             "burning_surface_gyration_radius: give r_e directly or R_e and R_B, not both")
        return direct
    if (R_e is None) != (R_B is None):
        missing = "burning_surface_gyration_radius" if R_B is None else "jet_exit_distance"
        raise InputError(f"missing field rocket.{missing}: R_e and R_B go together (r_e² = R_e² − R_B²)")
    if R_e is None:
        if values.get("mass_flow_rate", 0.0) > 0:
            raise InputError("missing field rocket.jet_damping_radius (or rocket.jet_exit_distance and "
                             "rocket.burning_surface_gyration_radius): mass_flow_rate needs the jet-damping radius")
        return 0.0
    if R_e < R_B:
        raise InputError(f"rocket.jet_exit_distance = {R_e:.6g} m is below rocket.burning_surface_gyration_radius "
                         f"= {R_B:.6g} m: r_e² = R_e² − R_B² would be negative (expected R_e >= R_B)")
    return math.sqrt(R_e**2 - R_B**2)


def rocket_from_dict(data: dict, source: str = "<dict>") -> Rocket:
    """Build a :class:`Rocket` from the parsed TOML tables.

    Parameters
    ----------
    data : dict
        ``{"rocket": {...}, "launch": {...}, "disturbances": {...}}`` as :mod:`tomllib` returns it.
    source : str
        Name used for the rocket when ``rocket.name`` is absent.

    Returns
    -------
    Rocket

    Raises
    ------
    InputError
        For any missing, unknown, malformed, wrongly dimensioned or out-of-range value.
    """
    if not isinstance(data, dict):
        raise InputError(f"a rocket description is a set of TOML tables, got {type(data).__name__}")
    for key in data:
        if key not in FIELD_TABLES and key != "uncertainty":
            raise _unknown("table", "", key, [*FIELD_TABLES, "uncertainty"])
    notices: list = []
    rocket, given = _table(data, "rocket", True, notices)
    launch, given_launch = _table(data, "launch", True, notices)
    disturbances, given_dist = _table(data, "disturbances", False, notices)
    aircraft, given_aircraft = _table(data, "aircraft", False, notices)
    full_model, given_full = _table(data, "full_model", False, notices)
    for part in (given_launch, given_dist, given_aircraft, given_full):
        given.update(part)
    check_relations({**{f"rocket.{k}": v for k, v in rocket.items()}}, given)
    curve = (data.get("full_model") or {}).get("thrust_curve")
    if curve is not None and not (isinstance(curve, str) and curve.strip()):
        raise InputError(f"full_model.thrust_curve = {echoed(repr(curve))} must be a file name (a .eng or .rse file)")
    # One place for each quantity: [full_model]'s burn time and [aircraft]'s dive angle move home, with a notice.
    notices.extend(relocate({"rocket": rocket, "launch": launch, "aircraft": aircraft, "full_model": full_model},
                            given))
    mach_table = None
    if "mach_table" in (data.get("full_model") or {}):
        from rocket_sym.numeric.mach_table import read_mach_table

        mach_table = read_mach_table(data["full_model"]["mach_table"], "drag_coefficient" in full_model)
    chosen, _ = resolve(rocket, launch, aircraft if "aircraft" in data else None, disturbances, given)
    disturbances = {**disturbances, "aircraft_angle_of_attack": chosen["aircraft_angle_of_attack"]}
    launch = {**launch, "speed": chosen["launch_speed"]}
    if "air_density" not in launch:  # the standard atmosphere at the altitude gives it (or refuses)
        from rocket_sym.numeric.atmosphere import atmosphere

        launch["air_density"] = atmosphere(altitude=launch.get("altitude")).density
        launch["air_density_from_altitude"] = True
        chosen["origin"] = {**chosen["origin"], "launch.air_density": "(the ISA density at launch.altitude)"}
    name = data["rocket"].get("name", source if plain_text(source) else repr(source))  # a file name: any bytes
    if name is not source and not (isinstance(name, str) and len(name) <= MAX_NAME_CHARS and plain_text(name)):
        raise InputError(f"rocket.name = {echoed(repr(name))} must be one line of printable text "
                         f"(1-{MAX_NAME_CHARS} characters, not blank)")
    r_e = _jet_damping_radius(rocket)
    built = Rocket(
        name=name,
        **{k: rocket[k] for k in ("mass", "transverse_inertia", "length", "reference_area",
                                  "reference_diameter", "thrust", "CN_alpha")},
        CM_alpha=chosen["CM_alpha"],
        mass_flow_rate=rocket.get("mass_flow_rate", 0.0),
        jet_damping_radius=r_e,
        thrust_offset=chosen["thrust_offset"],
        launch=Launch(**launch),
        disturbances=Disturbances(**disturbances),
        given=given,
        **{k: rocket.get(k) for k in ("jet_exit_distance", "burning_surface_gyration_radius", "static_margin",
                                      "thrust_misalignment_angle", "nozzle_exit_distance", "propellant_mass")},
        burn_time=chosen["burn_time"],
        aircraft=chosen["aircraft"],
        notices=tuple(notices),
        origin=dict(chosen["origin"]),
        trim_angle=rocket.get("trim_angle", 0.0),
        axial_inertia=rocket.get("axial_inertia", 0.0),
        full_model=full_model,
        thrust_curve=curve,
        mach_table=mach_table,
    )
    if "uncertainty" not in data:
        return built
    from rocket_sym.numeric.uncertainty import flatten_table, uncertainty_of

    with_uncertainty = dataclasses.replace(built, uncertainty_table=flatten_table(data["uncertainty"]))
    uncertainty_of(with_uncertainty)  # every entry checked now: a bad one is an error of the file
    return with_uncertainty


def load_rocket(path) -> Rocket:
    """Read a rocket description file.

    Parameters
    ----------
    path : str or path-like
        A TOML file with ``[rocket]``, ``[launch]`` and optionally ``[disturbances]``.

    Returns
    -------
    Rocket
        SI floats; ``Rocket.to_dict()`` echoes every input in SI.

    Raises
    ------
    InputError
        The file is missing or not TOML, or any field is wrong (the message names it).

    Examples
    --------
    >>> from importlib.resources import files
    >>> rocket = load_rocket(files("rocket_sym.data") / "generic.toml")
    >>> rocket.name
    'generic 2.75-inch class rocket (design example)'
    """
    path = Path(path)
    text = read_rocket_text(path)
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise InputError(f"rocket file {str(path)!r} is not valid TOML: {err}") from None
    rocket = rocket_from_dict(data, source=path.stem)
    if rocket.thrust_curve is not None and not Path(rocket.thrust_curve).is_absolute():
        rocket = replace(rocket, thrust_curve=str(path.parent / rocket.thrust_curve))  # beside the rocket file
    return rocket

