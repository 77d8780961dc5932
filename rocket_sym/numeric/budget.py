"""The error budget's bookkeeping: burnout, the checks of the report's assumptions, and the total.

**Burnout.**  With ``rocket.burn_time`` (or ``propellant_mass`` / ``mass_flow_rate``) the burnout point is
computed from the generated formulas of :mod:`rocket_sym.symbolic.burnout`: τ_b, the distance ℓ_b flown
(units of λ/2π; one yaw cycle is 2π), the speed V_b and the burnt mass fraction f_b.  A burnout beyond
x − x₁ = :data:`BURNOUT_LIMIT` is refused naming ``rocket.burn_time`` and the longest burn time of the rocket.

**Checks**, each naming the report's assumption it measures (:data:`ASSUMPTIONS`):

=====================================  ============  ==============================================
check                                  assumption    warns when
=====================================  ============  ==============================================
burnout before one yaw cycle           7             ℓ_b < 2π
burnout before x − x₁ = 36             7             ℓ_b < 36 (the report's 36 has thrust throughout)
burnt mass fraction                    5             f_b > 10 %
peak angle of attack                   3             max |α| > 0.1 rad along the flight
speed reached                          3, 7          the speed at the evaluation point enters Mach
                                                     0.8-1.2 (sea-level sound speed), where C_Nα,
                                                     C_Mα change; always reported as a number
=====================================  ============  ==============================================

**Total.**  Two kinds of dispersion source, combined by what their inputs are:

* **1σ sources**: the ``[disturbances]`` variations are one standard deviation of round-to-round variation
  (α_A's variations, ΔV₁/V₁, v; θ_F and C are the mean flow), so these sources' mils are 1σ in their plane;
* **magnitude sources** (:data:`UNIFORM_DIRECTION`): the thrust offset ε and the trim δ_t are nominal
  magnitudes whose direction is uniform in roll angle from round to round; an error of fixed size m in a
  direction φ uniform on the circle has, in any plane, the component m cos φ with variance m²/2: σ = m/√2.

Being independent causes, they combine as σ = √(Σ σᵢ² + Σ mⱼ²/2): the **1σ per plane** of the error, with
each 1σ source counted wholly in the plane considered (exact in its own plane, an upper bound in the other).
It is not a CEP: the magnitude sources make a ring, not a normal distribution (``rocket-sym montecarlo``
samples the same sources in their directions and gives the CEP and the ellipses).  Deviations are
systematic (sight corrections); their signs depend on the installation, which the file does not give, so
they are summed in magnitude (an upper bound of the combined correction).  :func:`total` names the sources
it uses, which are which, and the rule.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from rocket_sym.codegen.formula_modules import burnout_module
from rocket_sym.numeric.dispersion import ONE_YAW_CYCLE, formulas
from rocket_sym.numeric.records import FieldsToDict

__all__ = ["ASSUMPTIONS", "UNIFORM_DIRECTION", "MASS_FRACTION_LIMIT", "BURNOUT_LIMIT", "Burnout", "burnout", "Check",
           "checks", "total", "generated"]

ASSUMPTIONS = {
    1: "The yawing motion is planar.",
    2: "Lift and static moment are the only aerodynamic forces considered. Drag and damping moment are ignored.",
    3: "The aerodynamic forces are linear functions of the angle of attack, and are proportional to the square "
       "of the flight speed. The aerodynamic coefficients are true constants, independent of Mach number, "
       "Reynolds number, or other parameters.",
    4: "The thrust of the rocket remains constant, but may be misaligned with the longitudinal axis of symmetry "
       "of the rocket.",
    5: "The mass and moment of inertia of the rocket remain constant.",
    6: "The mass flow rate through the rocket exhaust may be large enough to cause jet damping.",
    7: "The thrust force continues to act throughout the entire flight, or at least for several yaw cycles.",
}
"""The report's seven assumptions ("Approach to the mechanical analysis"), verbatim."""

UNIFORM_DIRECTION = ("off_axis_thrust", "off_axis_thrust_one_cycle", "off_axis_thrust_rolled", "trim")
"""Error sources given as a magnitude whose direction is uniform in roll angle (the thrust offset ε, the trim
δ_t: properties of the rocket as built, in a random roll position): their per-plane σ is the magnitude/√2."""

BURNOUT_LIMIT = 3600.0
"""Largest x − x₁ (units of λ/2π; 100 times the report's 36, about 570 yaw cycles) at which a burn may end:
the errors settle within a few yaw cycles, so a later burnout is the report's thrust throughout
(assumption 7) for every value computed, and the flights to it would only cost steps."""

MASS_FRACTION_LIMIT = 0.10
"""Burnt mass fraction beyond which assumption 5 (constant mass and inertia) is warned about."""

TRANSONIC = (0.8, 1.2)


generated = burnout_module
"""``generated()``: the generated NumPy module of :mod:`rocket_sym.symbolic.burnout` (one function per id;
:func:`rocket_sym.codegen.formula_modules.burnout_module`)."""


@dataclass(frozen=True)
class Burnout(FieldsToDict):
    """Where the motor stops.

    Attributes
    ----------
    burn_time : float
        t_b, s.
    tau_b : float
    distance : float
        ℓ_b = x − x₁ at burnout, units of λ/2π.
    yaw_cycles : float
        ℓ_b / 2π.
    speed : float
        V_b, m/s.
    mass_fraction : float
        f_b = μ t_b / M.
    """

    burn_time: float
    tau_b: float
    distance: float
    yaw_cycles: float
    speed: float
    mass_fraction: float


def burnout(rocket, p) -> Burnout | None:
    """The burnout point of a rocket with a burn time (None without one).

    Parameters
    ----------
    rocket : Rocket
    p : Parameters

    Returns
    -------
    Burnout or None
    """
    if rocket.burn_time is None:
        return None
    g = generated()
    t_b = rocket.burn_time
    tau_b = float(g.burnout_tau(k=p.k_per_s4, t_b=t_b, tau1=p.tau1))
    ell = float(g.burnout_distance(tau1=p.tau1, tau_b=tau_b))
    if not ell <= BURNOUT_LIMIT:
        from rocket_sym.errors import InputError

        longest = float(formulas().flight_time(ell=BURNOUT_LIMIT, k=p.k_per_s4, tau1=p.tau1))
        raise InputError(f"rocket.burn_time = {rocket.given.get('rocket.burn_time', t_b)!r} ({t_b:.6g} s) puts burnout "
                         f"at x − x₁ = {ell:.4g} λ/2π ({ell / ONE_YAW_CYCLE:.3g} yaw cycles): expected burnout by "
                         f"x − x₁ = {BURNOUT_LIMIT:g} (burn_time <= {longest:.4g} s for this rocket); a burn that long "
                         "is the report's thrust throughout (assumption 7) for every error: leave burn_time out")
    return Burnout(t_b, tau_b, ell, ell / ONE_YAW_CYCLE,
                   float(g.burnout_speed(M=rocket.mass, T=rocket.thrust, V_1=rocket.launch.speed, t_b=t_b)),
                   float(g.burnt_mass_fraction(M=rocket.mass, mu=rocket.mass_flow_rate, t_b=t_b)))


@dataclass(frozen=True)
class Check(FieldsToDict):
    """One check of an assumption for this rocket.

    Attributes
    ----------
    id : str
    assumptions : tuple of int
        The report's assumptions (1-7) it measures.
    value : float
        What was measured.
    limit : float
        Where the warning starts.
    unit : str
    ok : bool
    message : str
        The warning (or the statement, when ok).
    """

    id: str
    assumptions: tuple
    value: float
    limit: float
    unit: str
    ok: bool
    message: str


def _named(numbers) -> str:
    return "; ".join(f"assumption {n}: \"{ASSUMPTIONS[n]}\"" for n in numbers)


def checks(rocket, p, burn: Burnout | None, peak_angles: dict, large_angle: float, end_speed: float,
           end_label: str) -> list[Check]:
    """The checks of :mod:`this module's table <rocket_sym.numeric.budget>`.

    Parameters
    ----------
    rocket : Rocket
    p : Parameters
    burn : Burnout or None
    peak_angles : dict
        ``{source: largest |α|, rad}``.
    large_angle : float
        The |α| limit, rad.
    end_speed : float
        Speed at the evaluation point, m/s.
    end_label : str
        Which point that is ("burnout", "x − x₁ = 36").

    Returns
    -------
    list of Check
    """
    out = []
    if burn is not None:
        cycle = ONE_YAW_CYCLE
        out.append(Check(
            "burnout_before_one_yaw_cycle", (7,), burn.distance, cycle, "λ/2π", burn.distance >= cycle,
            f"burnout after x − x₁ = {burn.distance:.3g} (λ/2π), {burn.yaw_cycles:.2f} yaw cycles: "
            + ("before one yaw cycle: the thrust does not act for several yaw cycles and the error is not "
               "settled at burnout; the coast after it (with drag) decides. " if burn.distance < cycle else "")
            + _named((7,))))
        out.append(Check(
            "burnout_before_36", (7,), burn.distance, 36.0, "λ/2π", burn.distance >= 36.0,
            f"the report's values at x − x₁ = 36 assume thrust to there; this rocket burns out at "
            f"{burn.distance:.3g}: its errors are given at burnout as well (y/x and the flight-path angle). "
            + _named((7,))))
        out.append(Check(
            "burnt_mass_fraction", (5,), burn.mass_fraction, MASS_FRACTION_LIMIT, "1",
            burn.mass_fraction <= MASS_FRACTION_LIMIT,
            f"{100 * burn.mass_fraction:.3g} % of the mass is burnt by burnout (μ t_b / M; limit "
            f"{100 * MASS_FRACTION_LIMIT:.0f} %): M, I and the jet damping change along the burn. " + _named((5,))))
    worst = max(peak_angles.items(), key=lambda kv: kv[1], default=(None, 0.0))
    out.append(Check(
        "peak_angle_of_attack", (3,), worst[1], large_angle, "rad", worst[1] <= large_angle,
        f"largest angle of attack {worst[1]:.3g} rad" + (f" ({worst[0]})" if worst[0] else "")
        + f" (limit {large_angle} rad): the forces are linear in α only for small α. " + _named((3,))))
    from rocket_sym.numeric.atmosphere import launch_atmosphere

    a_s = launch_atmosphere(rocket.launch).speed_of_sound  # the standard atmosphere of the launch's air
    mach = (rocket.launch.speed / a_s, end_speed / a_s)
    crosses = mach[0] < TRANSONIC[1] and mach[1] > TRANSONIC[0]
    measured = (3, 7) if burn is None else (3,)  # without a burn time the speed is that of endless thrust
    out.append(Check(
        "speed_reached", measured, end_speed, TRANSONIC[0] * a_s, "m/s", not crosses,
        f"speed from {rocket.launch.speed:.4g} m/s at launch to {end_speed:.4g} m/s at {end_label} (Mach "
        f"{mach[0]:.2f} to {mach[1]:.2f} at the launch's speed of sound {a_s:.4g} m/s)" + (": through the transonic range, where C_Nα and C_Mα "
                                                           "are not constants. " if crosses else ". ")
        + _named(measured)))
    return out


def total(errors: dict, dispersion_ids, deviation_ids) -> dict:
    """Per-plane 1σ of the independent dispersions (1σ sources, and magnitudes of uniform direction over √2);
    sum of the deviations' magnitudes.

    Parameters
    ----------
    errors : dict
        ``{id: mils}`` of every error source computed.
    dispersion_ids, deviation_ids : iterable of str
        The sources to combine (one per physical cause: the windowed form where there is one, the
        off-axis thrust rolled when it is valid).

    Returns
    -------
    dict
        ``{"dispersion_mils", "deviation_mils", "sources": {"dispersion": [...], "deviation": [...]},
        "statistics": {"one_sigma": [...], "magnitude_uniform_direction": [...]}, "rule": str}``;
        ``dispersion_mils`` is the per-plane 1σ.

    Examples
    --------
    >>> t = total({"off_axis_thrust": 2.0, "gust_dispersion": 1.0}, ["off_axis_thrust", "gust_dispersion"], [])
    >>> round(t["dispersion_mils"], 6) == round(math.sqrt(2.0**2 / 2 + 1.0**2), 6), t["statistics"]["one_sigma"]
    (True, ['gust_dispersion'])
    """
    disp = [i for i in dispersion_ids if i in errors]
    dev = [i for i in deviation_ids if i in errors]
    ring = [i for i in disp if i in UNIFORM_DIRECTION]
    normal = [i for i in disp if i not in UNIFORM_DIRECTION]
    return {
        "dispersion_mils": math.sqrt(sum(errors[i] ** 2 for i in normal) + sum(errors[i] ** 2 / 2 for i in ring)),
        "deviation_mils": sum(abs(errors[i]) for i in dev),
        "sources": {"dispersion": disp, "deviation": dev},
        "statistics": {"one_sigma": normal, "magnitude_uniform_direction": ring},
        "rule": "dispersion: the 1σ per plane of the total. The sources from the [disturbances] variations "
                f"({', '.join(normal) or 'none here'}) are 1σ in their plane (the values are one standard "
                "deviation); the sources given as a nominal magnitude whose direction is uniform in roll angle "
                f"({', '.join(ring) or 'none here'}: the thrust offset, the trim) have σ = magnitude/√2 in any "
                "plane (m cos φ, φ uniform on the circle). Independent causes: σ = √(Σ σᵢ² + Σ mⱼ²/2), each 1σ "
                "source counted wholly in the plane considered (exact in its plane, an upper bound in the "
                "other). Not a CEP: the magnitudes make a ring, not a normal distribution (rocket-sym "
                "montecarlo gives the CEP and ellipses). deviation: the systematic sight corrections named, "
                "summed in magnitude (their signs depend on the installation; an upper bound).",
    }
