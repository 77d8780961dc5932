"""``rocket-sym validate``: the linear and the fuller value of every error source, each assumption's effect."""

import json
from importlib.resources import files

import pytest

from rocket_sym.cli import main
from rocket_sym.numeric.full_rocket import ASSUMPTIONS, full_model_of, restore
from rocket_sym.numeric.rocket import load_rocket


@pytest.fixture(scope="module")
def generic_json(tmp_path_factory):
    import contextlib
    import io

    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        assert main(["validate", str(files("rocket_sym.data") / "generic.toml"), "--format", "json"]) == 0
    return json.loads(out.getvalue())


def test_every_source_has_linear_fuller_and_each_assumption(generic_json):
    sources = generic_json["sources"]
    assert {"off_axis_thrust", "weathercocking_deviation", "cross_flow_deviation", "gust_dispersion"} <= set(sources)
    flown = {k: s for k, s in sources.items() if s["fuller_mils"] is not None}
    assert len(flown) >= 7
    for key, s in flown.items():
        assert s["linear_mils"] > 0 and s["fuller_mils"] > 0
        assert set(s["effects"]) == set(ASSUMPTIONS), key
        # All assumptions restored: back to the linear value, to the disturbance's own nonlinearity (< 0.2 %).
        assert abs(s["restored_minus_linear"]) < 2e-3 * s["linear_mils"], key
    assert sources["off_axis_thrust_rolled"]["fuller_mils"] is None
    assert "roll" in sources["off_axis_thrust_rolled"]["note"]
    assert 0 < generic_json["largest_angle_of_attack_rad"] < 0.2
    assert "within 5 %" in generic_json["verdict"]


def test_drag_moves_the_off_axis_error_and_the_effects_are_differences(generic_json):
    s = generic_json["sources"]["off_axis_thrust"]
    assert s["effects"]["2_drag"]["mils"] > 0.1
    assert s["effects"]["2_drag"]["percent"] == pytest.approx(100 * s["effects"]["2_drag"]["mils"] / s["fuller_mils"])


def test_restoring_all_assumptions_gives_the_report_model():
    rocket = load_rocket(files("rocket_sym.data") / "generic.toml")
    model, _ = full_model_of(rocket)
    restored = restore(model, "all")
    assert (restored.C_D, restored.C_M_q, restored.g, restored.s_m, restored.t_b) == (0.0, 0.0, 0.0, 0.0, float("inf"))
    assert restored.eta * restored.T == pytest.approx(rocket.mass_flow_rate)


def test_markdown_and_bad_file(tmp_path, capsys):
    assert main(["validate", str(files("rocket_sym.data") / "hvar.toml")]) == 0
    text = capsys.readouterr().out
    assert "| `off_axis_thrust` |" in text and "**Verdict:**" in text
    bad = tmp_path / "bad.toml"
    bad.write_text((files("rocket_sym.data") / "generic.toml").read_text().replace(
        'burn_time = "1.4 s"', 'burn_time = "1.4 m"'))
    assert main(["validate", str(bad)]) == 2
    assert "rocket.burn_time" in capsys.readouterr().err


def test_assumptions_without_data_are_not_modelled_never_zero(generic_json):
    # generic.toml gives no thrust curve and no Mach tables: assumptions 3 and 4 cannot be questioned.
    for key in ("3_coefficients", "4_constant_thrust"):
        assert "no data" in generic_json["not_modelled"][key] and "[full_model]" in generic_json["not_modelled"][key]
        for s in generic_json["sources"].values():
            if s["fuller_mils"] is None:
                continue
            e = s["effects"][key]
            assert e["mils"] is None and e["percent"] is None and e["modelled"] is False
            assert key not in s["modelled_assumptions"]
    # What the file does give is modelled, with a number.
    s = generic_json["sources"]["off_axis_thrust"]
    assert s["effects"]["2_drag"]["modelled"] and "2_drag" in s["modelled_assumptions"]
    assert "own path" in generic_json["angle_of_attack_basis"]


def test_markdown_says_not_modelled_with_what_to_give(capsys):
    assert main(["validate", str(files("rocket_sym.data") / "generic.toml")]) == 0
    text = capsys.readouterr().out
    assert "not modelled (no data: give thrust_curve" in text
    row = next(line for line in text.splitlines() if line.startswith("| `off_axis_thrust` |"))
    assert row.count("not modelled (no data)") == 2  # 3_coefficients and 4_constant_thrust, not "+0"


def test_a_flight_through_the_transonic_range_on_constant_coefficients_is_warned(generic_json):
    # generic.toml gives no Mach table; its fuller flight goes from Mach 0.69 past 1.2: say so, with numbers.
    warning = [n for n in generic_json["notes"] if "transonic" in n]
    assert len(warning) == 1 and "Mach 0.69" in warning[0] and "[full_model.mach_table]" in warning[0]


def test_the_verdict_says_what_the_comparison_leaves_out():
    # Found by review: "within 5 % on 7 of 7" for generic.toml, whose fuller flight reaches Mach 4.1 on
    # constant coefficients and has no thrust curve; with Mach tables the same rocket is within 5 % on 3 of 7.
    from rocket_sym.numeric.validation import validate

    plain = validate(load_rocket(files("rocket_sym.data") / "generic.toml")).verdict
    assert "within 5 % of the fuller model on 7 of 7" in plain
    assert f"leaves out, for want of data, {ASSUMPTIONS['3_coefficients']}, {ASSUMPTIONS['4_constant_thrust']}" in plain
    assert "its Mach range: see the notes" in plain
    tables = validate(load_rocket(files("rocket_sym.data") / "generic-mach.toml")).verdict
    assert "on 3 of 7" in tables and ASSUMPTIONS["3_coefficients"] + " (" in tables
    assert "for want of data, " + ASSUMPTIONS["4_constant_thrust"] in tables and "Mach range" not in tables
