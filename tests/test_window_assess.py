"""The windowed cross flow and gust through the generated integrator (the registered ``window`` model, in
segments), against the independent SciPy integration of hand-written equations: the report's cross-flow
example in ``examples`` and ``examples/generic.toml`` in ``assess --format json``, within 2 % (in fact
1e-7), beside (41)-(43)."""

from __future__ import annotations

import json
import math
from importlib.resources import files

import pytest

from rocket_sym.cli import main

from tests.test_forcing_window import FT, hand_written, planar_unit

DATA = files("rocket_sym.data")


def test_report_cross_flow_example_in_examples(capsys):
    assert main(["examples", "--format", "json"]) == 0
    ex = json.loads(capsys.readouterr().out)
    C, lam, theta_F, tau1, K = 12 * FT, 1200 * FT, 0.1, 2.0, 0.05
    tau_w = tau1 + math.sqrt(4 * math.pi * C / lam)
    independent = abs(1000 * theta_F * tau1 * hand_written(K, 0.0, tau1, 1.0, tau_w))
    window = ex["cross_flow_deviation_window"]
    assert abs(window["value"] / independent - 1) < 0.02
    assert window["value"] == pytest.approx(independent, rel=1e-7)
    assert round(window["value"], 1) == 10.5 and round(ex["cross_flow_deviation"]["value"], 1) == 14.9
    assert window["inputs"]["difference_percent"] == pytest.approx(
        100 * (window["value"] / ex["cross_flow_deviation"]["value"] - 1), rel=1e-12)
    dispersion = ex["cross_flow_dispersion_window"]
    assert dispersion["value"] == pytest.approx(window["value"] * abs(dispersion["inputs"]["e_V_w"]) * 0.10,
                                                rel=1e-12)


def test_generic_cross_flow_and_gust_in_assess_json(capsys):
    assert main(["assess", str(DATA / "generic.toml"), "--format", "json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    p, e = doc["parameters"], doc["errors"]
    K, J, tau1, lam = p["K"], p["J"], p["tau1"], p["lambda_m"]
    d = {k.split(".")[1]: v["value"] for k, v in doc["inputs"].items() if k.startswith("disturbances.")}
    M, T = doc["inputs"]["rocket.mass"]["value"], doc["inputs"]["rocket.thrust"]["value"]
    V1 = doc["inputs"]["launch.speed"]["value"]

    tau_C = tau1 + math.sqrt(4 * math.pi * d["cross_flow_distance"] / lam)
    cross = abs(1000 * d["cross_flow_angle"] * tau1 * hand_written(K, J, tau1, 1.0, tau_C))
    assert abs(e["cross_flow_deviation_window"]["mils"] / cross - 1) < 0.02
    assert e["cross_flow_deviation_window"]["mils"] == pytest.approx(cross, rel=1e-7)

    w_hat = tau1 * d["gust_speed"] / V1                                       # ŵ = τ₁ v/V₁
    tau_G = math.sqrt(tau1**2 + 4 * math.pi * d["gust_length"] / lam)
    gust = abs(1000 * w_hat * hand_written(K, J, tau1, 1.0, tau_G))
    assert abs(e["gust_dispersion_window"]["mils"] / gust - 1) < 0.02
    assert e["gust_dispersion_window"]["mils"] == pytest.approx(gust, rel=1e-7)
    assert w_hat == pytest.approx(e["gust_dispersion_window"]["inputs"]["w_hat"], rel=1e-12)
    assert math.sqrt(M / T) > 0
    # beside the report's impulse formulas, 25-30 % lower
    for window, report in (("cross_flow_deviation_window", "cross_flow_deviation"),
                           ("gust_dispersion_window", "gust_dispersion")):
        ratio = e[window]["mils"] / e[report]["mils"]
        assert 0.6 < ratio < 0.8, (window, ratio)
        assert e[window]["inputs"]["difference_percent"] == pytest.approx(100 * (ratio - 1), rel=1e-12)
    assert round(e["gust_dispersion_window"]["mils"], 2) == 0.43 and round(e["gust_dispersion"]["mils"], 3) == 0.585
    # the total takes the windowed forms
    assert "gust_dispersion_window" in doc["total"]["sources"]["dispersion"]
    assert "cross_flow_dispersion_window" in doc["total"]["sources"]["dispersion"]
    assert "cross_flow_deviation_window" in doc["total"]["sources"]["deviation"]


@pytest.mark.parametrize("K", [0.0, 0.05, 0.1, 0.2])
def test_e_V_above_one_at_low_tau1_is_flagged(K, tmp_path):
    """At τ₁ = .5 the windowed model's e_V exceeds 1 (1.13-1.14 for the report's C/λ, where the impulse
    picture's slope gives 1.39-1.50): (42)'s "safer assumption" e_V = 1 under-estimates."""
    from rocket_sym.numeric.window import window_response, generated

    g = generated()
    C, lam = 12 * FT, 1200 * FT

    def ell(t):
        return float(g.cross_flow_window_length(C=C, lambda_=lam, tau1=t))

    r = window_response(K, 0.0, 0.5, ell, 36.0, slope=True)
    e_V = float(g.e_V_window(tau1=0.5, y_over_x_w=r.y_over_x, dy_over_x_w_dtau1=r.slope))
    dtau = math.sqrt(4 * math.pi * C / lam)
    h = 1e-4
    by_hand = math.log(abs((0.5 + h) * hand_written(K, 0.0, 0.5 + h, 1.0, 0.5 + h + dtau))
                       / abs((0.5 - h) * hand_written(K, 0.0, 0.5 - h, 1.0, 0.5 - h + dtau))) / (
        math.log(0.5 + h) - math.log(0.5 - h))
    assert e_V == pytest.approx(by_hand, abs=1e-4)
    assert 1.1 < e_V < 1.2
    assert planar_unit(K, 0.0, 0.5, thetadot1=1.0) > 0


def test_assess_flags_e_V_above_one_at_a_slow_launch():
    """The generic rocket launched slowly (τ₁ ≈ .5): the windowed e_V exceeds 1, the record's title and a
    warning say that (42) under-estimates."""
    import tomllib

    from rocket_sym.numeric.assessment import assess
    from rocket_sym.numeric.parameters import launch_speed_for_tau1
    from rocket_sym.numeric.rocket import rocket_from_dict

    data = tomllib.loads((DATA / "generic.toml").read_text())
    v1 = launch_speed_for_tau1(rocket_from_dict(data), 0.5)
    data["launch"]["speed"] = f"{v1!r} m/s"
    a = assess(rocket_from_dict(data))
    e = {x.id: x for x in a.errors}["cross_flow_dispersion_window"]
    assert e.inputs["e_V_w"] > 1 and e.inputs["report_under_estimates"] is True
    assert "UNDER-ESTIMATES" in e.title
    assert any("e_V = 1 in (42) under-estimates" in w for w in a.warnings)
    generic = {x.id: x for x in assess(rocket_from_dict(tomllib.loads((DATA / "generic.toml").read_text()))).errors}
    assert generic["cross_flow_dispersion_window"].inputs["e_V_w"] < 1
    assert "UNDER-ESTIMATES" not in generic["cross_flow_dispersion_window"].title
