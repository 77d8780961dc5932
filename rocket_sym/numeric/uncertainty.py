"""The ``[uncertainty]`` table of a rocket file: one standard deviation of each uncertain input.

Keys name fields of ``[rocket]``, ``[launch]`` and ``[disturbances]`` (``rocket.mass``, written as a TOML
dotted key ``rocket.mass`` or quoted ``"rocket.mass"`` inside ``[uncertainty]``, or in a sub-table
``[uncertainty.rocket]``: the same); each value is one standard
deviation σ of a normal distribution about the value the file gives, either a quantity of the field's
dimension (``"0.2 lb"``, ``"0.5 deg"``, a bare number for dimensionless fields) or a fraction of the value
(``"2 %"``).  Three more keys set the direction (roll angle, from the vertical plane towards the horizontal)
in which a disturbance acts, ``"uniform"`` (uniform in roll angle) or an angle:

==============================  =========  ============================================================
key                             default    why
==============================  =========  ============================================================
``direction.thrust_offset``     uniform    the misalignment's roll position is not controlled
``direction.cross_flow``        ``0 deg``  the aircraft's flow field is mostly up-wash: the vertical plane
``direction.initial_yaw_rate``  ``90 deg`` a yawing aircraft: the horizontal plane
==============================  =========  ============================================================

The sizes the file gives in ``[disturbances]`` for the variations (``weight_factor_variation``,
``air_density_variation``, ``aircraft_speed_variation``, ``launch_speed_variation``) are themselves one
standard deviation of a normal variation, and ``gust_speed`` the 1σ of each component of the gust's
lateral velocity (a gust from any direction): they take no ``[uncertainty]`` entry.

Every σ is converted once, with pint, into SI (:func:`uncertainty_of`); the Monte Carlo then samples in SI
floats (:mod:`rocket_sym.numeric.sampling`).  A bad entry raises :class:`~rocket_sym.errors.InputError`
naming the key: a key naming no field, a field the file does not give, a negative σ, a wrong dimension, a
fraction outside [0, 100 %], or, for a field that must stay positive, a σ above
:data:`MAX_RELATIVE_SIGMA` of its value.

Examples
--------
>>> from importlib.resources import files
>>> from rocket_sym.numeric.rocket import load_rocket
>>> u = uncertainty_of(load_rocket(files("rocket_sym.data") / "generic.toml"))
>>> [(e.key, round(e.sigma, 4)) for e in u.entries][:2]
[('rocket.mass', 0.0839), ('rocket.thrust', 115.6538)]
>>> u.directions["thrust_offset"] is None  # uniform in roll angle
True
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from rocket_sym.errors import InputError
from rocket_sym.notation import FIELD_TABLES
from rocket_sym.numeric.rocket import _PARSE_ERRORS, _unknown, quantity_of, unit_registry

__all__ = ["Entry", "Uncertainty", "uncertainty_of", "flatten_table", "VARIATIONS", "MAX_RELATIVE_SIGMA",
           "DIRECTIONS", "SIGNED_FIELDS", "DEFAULTED", "field_tables"]

VARIATIONS = ("weight_factor_variation", "air_density_variation", "aircraft_speed_variation",
              "launch_speed_variation", "gust_speed")
"""``[disturbances]`` fields that are already one standard deviation (sampled normal about 0)."""

DEFAULTED = ("rocket.thrust_offset",)
"""Fields that may vary without being given: their default (ε = 0) is a value."""

DIRECTIONS = {"thrust_offset": None, "cross_flow": 0.0, "initial_yaw_rate": math.pi / 2}
"""Default direction of each directed disturbance (rad from the vertical plane; None: uniform)."""

MAX_RELATIVE_SIGMA = 1 / 6
"""Largest σ/value of a field that must stay positive: below zero is then a 6σ event (P ≈ 1e-9)."""

SIGNED_FIELDS = ("rocket.thrust_offset", "disturbances.aircraft_angle_of_attack",
                 "disturbances.cross_flow_angle", "disturbances.initial_yaw_rate")
"""Fields whose sign may change in a sample (a direction reversed); all others must stay positive."""


def field_tables() -> dict:
    """The tables an ``[uncertainty]`` key may name, with their fields (:data:`rocket_sym.notation.FIELD_TABLES`)."""
    return dict(FIELD_TABLES)


@dataclass(frozen=True)
class Entry:
    """One uncertain input.

    One key of the file's ``[uncertainty]`` table, checked by :func:`uncertainty_of`: the Monte Carlo
    samples the field from a normal distribution of standard deviation ``sigma`` about ``nominal``.

    Attributes
    ----------
    key : str
        ``"table.field"`` (``"rocket.mass"``), however the file wrote it (:func:`flatten_table`).
    sigma : float
        One standard deviation, in the field's SI unit (a percentage already applied to ``nominal``).
    nominal : float
        The file's value, SI.
    given : str
        The σ as written (``"0.2 lb"``, ``"2 %"``), for the messages and the JSON.
    """

    key: str
    sigma: float
    nominal: float
    given: str


@dataclass(frozen=True)
class Uncertainty:
    """The checked ``[uncertainty]`` table.

    Built by :func:`uncertainty_of`, every σ already in SI and checked against its field; the directions
    with their defaults where the file sets none.  :func:`~rocket_sym.numeric.sampling.build_model` makes
    one factor of each entry with σ > 0.

    Attributes
    ----------
    entries : tuple of Entry
        In the order of the file.
    directions : dict
        ``{"thrust_offset": None | rad, "cross_flow": ..., "initial_yaw_rate": ...}``; None is uniform.
    """

    entries: tuple
    directions: dict

    def to_dict(self) -> dict:
        """Plain dict for JSON: σ in SI with what was written, and the directions (deg or "uniform")."""
        return {"sigma": {e.key: {"value": e.sigma, "nominal": e.nominal, "given": e.given}
                          for e in self.entries},
                "directions_deg": {k: ("uniform" if v is None else math.degrees(v))
                                   for k, v in self.directions.items()}}


def flatten_table(raw) -> dict:
    """``{"rocket": {"mass": "1 %"}}`` (dotted keys, sub-tables) -> ``{"rocket.mass": "1 %"}``.

    Parameters
    ----------
    raw : dict
        The ``[uncertainty]`` table as :mod:`tomllib` returns it.

    Returns
    -------
    dict
    """
    if not isinstance(raw, dict):
        raise InputError(f"uncertainty must be a table [uncertainty], got {raw!r}")
    flat = {}
    for key, value in raw.items():
        if isinstance(value, dict):
            for inner, v in flatten_table(value).items():
                flat[f"{key}.{inner}"] = v
        else:
            flat[key] = value
    return flat


_NOMINAL_TABLES = ("rocket", "launch", "disturbances")
"""The tables whose fields an ``[uncertainty]`` entry may give σ for (their values are the rocket's own)."""


def _nominal(rocket, table: str, name: str):
    obj = {"rocket": rocket, "launch": rocket.launch, "disturbances": rocket.disturbances}[table]
    return getattr(obj, name)


def _sigma(where: str, f, raw, nominal: float) -> tuple[float, bool]:
    """σ in SI from what is written; True when it was a fraction."""
    expected = (f"uncertainty.{where} must be one standard deviation: {f.kind} like the field "
                f"(e.g. {f.example}) or a fraction such as \"2 %\"")
    if isinstance(raw, bool) or not isinstance(raw, (str, int, float)):
        raise InputError(f"uncertainty.{where} = {raw!r} is not a quantity; {expected}")
    registry = unit_registry()
    relative = False
    if isinstance(raw, str):
        quantity = quantity_of(f"uncertainty.{where}", raw, expected)
        relative = quantity.units == registry.percent
        if relative:
            fraction = float(quantity.m_as("dimensionless"))
            if not 0 <= fraction <= 1:
                raise InputError(f"uncertainty.{where} = {raw!r}: a fraction must lie in [0 %, 100 %]")
            if nominal == 0:
                raise InputError(f"uncertainty.{where} = {raw!r}: a fraction of {where} = 0 is 0; give σ "
                                 f"as {f.kind} (e.g. {f.example})")
            value = fraction * abs(nominal)
        else:
            if quantity.dimensionality != registry.get_dimensionality(f.dimension or "[]"):
                got = str(quantity.dimensionality) if quantity.dimensionality else "dimensionless"
                raise InputError(f"uncertainty.{where} = {raw!r} has dimension {got}; {where} is {f.kind} "
                                 f"({f.dimension or 'dimensionless'}), so its σ must be too, e.g. "
                                 f"{f.example}, or a fraction such as \"2 %\"")
            value = float(quantity.m_as(f.si_unit or "dimensionless"))
    else:
        if f.dimension:
            raise InputError(f"uncertainty.{where} = {raw!r} has no unit; {expected}")
        value = float(raw)
    if not math.isfinite(value):
        raise InputError(f"uncertainty.{where} = {raw!r} is not finite; {expected}")
    if value < 0:
        raise InputError(f"uncertainty.{where} = {raw!r}: a standard deviation must be >= 0")
    return value, relative


def _direction(key: str, raw) -> float | None:
    if raw == "uniform":
        return None
    registry = unit_registry()
    where = f"uncertainty.direction.{key}"
    try:
        quantity = registry.Quantity(raw) if isinstance(raw, str) else None
    except _PARSE_ERRORS:
        quantity = None
    if quantity is None or not isinstance(quantity, registry.Quantity) or quantity.dimensionless is False:
        raise InputError(f"{where} = {raw!r} must be \"uniform\" or an angle such as \"90 deg\" (roll angle "
                         "from the vertical plane towards the horizontal)")
    value = float(quantity.m_as("rad"))
    if not math.isfinite(value):
        raise InputError(f"{where} = {raw!r} is not finite")
    return value


def uncertainty_of(rocket) -> Uncertainty:
    """Check and convert a rocket's ``[uncertainty]`` table.

    Parameters
    ----------
    rocket : Rocket
        From :func:`~rocket_sym.numeric.rocket.load_rocket` (its ``uncertainty_table``).

    Returns
    -------
    Uncertainty
        σ in SI; an empty table gives no entries and the default directions.

    Raises
    ------
    InputError
        Naming the key, for every bad entry (see the module's docstring).
    """
    tables = field_tables()
    entries, directions = [], dict(DIRECTIONS)
    for key, raw in rocket.uncertainty_table.items():
        table, _, name = key.partition(".")
        if table == "direction":
            if name not in DIRECTIONS:
                raise _unknown("direction", "uncertainty.direction.", name, list(DIRECTIONS))
            directions[name] = _direction(name, raw)
            continue
        if table not in tables or not name:
            raise _unknown("key", "uncertainty.", key,
                           [f"{t}.{f.key}" for t, fields in tables.items() for f in fields]
                           + [f"direction.{d}" for d in DIRECTIONS])
        fields = {f.key: f for f in tables[table]}
        if name not in fields:
            raise _unknown("key", f"uncertainty.{table}.", name, list(fields))
        if table == "disturbances" and name in VARIATIONS:
            raise InputError(f"uncertainty.{key}: disturbances.{name} is itself one standard deviation (the "
                             "Monte Carlo samples it as a normal variation); give its size in [disturbances]")
        if key not in rocket.given and key not in DEFAULTED:
            raise InputError(f"uncertainty.{key}: the file gives no {key} to vary; give it in [{table}]")
        if table not in _NOMINAL_TABLES:  # e.g. [full_model]: validate measures its effect instead
            raise InputError(f"uncertainty.{key}: the Monte Carlo varies no [{table}] field (it varies fields of "
                             f"{', '.join(f'[{t}]' for t in _NOMINAL_TABLES)}); `rocket-sym validate` shows what "
                             f"[{table}] changes")
        nominal = _nominal(rocket, table, name)
        sigma, _ = _sigma(key, fields[name], raw, nominal)
        # Only a field that must keep its sign limits σ; a signed field (any sign, e.g. launch.dive_angle) is
        # left to the sampling model, which says whether it varies it at all.
        if key not in SIGNED_FIELDS and fields[name].sign in ("positive", "nonnegative"):
            if nominal == 0:
                raise InputError(f"uncertainty.{key} = {raw!r}: {key} is 0 and must be >= 0, so a normal σ about it "
                                 "would put half the samples below 0; give the field a value or drop its σ")
            if sigma > MAX_RELATIVE_SIGMA * abs(nominal):
                raise InputError(f"uncertainty.{key} = {raw!r} is {sigma / abs(nominal):.3g} of the value: above "
                                 f"1/6 a normal distribution puts {key} below 0 too often (more than 1 in 1e9 "
                                 "samples); it must stay positive")
        entries.append(Entry(key, sigma, nominal, raw if isinstance(raw, str) else repr(raw)))
    return Uncertainty(tuple(entries), directions)
