"""The report's "most probable value, if the length of the time interval is random, of 1/Ω": an erratum.

The derived arcsine law (rocket_sym.symbolic.roll_impulse) is checked against a direct sampling of
random intervals, with the impulse integrated numerically (not from the closed form); the mean is 1/Ω,
the density is smallest there and largest at 0 and 2/Ω.  The derivation report lists the claim as an
erratum.
"""

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import quad

from rocket_sym.symbolic.quantities import S
from rocket_sym.symbolic.roll_impulse import derive_roll_impulse

OMEGA = 2 * np.pi * 12  # rad/s: any roll rate; X = ΩH/M_T does not depend on it


@pytest.fixture(scope="module")
def samples():
    rng = np.random.default_rng(103)
    lengths = rng.uniform(0, 50 / OMEGA, 4000)  # random interval lengths over many roll periods
    planar = np.array([quad(lambda s: np.sin(OMEGA * s), 0, T, limit=200)[0] for T in lengths[:400]])
    cos_part = np.array([quad(lambda s: np.cos(OMEGA * s), 0, T, limit=200)[0] for T in lengths[:400]])
    closed = (1 - np.cos(OMEGA * lengths)) / OMEGA
    np.testing.assert_allclose(planar, closed[:400], atol=1e-12)
    magnitude = np.hypot(planar, cos_part)
    return OMEGA * closed, OMEGA * magnitude, 2 * np.abs(np.sin(OMEGA * lengths / 2))


def _density(key):
    d = derive_roll_impulse()[key].equation
    return sp.lambdify(S.X_roll, d.rhs, "numpy")


def test_planar_mean_is_one_over_omega_but_least_probable(samples):
    X, _, _ = samples
    assert X.mean() == pytest.approx(1.0, abs=0.05)          # the report's 1/Ω: the mean
    assert np.median(X) == pytest.approx(1.0, abs=0.06)
    counts, edges = np.histogram(X, bins=10, range=(0, 2))
    # U-shaped: the end bins (near 0 and 2/Ω) hold the most, the middle bins the fewest.
    assert counts[0] > 2 * counts[4] and counts[-1] > 2 * counts[5]
    p = _density("roll_impulse_distribution")
    centres = np.linspace(0.05, 1.95, 39)
    assert np.argmin(p(centres)) == 19 and centres[19] == pytest.approx(1.0)
    # The derived density predicts the bin fractions.
    expected = [quad(p, a, b)[0] for a, b in zip(edges[:-1], edges[1:])]
    np.testing.assert_allclose(counts / X.size, expected, atol=0.025)


def test_two_plane_magnitude_is_most_probably_the_largest(samples):
    _, quad_magnitude, X = samples
    np.testing.assert_allclose(quad_magnitude, X[:400], atol=1e-10)
    assert X.mean() == pytest.approx(4 / np.pi, abs=0.03)
    counts, edges = np.histogram(X, bins=10, range=(0, 2))
    assert np.argmax(counts) == 9
    p = _density("roll_impulse_magnitude")
    expected = [quad(p, a, b)[0] for a, b in zip(edges[:-1], edges[1:])]
    np.testing.assert_allclose(counts / X.size, expected, atol=0.025)


def test_the_claim_is_an_erratum():
    from derivation import off_axis_thrust
    from derivation.check import check_section

    (check,) = [c for c in check_section(off_axis_thrust.SECTION) if c.printed.id == "roll_most_probable"]
    assert check.status == "erratum"
    assert check.derived.equation.rhs == 2 * S.M_T / S.Omega
    assert "1}{2}" in check.note
