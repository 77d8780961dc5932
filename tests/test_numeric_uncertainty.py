"""The [uncertainty] table: σ converted once with pint, samples in SI floats equal to pint's, bad entries."""

import tomllib
from importlib.resources import files

import numpy as np
import pytest

from rocket_sym.cli import main
from rocket_sym.errors import InputError
from rocket_sym.numeric.rocket import load_rocket, rocket_from_dict
from rocket_sym.numeric.sampling import build_model, pint_sample
from rocket_sym.numeric.uncertainty import DIRECTIONS, uncertainty_of
from rocket_sym.commands.montecarlo import check_conversion

DATA = files("rocket_sym.data")


def _data(name="generic.toml"):
    return tomllib.loads((DATA / name).read_text(encoding="utf-8"))


def _with(uncertainty, name="generic.toml"):
    data = _data(name)
    data["uncertainty"] = uncertainty
    return data


def test_fractions_and_quantities_become_sigma_in_si():
    rocket = rocket_from_dict(_with({"rocket": {"mass": "1 %", "thrust": "13 lbf", "CN_alpha": 0.4},
                                     "launch": {"speed": "5 knot"},
                                     "disturbances": {"cross_flow_angle": "0.5 deg"}}))
    sigma = {e.key: e.sigma for e in uncertainty_of(rocket).entries}
    assert sigma["rocket.mass"] == pytest.approx(0.01 * rocket.mass, rel=1e-15)
    assert sigma["rocket.thrust"] == pytest.approx(13 * 4.4482216152605, rel=1e-12)
    assert sigma["rocket.CN_alpha"] == 0.4
    assert sigma["launch.speed"] == pytest.approx(5 * 1852 / 3600, rel=1e-12)
    assert sigma["disturbances.cross_flow_angle"] == pytest.approx(np.radians(0.5), rel=1e-12)


def test_dotted_keys_and_sub_tables_are_the_same_table():
    dotted = tomllib.loads('[uncertainty]\nrocket.mass = "1 %"\n"launch.speed" = "2 %"\n')["uncertainty"]
    nested = tomllib.loads('[uncertainty.rocket]\nmass = "1 %"\n[uncertainty.launch]\nspeed = "2 %"\n')
    a = uncertainty_of(rocket_from_dict(_with(dotted)))
    b = uncertainty_of(rocket_from_dict(_with(nested["uncertainty"])))
    assert a.entries == b.entries


def test_directions_default_and_given():
    u = uncertainty_of(rocket_from_dict(_with({"direction": {"cross_flow": "uniform",
                                                             "thrust_offset": "90 deg"}})))
    assert u.directions["cross_flow"] is None
    assert u.directions["thrust_offset"] == pytest.approx(np.pi / 2)
    assert u.directions["initial_yaw_rate"] == DIRECTIONS["initial_yaw_rate"]


@pytest.mark.parametrize("name", ["generic.toml", "ffar-mk4.toml", "zuni.toml"])
def test_vectorised_conversion_equals_pint_on_samples(name):
    # Every field that can vary, written back in the file's own units (lb, knot, deg, ...) and read by pint.
    keys = {"rocket": {"mass": "2 %", "thrust": "3 %", "transverse_inertia": "2 %", "CM_alpha": "4 %",
                       "length": "1 %", "reference_diameter": "1 %"},
            "launch": {"speed": "2 %", "air_density": "3 %"},
            "disturbances": {"cross_flow_angle": "0.3 deg", "gust_length": "1 %"}}
    present = _data(name).get("disturbances", {})
    keys["disturbances"] = {k: v for k, v in keys["disturbances"].items() if k in present}
    data = _with(keys, name)
    rocket = rocket_from_dict(data)
    model = build_model(rocket)
    variates = model.draw(np.random.default_rng(5), 6)
    assert check_conversion(rocket, model, variates, count=6) <= 1e-12
    sample = pint_sample(rocket, model, variates, 0)
    assert sample.mass != rocket.mass and sample.launch.speed != rocket.launch.speed  # really varied


def test_the_check_catches_a_conversion_that_differs():
    rocket = rocket_from_dict(_with({"rocket": {"mass": "2 %"}}))
    model = build_model(rocket)
    variates = model.draw(np.random.default_rng(5), 2)
    wrong = build_model(rocket_from_dict(_with({"rocket": {"mass": "2.0001 %"}})))
    with pytest.raises(ArithmeticError, match="differ"):
        check_conversion(rocket, wrong, variates)


BAD = [
    ({"rocket": {"mas": "1 %"}}, "uncertainty.rocket.mas", "did you mean"),
    ({"wing": {"span": "1 %"}}, "uncertainty.wing.span", "unknown key"),
    ({"rocket": {"mass": "-1 %"}}, "uncertainty.rocket.mass", "[0 %, 100 %]"),
    ({"rocket": {"mass": "-0.1 lb"}}, "uncertainty.rocket.mass", ">= 0"),
    ({"rocket": {"mass": "0.1 ft"}}, "uncertainty.rocket.mass", "dimension"),
    ({"rocket": {"thrust": "10 lb"}}, "uncertainty.rocket.thrust", "lbf"),
    ({"rocket": {"mass": "150 %"}}, "uncertainty.rocket.mass", "[0 %, 100 %]"),
    ({"rocket": {"mass": "30 %"}}, "uncertainty.rocket.mass", "below 0"),
    ({"rocket": {"mass": 0.1}}, "uncertainty.rocket.mass", "no unit"),
    ({"rocket": {"mass": "fast"}}, "uncertainty.rocket.mass", "not a quantity"),
    ({"rocket": {"mass": "1" * 400 + " lb"}}, "uncertainty.rocket.mass", "more than the 100 a quantity may have"),
    ({"rocket": {"mass": "(" * 8 + "1" + ")" * 8 + " lb"}}, "uncertainty.rocket.mass", "nested parentheses"),
    ({"rocket": {"jet_damping_radius": "1 %"}}, "uncertainty.rocket.jet_damping_radius", "gives no"),
    ({"disturbances": {"gust_speed": "1 ft/s"}}, "uncertainty.disturbances.gust_speed",
     "itself one standard deviation"),
    ({"direction": {"thrust_offset": "north"}}, "uncertainty.direction.thrust_offset", "uniform"),
    ({"direction": {"roll": "uniform"}}, "uncertainty.direction.roll", "unknown direction"),
]


@pytest.mark.parametrize("table, key, words", BAD, ids=[b[1] + ":" + b[2] for b in BAD])
def test_bad_uncertainty_entries_are_input_errors_naming_the_key(table, key, words):
    with pytest.raises(InputError) as info:
        rocket_from_dict(_with(table))
    assert key in str(info.value) and words in str(info.value)


def _write(tmp_path, table):
    lines = ["[uncertainty]"] + [f'{k} = "{v}"' for k, v in table.items()]
    text = (DATA / "generic.toml").read_text(encoding="utf-8").split("[uncertainty]")[0]
    path = tmp_path / "rocket.toml"
    path.write_text(text + "\n".join(lines) + "\n", encoding="utf-8")
    return path


@pytest.mark.parametrize("command", ["montecarlo", "assess"])
def test_bad_entries_exit_2_from_the_command_line(command, tmp_path, capsys):
    path = _write(tmp_path, {"rocket.mass": "0.1 m"})
    extra = ["--samples", "10"] if command == "montecarlo" else []
    assert main([command, str(path), *extra]) == 2
    captured = capsys.readouterr()
    assert "uncertainty.rocket.mass" in captured.err and "Traceback" not in captured.err
    assert captured.out == ""


def test_a_variation_too_wide_to_sample_is_refused(tmp_path):
    data = _data()
    data["disturbances"]["launch_speed_variation"] = 0.3
    with pytest.raises(InputError, match="disturbances.launch_speed_variation"):
        build_model(rocket_from_dict(data))


def test_the_example_has_an_uncertainty_table_and_assess_ignores_it():
    rocket = load_rocket(DATA / "generic.toml")
    assert rocket.uncertainty_table
    plain = _data()
    del plain["uncertainty"]
    from rocket_sym.numeric.parameters import rocket_parameters

    assert rocket_parameters(rocket) == rocket_parameters(rocket_from_dict(plain))


def test_every_argument_of_the_parameter_functions_has_its_field():
    from rocket_sym.notation import PRIMARY_INPUTS
    from rocket_sym.numeric.sampling import FIELD_SYMBOLS

    assert sorted(FIELD_SYMBOLS.values()) == sorted(PRIMARY_INPUTS)
    rocket = load_rocket(DATA / "generic.toml")
    values = rocket.symbol_values()
    for key, symbol in FIELD_SYMBOLS.items():
        table, _, name = key.partition(".")
        holder = rocket if table == "rocket" else rocket.launch
        assert getattr(holder, name) == values[symbol], key


def test_the_jet_damping_radii_vary_through_r_e_squared():
    from rocket_sym.numeric.sampling import RADII

    names = [key.partition(".")[2] for key in RADII]
    rocket = rocket_from_dict(_with({"rocket": {names[0]: "3 %", names[1]: "0.01 ft"}}))
    model = build_model(rocket)
    variates = model.draw(np.random.default_rng(8), 4)
    assert check_conversion(rocket, model, variates, count=4) <= 1e-12
    r_e = model.inputs(variates)["primary"]["r_e"]
    assert np.all(r_e != rocket.jet_damping_radius) and np.allclose(r_e, rocket.jet_damping_radius, rtol=0.2)


def test_sigma_on_fields_the_monte_carlo_cannot_take_is_refused_by_name_not_a_traceback():
    # Found by review: a σ on a [full_model] field was a KeyError, a σ on a field whose value is 0 a
    # ZeroDivisionError, and a σ on the signed launch.dive_angle was told "it must stay positive".
    from rocket_sym.numeric.sampling import build_model

    with pytest.raises(InputError, match=r"uncertainty\.full_model\.drag_coefficient: the Monte Carlo varies no "
                                         r"\[full_model\] field"):
        rocket_from_dict(_with({"full_model": {"drag_coefficient": "10 %"}}))
    data = _with({"rocket": {"CN_alpha": 0.1}})
    data["rocket"]["CN_alpha"] = 0.0
    with pytest.raises(InputError, match=r"uncertainty\.rocket\.CN_alpha = 0\.1: rocket\.CN_alpha is 0 and must be >= 0"):
        rocket_from_dict(data)
    for dive in ("30 deg", "0 deg", "-30 deg"):
        data = _with({"launch": {"dive_angle": "5 deg"}})
        data["launch"]["dive_angle"] = dive
        with pytest.raises(InputError, match=r"does not vary launch\.dive_angle"):
            build_model(rocket_from_dict(data))
