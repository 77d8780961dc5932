"""The rolling model's step count: the roll phase as extra span for the step rule.

The generator's step rule (:data:`rocket_sym.codegen.scheme.STEP_RULE`) takes steps in proportion to the
span of ξ = x + 2τ, which holds 1e-9 while the yaw phase advances by at most about a radian per unit of
ξ.  The rolling model (:mod:`rocket_sym.symbolic.rolling`) also turns its forcing with the roll angle φ,
at ω̂ per unit τ, a rate held in a state the rule cannot see; :func:`roll_span` adds
:data:`XI_PER_ROLL_RADIAN` units of span per radian rolled.  At zero roll the step count is the planar
model's, so the two agree to rounding there.

Examples
--------
>>> import numpy as np
>>> float(roll_span({"tau_start": np.array([1.0]), "distance": np.array([36.0]),
...                  "omega_hat": np.array([0.0]), "a_Omega": np.array([0.0])})[0])
0.0
"""

from __future__ import annotations

import numpy as np

__all__ = ["roll_span", "roll_angle_flown", "XI_PER_ROLL_RADIAN"]

XI_PER_ROLL_RADIAN = 2.5
"""Span of ξ added per radian rolled, measured against SciPy's ``solve_ivp`` for |ω̂| <= 50 and τ₁ from
0.1 to 3 (``tests/test_numeric_rolling.py``)."""


def roll_angle_flown(omega_start, roll_acceleration, tau_start, distance):
    """∫|ω̂| dτ over the flight, ω̂ = ω̂_s + â (τ − τ_s), τ_e from x = τ²/2 (20).

    Parameters
    ----------
    omega_start, roll_acceleration, tau_start, distance : numpy.ndarray
        ω̂ and â at the start, the start time and x − x(τ_s).

    Returns
    -------
    numpy.ndarray
        Radians rolled (whatever the direction).
    """
    from rocket_sym.codegen.formula_modules import burnout_module

    T = burnout_module().tau_of_distance(tau1=tau_start, ell=distance) - tau_start
    w, a = np.asarray(omega_start, float), np.asarray(roll_acceleration, float)
    end = w + a * T
    same = w * end >= 0
    with np.errstate(divide="ignore", invalid="ignore"):
        crossing = (w**2 + end**2) / (2 * np.abs(np.where(same, 1.0, a)))
    return np.where(same, np.abs(w + end) / 2 * T, crossing)


def roll_span(values: dict) -> np.ndarray:
    """Extra span of ξ for the rolling model's flights: :data:`XI_PER_ROLL_RADIAN` per radian rolled.

    Parameters
    ----------
    values : dict of str to numpy.ndarray
        The flights' inputs by name (``omega_hat``, ``a_Omega``, ``tau_start``, ``distance`` are read).

    Returns
    -------
    numpy.ndarray
    """
    return XI_PER_ROLL_RADIAN * roll_angle_flown(values["omega_hat"], values["a_Omega"], values["tau_start"],
                                                 values["distance"])
