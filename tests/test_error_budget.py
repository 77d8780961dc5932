"""The error budget of ``assess``: burnout (by hand and by an independent integration), the checks naming
the report's assumptions, and the total (the root sum of squares of the sources it names)."""

from __future__ import annotations

import json
import math
import tomllib
from importlib.resources import files

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from rocket_sym.cli import main
from rocket_sym.numeric.assessment import assess
from rocket_sym.numeric.budget import ASSUMPTIONS
from rocket_sym.numeric.rocket import rocket_from_dict

from tests.test_numeric_rocket import to_toml

DATA = files("rocket_sym.data")


def generic(**rocket) -> dict:
    data = tomllib.loads((DATA / "generic.toml").read_text())
    data["rocket"].update(rocket)
    return data


def scipy_drift(K, J, B, tau1, length, theta1=0.0, thetadot1=0.0, gamma=False):
    """y/(x − x₁) of (21)-(22), hand-written, integrated by SciPy (or the flight-path angle ẏ/τ there)."""
    def f(tau, z):
        y, yd, th, thd = z
        thdd = -J * thd - tau**2 * th + tau * yd + B
        return [yd, th - K * (thdd + J * thd - B), thd, thdd]

    tau_end = math.sqrt(tau1**2 + 2 * length)
    sol = solve_ivp(f, (tau1, tau_end), [0, 0, theta1, thetadot1], rtol=1e-12, atol=1e-14, method="DOP853")
    return sol.y[1, -1] / tau_end if gamma else sol.y[0, -1] / length


def test_total_is_the_root_sum_of_squares_of_the_sources_it_names(capsys):
    assert main(["assess", str(DATA / "generic.toml"), "--format", "json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    t = doc["total"]
    names = t["sources"]["dispersion"]
    assert names and all(doc["errors"][n]["kind"] == "dispersion" for n in names)
    # generic.toml gives a burn time ([full_model]): the total is taken at burnout, from the flight-path angle
    at_burnout = t["evaluated_at"].startswith("burnout")
    assert at_burnout

    def mils(n):
        return doc["errors"][n]["at_burnout"]["flight_path_angle"] if at_burnout else doc["errors"][n]["mils"]

    ring = t["statistics"]["magnitude_uniform_direction"]
    assert set(ring) | set(t["statistics"]["one_sigma"]) == set(names) and "off_axis_thrust_rolled" in ring
    # a magnitude of uniform direction counts m²/2 in a plane; a 1σ source its σ²
    assert t["dispersion_mils"] == pytest.approx(
        math.sqrt(sum(mils(n) ** 2 / (2 if n in ring else 1) for n in names)), rel=1e-14)
    assert t["deviation_mils"] == pytest.approx(sum(abs(mils(n)) for n in t["sources"]["deviation"]), rel=1e-14)
    assert all(doc["errors"][n]["kind"] == "deviation" for n in t["sources"]["deviation"])
    # one source per cause: never both (42) and the computed slope; with a roll rate the off-axis thrust is
    # the two-plane model's rolled error (valid at any roll rate: no heuristic resonance band), not both
    assert "cross_flow_dispersion" not in names
    assert doc["roll"]["roll_rate"] > 0 and "off_axis_thrust_rolled" in names and "off_axis_thrust" not in names
    assert "one standard deviation" in t["rule"] and "magnitude/√2" in t["rule"] and "1σ per plane" in t["rule"]
    assert "Not a CEP" in t["rule"]


def test_burnout_by_hand_and_errors_at_burnout_by_an_independent_integration():
    rocket = rocket_from_dict(generic(burn_time="1.2 s"))
    a = assess(rocket)
    p, b = a.parameters, a.burnout
    assert b.tau_b == pytest.approx(p.tau1 + p.k_per_s4 ** 0.25 * 1.2, rel=1e-14)          # (9)
    assert b.distance == pytest.approx((b.tau_b**2 - p.tau1**2) / 2, rel=1e-14)              # (20)
    assert b.speed == pytest.approx(rocket.launch.speed + rocket.thrust / rocket.mass * 1.2, rel=1e-14)  # (1)
    assert b.mass_fraction == pytest.approx(rocket.mass_flow_rate * 1.2 / rocket.mass, rel=1e-14)
    alpha = rocket.disturbances.aircraft_angle_of_attack
    for key, gamma in (("y_over_x", False), ("flight_path_angle", True)):
        ratio = scipy_drift(p.K, p.J, 1.0, p.tau1, b.distance, gamma=gamma)
        assert a.at_burnout["off_axis_thrust"][key] == pytest.approx(1000 * p.B * ratio, rel=1e-8)
        yaw = scipy_drift(p.K, p.J, 0.0, p.tau1, b.distance, theta1=1.0, gamma=gamma)
        assert a.at_burnout["weathercocking_deviation"][key] == pytest.approx(1000 * (1 - yaw) * alpha, rel=1e-8)
    assert a.total["evaluated_at"] == "burnout (flight-path angle)"
    names = a.total["sources"]["dispersion"]
    ring = a.total["statistics"]["magnitude_uniform_direction"]
    assert a.total["dispersion_mils"] == pytest.approx(
        math.sqrt(sum(a.at_burnout[n]["flight_path_angle"] ** 2 / (2 if n in ring else 1) for n in names)),
        rel=1e-14)


def test_total_per_plane_sigma_by_a_tiny_monte_carlo():
    """Sample what the total says: magnitudes in a direction uniform in roll, 1σ sources normal in the plane.

    The per-plane standard deviation of 200 000 samples matches total()'s σ = √(Σσᵢ² + Σmⱼ²/2) to its
    sampling error (relative 1/√(2N) ≈ 0.16 %; 1 % allowed); treating the magnitude as 1σ (the old rule)
    is 40 % off.
    """
    from rocket_sym.numeric.budget import UNIFORM_DIRECTION, total

    errors = {"off_axis_thrust_rolled": 3.0, "trim": 1.5, "gust_dispersion_window": 0.8,
              "weathercocking_dispersion": 1.2}
    assert {"off_axis_thrust_rolled", "trim"} <= set(UNIFORM_DIRECTION)
    t = total(errors, list(errors), [])
    rng = np.random.default_rng(1965)
    n = 200_000
    plane = sum(m * np.cos(rng.uniform(0, 2 * np.pi, n)) for k, m in errors.items() if k in UNIFORM_DIRECTION)
    plane = plane + sum(s * rng.standard_normal(n) for k, s in errors.items() if k not in UNIFORM_DIRECTION)
    assert t["dispersion_mils"] == pytest.approx(float(np.std(plane)), rel=0.01)
    assert math.sqrt(sum(v**2 for v in errors.values())) > 1.3 * float(np.std(plane))


def test_checks_name_the_assumptions_they_measure():
    a = assess(rocket_from_dict(generic(burn_time="0.2 s")))
    by_id = {c.id: c for c in a.checks}
    assert set(by_id) == {"burnout_before_one_yaw_cycle", "burnout_before_36", "burnt_mass_fraction",
                          "peak_angle_of_attack", "speed_reached"}
    assert by_id["burnout_before_one_yaw_cycle"].assumptions == (7,) and not by_id["burnout_before_one_yaw_cycle"].ok
    assert by_id["burnt_mass_fraction"].assumptions == (5,)
    assert by_id["burnt_mass_fraction"].value == pytest.approx(5.5 * 0.2 / 18.5, rel=1e-12)
    assert by_id["burnt_mass_fraction"].ok                                                   # 5.9 % < 10 %
    assert by_id["peak_angle_of_attack"].assumptions == (3,)
    for c in a.checks:
        for n in c.assumptions:
            assert ASSUMPTIONS[n] in c.message
    warned = [w for w in a.warnings if "assumption 7" in w]
    assert any("before one yaw cycle" in w for w in warned)


def test_warnings_of_the_long_burn_and_without_burn_time():
    long_burn = assess(rocket_from_dict(generic(burn_time="1.2 s")))
    assert any("assumption 5" in w and "35.7 %" in w for w in long_burn.warnings)
    assert any("transonic" in w and "assumption 3" in w for w in long_burn.warnings)
    data = generic()
    del data["rocket"]["burn_time"]  # no burn time anywhere: the report's thrust throughout
    plain = assess(rocket_from_dict(data))
    assert plain.burnout is None and plain.total["evaluated_at"] == "x − x₁ = 36"
    speed = {c.id: c for c in plain.checks}["speed_reached"]
    assert speed.assumptions == (3, 7) and not speed.ok and speed.value > 1000


def test_old_field_names_appear_as_warnings(tmp_path, capsys):
    data = generic()
    data["rocket"]["nozzle_flow_radius"] = data["rocket"].pop("jet_exit_distance")
    path = tmp_path / "r.toml"
    path.write_text(to_toml(data))
    assert main(["assess", str(path), "--format", "json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert any("rocket.nozzle_flow_radius is read as rocket.jet_exit_distance" in w for w in doc["warnings"])


def test_launch_speed_sweep_bears_out_the_report_with_alpha_A_from_32():
    """"Accuracy is enhanced by firing at the highest practicable flying speed": with α_A from (32)-(33) at
    each speed the weathercocking dispersion falls with speed; with α_A held it rises (the failure the fixed
    input showed)."""
    from rocket_sym.numeric.sweep import launch_speed_sweep
    from rocket_sym.report.examples import compute_examples
    from tests.test_rocket_file_fields import with_aircraft

    knot = 1852 / 3600
    rows = launch_speed_sweep(rocket_from_dict(with_aircraft()), [k * knot for k in (250, 350, 450, 550, 650)])
    falling = [r["dispersion_mils"] for r in rows]
    rising = [r["fixed_alpha_mils"] for r in rows]
    assert all(a > b for a, b in zip(falling, falling[1:])) and all(a < b for a, b in zip(rising, rising[1:]))
    assert rows[2]["dispersion_mils"] == pytest.approx(rows[2]["fixed_alpha_mils"], rel=1e-14)  # the file's speed
    for r in rows:                                            # α_A ∝ 1/V_A² (32)
        assert r["alpha_A"] * r["speed"] ** 2 == pytest.approx(rows[0]["alpha_A"] * rows[0]["speed"] ** 2, rel=1e-12)
    ex = compute_examples()
    values = [ex[f"launch_speed_sweep_tau1_{t}"]["value"] for t in ("0_5", "1_0", "2_0", "3_0")]
    held = [ex[f"launch_speed_sweep_tau1_{t}"]["inputs"]["held_alpha_mils"] for t in ("0_5", "1_0", "2_0", "3_0")]
    assert [round(v, 2) for v in values] == [6.42, 2.67, 0.90, 0.43]
    assert all(a > b for a, b in zip(values, values[1:])) and all(a < b for a, b in zip(held, held[1:]))
    assert values[1] == pytest.approx(ex["weathercocking_computed"]["value"], rel=1e-9)
