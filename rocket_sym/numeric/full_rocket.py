"""A rocket file's data for the fuller model, and the report's assumptions restored one at a time.

:func:`full_model_of` reads ``[rocket]`` (with the burn time and propellant), ``[launch]`` (with the dive
angle) and the optional ``[full_model]`` table
(:data:`rocket_sym.numeric.rocket.FULL_MODEL_FIELDS`) into a :class:`~rocket_sym.numeric.full.FullModel`,
with a note for every value that is not given and what stands in for it.  :data:`ASSUMPTIONS` lists the
report's assumptions the fuller model drops, and :func:`restore` puts one (or all) of them back.

Examples
--------
>>> from importlib.resources import files
>>> from rocket_sym.numeric.rocket import load_rocket
>>> model, notes = full_model_of(load_rocket(files("rocket_sym.data") / "generic.toml"))
>>> model.C_D, model.s_m
(0.35, 1.0)
"""

from __future__ import annotations

import math

from rocket_sym.numeric.dispersion import metres
from rocket_sym.numeric.full import STANDARD_GRAVITY, FullModel
from rocket_sym.numeric.input_limits import MAX_PROPELLANT_FRACTION, check_propellant
from rocket_sym.numeric.thrust_curve import load_thrust_curve

__all__ = ["ASSUMPTIONS", "KEPT", "full_model_of", "restore", "full_trajectory", "mach_coverage", "freeze_tables"]

ASSUMPTIONS = {
    "2_drag": "assumption 2: no drag",
    "2_damping": "assumption 2: no aerodynamic pitch damping",
    "3_coefficients": "assumption 3: coefficients independent of Mach number",
    "4_constant_thrust": "assumption 4: constant thrust (the curve's average over its burn)",
    "5_constant_mass": "assumption 5: constant mass and inertia",
    "7_thrust_throughout": "assumption 7: the thrust acts throughout the flight (no burnout)",
    "gravity": "no gravity (the report's axes have none; assumption 1 keeps the yaw plane)",
}
"""The report's simplifications the fuller model drops, by key; :func:`restore` puts each back."""

KEPT = ("assumption 1 (planar motion: one yaw plane, no roll and no wind; cross flow and gust enter as their "
        "equivalent yaw rates (40), (43)) and assumption 6 (the jet damping η T(t) r_e², as the report models it)")
"""What the fuller model still rests on of the report's assumptions, whatever the rocket file gives."""


def full_model_of(rocket) -> tuple[FullModel, list[str]]:
    """The fuller model of a rocket file, and notes on what was not given.

    Parameters
    ----------
    rocket : Rocket
        From :func:`~rocket_sym.numeric.rocket.load_rocket`: the tables of this module's docstring, with
        its thrust curve and Mach table when given.

    Returns
    -------
    FullModel, list of str
        The model in SI, and notes: each value not given and what stands in for it (e.g.
        ``"full_model.pitch_damping not given: no aerodynamic damping"``), the air at launch, the Mach
        table's values at the launch Mach, a climb, a burn time the thrust curve replaces.

    Raises
    ------
    InputError
        A propellant mass, ``full_model.burnout_inertia`` or ``full_model.pitch_damping`` that the rocket's
        mass, inertia and stiffness contradict; a bad thrust curve (:func:`load_thrust_curve`).
    """
    data, notes = rocket.full_model, []
    v = rocket.symbol_values()
    curve = load_thrust_curve(rocket.thrust_curve) if rocket.thrust_curve else None
    if curve is not None:
        notes.extend(curve.notes)
        T, t_b = curve.average_thrust, curve.burn_time
        if rocket.burn_time is not None:
            notes.append(f"rocket.burn_time ignored by the fuller model: the thrust curve burns {t_b:.4g} s")
    else:
        T = v["T"]
        t_b = rocket.burn_time if rocket.burn_time is not None else math.inf
        if rocket.burn_time is None:
            notes.append("rocket.burn_time not given: the thrust acts throughout (assumption 7 kept)")
    propellant, source = rocket.propellant_mass, ("rocket.propellant_mass", rocket.given.get("rocket.propellant_mass"))
    if propellant is None and curve is not None and curve.propellant_mass is not None:
        propellant, source = curve.propellant_mass, (f"the propellant mass of {curve.source}'s header",
                                                     f"{curve.propellant_mass:g} kg")
    if propellant is None and math.isfinite(t_b) and v["mu"] > 0:
        propellant = v["mu"] * t_b
        source = ("rocket.mass_flow_rate × the burn time", f"{rocket.given.get('rocket.mass_flow_rate')} × {t_b:.4g} s")
        notes.append(f"rocket.propellant_mass not given: μ t_b = {propellant:.4g} kg")
    if propellant is None:
        notes.append("no propellant mass (no burn time or mass flow): constant mass (assumption 5 kept)")
    impulse = curve.total_impulse if curve is not None else T * t_b
    M, I = v["M"], v["I"]
    if propellant is not None:
        check_propellant(source[0], source[1], propellant, M, rocket.given.get("rocket.mass"))
    burnt = propellant or 0.0
    if "burnout_inertia" in data:
        I_b = data["burnout_inertia"]
        # Burning takes mass away, so the inertia can only fall, and by no more than the mass may
        # (MAX_PROPELLANT_FRACTION): a burnout mass of a tenth with the same radius of gyration.
        low = I * (1 - MAX_PROPELLANT_FRACTION)
        if not low <= I_b <= I:
            from rocket_sym.errors import InputError

            raise InputError(f"full_model.burnout_inertia = {rocket.given.get('full_model.burnout_inertia', I_b)!r} "
                             f"({I_b:.4g} kg m²): expected {low:.4g} <= burnout_inertia <= {I:.4g} kg m² (at most "
                             f"rocket.transverse_inertia: burning only takes mass away; at least {1 - MAX_PROPELLANT_FRACTION:g} "
                             "of it, as the burnout mass must be)")
    else:
        I_b = I * (M - burnt) / M
        if burnt:
            notes.append(f"full_model.burnout_inertia not given: I M_b/M = {I_b:.4g} kg m²")
    eta = v["mu"] / T if v["mu"] > 0 else (burnt / impulse if burnt and math.isfinite(impulse) else 0.0)
    flow = None
    if burnt and math.isfinite(impulse) and impulse > 0:
        rate = burnt / impulse  # kg per N s: the flow follows the thrust
        if curve is not None:
            flow = (curve.times, tuple(rate * f for f in curve.thrusts))
        else:
            flow = ((0.0, t_b), (rate * T, rate * T))
    drag_table = rocket.mach_table is not None and "drag_coefficient" in rocket.mach_table.columns
    for key, what in (("drag_coefficient", "no drag"), ("pitch_damping", "no aerodynamic damping")):
        if key not in data and not (key == "drag_coefficient" and drag_table):
            notes.append(f"full_model.{key} not given: {what}")
    from rocket_sym.numeric.atmosphere import launch_atmosphere

    delta = rocket.launch.dive_angle or 0.0
    if delta < 0:
        notes.append(f"launch.dive_angle = {math.degrees(delta):.4g}°: a climb (the report's attacks are dives); gravity "
                     f"slows the rocket along its path by g sin {math.degrees(-delta):.4g}° = "
                     f"{data.get('gravity', STANDARD_GRAVITY) * math.sin(-delta):.3g} m/s², and bends it down by "
                     f"g cos δ as in a dive")
    air = launch_atmosphere(rocket.launch)
    notes.append(f"air at launch: {air.basis}")
    tables = _tables(rocket, air.speed_of_sound, notes)
    model = FullModel(
        rho_a=v["rho_a"], A=v["A"], D=v["D"], L=v["L"], epsilon=v["epsilon"], C_N_alpha=v["C_N_alpha"],
        C_M_alpha=v["C_M_alpha"], C_D=data.get("drag_coefficient", 0.0), C_M_q=data.get("pitch_damping", 0.0),
        M=M, I=I, kappa_I=(I - I_b) / burnt if burnt else 0.0, eta=eta, r_e=v["r_e"],
        g=data.get("gravity", STANDARD_GRAVITY), delta=delta, a_s=air.speed_of_sound,
        s_m=1.0 if burnt else 0.0, T=T, t_b=t_b, thrust_curve=curve.table() if curve is not None else None,
        mass_flow_curve=flow, **tables)
    _check_damping(model, rocket.given.get("full_model.pitch_damping"))
    return model, notes


MAX_DAMPING_RATIO = 1.0
"""Largest damping ratio ζ of the yaw that ``full_model.pitch_damping`` may give (critical damping)."""


def _check_damping(model: FullModel, raw) -> None:
    """Refuse an aerodynamic damping beyond critical: ζ = −(C_mq + C_mα̇) (D/4) (ρ_a A D/(2 I C_Mα))^½.

    The damping moment (C_mq + C_mα̇) ρ_a V² A D (D θ̇/2V)/2 over I against the yaw frequency
    V (C_Mα ρ_a A D/(2I))^½ of (5), at the smallest inertia (burnout) and C_Mα of the flight, where ζ is
    largest.  Finned rockets have ζ of a few hundredths; beyond 1 the yaw no longer oscillates, and the
    integrator's step rule (4 steps per radian of yaw phase) no longer resolves the damping.
    """
    stiffness = float(min(model.C_M_alpha_table[1])) if model.C_M_alpha_table is not None else model.C_M_alpha
    per_unit = model.D / 4 * math.sqrt(model.rho_a * model.A * model.D / (2 * model.smallest_inertia() * stiffness))
    if -model.C_M_q * per_unit > MAX_DAMPING_RATIO:
        from rocket_sym.errors import InputError

        # The bound rounded inward (towards 0) at 4 digits, so the value printed is one accepted; ζ with
        # digits enough to show it is above 1.
        bound = -MAX_DAMPING_RATIO / per_unit
        scale = 10.0 ** (math.floor(math.log10(-bound)) - 3)
        shown = math.ceil(bound / scale) * scale
        zeta = -model.C_M_q * per_unit
        digits = max(4, 1 - math.floor(math.log10(zeta - MAX_DAMPING_RATIO)) + 1)
        raise InputError(f"full_model.pitch_damping = {raw} gives the yaw a damping ratio ζ = "
                         f"{zeta:.{digits}g} at burnout, beyond critical damping (ζ = 1): expected "
                         f"{shown:.4g} <= pitch_damping <= 0 for this rocket (ζ = −(C_mq + "
                         "C_mα̇) (D/4) (ρ_a A D/(2 I C_Mα))^½ at its smallest inertia and C_Mα; finned rockets have "
                         "ζ of a few hundredths, and beyond 1 the yaw no longer oscillates and the integrator's step "
                         "rule no longer resolves the damping)")


def _tables(rocket, a_s, notes) -> dict:
    """The Mach tables as FullModel fields, with a note on each beside the constant the linear theory uses."""
    from rocket_sym.numeric.mach_table import MODEL_NAMES

    table = rocket.mach_table
    if table is None:
        return {}
    mach = rocket.launch.speed / a_s
    constants = {"CN_alpha": rocket.CN_alpha, "CM_alpha": rocket.CM_alpha,
                 "drag_coefficient": rocket.full_model.get("drag_coefficient", 0.0)}
    out = {}
    for column, values in table.columns.items():
        out[f"{MODEL_NAMES[column]}_table"] = (table.mach, values)
        at_launch = table.value_at(column, mach)
        where = "full_model.drag_coefficient" if column == "drag_coefficient" else f"rocket.{column}"
        differs = abs(at_launch - constants[column]) > 1e-9 * max(abs(at_launch), 1.0)
        notes.append(f"full_model.mach_table.{column}: {at_launch:.4g} at the launch Mach {mach:.3f}"
                     + (f"; the linear theory uses {where} = {constants[column]:.4g}"
                        f" ({100 * (constants[column] / at_launch - 1) if at_launch else math.inf:+.1f} %)"
                        if differs and column != "drag_coefficient" else ""))
    lo, hi = table.mach[0], table.mach[-1]
    if not lo <= mach <= hi:
        notes.append(f"warning: the launch Mach {mach:.3f} lies outside the table's {lo:g} to {hi:g}: the "
                     "coefficients are held at the table's end values there")
    return out


def mach_coverage(model: FullModel, flight) -> list[str]:
    """A warning when the flights' Mach range leaves the model's tables, or, without tables, crosses the
    transonic range on constant coefficients (empty otherwise).

    Parameters
    ----------
    model : FullModel
    flight : FullFlight
        Its ``mach_min`` and ``mach_max``.

    Returns
    -------
    list of str
    """
    if flight.mach_min is None:
        return []
    low, high = float(min(flight.mach_min)), float(max(flight.mach_max))
    if not model.has_mach_tables():
        from rocket_sym.numeric.budget import TRANSONIC

        if low < TRANSONIC[1] and high > TRANSONIC[0]:
            return [f"warning: the flight reaches Mach {low:.3f} to {high:.3f}, through the transonic range "
                    f"{TRANSONIC[0]:g} to {TRANSONIC[1]:g}, on constant coefficients (assumption 3 kept by the "
                    "fuller model too): its values there are as uncertain as the linear theory's; give "
                    "[full_model.mach_table]"]
        return []
    points = [t[0] for t in (model.C_N_alpha_table, model.C_M_alpha_table, model.C_D_table) if t is not None]
    lo, hi = min(p[0] for p in points), max(p[-1] for p in points)
    if lo <= low and high <= hi:
        return []
    return [f"warning: the flight reaches Mach {low:.3f} to {high:.3f}, beyond the Mach table's {lo:g} to {hi:g}: "
            "outside it the coefficients are held at the table's end values (an extrapolation; extend the table)"]


def freeze_tables(model: FullModel, speed: float) -> FullModel:
    """The model with each Mach table replaced by its value at the launch Mach ``speed``/a_s (assumption 3).

    Parameters
    ----------
    model : FullModel
    speed : float
        Launching speed V₁, m/s.

    Returns
    -------
    FullModel
    """
    import numpy as np

    mach = speed / model.a_s
    frozen = {}
    for name in ("C_N_alpha", "C_M_alpha", "C_D"):
        table = getattr(model, f"{name}_table")
        if table is not None:
            frozen[name] = float(np.interp(mach, *table))
    return model.with_changes(C_N_alpha_table=None, C_M_alpha_table=None, C_D_table=None, **frozen)


def restore(model: FullModel, key: str, speed: float | None = None) -> FullModel:
    """The model with one of the report's assumptions put back (``"all"``: every one).

    Parameters
    ----------
    model : FullModel
    key : str
        A key of :data:`ASSUMPTIONS`, or ``"all"``.
    speed : float, optional
        Launching speed V₁, m/s: ``"3_coefficients"`` freezes Mach tables at the launch Mach V₁/a_s
        (:func:`freeze_tables`); without it, the constants the linear theory uses replace them (as
        ``"all"`` always does, so that every assumption restored is the linear theory's rocket).

    Returns
    -------
    FullModel
    """
    if key == "all":
        for k in ASSUMPTIONS:
            model = restore(model, k)
        return model.with_changes(mass_flow_curve=None, eta=model.eta)
    if key == "2_drag":
        return model.with_changes(C_D=0.0, C_D_table=None)
    if key == "2_damping":
        return model.with_changes(C_M_q=0.0)
    if key == "3_coefficients":
        if speed is not None:
            return freeze_tables(model, speed)
        return model.with_changes(C_N_alpha_table=None, C_M_alpha_table=None, C_D_table=None)
    if key == "4_constant_thrust":
        if model.thrust_curve is None:
            return model
        return model.with_changes(thrust_curve=None, t_b=model.thrust_curve[0][-1])
    if key == "5_constant_mass":
        return model.with_changes(s_m=0.0)
    if key == "7_thrust_throughout":
        if model.thrust_curve is not None:
            times, thrusts = model.thrust_curve
            # After the curve, its average thrust continues; the propellant flow (the mass) stops as it did.
            tail = (times[-1] * (1 + 1e-9), 1e9)
            flow = model.mass_flow_curve
            return model.with_changes(thrust_curve=(tuple(times) + tail, tuple(thrusts) + (model.T, model.T)),
                                      mass_flow_curve=flow)
        return model.with_changes(t_b=math.inf)
    if key == "gravity":
        return model.with_changes(g=0.0)
    raise KeyError(f"unknown assumption {key!r}; expected one of {', '.join(ASSUMPTIONS)} or 'all'")


def full_trajectory(rocket, theta1=0.0, thetadot1=0.0, range=None, time=None, model=None):  # noqa: A002
    """The rocket's own flight in the fuller model, to a range or for a time.

    Parameters
    ----------
    rocket : Rocket or str or path-like
        A loaded rocket or its file.
    theta1 : float
        Initial yaw angle θ₁, rad.
    thetadot1 : float
        Initial yaw rate as the report's dimensionless θ̇₁ of (25) (the physical rate is θ̇₁ divided by
        the rocket's factor (λM/(2πT))^(1/2)).
    range : float, optional
        Fly to x = ``range`` metres from the launch point (default: x − x₁ = 36 λ/2π, the report's).
    time : float, optional
        Fly for ``time`` seconds instead.
    model : FullModel, optional
        Instead of the rocket file's (e.g. with assumptions restored by :func:`restore`).

    Returns
    -------
    FullFlight
        The end state and ``steps`` (every integration step).

    Examples
    --------
    >>> from importlib.resources import files
    >>> flight = full_trajectory(files("rocket_sym.data") / "generic.toml", theta1=0.01, range=500.0)
    >>> round(float(flight.x[0]), 6), len(flight.steps["t"]) > 10
    (500.0, True)
    """
    from rocket_sym.errors import InputError
    from rocket_sym.numeric.full import integrate
    from rocket_sym.numeric.parameters import rocket_parameters
    from rocket_sym.numeric.rocket import Rocket, load_rocket

    if not isinstance(rocket, Rocket):
        rocket = load_rocket(rocket)
    if range is not None and time is not None:
        raise InputError("give a range or a time to fly, not both")
    p = rocket_parameters(rocket)
    if model is None:
        model, _ = full_model_of(rocket)
    end = ("time", time) if time is not None else ("range", range if range is not None else metres(p.lambda_m))
    for name, value in (("theta1", theta1), ("thetadot1", thetadot1)):
        if not (isinstance(value, (int, float)) and math.isfinite(value)):
            raise InputError(f"{name} must be a finite number, got {value!r}")
    # Shorter than any step resolves, the flight's checks would misread it; longer, the flat earth of the
    # fuller model (one uniform gravity, fixed axes) has long stopped holding.
    option, unit, shortest, longest = ("--time", "s", 1e-6, 1e5) if time is not None else ("--range", "m", 1e-3, 1e7)
    if not shortest <= end[1] <= longest:
        raise InputError(f"{option} = {end[1]!r} {unit}: expected {shortest:g} to {longest:g} {unit} (below, shorter "
                         "than a step resolves; above, beyond the flat earth of the fuller model)")
    try:
        return integrate(model, rocket.launch.speed, theta1, thetadot1 / p.thetadot_factor_s, end=end, record=True)
    except InputError as err:  # say which end was asked for: the integrator speaks of its own scaled distance
        raise InputError(f"{option} = {end[1]!r} {unit}: {err}") from None
