"""(20) solved the other way, once: the τ at which a distance is reached, and flight_time as the burn time
that ends there.

They replace hand-typed copies (the window rise in ``flights``, the burn-length panel of ``linear_band``, the
longest burn time of ``budget``'s refusal, the rolling model's end of flight, the benchmark's)."""

import numpy as np
import pytest
import sympy as sp

from rocket_sym.codegen.formula_modules import burnout_module
from rocket_sym.numeric.dispersion import formulas
from rocket_sym.symbolic.burnout import INVERSE_ORDER, derive_burnout, derive_burnout_inverses
from rocket_sym.symbolic.dimensions import check_equation
from rocket_sym.symbolic.dispersion import derive_dispersion
from rocket_sym.symbolic.model import derive_all
from rocket_sym.symbolic.quantities import S

FORWARD, INVERSE = derive_burnout(), derive_burnout_inverses()


@pytest.mark.parametrize("name", INVERSE_ORDER)
def test_each_inverse_is_dimensionally_consistent(name):
    check = check_equation(INVERSE[name].equation)
    assert check.consistent, check.message


def test_the_inverse_undoes_the_forward_record_and_is_flight_times_own_step():
    tau_of = INVERSE["tau_of_distance"].equation.rhs
    ell = FORWARD["burnout_distance"].equation.rhs
    assert sp.simplify(ell.subs(S.tau_b, tau_of) - S.ell) == 0
    flight = derive_dispersion()["flight_time"]
    assert tau_of.subs({S.tau1: 2, S.ell: 6}) == 4  # the positive root: τ = 4 flies (16 − 4)/2 = 6 from τ₁ = 2
    # flight_time is the burn time that ends at ℓ: τ_b = τ₁ + k^(1/4) t_b there
    tau_b = FORWARD["burnout_tau"].equation.rhs
    assert sp.simplify(tau_b.subs(S.t_b, flight.equation.rhs) - tau_of) == 0


def test_the_generated_inverse_round_trips_and_takes_the_positive_root():
    g, rng = burnout_module(), np.random.default_rng(7)
    tau1, k, t_b = rng.uniform(0.1, 10, 50), rng.uniform(1e-3, 1e4, 50), rng.uniform(1e-3, 5, 50)
    tau_b = g.burnout_tau(k=k, t_b=t_b, tau1=tau1)
    ell = g.burnout_distance(tau1=tau1, tau_b=tau_b)
    np.testing.assert_allclose(g.tau_of_distance(tau1=tau1, ell=ell), tau_b, rtol=1e-12)
    np.testing.assert_allclose(formulas().flight_time(ell=ell, k=k, tau1=tau1), t_b, rtol=1e-9)
    assert np.all(g.tau_of_distance(tau1=tau1, ell=0.0) == tau1)


def test_the_inverse_is_not_a_section_of_the_derive_document():
    # derive's recorded output is unchanged: the inverse is generated, not a new derivation section.
    assert not set(INVERSE_ORDER) & set(derive_all())
