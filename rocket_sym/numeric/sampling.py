"""One Monte Carlo sample of a rocket: random inputs in SI floats, then the generated integrator.

**Conversion.**  The rocket file is converted once with pint (:func:`~rocket_sym.numeric.rocket.load_rocket`,
:func:`~rocket_sym.numeric.uncertainty.uncertainty_of`): every nominal value and every σ becomes an SI
float.  A sample is then ``nominal + σ z`` in SI (z standard normal), for a whole chunk of samples at
once in NumPy; pint per sample (a rocket file's fields parsed and converted) measured 76 ms against 6 µs
vectorised (on the loaded 2-core machine): a million samples would take 21 hours.  Since pint's
conversion of a quantity is a multiplication by a constant, the two are the same number to rounding:
:func:`pint_sample` draws a sample from the same variates in the file's own units (σ converted to them by
pint), writes it as strings with their units and reads it through the same pint-checked
:func:`~rocket_sym.numeric.rocket.rocket_from_dict` as ``convert``, and the tests (and every run, on its
first samples) check that the two agree to 1e-12.

**Per sample.**  The generated parameter functions give λ, k, K, J, B, τ₁ and the θ̇₁ factor of (25)
(:meth:`Model.cases`); the disturbances give each plane's initial conditions and forcing (vertical: the
aircraft's plane of symmetry; horizontal):

* weathercocking: θ₁ = α_A in the vertical plane, α_A varied through (32) by the sampled ΔW′/W′,
  Δρ_a/ρ_a, ΔV_A/V_A (exactly, not only to the first order of (34)); the velocity is α_A below the
  pointing direction, so the impact is y/x − α_A from it (the reading of (31));
* cross flow and gust: their windows (ℓ_w at the sample's C or G, λ, τ₁) and per plane θ_F or the gust's
  velocity (1σ = v per component), flown as they act; and their short-window impulses −(40), −(43) on θ̇₁;
* yaw rate at firing: θ̇₁ = factor (25) × (dθ/dt)₁, in its direction;
* off-axis thrust: B (19) at its roll angle (uniform by default), and ω̂ = Ω k^(−1/4) with a roll rate.

The model named by :attr:`Model.kind` flies them (:mod:`rocket_sym.numeric.flights`: ``linear``,
``rolling``, ``full``, and how each gives the two planes).  The launch speed V₁ = V_A (1 + ΔV₁/V₁) changes
τ₁ (24), so every y/x, not only the cross flow's.

Examples
--------
>>> import numpy as np
>>> from importlib.resources import files
>>> from rocket_sym.numeric.rocket import load_rocket
>>> model = build_model(load_rocket(files("rocket_sym.data") / "generic.toml"))
>>> variates = model.draw(np.random.default_rng(1), 3)
>>> u, w = model.impact(variates)
>>> u.shape, bool(np.all(w < 0))  # the weathercocking deviation is below the pointing direction
((3,), True)
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np

from rocket_sym.errors import InputError
from rocket_sym.notation import FIELD_TABLES, PRIMARY_INPUTS
from rocket_sym.numeric.dispersion import formulas
from rocket_sym.numeric.parameters import generated, rocket_parameters
from rocket_sym.numeric.uncertainty import MAX_RELATIVE_SIGMA, uncertainty_of

__all__ = ["Factor", "Model", "build_model", "pint_sample", "generated_modules", "MILS_PER_RADIAN", "FIELD_SYMBOLS", "PLANES"]

MILS_PER_RADIAN = 1000.0
"""The report's mil, 1/1000 radian (``rocket_sym.symbolic.dispersion.MILS_PER_RADIAN``)."""

PLANES = ("horizontal", "vertical")
"""The two planes through the flight direction: u (horizontal, positive to the right), w (vertical, up)."""

FIELD_SYMBOLS = {f"{table}.{f.key}": f.quantity for table, fields in FIELD_TABLES.items() for f in fields
                 if f.quantity in PRIMARY_INPUTS}
"""Field of the rocket file -> argument of the generated parameter functions (``Rocket.symbol_values``), from
the notation table (each field names its quantity)."""

RADII = tuple(f"rocket.{f.key}" for quantity in ("R_e", "R_B") for f in FIELD_TABLES["rocket"]
              if f.quantity == quantity)
"""The fields of R_e and R_B (r_e² = R_e² − R_B²), from the notation table."""

_DISTURBANCE_VALUES = ("aircraft_angle_of_attack", "cross_flow_angle", "cross_flow_distance", "gust_length",
                       "roll_rate", "initial_yaw_rate")

_WEATHERCOCKING_VARIATIONS = {"weight_factor_variation": "W_prime", "air_density_variation": "rho_a",
                              "aircraft_speed_variation": "V_A"}
"""Variation -> argument of (32) it scales."""


@dataclass(frozen=True)
class Factor:
    """One independent random source of a sample.

    Attributes
    ----------
    name : str
        ``"rocket.mass"`` (an ``[uncertainty]`` entry), ``"disturbances.launch_speed_variation"`` (a
        variation), ``"disturbances.gust_speed"`` (the gust's two components), ``"direction.thrust_offset"``
        (a roll angle, uniform).
    kind : str
        ``"normal"`` (standard normal variates, scaled by ``sigma``) or ``"angle"`` (uniform in [0, 2π)).
    sigma : float
        One standard deviation, SI (1 for angles).
    columns : int
        Variates per sample (2 for the gust).
    """

    name: str
    kind: str
    sigma: float
    columns: int = 1


@dataclass(frozen=True)
class Model:
    """Everything a worker needs to compute samples: SI floats only (picklable, no pint, no SymPy).

    Attributes
    ----------
    name : str
        The rocket's name.
    primary : dict
        Nominal values of :data:`~rocket_sym.notation.PRIMARY_INPUTS`, SI.
    radii : tuple or None
        (R_e, R_B) when the file gives them (r_e² = R_e² − R_B²), else None.
    disturbances : dict
        Nominal α_A, θ_F, C, G, Ω, (dθ/dt)₁ (None where not given) and the gust speed v.
    factors : tuple of Factor
    directions : dict
        Fixed directions (rad from the vertical) of the directed disturbances; None where uniform.
    rocket : Rocket
        The nominal rocket (SI floats; the linear budget evaluates ``assess``'s records on it).
    kind : str
        The model each sample is flown by: ``"linear"``, ``"rolling"`` or ``"full"``
        (:data:`rocket_sym.numeric.flights.FLIGHTS`).
    extras : dict
        What that model computes once per run (:func:`rocket_sym.numeric.flights.prepare`).
    """

    name: str
    primary: dict
    radii: tuple | None
    disturbances: dict
    factors: tuple
    directions: dict
    rocket: object = None
    kind: str = "linear"
    extras: dict = field(default_factory=dict)

    @property
    def columns(self) -> int:
        """Variates per sample."""
        return sum(f.columns for f in self.factors)

    def slices(self) -> dict:
        """``{factor name: slice of its rows in the variates}``."""
        out, start = {}, 0
        for f in self.factors:
            out[f.name] = slice(start, start + f.columns)
            start += f.columns
        return out

    def draw(self, rng: np.random.Generator, n: int) -> np.ndarray:
        """Standard variates of ``n`` samples, ``(columns, n)``: factor by factor, in order.

        Parameters
        ----------
        rng : numpy.random.Generator
        n : int

        Returns
        -------
        numpy.ndarray
        """
        rows = []
        for f in self.factors:
            if f.kind == "angle":
                rows.append(rng.uniform(0.0, 2 * math.pi, (1, n)))
            else:
                rows.append(rng.standard_normal((f.columns, n)))
        return np.concatenate(rows) if rows else np.empty((0, n))

    def inputs(self, variates: np.ndarray) -> dict:
        """The vectorised conversion: SI values of every input of each sample.

        Parameters
        ----------
        variates : numpy.ndarray
            From :meth:`draw`.

        Returns
        -------
        dict
            ``{"primary": {symbol: array}, "disturbances": {name: array or None}, "variations": {name:
            array}, "angles": {name: array}}``.
        """
        n = variates.shape[1]
        s = self.slices()
        by_name = {f.name: f for f in self.factors}

        def value(key, nominal):
            if key in by_name:
                return nominal + by_name[key].sigma * variates[s[key]][0]
            return np.full(n, nominal)

        symbol_key = {v: k for k, v in FIELD_SYMBOLS.items()}
        primary = {sym: value(symbol_key[sym], self.primary[sym]) for sym in PRIMARY_INPUTS}
        if self.radii is not None:
            R_e = value(RADII[0], self.radii[0])
            R_B = value(RADII[1], self.radii[1])
            bad = R_e < R_B
            if bad.any():
                raise InputError(f"uncertainty.{RADII[0]}/{RADII[1]}: a sample has R_e < R_B (negative r_e²); "
                                 "reduce their σ")
            primary["r_e"] = np.sqrt(R_e**2 - R_B**2)  # r_e² = R_e² − R_B², as rocket.py
        variations = {}
        for name in ("weight_factor_variation", "air_density_variation", "aircraft_speed_variation",
                     "launch_speed_variation"):
            key = f"disturbances.{name}"
            variations[name] = (by_name[key].sigma * variates[s[key]][0]) if key in by_name else np.zeros(n)
        primary["V_1"] = primary["V_1"] * (1.0 + variations["launch_speed_variation"])
        disturbances = {}
        for name in _DISTURBANCE_VALUES:
            nominal = self.disturbances[name]
            disturbances[name] = None if nominal is None else value(f"disturbances.{name}", nominal)
        gust = "disturbances.gust_speed"
        disturbances["gust_velocity"] = (by_name[gust].sigma * variates[s[gust]]) if gust in by_name else None
        angles = {}
        for name, fixed in self.directions.items():
            key = f"direction.{name}"
            angles[name] = variates[s[key]][0] if key in by_name else np.full(n, fixed if fixed else 0.0)
        return {"primary": primary, "disturbances": disturbances, "variations": variations, "angles": angles}

    def impact(self, variates: np.ndarray, first_index: int = 0) -> tuple[np.ndarray, np.ndarray]:
        """Impact angles from the pointing direction, mils, horizontal u and vertical w.

        Each sample is flown by the model :attr:`kind` names (:data:`rocket_sym.numeric.flights.FLIGHTS`).

        Parameters
        ----------
        variates : numpy.ndarray
            From :meth:`draw`.
        first_index : int
            Index of the first sample in the whole run, for messages.

        Returns
        -------
        u, w : numpy.ndarray
        """
        from rocket_sym.numeric.flights import FLIGHTS

        return FLIGHTS[self.kind](self, self.cases(variates, first_index))

    def cases(self, variates: np.ndarray, first_index: int = 0) -> dict:
        """Every sample's parameters and disturbances, ready for a model (SI floats and the report's units).

        Parameters
        ----------
        variates : numpy.ndarray
            From :meth:`draw`, ``n`` columns.
        first_index : int
            Index of the first sample in the whole run, for messages.

        Returns
        -------
        dict
            ``formulas`` (the generated dispersion module), ``primary`` (the SI inputs), ``K, J, B, tau1, lambda_, k, factor`` (θ̇₁ of (25) per rad/s),
            ``alpha`` (α_A, rad), ``theta1``, ``thetadot1`` ((2, n): u, w; θ₁ = α_A in the vertical, the
            yaw rate at firing in its direction), ``thrust_direction`` (φ of the off-axis thrust, rad),
            ``omega_hat`` (ω̂ = Ω k^(−1/4), 0 without roll), ``cross_flow`` and ``gust`` (None, or the window's
            ``length`` ℓ_w and per plane (2, n) ``theta_F`` or the gust's velocity ``v``), ``impulse`` ((2, n): the θ̇₁ of (40) and (43)
            in the short-window limit, −τ₁ŵΔτ along the flow).
        """
        x = self.inputs(variates)
        vals, d = x["primary"], x["disturbances"]
        _check_positive(vals, first_index)
        p, f = generated_modules()
        lam, k, tau1 = p.lambda_(**vals), p.k(**vals), p.tau1(**vals)
        n = variates.shape[1]
        c = {"formulas": f, "primary": vals, "K": p.K(**vals), "J": p.J(**vals), "B": p.B(**vals), "tau1": tau1, "lambda_": lam,
             "k": k, "factor": p.thetadot_factor(**vals), "alpha": np.zeros(n), "theta1": np.zeros((2, n)),
             "thetadot1": np.zeros((2, n)), "impulse": np.zeros((2, n)),
             "thrust_direction": x["angles"]["thrust_offset"], "omega_hat": np.zeros(n),
             "cross_flow": None, "gust": None}
        if d["aircraft_angle_of_attack"] is not None:
            v = x["variations"]
            ratio = (f.eq32(C_N_alpha_A=1.0, S=1.0, W_prime=1.0 + v["weight_factor_variation"],
                            rho_a=1.0 + v["air_density_variation"], V_A=1.0 + v["aircraft_speed_variation"])
                     / f.eq32(C_N_alpha_A=1.0, S=1.0, W_prime=1.0, rho_a=1.0, V_A=1.0))
            c["alpha"] = d["aircraft_angle_of_attack"] * ratio
            c["theta1"][1] = c["alpha"]
        if d["cross_flow_angle"] is not None and d["cross_flow_distance"] is not None:
            direction = _unit(x["angles"]["cross_flow"])
            theta_F = d["cross_flow_angle"]
            c["cross_flow"] = {"length": f.cross_flow_window_length(C=d["cross_flow_distance"], lambda_=lam,
                                                                   tau1=tau1), "theta_F": theta_F * direction}
            c["impulse"] -= f.eq40(C=d["cross_flow_distance"], lambda_=lam, tau1=tau1, theta_F=theta_F) * direction
        if d["gust_velocity"] is not None and d["gust_length"] is not None:
            c["gust"] = {"length": f.gust_window_length(G=d["gust_length"], lambda_=lam) + np.zeros(n),
                         "v": d["gust_velocity"]}
            c["impulse"] -= f.gust_yaw_rate(G=d["gust_length"], M=vals["M"], T=vals["T"], lambda_=lam,
                                            v=1.0) * d["gust_velocity"]
        if d["initial_yaw_rate"] is not None:
            c["thetadot1"] += c["factor"] * d["initial_yaw_rate"] * _unit(x["angles"]["initial_yaw_rate"])
        if d["roll_rate"] is not None:
            c["omega_hat"] = d["roll_rate"] * c["factor"]  # ω̂ = Ω k^(−1/4): the factor of (25)
        return c


def generated_modules():
    """The generated parameter and dispersion modules.

    Each is read from the disk cache (and verified) once per process and cache directory, by
    :mod:`rocket_sym.codegen.formula_modules`: a second memo here would miss a change of cache directory.

    Returns
    -------
    parameters, dispersion : module
    """
    return generated(), formulas()


def _unit(angle: np.ndarray) -> np.ndarray:
    """(u, w) of the direction at roll angle φ from the vertical towards the horizontal."""
    return np.stack([np.sin(angle), np.cos(angle)])


_POSITIVE = ("M", "I", "L", "A", "D", "T", "C_M_alpha", "rho_a", "V_1")


def _check_positive(vals: dict, first_index: int) -> None:
    symbol_key = {v: k for k, v in FIELD_SYMBOLS.items()}
    for sym in (*_POSITIVE, "C_N_alpha", "mu"):
        array = vals[sym]
        bad = array <= 0 if sym in _POSITIVE else array < 0
        if bad.any():
            i = int(np.argmax(bad))
            key = symbol_key[sym]
            cause = "launch.speed or disturbances.launch_speed_variation" if sym == "V_1" else key
            raise InputError(f"uncertainty.{cause}: sample {first_index + i} gives {key} = {array[i]:.6g}, "
                             f"outside its range; reduce its σ")


def _check_sampled_propellant(rocket, u) -> None:
    """Refuse a mass σ whose samples would burn more than the accepted fraction of their own mass.

    The rocket file's check (:func:`~rocket_sym.numeric.input_limits.check_propellant`) holds for the
    nominal mass; a sample's mass reaches M − 6σ about once in 1e9 draws (the bound
    :data:`~rocket_sym.numeric.uncertainty.MAX_RELATIVE_SIGMA` keeps it positive), so the propellant must
    stay within the limit there, or which samples are refused would depend on the seed.
    """
    from rocket_sym.numeric.input_limits import MAX_PROPELLANT_FRACTION

    sigma = {e.key: e for e in u.entries}.get("rocket.mass")
    mu = rocket.symbol_values()["mu"]
    propellant = rocket.propellant_mass
    if propellant is None and rocket.burn_time is not None and mu > 0:
        propellant = mu * rocket.burn_time
    if sigma is None or not sigma.sigma or propellant is None:
        return
    lowest = rocket.symbol_values()["M"] - 6 * sigma.sigma
    if propellant >= MAX_PROPELLANT_FRACTION * lowest:
        raise InputError(f"uncertainty.rocket.mass = {sigma.given!r} lets the sampled mass fall to {lowest:.4g} kg "
                         f"(6σ below rocket.mass, about once in 1e9 samples), where the propellant burnt by "
                         f"burnout, {propellant:.4g} kg, would be {propellant / lowest:.3g} of it: expected a "
                         f"fraction < {MAX_PROPELLANT_FRACTION:g} there too (give a smaller σ, or less propellant)")


def build_model(rocket, uncertainty=None, kind: str = "linear", full_model=None) -> Model:
    """The sampling model of a rocket and its ``[uncertainty]`` table.

    Parameters
    ----------
    rocket : Rocket
        From :func:`~rocket_sym.numeric.rocket.load_rocket`: the nominal values the samples vary about.
    uncertainty : Uncertainty, optional
        :func:`~rocket_sym.numeric.uncertainty.uncertainty_of` of ``rocket`` when omitted.
    kind : str
        ``"linear"``, ``"rolling"`` or ``"full"``: the model each sample is flown by.
    full_model : FullModel, optional
        For ``"full"``: instead of :func:`~rocket_sym.numeric.full_rocket.full_model_of` of the rocket (e.g.
        with the report's assumptions restored by :func:`~rocket_sym.numeric.full_rocket.restore`).

    Returns
    -------
    Model
        Its factors: a normal one per ``[uncertainty]`` entry with σ > 0, per variation of
        ``[disturbances]`` whose disturbance is given, and for the gust; an angle per given disturbance of
        random direction.

    Raises
    ------
    InputError
        The nominal rocket's K, J, B or τ₁ outside their range (:func:`rocket_parameters`, naming the
        fields behind them); a variation of ``[disturbances]`` too large to sample as a normal (1 + Δ must
        stay positive; ``launch_speed_variation`` always acts, the others with their disturbance); an
        ``[uncertainty]`` entry for a field the model does not vary, or for R_e or R_B when the file gives
        the jet damping radius r_e; a mass σ whose samples (down to M − 6σ) would burn more than the
        accepted fraction of their own mass.
    """
    rocket_parameters(rocket)  # the nominal rocket's K, J, B, τ₁ checked first, naming the fields behind them
    u = uncertainty_of(rocket) if uncertainty is None else uncertainty
    d = rocket.disturbances
    sampled = {*FIELD_SYMBOLS, *RADII,
               *(f"disturbances.{name}" for name in _DISTURBANCE_VALUES)}
    for e in u.entries:
        if e.key not in sampled:  # a field the file format knows but this model does not take
            raise InputError(f"uncertainty.{e.key}: the Monte Carlo's model does not vary {e.key} (it varies "
                             f"{', '.join(sorted(sampled))})")
    factors = [Factor(e.key, "normal", e.sigma) for e in u.entries if e.sigma > 0]
    _check_sampled_propellant(rocket, u)
    # A variation whose disturbance is absent changes nothing: no factor.
    acts = {name: d.aircraft_angle_of_attack is not None for name in _WEATHERCOCKING_VARIATIONS}
    acts["launch_speed_variation"] = True
    for name, active in acts.items():
        size = getattr(d, name)
        if not size or not active:
            continue
        if size > MAX_RELATIVE_SIGMA:
            raise InputError(f"disturbances.{name} = {size!r} is too large to sample as one standard "
                             f"deviation of a normal variation (at most {MAX_RELATIVE_SIGMA:.3g}: 1 + Δ must "
                             "stay positive)")
        factors.append(Factor(f"disturbances.{name}", "normal", size))
    if d.gust_speed and d.gust_length is not None:
        factors.append(Factor("disturbances.gust_speed", "normal", d.gust_speed, columns=2))
    present = {"thrust_offset": rocket.thrust_offset != 0 or "rocket.thrust_offset" in
               {e.key for e in u.entries},
               "cross_flow": d.cross_flow_angle is not None and d.cross_flow_distance is not None,
               "initial_yaw_rate": d.initial_yaw_rate is not None}
    for name, direction in u.directions.items():
        if direction is None and present[name]:
            factors.append(Factor(f"direction.{name}", "angle", 1.0))
    radii = None
    R_e, R_B = (getattr(rocket, key.partition(".")[2]) for key in RADII)
    if R_e is not None:
        radii = (R_e, R_B)
    elif any(e.key in RADII for e in u.entries):
        raise InputError(f"uncertainty.{RADII[0]}: the file gives r_e directly (rocket.jet_damping_radius)")
    disturbances = {name: getattr(d, name) for name in _DISTURBANCE_VALUES}
    disturbances["roll_rate"] = d.roll_rate or None  # Ω = 0: no roll, as in assess
    disturbances["gust_speed"] = d.gust_speed
    from rocket_sym.numeric.flights import prepare

    model = Model(rocket.name, dict(rocket.symbol_values()), radii, disturbances, tuple(factors),
                  dict(u.directions), rocket, kind)
    return dataclasses.replace(model, extras=prepare(model, full_model))


def pint_sample(rocket, model: Model, variates: np.ndarray, j: int):
    """Sample ``j`` drawn in the file's own units and read through pint, as ``convert`` reads a file.

    Independent of :meth:`Model.inputs`: each varied field is ``value + σ z`` computed in the units the
    file writes it in (``"18.5 lb"`` with σ ``"1 %"`` is 18.5 (1 + 0.01 z) lb; σ ``"0.2 kg"`` is converted to
    lb by pint first), the launch speed times (1 + ΔV₁/V₁ z), written back as a string with its unit and
    read by :func:`~rocket_sym.numeric.rocket.rocket_from_dict`.

    Parameters
    ----------
    rocket : Rocket
        The nominal rocket (its ``given`` strings carry the units).
    model : Model
    variates : numpy.ndarray
    j : int
        Column of ``variates``.

    Returns
    -------
    Rocket
        The sample as a rocket file would give it.
    """
    from rocket_sym.numeric.rocket import rocket_from_dict, unit_registry
    from rocket_sym.numeric.uncertainty import field_tables

    registry = unit_registry()
    slices = model.slices()
    z = {f.name: float(variates[slices[f.name], j][0]) for f in model.factors}
    fields = {f"{t}.{f.key}": f for t, table in field_tables().items() for f in table}
    sigma_given = {key: raw for key, raw in rocket.uncertainty_table.items()}
    data: dict = {"rocket": {"name": rocket.name}, "launch": {}, "disturbances": {}}
    for key, given in rocket.given.items():
        table, _, name = key.partition(".")
        try:
            magnitude, units = float(given), None
        except ValueError:
            quantity = registry.Quantity(given)
            magnitude, units = float(quantity.magnitude), quantity.units
        if key in z and key in sigma_given:
            raw = sigma_given[key]
            sigma = registry.Quantity(raw) if isinstance(raw, str) else registry.Quantity(float(raw))
            if sigma.units == registry.percent:
                magnitude = magnitude + abs(magnitude) * float(sigma.m_as("dimensionless")) * z[key]
            elif units is None:  # a bare number: SI (radians, per radian)
                magnitude = magnitude + float(sigma.m_as(fields[key].si_unit or "dimensionless")) * z[key]
            else:
                magnitude = magnitude + float(sigma.m_as(units)) * z[key]
        if key == "launch.speed" and "disturbances.launch_speed_variation" in z:
            f = next(f for f in model.factors if f.name == "disturbances.launch_speed_variation")
            magnitude = magnitude * (1 + f.sigma * z[f.name])
        data.setdefault(table, {})[name] = magnitude if units is None else f"{magnitude!r} {units}"
    return rocket_from_dict({k: v for k, v in data.items() if v or k != "disturbances"})
