"""The weathercocking example (Interpretation of results): α_A = .04 rad, 10 % in W′ or 5 % in speed, τ₁ = 1.

Report: "Equation (34) would then predict that a 10 percent change in W′, or a 5 percent change in the
speed, would cause a 10 percent change in the angle of attack, giving Δα_A = 4 mils.  If a τ₁ value of 1.0
be assumed, the dispersion would be m = 2.5 mils."
"""

import math

import pytest

from example_support import examples


@pytest.mark.parametrize("key", ["weathercocking_delta_alpha_A", "weathercocking_delta_alpha_A_speed"])
def test_example_weathercocking_delta_alpha_A_is_4_mils(key):
    e = examples()[key]
    assert e["report"] == "Δα_A = 4 mils"
    assert round(e["value"]) == 4, e


def test_example_weathercocking_2_5_mils_comes_from_formula_30():
    e = examples()["weathercocking"]
    assert e["report"] == "m = 2.5 mils"
    assert e["inputs"]["y_over_x"] == pytest.approx(math.exp(-1.0), rel=1e-15)  # (30) at tau1 = 1
    assert round(e["value"], 1) == 2.5, e
    assert "(30)" in e["note"]


def test_example_weathercocking_with_the_computed_drift_ratio_is_larger():
    """The computed y/x at τ₁ = 1 (.332 at K = .05, Table 2) is below e^-1, so m is about 2.7 mils."""
    computed = examples()["weathercocking_computed"]
    assert round(computed["inputs"]["y_over_x"], 3) == 0.332
    assert round(computed["value"], 1) == 2.7
    assert computed["value"] > examples()["weathercocking"]["value"]
