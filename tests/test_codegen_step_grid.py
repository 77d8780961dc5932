"""One change of variable for every step grid (rocket_sym.codegen.step_grid): the RK8's CasADi functions, its
C kernel and the Taylor kernels print the same x(τ), ξ(τ) and inverses (they were built three times)."""

from types import SimpleNamespace

import numpy as np
import pytest
import sympy as sp

from rocket_sym.codegen import rhs, rk8_c
from rocket_sym.codegen.models import model_system
from rocket_sym.codegen.scheme import BLEND
from rocket_sym.codegen.step_grid import blended_grid, change_of_variable, step_grid


@pytest.mark.parametrize("name", ["planar", "full"])
def test_the_casadi_functions_and_the_c_kernel_take_the_same_grid(name):
    system = model_system(name)
    grid = change_of_variable(system, BLEND)
    value = sp.Symbol("value", positive=True)
    expected = {"planar": sp.sqrt(2 * value + 4) - 2, "full": value / 3}[name]  # ξ = τ²/2 + 2τ; ξ = τ + 2τ
    assert sp.simplify(rk8_c._kinematics(system)["tau_of_xi"][1] - expected) == 0
    assert rk8_c._kinematics(system)["tau_of_xi"] == (grid.value, grid.tau_of_xi)
    k = rhs.kinematics_functions(system)
    for tau in (0.05, 1.0, 7.5):
        xi = float(k.xi_of_tau(tau))
        assert xi == pytest.approx(float(grid.xi_of_tau.subs(grid.tau, tau)), rel=1e-15)
        assert float(k.tau_of_xi(xi)) == pytest.approx(tau, rel=1e-14)
        assert float(k.tau_of_x(float(k.x_of_tau(tau)))) == pytest.approx(tau, rel=1e-14)


def test_the_blended_grid_is_the_planar_one_at_the_fixed_blend():
    g, planar = blended_grid(), step_grid()
    assert sp.simplify(g.tau_of_xi.subs(g.blend, BLEND) - planar.tau_of_xi) == 0
    assert g.tau_of_x == planar.tau_of_x and planar.blend is None
    inverse = sp.lambdify((g.value, g.blend), g.tau_of_xi)
    for tau, blend in ((0.3, 2.0), (4.0, 51.0)):
        assert inverse(float(g.xi_of_tau.subs({g.tau: tau, g.blend: blend})), blend) == pytest.approx(tau, rel=1e-13)


def test_an_x_without_one_positive_root_is_refused():
    tau = sp.Symbol("tau", real=True)
    with pytest.raises(ValueError, match="expected one positive root"):
        change_of_variable(SimpleNamespace(independent=tau, x=-tau**2), BLEND)
    assert np.isfinite(float(change_of_variable(SimpleNamespace(independent=tau, x=tau), 1.0).tau_of_xi.subs(
        sp.Symbol("value", positive=True), 3)))
