"""(20) and (9) solved the other way: the τ and the burn time at which a distance is reached.

They replace four hand-typed copies (the window rise in ``flights``, the burn-length panel of ``linear_band``,
the longest burn time of ``budget``'s refusal, the benchmark's end of flight)."""

import numpy as np
import pytest
import sympy as sp

from rocket_sym.codegen.formula_modules import burnout_module
from rocket_sym.symbolic.burnout import INVERSE_ORDER, derive_burnout, derive_burnout_inverses
from rocket_sym.symbolic.dimensions import check_equation
from rocket_sym.symbolic.model import derive_all
from rocket_sym.symbolic.quantities import S

FORWARD, INVERSE = derive_burnout(), derive_burnout_inverses()


@pytest.mark.parametrize("name", INVERSE_ORDER)
def test_each_inverse_is_dimensionally_consistent(name):
    check = check_equation(INVERSE[name].equation)
    assert check.consistent, check.message


def test_the_inverses_undo_the_forward_records():
    ell = FORWARD["burnout_distance"].equation.rhs
    tau_of = INVERSE["tau_of_distance"].equation.rhs
    assert sp.simplify(ell.subs(S.tau_b, tau_of) - S.ell_b) == 0
    tau_b = FORWARD["burnout_tau"].equation.rhs
    assert sp.simplify(tau_b.subs(S.t_b, INVERSE["burn_time_of_distance"].equation.rhs) - tau_of) == 0


def test_the_generated_inverses_round_trip_and_take_the_positive_root():
    g, rng = burnout_module(), np.random.default_rng(7)
    tau1, k, t_b = rng.uniform(0.1, 10, 50), rng.uniform(1e-3, 1e4, 50), rng.uniform(1e-3, 5, 50)
    tau_b = g.burnout_tau(k=k, t_b=t_b, tau1=tau1)
    ell = g.burnout_distance(tau1=tau1, tau_b=tau_b)
    np.testing.assert_allclose(g.tau_of_distance(tau1=tau1, ell_b=ell), tau_b, rtol=1e-12)
    np.testing.assert_allclose(g.burn_time_of_distance(k=k, tau1=tau1, ell_b=ell), t_b, rtol=1e-9)
    assert np.all(g.tau_of_distance(tau1=tau1, ell_b=0.0) == tau1)


def test_the_inverses_are_not_sections_of_the_derive_document():
    # derive's recorded output is unchanged: the inverses are generated, not new derivation sections.
    assert not set(INVERSE_ORDER) & set(derive_all())
