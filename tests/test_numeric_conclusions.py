"""The claims table of conclusions 1-2: the verdict rule can fail, and the numbers are validate's."""

import math
from importlib.resources import files

import pytest

from rocket_sym.numeric.conclusions import (CLAIMS, FACTORS, INFLUENCE, RULE, Series, step_effect, sweep_errors,
                                            verdict)
from rocket_sym.numeric.parameters import rocket_parameters
from rocket_sym.numeric.rocket import load_rocket

CLAIM = {c.key: c for c in CLAIMS}
S = (0.5, 1.0, 2.0)


def test_a_claim_of_direction_holds_fails_or_holds_only_where_from_the_numbers():
    falling, rising = (30.0, 20.0, 10.0), (10.0, 20.0, 30.0)
    c = CLAIM["1_stability"]  # the off-axis error should fall as C_M_alpha grows
    assert verdict(c, [Series("a", "off_axis_thrust", S, falling)]).word == "holds"
    assert verdict(c, [Series("a", "off_axis_thrust", S, rising)]).word == "fails"
    mixed = verdict(c, [Series("a", "off_axis_thrust", S, falling), Series("b", "off_axis_thrust", S, rising),
                        Series("c", "off_axis_thrust", S, (30.0, 20.0, 25.0))])
    assert mixed.word == "holds only where" and (mixed.steps_for, mixed.steps) == (3, 6)
    assert "for off_axis_thrust on a;" in mixed.text and "off_axis_thrust on c only for s in 0.5–1" in mixed.text
    assert "on b" not in mixed.text
    nowhere = verdict(c, [Series("a", "off_axis_thrust", S, falling), Series("a", "gust", S, rising)])
    assert nowhere.text.endswith("for off_axis_thrust on every rocket; not for gust on any rocket")
    # The opposite claim on the same numbers: low static stability for the other errors.
    assert verdict(CLAIM["2_low_stability"], [Series("a", "cross_flow", S, falling)]).word == "fails"
    assert verdict(CLAIM["2_low_stability"], [Series("a", "cross_flow", S, rising)]).word == "holds"


def test_one_threshold_for_both_kinds_of_claim_and_the_rule_fails_both_ways():
    """Found by review: a claim of direction counted a 0.1 % change for it while "no strong influence" allowed
    an elasticity of 0.5 (-42 % to +61 % over a sweep).  Now one threshold on |Δ ln E| serves both: every step
    is for exactly one of "falls", "rises" and "no influence"."""
    below, above = math.exp(0.9 * INFLUENCE), math.exp(1.1 * INFLUENCE)
    small = (10.0, 10.0 / below, 10.0 / below**2)  # falls by 0.9 % a step: no influence
    large = (10.0, 10.0 / above, 10.0 / above**2)  # falls by 1.1 % a step: an influence
    fall, rise, none_ = CLAIM["2_inertia"], CLAIM["2_low_stability"], CLAIM["2_thrust_to_mass"]
    # A small change fails the claim of direction and holds "no strong influence" ...
    assert verdict(fall, [Series("a", "gust", S, small)]).word == "fails"
    assert verdict(none_, [Series("a", "gust", S, small)]).word == "holds"
    # ... a change just beyond the threshold does the opposite: the rule fails both ways, at one threshold.
    assert verdict(fall, [Series("a", "gust", S, large)]).word == "holds"
    assert verdict(none_, [Series("a", "gust", S, large)]).word == "fails"
    assert verdict(rise, [Series("a", "gust", S, large)]).word == "fails"
    assert verdict(none_, []).word == "not tested"
    for e1 in (10.0 / above, 10.0 / below, 10.0, 10.0 * below, 10.0 * above, 0.0):
        assert sum(verdict(c, [Series("a", "gust", (1.0, 2.0), (10.0, e1))]).word == "holds"
                   for c in (fall, rise, none_)) == 1  # exactly one of the three
    assert [step_effect(10.0, e) for e in (10.0 / above, 10.0 * below, 10.0 * above)] == [-1, 0, 1]
    assert f"{INFLUENCE:.0%}" in RULE and "one threshold for both kinds of claim" in RULE


def test_the_unswept_point_is_validates_fuller_value():
    # Two ways: the sweep's middle point (s = 1) is the fuller value `validate` reports.
    from rocket_sym.numeric.validation import validate

    rocket = load_rocket(files("rocket_sym.data") / "generic.toml")
    X = 36 * rocket_parameters(rocket).lambda_m / (2 * math.pi)
    errors = sweep_errors(rocket, FACTORS["inertia"], X)
    v = validate(rocket).sources
    assert errors["off_axis_thrust"][2] == pytest.approx(v["off_axis_thrust"].fuller, rel=1e-9)
    assert errors["weathercocking"][2] == pytest.approx(v["weathercocking_deviation"].fuller, rel=1e-9)
    assert errors["cross_flow"][2] == pytest.approx(v["cross_flow_deviation"].fuller, rel=1e-9)
    assert errors["gust"][2] == pytest.approx(v["gust_dispersion"].fuller, rel=1e-9)
    # A larger inertia: a longer yaw wavelength, so a smaller cross-flow impulse (40) and error.
    assert errors["cross_flow"][0] > errors["cross_flow"][2] > errors["cross_flow"][4]


def test_markdown_lays_out_every_claim_with_its_numbers():
    from rocket_sym.report.conclusions import render_markdown, summary_line

    c = CLAIM["1_stability"]
    v = verdict(c, [Series("a.toml", "off_axis_thrust", S, (30.0, 20.0, 10.0))]).to_dict()
    doc = {"claims": {c.key: {"claim": c.text, "conclusion": 1, "factor": c.factor, "direction": -1, **v}},
           "factors": {c.factor: {"label": FACTORS[c.factor].label, "values": list(S)}}, "rockets": ["a.toml"],
           "skipped": [], "rule": "the rule"}
    text = render_markdown(doc)
    assert "| 1 | high static stability lessens the off-axis-thrust error |" in text and "**holds**" in text
    assert "| -67 % | 1/1 |" not in text and "| -67 % | 2/2 |" in text  # moved 30 -> 10, two steps
    assert "| `a.toml` | off_axis_thrust | 30 | 20 | 10 |" in text
    assert summary_line(doc) == "1 claims: 1 hold, 0 hold only where the numbers say, 0 fail"
    # What the fuller model still rests on is said (found by review: the table named no assumption).
    from rocket_sym.numeric.full_rocket import KEPT

    assert "Rests on " not in text
    assert "Rests on assumption 1 (planar motion" in render_markdown({**doc, "assumptions": KEPT})


def test_the_stability_sweep_reaches_a_rocket_flown_on_mach_tables():
    # With [full_model.mach_table] the flight takes C_Mα from the table: the sweep must scale the table
    # too, or the claim is "tested" on a rocket whose stability never changed.
    from dataclasses import replace

    rocket = load_rocket(files("rocket_sym.data") / "generic-mach.toml")
    X = 36 * rocket_parameters(rocket).lambda_m / (2 * math.pi)
    factor = replace(FACTORS["static_stability"], values=(0.5, 1.0, 2.0))
    off_axis = sweep_errors(rocket, factor, X)["off_axis_thrust"]
    assert off_axis[0] > 1.2 * off_axis[1] > 1.44 * off_axis[2]  # high stability lessens it, as in generic.toml


def test_a_step_is_judged_on_the_log_of_the_change_and_a_non_finite_error_is_refused():
    # Found by review: the rule said "more than 1 %" where the code tests |Δ ln E| > 0.01, and a NaN counted
    # as a fall.  The rule now says the log, and the two sides of the threshold are where the log puts them.
    from rocket_sym.numeric.conclusions import RULE, step_effect

    assert "|Δ ln E| = 0.01" in RULE
    assert step_effect(100.0, 101.004) == 0 and step_effect(100.0, 101.006) == 1
    assert step_effect(100.0, 99.006) == 0 and step_effect(100.0, 99.004) == -1
    for bad in (float("nan"), float("inf")):
        with pytest.raises(ValueError, match="must be finite"):
            step_effect(10.0, bad)
