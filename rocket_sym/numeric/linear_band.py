"""Where the linear theory's y/x stays within 5 % of the fuller model's: four factors, one at a time.

The rocket is an example rocket (default ``generic.toml``) with the report's assumptions
(:meth:`~rocket_sym.numeric.full.FullModel.report`: no drag, damping or gravity, constant thrust
throughout, constant mass; exact angles kept).  From there one factor at a time is moved outwards, the
others at the report's values:

* ``burn_length``: the thrust stops after the rocket has flown n yaw wavelengths, n from 8 (burnout
  beyond x − x₁ = 36, the report's flight) down to 1/4; the time of burnout is from the report's
  kinematics (20), x − x₁ = (τ² − τ₁²)/2 in units of λ/2π, so τ_b = (τ₁² + 4πn)^½ and
  t_b = (τ_b − τ₁)/k^¼; constant mass (assumption 5 kept), the jet damping stopping with the thrust;
* ``drag``: C_D from 0 to 1;
* ``gravity``: g from 0 to 2 g₀ as ``validate`` flies it: at the rocket's dive angle δ (``launch.dive_angle``)
  and with its burnout (``rocket.burn_time``) and the coast after it, where the slower rocket's path bends
  most; the ratio is the same flight without gravity over the flight with it (gravity's effect alone, as
  ``validate``'s ``gravity`` column; the burnout's own effect is the burn-length panel).  A level launch
  with thrust throughout would show gravity at 0.07 % where ``validate`` finds 1.2 %;
* ``size``: the disturbance δ of the unit cases from 1e-4 to 1 (the report's unit cases at full size;
  the other panels use :data:`SMALL`).

For each the three unit cases are flown, scaled by δ: θ₁ = δ; θ̇₁ = δ (the report's dimensionless rate,
(25)); B = δ (the thrust offset ε that gives it by (19)).  The fuller y/x is Δy/X at X = 36 λ/2π, Δy
against the undisturbed flight (the gravity drop cancels), divided by δ; the linear y/x is
:func:`rocket_sym.numeric.api.drift_ratio` of the same unit case.  The figure shows linear/fuller;
the *boundary* of each case is where |linear/fuller − 1| first exceeds :data:`BAND` going outwards from
the report's value (linear interpolation between the sweep's points), None when it stays inside.  Each
panel says what it flies (``Panel.flies``, ``"flies"`` in the JSON).

Examples
--------
>>> b = boundary([0.0, 1.0, 2.0], [1.0, 1.02, 1.08])
>>> round(b, 6)
1.5
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from rocket_sym.numeric.dispersion import ONE_YAW_CYCLE, formulas, metres
from rocket_sym.numeric.full import PARAMETER_NAMES, STANDARD_GRAVITY, FullModel
from rocket_sym.numeric.validation import fly_to_range

__all__ = ["BAND", "SMALL", "CASES", "PANELS", "Panel", "boundary", "band_panels"]

BAND = 0.05
"""The band: the linear y/x within 5 % of the fuller model's."""

SMALL = 1e-4
"""The disturbance (rad; B) of the unit cases in the panels that do not sweep it."""

CASES = ("yaw_angle", "yaw_rate", "off_axis_thrust")
"""The report's three unit cases: θ₁ = 1, θ̇₁ = 1, B = 1 (scaled by δ)."""

PANELS = {
    "burn_length": ("burn length, yaw cycles flown under thrust", (8.0, 5.0, 3.0, 2.0, 1.5, 1.0, 0.7, 0.5, 0.35, 0.25)),
    "drag": ("drag coefficient C_D", (0.0, 0.05, 0.1, 0.2, 0.35, 0.5, 0.75, 1.0)),
    "gravity": ("gravity g / g₀ (the rocket's dive and burnout)", (0.0, 0.25, 0.5, 1.0, 1.5, 2.0)),
    "size": ("disturbance δ (θ₁ rad, θ̇₁, B)", (1e-4, 1e-3, 0.01, 0.03, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0)),
}
"""Each panel's factor and its values, from the report's (first) outwards."""


@dataclass(frozen=True)
class Panel:
    """One factor's sweep.

    Attributes
    ----------
    key, label : str
    values : numpy.ndarray
    linear, fuller : dict
        {case: array of y/x per unit disturbance over the values}.
    boundary : dict
        {case: the value where the ratio leaves the band, or None}.
    flies : str
        What the fuller flights are and what the ratio compares.
    reference : dict or None
        {case: array}: the y/x the ratio divides by the fuller one instead of the linear theory's (the
        gravity panel: the same flight without gravity); None: the linear theory's.
    """

    key: str
    label: str
    values: np.ndarray
    linear: dict
    fuller: dict
    boundary: dict
    flies: str = ""
    reference: dict | None = None

    def ratio(self, case: str) -> np.ndarray:
        """linear (or the reference) / fuller of one case over the values."""
        return (self.linear if self.reference is None else self.reference)[case] / self.fuller[case]

    def to_dict(self) -> dict:
        out = {"label": self.label, "flies": self.flies, "values": self.values.tolist(),
               "ratio": {c: self.ratio(c).tolist() for c in CASES},
               "linear_y_over_x": {c: np.asarray(v).tolist() for c, v in self.linear.items()},
               "fuller_y_over_x": {c: np.asarray(v).tolist() for c, v in self.fuller.items()},
               "boundary": self.boundary}
        if self.reference is not None:
            out["reference_y_over_x"] = {c: np.asarray(v).tolist() for c, v in self.reference.items()}
        return out


def boundary(values, ratio, band: float = BAND):
    """Where |ratio − 1| first exceeds ``band`` along ``values`` (linear interpolation), or None.

    Parameters
    ----------
    values, ratio : sequence of float
        The sweep in order, from the report's value outwards.
    band : float

    Returns
    -------
    float or None
    """
    off = np.abs(np.asarray(ratio, float) - 1.0) - band
    for i in range(len(off)):
        if off[i] > 0:
            if i == 0:
                return float(values[0])
            f = -off[i - 1] / (off[i] - off[i - 1])
            return float(values[i - 1] + f * (values[i] - values[i - 1]))
    return None


def _unit_inputs(rocket, delta):
    """(θ₁, physical (dθ/dt)₁ rad/s, ε) of each unit case at size δ (arrays)."""
    from dataclasses import replace

    from rocket_sym.numeric.parameters import rocket_parameters

    p = rocket_parameters(rocket)
    B_per_epsilon = rocket_parameters(replace(rocket, thrust_offset=1.0)).B
    d = np.asarray(delta, float)
    zero = np.zeros_like(d)
    return {"yaw_angle": (d, zero, zero), "yaw_rate": (zero, d / p.thetadot_factor_s, zero),
            "off_axis_thrust": (zero, zero, d / B_per_epsilon)}


def _fuller(model, rocket, X, delta, changes=None):
    """Fuller y/x per unit δ of each case (with ``changes``: {parameter: array over the points})."""
    delta = np.atleast_1d(np.asarray(delta, float))
    n = delta.size
    inputs = _unit_inputs(rocket, delta)
    blocks = [("nominal", (np.zeros(n),) * 3)] + [(c, inputs[c]) for c in CASES]
    p = np.tile(model.vector(), (len(blocks) * n, 1))
    for name, column in (changes or {}).items():
        p[:, PARAMETER_NAMES.index(name)] = np.tile(np.broadcast_to(column, (n,)), len(blocks))
    p[:, PARAMETER_NAMES.index("epsilon")] = np.concatenate([b[1][2] for b in blocks])
    theta = np.concatenate([b[1][0] for b in blocks])
    rate = np.concatenate([b[1][1] for b in blocks])
    flight = fly_to_range(model, np.full(len(blocks) * n, rocket.launch.speed), theta, rate, X, parameters=p)
    y = flight.y.reshape(len(blocks), n)
    return {c: (y[i + 1] - y[0]) / (X * delta) for i, c in enumerate(CASES)}


def band_panels(rocket=None) -> dict:
    """The four panels of the figure (module docstring).

    Parameters
    ----------
    rocket : Rocket, optional
        Default: ``rocket_sym/data/generic.toml``.

    Returns
    -------
    dict
        ``{"rocket", "K", "J", "tau1", "panels": {key: Panel}}``.
    """
    from importlib.resources import files

    from rocket_sym.numeric.api import drift_ratio
    from rocket_sym.numeric.parameters import rocket_parameters
    from rocket_sym.numeric.rocket import load_rocket

    if rocket is None:
        rocket = load_rocket(files("rocket_sym.data") / "generic.toml")
    p = rocket_parameters(rocket)
    v = rocket.symbol_values()
    model = FullModel.report(M=v["M"], I=v["I"], L=v["L"], A=v["A"], D=v["D"], T=v["T"], C_N_alpha=v["C_N_alpha"],
                             C_M_alpha=v["C_M_alpha"], rho_a=v["rho_a"], mu=v["mu"], r_e=v["r_e"])
    X = metres(p.lambda_m)
    units = {"yaw_angle": (0.0, 1.0, 0.0), "yaw_rate": (0.0, 0.0, 1.0), "off_axis_thrust": (1.0, 0.0, 0.0)}

    def linear(delta):
        out = {}
        for c, (B, theta1, thetadot1) in units.items():
            d = np.asarray(delta, float)
            out[c] = np.asarray(drift_ratio(p.K, p.J, B * d, p.tau1, theta1 * d, thetadot1 * d), float) / d
        return out

    panels = {}
    report_flies = ("the fuller model with the report's assumptions (no drag, damping or gravity, constant mass, "
                    "thrust throughout, level launch) but for the factor; ratio: the linear theory's y/x over the "
                    "fuller one")
    for key, (label, values) in PANELS.items():
        values = np.array(values, float)
        flies, reference = report_flies, None
        if key == "burn_length":
            t_b = formulas().flight_time(ell=ONE_YAW_CYCLE * values, k=p.k_per_s4, tau1=p.tau1)  # burnout there
            flights = [_fuller(model.with_changes(t_b=float(t)), rocket, X, SMALL) for t in t_b]
            fuller = {c: np.array([f[c][0] for f in flights]) for c in CASES}
            lin = {c: np.full(values.size, y[0]) for c, y in linear([SMALL]).items()}
        elif key == "size":
            fuller, lin = _fuller(model, rocket, X, values), linear(values)
        elif key == "drag":
            small = np.full(values.size, SMALL)
            fuller, lin = _fuller(model, rocket, X, small, {"C_D": values}), linear(small)
        else:
            # Gravity as validate flies it: the rocket's dive and its burnout, then the coast (module docstring).
            dive, t_b = rocket.launch.dive_angle or 0.0, rocket.burn_time or math.inf
            small = np.full(values.size, SMALL)
            fuller = _fuller(model.with_changes(delta=dive, t_b=t_b), rocket, X, small,
                             {"g": values * STANDARD_GRAVITY})
            lin = linear(small)
            reference = {c: np.full(values.size, fuller[c][values == 0.0][0]) for c in CASES}
            flies = (f"the fuller model with the report's assumptions but gravity g, at the rocket's dive angle "
                     f"δ = {math.degrees(dive):.3g}° and with its burnout at "
                     + (f"t_b = {t_b:.3g} s and the coast after it" if math.isfinite(t_b) else "no burnout (none given)")
                     + " as validate flies it; ratio: the same flight without gravity (g = 0) over the flight with g "
                     "(gravity's effect alone)")
        panel = Panel(key, label, values, lin, fuller, {}, flies, reference)
        panels[key] = Panel(key, label, values, lin, fuller,
                            {c: boundary(values, panel.ratio(c)) for c in CASES}, flies, reference)
    return {"rocket": rocket.name, "K": p.K, "J": p.J, "tau1": p.tau1, "panels": panels}
