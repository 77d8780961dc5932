"""Burnout: where a real motor stops, in the report's variables (assumption 7 made a number).

The report keeps the thrust on throughout (assumption 7) and the mass constant (assumption 5).  A rocket
that burns for t_b after launch reaches, by (1) and (9):

* ``burnout_tau``: τ_b = τ₁ + k^(1/4) t_b (t is counted from the fictitious instant of zero speed of (1),
  launch is at t₁ = τ₁ k^(-1/4));
* ``burnout_distance``: ℓ_b = x(τ_b) − x₁ = (τ_b² − τ₁²)/2 by (20), in units of λ/2π (one yaw cycle is 2π);
* ``burnout_speed``: V_b = V₁ + (T/M) t_b by (1);
* ``burnt_mass_fraction``: f_b = μ t_b / M (the size of the departure from assumption 5);
* ``flight_path_angle``: γ = (dy/dt)/(dx/dt) = ẏ/τ by (12)-(14): the direction in which the rocket coasts
  on after burnout, and the limit of y/x far beyond it.

:func:`derive_burnout_inverses` gives the τ at which a distance is reached (the end of a flight or of the
window of a cross flow or gust), generated beside the others but not a section of ``derive``'s document: it is
the first step of ``flight_time`` (:mod:`rocket_sym.symbolic.dispersion`), whose result is the burn time that
ends at a distance.
"""

from __future__ import annotations


import sympy as sp

from rocket_sym.errors import DerivationError
from rocket_sym.symbolic.derived import Derived, Step, derivation_records
from rocket_sym.symbolic.dimensionless import derive_dimensionless
from rocket_sym.symbolic.motion import speed
from rocket_sym.symbolic.quantities import S, t, tau, x_tau, y_tau
from rocket_sym.symbolic.scaling import derive_scaling, to_dimensionless

__all__ = ["derive_burnout", "derive_burnout_inverses", "BURNOUT_ORDER", "INVERSE_ORDER"]

SECTION = "Beyond the report: burnout"

BURNOUT_ORDER = ("burnout_tau", "burnout_distance", "burnout_speed", "burnt_mass_fraction", "flight_path_angle")
"""Ids of :func:`derive_burnout`."""

INVERSE_ORDER = ("tau_of_distance",)
"""Ids of :func:`derive_burnout_inverses`."""


@derivation_records
def derive_burnout() -> dict[str, Derived]:
    """τ, distance, speed and burnt mass fraction at burnout, and the flight-path angle, as :class:`Derived`
    records keyed by :data:`BURNOUT_ORDER`.

    Examples
    --------
    >>> from rocket_sym.symbolic.burnout import derive_burnout
    >>> derive_burnout()["flight_path_angle"].equation
    Eq(gamma, ydot/tau)
    """
    scaling = derive_scaling()
    c = S.k ** sp.Rational(1, 4)
    t1 = S.tau1 / c
    tau_b = sp.expand(scaling["9"].equation.rhs.subs(t, t1 + S.t_b))
    out = {"burnout_tau": Derived(
        "burnout_tau", "τ at burnout", sp.Eq(S.tau_b, tau_b), S.tau_b,
        (Step("launch at t₁ = τ₁ k^(-1/4) (9); burnout t_b later", sp.Eq(sp.Symbol("t_1"), t1)),
         Step("τ = k^(1/4) t (9) at t₁ + t_b", sp.Eq(S.tau_b, tau_b))), SECTION)}
    x_of = derive_dimensionless()["20"].equation.rhs
    ell = sp.expand(x_of.subs(tau, S.tau_b) - x_of.subs(tau, S.tau1))
    out["burnout_distance"] = Derived(
        "burnout_distance", "Distance flown to burnout", sp.Eq(S.ell_b, ell), S.ell_b,
        (Step("x(τ_b) − x(τ₁) by (20)", sp.Eq(S.ell_b, ell)),), SECTION)
    V = speed()
    V_b = sp.expand(V.subs(t, t1 + S.t_b) - V.subs(t, t1) + S.V_1)
    out["burnout_speed"] = Derived(
        "burnout_speed", "Speed at burnout", sp.Eq(S.V_b, V_b), S.V_b,
        (Step("V = Tt/M (1): V₁ at t₁, plus (T/M) t_b", sp.Eq(S.V_b, V_b)),), SECTION)
    out["burnt_mass_fraction"] = Derived(
        "burnt_mass_fraction", "Fraction of the mass burnt", sp.Eq(S.f_b, S.mu * S.t_b / S.M), S.f_b,
        (Step("constant mass flow μ for t_b, over the mass M the model holds constant (assumption 5)",
              sp.Eq(S.f_b, S.mu * S.t_b / S.M)),), SECTION)
    x_t, y_t = sp.Function("x", real=True)(t), sp.Function("y", real=True)(t)
    slope = to_dimensionless(sp.diff(y_t, t) / sp.diff(x_t, t))
    gamma = sp.simplify(slope.subs(sp.diff(x_tau, tau), scaling["14"].equation.rhs))
    gamma = gamma.subs(sp.diff(y_tau, tau), S.ydot)
    out["flight_path_angle"] = Derived(
        "flight_path_angle", "Flight-path angle", sp.Eq(S.gamma, gamma), S.gamma,
        (Step("(dy/dt)/(dx/dt) by the change of variables", sp.Eq(S.gamma, slope)),
         Step("dx′/dτ = τ (14)", sp.Eq(S.gamma, gamma))), SECTION)
    return out


@derivation_records
def derive_burnout_inverses() -> dict[str, Derived]:
    """τ at which the rocket has flown ℓ past launch, as a :class:`Derived` record keyed by
    :data:`INVERSE_ORDER`: the first step of ``flight_time`` (:mod:`rocket_sym.symbolic.dispersion`), where
    (20) is solved for τ once; ``flight_time`` itself is the burn time that ends at ℓ.

    Examples
    --------
    >>> derive_burnout_inverses()["tau_of_distance"].equation
    Eq(tau, sqrt(2*ell + tau1**2))
    """
    from rocket_sym.symbolic.dispersion import derive_dispersion

    flight = derive_dispersion()["flight_time"]
    at = flight.steps[0].expr
    if at.lhs != tau or at.rhs.free_symbols != {S.ell, S.tau1}:
        raise DerivationError(f"flight_time's first step is not τ at x − x₁ = ℓ: {at}")
    return {"tau_of_distance": Derived("tau_of_distance", "τ at which ℓ has been flown", at, tau,
                                       (Step(flight.steps[0].description + " (of flight_time)", at),), SECTION)}
