"""The air at launch: density, temperature and speed of sound from one standard atmosphere.

The formulas are :mod:`rocket_sym.symbolic.atmosphere`'s (the ISA troposphere and the isothermal lower
stratosphere to 20 km), generated into the ``fuller`` formula module.  :func:`launch_atmosphere` reads
what a rocket file's ``[launch]`` gives (an altitude, an air density, an air temperature, in any
combination with a density or an altitude) and completes the rest from the ISA, so the density and the
speed of sound that the fuller model's Mach number uses come from the same air:

* the altitude given: the ISA temperature there, and the ISA density unless the density is given too;
* only the density given: the ISA altitude of that density, and its temperature;
* the air temperature given: the speed of sound from it (the density as above).

Examples
--------
>>> air = atmosphere(altitude=0.0)
>>> round(air.speed_of_sound, 2), round(air.density, 3)
(340.29, 1.225)
>>> round(atmosphere(altitude=11000.0).temperature, 2)
216.65
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rocket_sym.errors import InputError

__all__ = ["Atmosphere", "atmosphere", "launch_atmosphere", "ALTITUDE_RANGE", "TEMPERATURE_RANGE"]

TROPOPAUSE = 11000.0
"""m: the ISA troposphere's top (h₁₁ of :data:`rocket_sym.symbolic.atmosphere.ISA`)."""

ALTITUDE_RANGE = (-2000.0, 20000.0)
"""m: the altitudes the two layers cover (the ISA's troposphere extended 2 km below sea level, the lower
stratosphere to 20 km)."""

TEMPERATURE_RANGE = (180.0, 330.0)
"""K: the air temperatures accepted as ``launch.air_temperature`` (the coldest and hottest air measured near the
ground are about 184 K and 330 K; the ISA in :data:`ALTITUDE_RANGE` lies between)."""


@dataclass(frozen=True)
class Atmosphere:
    """The air at launch (SI floats) and where each value came from.

    Attributes
    ----------
    altitude : float
        h_a, m (given, or the ISA altitude of the given density).
    temperature : float
        T_a, K.
    density : float
        ρ_a, kg/m³.
    speed_of_sound : float
        a_s = (γ_a R T_a)^(1/2), m/s.
    basis : str
        In words: what was given and what the ISA supplied.
    """

    altitude: float
    temperature: float
    density: float
    speed_of_sound: float
    basis: str

    def to_dict(self) -> dict:
        """JSON: ``altitude_m``, ``temperature_K``, ``density_kg_per_m3``, ``speed_of_sound_m_per_s``, ``basis``."""
        return {"altitude_m": self.altitude, "temperature_K": self.temperature, "density_kg_per_m3": self.density,
                "speed_of_sound_m_per_s": self.speed_of_sound, "basis": self.basis}


def _isa():
    from rocket_sym.codegen.formula_modules import fuller_module

    return fuller_module()


def _temperature(h):
    return float(_isa().isa_temperature(h_alt=min(h, TROPOPAUSE)))


def _density(h):
    isa = _isa()
    return float(isa.isa_density(h_alt=h) if h <= TROPOPAUSE else isa.isa_stratosphere_density(h_alt=h))


def _altitude(rho):
    isa = _isa()
    if rho >= _density(TROPOPAUSE):
        return float(isa.isa_altitude(rho_a=rho))
    return float(isa.isa_stratosphere_altitude(rho_a=rho))


def atmosphere(altitude=None, density=None, temperature=None) -> Atmosphere:
    """The air from an altitude or a density (and optionally a temperature), completed by the ISA.

    Parameters
    ----------
    altitude : float, optional
        m above mean sea level, in :data:`ALTITUDE_RANGE`.
    density : float, optional
        kg/m³; one of ``altitude`` and ``density`` is needed.
    temperature : float, optional
        K: the speed of sound from it instead of the ISA temperature.

    Returns
    -------
    Atmosphere

    Raises
    ------
    InputError
        Without an altitude or a density, or an altitude outside :data:`ALTITUDE_RANGE` (naming the
        ``launch`` field).

    Examples
    --------
    >>> round(atmosphere(density=1.225).altitude, 1)
    0.0
    """
    if altitude is None and density is None:
        raise InputError("missing field launch.air_density (ρ_a): give the air density or launch.altitude "
                         "(the ISA then gives the density)")
    words = []
    if altitude is not None:
        low, high = ALTITUDE_RANGE
        if not low <= altitude <= high:
            raise InputError(f"launch.altitude = {altitude:.6g} m is outside {low:g} to {high:g} m, the standard "
                             "atmosphere's troposphere and lower stratosphere that rocket-sym computes")
        words.append(f"altitude {altitude:.6g} m given")
    if density is None:
        density = _density(altitude)
        words.append(f"the ISA density there, {density:.5g} kg/m³")
    elif altitude is None:
        words.append(f"air density {density:.5g} kg/m³ given")
        rho_high = _density(ALTITUDE_RANGE[1])
        rho_low = _density(ALTITUDE_RANGE[0])
        altitude = _altitude(float(np.clip(density, rho_high, rho_low)))
        clipped = "" if rho_high <= density <= rho_low else " (the density lies beyond the ISA's −2 to 20 km: its end)"
        words.append(f"the ISA altitude of that density, {altitude:.5g} m{clipped}")
    else:
        words.append(f"air density {density:.5g} kg/m³ given (the ISA's there: {_density(altitude):.5g})")
    if temperature is None:
        temperature = _temperature(altitude)
        words.append(f"the ISA temperature there, {temperature:.5g} K")
    else:
        low, high = TEMPERATURE_RANGE
        if not low <= temperature <= high:
            raise InputError(f"launch.air_temperature = {temperature:.6g} K is outside {low:g} to {high:g} K, the "
                             "air's temperatures near the ground and in the ISA's −2 to 20 km")
        words.append(f"air temperature {temperature:.5g} K given")
    a_s = float(_isa().speed_of_sound(T_air=temperature))
    words.append(f"speed of sound (γ_a R T_a)^½ = {a_s:.5g} m/s")
    return Atmosphere(float(altitude), float(temperature), float(density), a_s, "; ".join(words))


def launch_atmosphere(launch) -> Atmosphere:
    """The air at launch of a rocket file's ``[launch]`` (:class:`rocket_sym.numeric.rocket.Launch`).

    Parameters
    ----------
    launch : Launch
        Its ``air_density`` (always set: given, or the ISA's at ``altitude``), ``altitude`` and
        ``air_temperature`` (None when not given).

    Returns
    -------
    Atmosphere
        With ``density`` equal to ``launch.air_density``.

    Examples
    --------
    >>> from importlib.resources import files
    >>> from rocket_sym.numeric.rocket import load_rocket
    >>> air = launch_atmosphere(load_rocket(files("rocket_sym.data") / "generic.toml").launch)
    >>> round(air.speed_of_sound, 2)
    333.46
    """
    given_density = None if launch.air_density_from_altitude else launch.air_density
    return atmosphere(launch.altitude, given_density, launch.air_temperature)
