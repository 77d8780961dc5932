"""The air at launch: the International Standard Atmosphere's temperature, density and speed of sound.

Beyond the report, which takes the air density ρ_a as given.  The fuller model's Mach number Ma = V/a
needs the speed of sound a at the firing altitude, and the same atmosphere must give the density, so the
two agree.  The ISA (ISO 2533) up to 20 km, derived here from its definitions:

* the troposphere, 0 to h₁₁ = 11 km: the temperature falls linearly, T_a = T₀ − L_T h_a;
* hydrostatic equilibrium dp/dh = −ρ g₀ with the perfect gas p = ρ R T: integrated over the lapse,
  p_a = p₀ (T_a/T₀)^(g₀/(R L_T)), ρ_a = p_a/(R T_a);
* the lower stratosphere, 11 to 20 km: isothermal at T₁₁ = T₀ − L_T h₁₁, ρ falls exponentially;
* the speed of sound a = (γ_a R T_a)^(1/2).

Each density law is also solved for the altitude (the file may give ρ_a, not h_a).  The ISA constants
(:data:`ISA`) are substituted only in :func:`atmosphere_formulas`, the records the numeric side is generated
from; the equations keep their symbols so that their units are checked.

Examples
--------
>>> from rocket_sym.symbolic.atmosphere import derive_atmosphere
>>> derive_atmosphere()["speed_of_sound"].equation.rhs
sqrt(R_air)*sqrt(T_air)*sqrt(gamma_air)
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from rocket_sym.symbolic.derived import Derived, Step
from rocket_sym.symbolic.quantities import S, latex

__all__ = ["derive_atmosphere", "atmosphere_formulas", "ATMOSPHERE_ORDER", "ISA"]

SECTION = "The air at launch (International Standard Atmosphere)"

ATMOSPHERE_ORDER = ("isa_temperature", "isa_density", "isa_altitude", "isa_stratosphere_density",
                    "isa_stratosphere_altitude", "speed_of_sound")
"""Ids of :func:`derive_atmosphere`, and the names of the generated functions."""

ISA = {S.T_0: sp.Rational(28815, 100), S.p_0: sp.Integer(101325), S.L_T: sp.Rational(65, 10000),
       S.R_air: sp.Rational(28705287, 100000), S.g_0: sp.Rational(980665, 100000), S.gamma_air: sp.Rational(7, 5),
       S.h_11: sp.Integer(11000)}
"""The ISA's constants (SI: K, Pa, K/m, J/(kg K), m/s², 1, m)."""


def _check_inverse(density, altitude, layer):
    """ρ(h(ρ)) = ρ at the ISA's constants (a symbolic exponent of unknown sign does not simplify)."""
    for value in (sp.Rational(1, 10), sp.Rational(1, 2), sp.Integer(1), sp.Rational(13, 10)):
        floats = {k: sp.Float(v, 40) for k, v in ISA.items()}
        back = density.subs(S.h_alt, altitude).subs(floats).subs(S.rho_a, sp.Float(value, 40))
        if abs(sp.N(back - value, 40)) > sp.Float(1e-30):
            raise ArithmeticError(f"the {layer}'s altitude of a density does not invert its density law")


@lru_cache(maxsize=None)
def _derive() -> dict[str, Derived]:
    h, rho = S.h_alt, S.rho_a
    lapse = sp.Eq(S.T_air, S.T_0 - S.L_T * h)
    T_of = lapse.rhs
    pressure = sp.Eq(S.p_air, S.p_0 * (T_of / S.T_0) ** (S.g_0 / (S.R_air * S.L_T)))
    # dp/dh = −ρ g₀ with ρ = p/(R T): d(ln p)/dh = −g₀/(R T(h)), and p = p₀ at sea level.
    hydrostatic = sp.Eq(sp.Derivative(S.p_air, h) / S.p_air, -S.g_0 / (S.R_air * T_of))
    if (sp.simplify(sp.diff(sp.log(pressure.rhs), h) - hydrostatic.rhs) != 0
            or sp.simplify(pressure.rhs.subs(h, 0) - S.p_0) != 0):
        raise ArithmeticError(f"the lapse-rate pressure law {pressure.rhs} does not solve dp/dh = -rho g0")
    density = sp.Eq(rho, pressure.rhs / (S.R_air * T_of))
    out: dict[str, Derived] = {}
    out["isa_temperature"] = Derived("isa_temperature", "ISA troposphere: temperature at the altitude", lapse,
                                     S.T_air, (Step("linear lapse from sea level, 0 to 11 km", lapse),), SECTION)
    out["isa_density"] = Derived(
        "isa_density", "ISA troposphere: density at the altitude", density, rho,
        (Step("hydrostatic dp/dh = −ρ g₀ with p = ρ R T_a, integrated over the lapse", hydrostatic),
         Step("solved from p₀ at sea level", pressure), Step("perfect gas ρ_a = p_a/(R T_a)", density)), SECTION)
    exponent = S.g_0 / (S.R_air * S.L_T) - 1
    ratio = (rho * S.R_air * S.T_0 / S.p_0) ** (1 / exponent)  # T_a/T₀ of the density ρ_a
    altitude = sp.Eq(h, S.T_0 / S.L_T * (1 - ratio))
    _check_inverse(density.rhs, altitude.rhs, "troposphere")
    out["isa_altitude"] = Derived(
        "isa_altitude", "ISA troposphere: the altitude of a given density", altitude, h,
        (Step("ρ_a = p₀/(R T₀) (T_a/T₀)^(g₀/(R L_T) − 1), solved for T_a/T₀ (checked: ρ(h(ρ_a)) = ρ_a)",
              sp.Eq(S.T_air / S.T_0, ratio)),
         Step("the lapse solved for h_a", altitude)), SECTION)
    T_11 = T_of.subs(h, S.h_11)
    rho_11 = density.rhs.subs(h, S.h_11)
    strat = sp.Eq(rho, rho_11 * sp.exp(-S.g_0 * (h - S.h_11) / (S.R_air * T_11)))
    if sp.simplify(sp.diff(sp.log(strat.rhs), h) + S.g_0 / (S.R_air * T_11)) != 0:
        raise ArithmeticError("the isothermal density law does not solve dp/dh = -rho g0")
    out["isa_stratosphere_density"] = Derived(
        "isa_stratosphere_density", "ISA lower stratosphere (11 to 20 km): density at the altitude", strat, rho,
        (Step("isothermal at T₁₁ = T₀ − L_T h₁₁: d(ln ρ)/dh = −g₀/(R T₁₁) from the tropopause", strat),), SECTION)
    strat_altitude = sp.Eq(h, S.h_11 - S.R_air * T_11 / S.g_0 * sp.log(rho / rho_11))
    _check_inverse(strat.rhs, strat_altitude.rhs, "stratosphere")
    out["isa_stratosphere_altitude"] = Derived(
        "isa_stratosphere_altitude", "ISA lower stratosphere: the altitude of a given density", strat_altitude, h,
        (Step("the exponential law solved for h_a (checked: ρ(h(ρ_a)) = ρ_a)", strat_altitude),), SECTION)
    sound = sp.Eq(S.a_s, sp.sqrt(S.gamma_air * S.R_air * S.T_air))
    out["speed_of_sound"] = Derived(
        "speed_of_sound", "Speed of sound in the air at launch", sound, S.a_s,
        (Step("isentropic sound speed of a perfect gas, a² = γ_a p_a/ρ_a = γ_a R T_a", sound),), SECTION)
    return out


def derive_atmosphere() -> dict[str, Derived]:
    """The ISA's temperature, density (and its inverse) and the speed of sound as :class:`Derived` records.

    Returns
    -------
    dict of str to Derived
        Keyed by :data:`ATMOSPHERE_ORDER`.

    Examples
    --------
    >>> list(derive_atmosphere())[:2]
    ['isa_temperature', 'isa_density']
    """
    return dict(_derive())


def atmosphere_formulas() -> list:
    """The records of :func:`derive_atmosphere` with the ISA's constants put in, for code generation.

    Returns
    -------
    list of rocket_sym.symbolic.formulas.FormulaRecord
        ``isa_temperature(h_alt)``, ``isa_density(h_alt)``, ``isa_altitude(rho_a)``,
        ``isa_stratosphere_density(h_alt)``, ``isa_stratosphere_altitude(rho_a)``, ``speed_of_sound(T_air)``
        (SI: m, K, kg/m³, m/s).

    Examples
    --------
    >>> [r.arguments for r in atmosphere_formulas()][-1]
    (T_air,)
    """
    from rocket_sym.symbolic.formulas import FormulaRecord

    out = []
    for name, d in derive_atmosphere().items():
        rhs = d.equation.rhs.subs({k: sp.Float(v, 17) for k, v in ISA.items()})
        out.append(FormulaRecord(name, tuple(sorted(rhs.free_symbols, key=str)), rhs, f"{d.title} (ISA).",
                                 latex(d.equation)))
    return out
