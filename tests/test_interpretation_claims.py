"""Claims the report's "Interpretation of results" makes in words, checked on the computed y/x.

* Weathercocking: "the most desirable launching speed is that which minimizes τ₁⁻²(1 − y/x) ... it is
  dominated by τ₁⁻², so ... accuracy is enhanced by firing at the highest practicable flying speed."
* Gust (43): "an increase in λ increases y/x but decreases the factor (2π/λ)^(3/2). The latter factor
  predominates": d ln m / d ln λ < 0 at fixed M/T and V₁ (τ₁ ∝ λ^(-1/2), (24)).
* Cross flow (41): "The dispersion, as well as the constant deviation, can be reduced by long yaw
  wavelength": the same elasticity.
"""

import numpy as np
import pytest

import rocket_sym

K = np.array([0.0, 0.05, 0.10, 0.20])[:, None]
TAU1 = np.linspace(0.5, 3.0, 26)[None, :]


@pytest.fixture(scope="module")
def yaw_rate():
    return rocket_sym.sensitivities(K, 0.0, 0.0, TAU1, thetadot1=1.0)


def test_weathercocking_product_falls_with_launch_speed():
    y = rocket_sym.drift_ratio(K, 0.0, 0.0, TAU1, theta1=1.0)
    product = TAU1**-2 * (1 - y)
    assert np.all(np.diff(product, axis=1) < 0)


def test_gust_dispersion_falls_with_yaw_wavelength(yaw_rate):
    # m ∝ Y(τ₁) λ^(-3/2) with τ₁ ∝ λ^(-1/2): d ln m/d ln λ = −3/2 − (1/2) d ln Y/d ln τ₁.
    elasticity = TAU1 * yaw_rate.d_tau1 / yaw_rate.y_over_x
    assert np.all(-1.5 - 0.5 * elasticity < 0)


def test_cross_flow_deviation_falls_with_yaw_wavelength(yaw_rate):
    # deviation ∝ λ^(-1/2) τ₁² Y(τ₁), τ₁ ∝ λ^(-1/2): d ln/d ln λ = −1/2 − (1/2)(2 + d ln Y/d ln τ₁).
    elasticity = TAU1 * yaw_rate.d_tau1 / yaw_rate.y_over_x
    assert np.all(-0.5 - 0.5 * (2 + elasticity) < 0)
