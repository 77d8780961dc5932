"""The rocket file's alternative fields, renamed fields and the ``[aircraft]`` table.

:mod:`rocket_sym.numeric.rocket` parses every field to an SI float; this module decides what the parsed
values mean when the file gives one quantity in another form:

* ``rocket.static_margin`` (calibres of D) instead of ``rocket.CM_alpha``: C_Mα = h C_Nα (``static_margin``
  of :mod:`rocket_sym.symbolic.inputs`);
* ``rocket.thrust_misalignment_angle`` with ``rocket.nozzle_exit_distance`` instead of ``rocket.thrust_offset``:
  ε = l_N δ_T / L (``thrust_misalignment``);
* ``rocket.propellant_mass`` instead of ``rocket.burn_time``: t_b = m_p / μ (constant mass flow, as the
  report's constant μ);
* ``[aircraft]`` (W, S, C_Nα_A, δ, a, V_A): α_A by (32)-(33) (``aircraft_angle_of_attack`` of
  :mod:`rocket_sym.symbolic.dispersion`), and ``launch.speed`` V₁ defaults to V_A;
* one place for each quantity (:data:`MOVED`): ``burn_time`` and ``propellant_mass`` in ``[rocket]``,
  ``dive_angle`` in ``[launch]``; their old places (``[full_model]``, ``[aircraft]``) are still read, with a
  notice, and two different values are refused (:func:`relocate`);
* the old names ``nozzle_flow_radius`` and ``burning_surface_radius`` are read as ``jet_exit_distance`` (R_e)
  and ``burning_surface_gyration_radius`` (R_B), with a notice.

The formulas are generated from SymPy once and cached (:func:`generated`); no SymPy at run time.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from rocket_sym.codegen.formula_modules import rocket_options_module
from rocket_sym.errors import InputError
from rocket_sym.numeric.input_limits import check_propellant

__all__ = ["RENAMED", "MOVED", "Aircraft", "STANDARD_GRAVITY", "generated", "resolve", "renamed", "relocate"]

STANDARD_GRAVITY = 9.80665
"""g of (33), m/s² (the standard value; a in (33) is measured in the same units)."""

RENAMED = {
    "nozzle_flow_radius": "jet_exit_distance",
    "burning_surface_radius": "burning_surface_gyration_radius",
}
"""Old field name → new one.  The old names invited geometric radii; R_e is a distance along the axis and
R_B a radius of gyration."""

RENAME_WHY = {
    "jet_exit_distance": "R_e is the distance from the centre of mass back to where the nozzle stops guiding "
                         "the gas, not a radius of the nozzle",
    "burning_surface_gyration_radius": "R_B is the radius of gyration of the burning surface about the "
                                       "centre of mass, not the grain's radius",
}

@dataclass(frozen=True)
class Aircraft:
    """The attacking aircraft, SI.

    Parameters
    ----------
    weight : float
        W, N.
    wing_area : float
        S, m².
    CN_alpha : float
        C_Nα_A, per radian.
    dive_angle : float
        δ, rad.
    acceleration : float
        a of (33), m/s², normal to the flight path (pull-out positive).
    speed : float
        V_A, m/s.
    """

    weight: float
    wing_area: float
    CN_alpha: float
    dive_angle: float
    acceleration: float
    speed: float


generated = rocket_options_module
"""``generated()``: ``epsilon_from_misalignment(L, delta_T, l_N)``, ``C_M_alpha_from_margin(C_N_alpha, h_s)``
(:func:`rocket_sym.codegen.formula_modules.rocket_options_module`)."""


def _one_of(values: dict, a: str, b: str, required: bool) -> None:
    if a in values and b in values:
        raise InputError(f"rocket.{a} and rocket.{b} are two forms of one quantity: give one of them")
    if required and a not in values and b not in values:
        raise InputError(f"missing field rocket.{a} (or rocket.{b}): one of them is required")


def resolve(rocket: dict, launch: dict, aircraft: dict | None, disturbances: dict,
            given: dict | None = None) -> tuple[dict, list]:
    """Turn the alternative forms into the report's quantities.

    Parameters
    ----------
    rocket, launch, disturbances : dict
        Parsed SI values by field key (modified copies are returned, the inputs are not changed).
    aircraft : dict or None
        Parsed ``[aircraft]`` values, or None without the table.
    given : dict, optional
        ``{"rocket.mass": "18.5 lb", ...}``: the values as written, for the messages.

    Returns
    -------
    values : dict
        ``{"CM_alpha", "thrust_offset", "burn_time" (or None), "launch_speed", "aircraft" (Aircraft or
        None), "aircraft_angle_of_attack" (or None), "origin": {field: how it was obtained}}``.
    notices : list of str
        One line per old field name read.

    Raises
    ------
    InputError
        Two forms of one quantity, a form without its companion field, a missing required quantity.
    """
    origin, notices, given = {}, [], given or {}
    _one_of(rocket, "CM_alpha", "static_margin", True)
    if "static_margin" in rocket:
        CM_alpha = float(generated().C_M_alpha_from_margin(C_N_alpha=rocket["CN_alpha"], h_s=rocket["static_margin"]))
        if not CM_alpha > 0:
            raise InputError(f"rocket.static_margin with rocket.CN_alpha = {rocket['CN_alpha']:.6g} gives "
                             f"C_Mα = {CM_alpha:.6g}: a stable rocket needs C_Nα > 0 and a positive margin")
        origin["rocket.CM_alpha"] = "(from static_margin: C_Mα = h C_Nα)"
    else:
        CM_alpha = rocket["CM_alpha"]

    angular = "thrust_misalignment_angle" in rocket
    _one_of(rocket, "thrust_offset", "thrust_misalignment_angle", False)
    if angular != ("nozzle_exit_distance" in rocket):
        raise InputError("rocket.thrust_misalignment_angle and rocket.nozzle_exit_distance go together "
                         "(ε = l_N δ_T / L): give both, or rocket.thrust_offset")
    if angular:
        thrust_offset = float(generated().epsilon_from_misalignment(
            L=rocket["length"], delta_T=rocket["thrust_misalignment_angle"], l_N=rocket["nozzle_exit_distance"]))
        origin["rocket.thrust_offset"] = "(from thrust_misalignment_angle and nozzle_exit_distance: ε = l_N δ_T / L)"
    else:
        thrust_offset = rocket.get("thrust_offset", 0.0)

    _one_of(rocket, "burn_time", "propellant_mass", False)
    burn_time = rocket.get("burn_time")
    if "propellant_mass" in rocket:
        mu = rocket.get("mass_flow_rate", 0.0)
        if not mu > 0:
            raise InputError("rocket.propellant_mass needs rocket.mass_flow_rate > 0 (t_b = m_p / μ), or give "
                             "rocket.burn_time")
        check_propellant("rocket.propellant_mass", given.get("rocket.propellant_mass", rocket["propellant_mass"]),
                         rocket["propellant_mass"], rocket["mass"], given.get("rocket.mass", rocket["mass"]))
        burn_time = rocket["propellant_mass"] / mu
        origin["rocket.burn_time"] = "(from propellant_mass / mass_flow_rate)"
    elif burn_time is not None and rocket.get("mass_flow_rate", 0.0) > 0:
        shown = f"{given.get('rocket.mass_flow_rate', rocket['mass_flow_rate'])} × {given.get('rocket.burn_time', burn_time)}"
        check_propellant("rocket.mass_flow_rate × rocket.burn_time", shown, rocket["mass_flow_rate"] * burn_time,
                         rocket["mass"], given.get("rocket.mass", rocket["mass"]))

    plane, alpha_A = None, disturbances.get("aircraft_angle_of_attack")
    if aircraft is not None:
        if "dive_angle" not in launch:
            raise InputError("missing field launch.dive_angle (δ): [aircraft]'s (32)-(33) need the dive angle, "
                             "e.g. dive_angle = \"30 deg\" in [launch] (0 for level flight)")
        plane = Aircraft(**aircraft, dive_angle=launch["dive_angle"])
        if alpha_A is not None:
            raise InputError("disturbances.aircraft_angle_of_attack given together with [aircraft]: α_A comes "
                             "from (32)-(33) with the aircraft's data; give one of them")
        from rocket_sym.numeric.dispersion import formulas

        alpha_A = float(formulas().aircraft_angle_of_attack(
            W=plane.weight, S=plane.wing_area, C_N_alpha_A=plane.CN_alpha, delta=plane.dive_angle,
            a=plane.acceleration, g=STANDARD_GRAVITY, rho_a=launch["air_density"], V_A=plane.speed))
        if not alpha_A > 0:
            raise InputError(f"[aircraft] gives α_A = {alpha_A:.6g} rad by (32)-(33): W′ = W(cos δ + a/g) must be "
                             "> 0 (check dive_angle and acceleration)")
        origin["disturbances.aircraft_angle_of_attack"] = "(from [aircraft] by (32)-(33))"
    launch_speed = launch.get("speed")
    if launch_speed is None:
        if plane is None:
            raise InputError("missing field launch.speed (V₁): expected a speed, e.g. speed = \"450 knot\" "
                             "(or an [aircraft] table, whose speed V_A it then defaults to)")
        launch_speed = plane.speed
        origin["launch.speed"] = "(not given: the aircraft's speed V_A)"
    return {"CM_alpha": CM_alpha, "thrust_offset": thrust_offset, "burn_time": burn_time,
            "launch_speed": launch_speed, "aircraft": plane, "aircraft_angle_of_attack": alpha_A,
            "origin": origin}, notices


MOVED = {
    "full_model.burn_time": ("rocket.burn_time", "the motor's burn time is the rocket's, used by assess and the "
                                                "fuller model alike"),
    "full_model.propellant_mass": ("rocket.propellant_mass", "the propellant is the rocket's, used by assess and the "
                                                            "fuller model alike"),
    "aircraft.dive_angle": ("launch.dive_angle", "the dive is the launch's direction below the horizon: (32)-(33) "
                                                 "and the fuller model's gravity use the same one, with or without "
                                                 "[aircraft]"),
    "full_model.dive_angle": ("launch.dive_angle", "the dive is the launch's direction below the horizon: (32)-(33) "
                                                   "and the fuller model's gravity use the same one"),
}
"""Fields read in a second place (deprecated) → their one home, and why it is there."""


def relocate(tables: dict, given: dict) -> list:
    """Move each deprecated field of :data:`MOVED` to its one home; refuse two different values.

    Parameters
    ----------
    tables : dict
        ``{"rocket": {...}, "launch": {...}, "aircraft": {...}, "full_model": {...}}``: parsed SI values by
        field key, changed in place (the deprecated keys are removed, their homes filled).
    given : dict
        ``{"rocket.burn_time": "1.4 s", ...}``: the values as written, for the messages.

    Returns
    -------
    list of str
        A deprecation notice for each field read in its old place.

    Raises
    ------
    InputError
        A field given in both places with different values, naming both.

    Examples
    --------
    >>> tables = {"rocket": {}, "launch": {}, "full_model": {"burn_time": 1.4}}
    >>> relocate(tables, {"full_model.burn_time": "1.4 s"})[0][:56]
    'full_model.burn_time is read as rocket.burn_time (its on'
    >>> tables["rocket"]
    {'burn_time': 1.4}
    """
    notices, moved = [], set()
    for old, (new, why) in MOVED.items():
        old_table, old_key = old.split(".")
        new_table, new_key = new.split(".")
        if old_key not in tables.get(old_table, {}):
            continue
        value = tables[old_table].pop(old_key)
        home = tables.setdefault(new_table, {})
        if new_key in home:
            if not math.isclose(home[new_key], value, rel_tol=1e-9, abs_tol=1e-12):
                raise InputError(f"{old} = {given.get(old)!r} contradicts {new} = {given.get(new)!r}: one quantity "
                                 f"in two places; give it once, as {new} ({why})")
            notices.append(f"{old} repeats {new}: please remove it ({new} is its one place: {why})")
            continue
        home[new_key] = value
        moved.add(new_key)
        given.setdefault(new, given.get(old))
        notices.append(f"{old} is read as {new} (its one place: {why}); please move it (deprecated)")
    rocket = tables.get("rocket", {})
    if moved & {"burn_time", "propellant_mass"} and {"burn_time", "propellant_mass"} <= rocket.keys() \
            and rocket.get("mass_flow_rate", 0.0) > 0:
        # Both moved from [full_model], where they could be given together: consistent with μ, one is enough.
        t_b, m_p, mu = rocket["burn_time"], rocket["propellant_mass"], rocket["mass_flow_rate"]
        if math.isclose(m_p, mu * t_b, rel_tol=1e-6):
            del rocket["propellant_mass"]
    return notices


def renamed(table: str, raw: dict) -> tuple[dict, list]:
    """Read the old field names as the new ones, with a notice each.

    Parameters
    ----------
    table : str
        Table name (only ``"rocket"`` has renamed fields).
    raw : dict
        The table as TOML gives it.

    Returns
    -------
    raw : dict
        A copy with the new names.
    notices : list of str
    """
    if table != "rocket":
        return raw, []
    out, notices = dict(raw), []
    for old, new in RENAMED.items():
        if old in out:
            if new in out:
                raise InputError(f"rocket.{old} and rocket.{new} are the same field (renamed): give rocket.{new}")
            out[new] = out.pop(old)
            notices.append(f"rocket.{old} is read as rocket.{new}: {RENAME_WHY[new]}; please rename it")
    return out, notices
