"""The report's conclusion on launching speed, tested: a sweep of the aircraft's speed.

"It is concluded that with a given rocket and a given airplane, accuracy is enhanced by firing at the highest
practicable flying speed" (weathercocking errors): raising V_A = V₁ raises τ₁ ∝ V₁ (24), which raises the
rocket's tendency 1 − y/x to follow the relative wind, but lowers the airplane's angle of attack α_A ∝ 1/V_A²
(32), and with it every variation Δα_A of (34).  With the aircraft's data (``[aircraft]``) :func:`launch_speed_sweep`
evaluates the weathercocking dispersion (35) at each speed, α_A from (32)-(33) at that speed, beside the same
with α_A held at its value at the file's speed (what a fixed ``aircraft_angle_of_attack`` gives, and why the
conclusion seemed to fail before α_A was computed).

Examples
--------
>>> from importlib.resources import files
>>> import tomllib
>>> from rocket_sym.numeric.rocket import rocket_from_dict
>>> data = tomllib.loads((files("rocket_sym.data") / "generic.toml").read_text())
>>> del data["disturbances"]["aircraft_angle_of_attack"]
>>> data["aircraft"] = {"weight": "20000 lbf", "wing_area": "260 ft**2", "CN_alpha": 4.5,
...                     "dive_angle": "30 deg", "acceleration": "0 ft/s**2", "speed": "450 knot"}
>>> rows = launch_speed_sweep(rocket_from_dict(data), [150.0, 300.0])
>>> rows[0]["dispersion_mils"] > rows[1]["dispersion_mils"], rows[0]["fixed_alpha_mils"] < rows[1]["fixed_alpha_mils"]
(True, True)
"""

from __future__ import annotations

import dataclasses

import numpy as np

from rocket_sym.errors import InputError
from rocket_sym.numeric.dispersion import formulas
from rocket_sym.numeric.parameters import rocket_parameters
from rocket_sym.numeric.rocket_options import STANDARD_GRAVITY

__all__ = ["launch_speed_sweep"]


def _dispersion(f, alpha_A, y_over_x, variations: dict) -> float:
    """(35) for each variation alone, in quadrature (as ``assess``)."""
    names = ("dW_over_W", "drho_over_rho", "dV_A_over_V_A")
    each = [float(f.eq35(alpha_A=alpha_A, y_over_x=y_over_x, **{k: (v if k == name else 0.0) for k in names}))
            for name, v in variations.items()]
    return float(np.sqrt(sum(m**2 for m in each)))


def launch_speed_sweep(rocket, speeds) -> list[dict]:
    """Weathercocking dispersion against the launching speed V₁ = V_A, α_A from (32)-(33) at each speed.

    Parameters
    ----------
    rocket : Rocket
        With ``aircraft`` (the ``[aircraft]`` table) and the variations of ``[disturbances]``.
    speeds : sequence of float
        V_A = V₁, m/s.

    Returns
    -------
    list of dict
        One per speed: ``speed`` (m/s), ``tau1``, ``alpha_A`` (rad), ``y_over_x`` (θ₁ = 1 at x − x₁ = 36),
        ``dispersion_mils`` ((35) with α_A at that speed), ``fixed_alpha_mils`` ((35) with α_A at the file's
        speed), ``report_product`` (the report's τ₁⁻²(1 − y/x)).

    Raises
    ------
    InputError
        Without ``[aircraft]`` or without any of the variations of (34).
    """
    from rocket_sym.numeric.api import drift_ratio

    plane, d = rocket.aircraft, rocket.disturbances
    if plane is None:
        raise InputError("the launch-speed sweep needs the [aircraft] table (α_A from (32)-(33) at each speed)")
    variations = {k: v for k, v in (("dW_over_W", d.weight_factor_variation),
                                    ("drho_over_rho", d.air_density_variation),
                                    ("dV_A_over_V_A", d.aircraft_speed_variation)) if v is not None}
    if not variations:
        raise InputError("the launch-speed sweep needs at least one variation of (34) in [disturbances]")
    f = formulas()

    def alpha_at(speed):
        return float(f.aircraft_angle_of_attack(
            W=plane.weight, S=plane.wing_area, C_N_alpha_A=plane.CN_alpha, delta=plane.dive_angle,
            a=plane.acceleration, g=STANDARD_GRAVITY, rho_a=rocket.launch.air_density, V_A=speed))

    fixed = alpha_at(plane.speed)
    rows = []
    taus = []
    for speed in speeds:
        moved = dataclasses.replace(rocket, launch=dataclasses.replace(rocket.launch, speed=float(speed)))
        taus.append(rocket_parameters(moved).tau1)
    p = rocket_parameters(rocket)
    ratios = np.atleast_1d(drift_ratio(p.K, p.J, 0.0, np.array(taus), theta1=1.0))
    for speed, tau1, y_over_x in zip(speeds, taus, ratios):
        alpha = alpha_at(float(speed))
        rows.append({"speed": float(speed), "tau1": float(tau1), "alpha_A": alpha, "y_over_x": float(y_over_x),
                     "dispersion_mils": _dispersion(f, alpha, float(y_over_x), variations),
                     "fixed_alpha_mils": _dispersion(f, fixed, float(y_over_x), variations),
                     "report_product": float((1 - y_over_x) / tau1**2)})
    return rows
