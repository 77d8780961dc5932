"""λ, k, K, J, B, τ₁ and the θ̇₁ factor through the generated NumPy code."""

import math
from importlib.resources import files

import pytest
import sympy as sp

from rocket_sym.numeric.parameters import PARAMETER_NAMES, generated, rocket_parameters, thrust_offset_for_B
from rocket_sym.numeric.rocket import load_rocket
from rocket_sym.symbolic.parameters import parameter_definitions
from rocket_sym.symbolic.quantities import S

DATA = files("rocket_sym.data")


@pytest.mark.parametrize("name", ["generic.toml", "zuni.toml", "hvar.toml"])
def test_generated_parameters_equal_sympy_evaluation(name):
    rocket = load_rocket(DATA / name)
    values = rocket.symbol_values()
    substitutions = {getattr(S, key): sp.Float(value, 30) for key, value in values.items()}
    module = generated()
    for key in PARAMETER_NAMES:
        exact = float(parameter_definitions()[key].subs(substitutions).evalf(30))
        assert float(getattr(module, key)(**values)) == pytest.approx(exact, rel=1e-13, abs=1e-300), key


def test_generated_functions_document_their_argument_order():
    doc = generated().K.__doc__
    assert "Arguments, in order: M, I, L, A, D, T, C_N_alpha, C_M_alpha, mu, r_e, epsilon, rho_a, V_1." in doc


def test_B_equal_one_is_the_report_radius_of_gyration_statement():
    """'B = 1.0 ... is equivalent to making the moment arm of the off-axis thrust the same fraction of the
    radius of gyration of the rocket as the radius of gyration is of the distance unit λ/2π.'"""
    rocket = load_rocket(DATA / "generic.toml")
    p = rocket_parameters(rocket)
    epsilon = thrust_offset_for_B(rocket, 1.0)
    gyration = math.sqrt(rocket.transverse_inertia / rocket.mass)
    arm = epsilon * rocket.length
    assert arm / gyration == pytest.approx(gyration / (p.lambda_m / (2 * math.pi)), rel=1e-13)
    # 'For a typical situation this may correspond to a thrust moment arm of .002 times the length'.
    assert 0.001 < epsilon < 0.005


def test_B_does_not_depend_on_the_thrust_but_tau1_does():
    """(19): 'the thrust does not appear in the expression for B'."""
    import tomllib

    from rocket_sym.numeric.rocket import rocket_from_dict

    data = tomllib.loads((DATA / "generic.toml").read_text())
    base = rocket_parameters(rocket_from_dict(data))
    data["rocket"]["thrust"] = "5200 lbf"
    more = rocket_parameters(rocket_from_dict(data))
    assert more.B == pytest.approx(base.B, rel=1e-15)
    assert more.tau1 == pytest.approx(base.tau1 / 2, rel=1e-14)  # τ₁ ∝ (M/T)^(1/2) V₁
    assert more.J == pytest.approx(base.J / 2, rel=1e-14)  # (18): J ∝ T^(-1/2), T four times
