"""``rocket-sym montecarlo``: the JSON contract, the budget beside it, refused models, figures."""

import json
from importlib.resources import files

import pytest

from rocket_sym.cli import main

DATA = files("rocket_sym.data")
KEYS = ("samples", "seed", "mean_deviation_mils", "dispersion_mils", "cep_mils", "linear_budget_mils", "shares")


def _json(capsys, *args):
    assert main(["montecarlo", str(DATA / "generic.toml"), "--format", "json", *args]) == 0
    return json.loads(capsys.readouterr().out)


@pytest.fixture(scope="module")
def doc():
    import contextlib
    import io

    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        assert main(["montecarlo", str(DATA / "generic.toml"), "--samples", "20000", "--seed", "1",
                     "--sobol-samples", "2000", "--format", "json"]) == 0
    return json.loads(out.getvalue())


def test_json_keys_of_the_contract(doc):
    assert set(KEYS) <= set(doc)
    assert doc["samples"] == 20000 and doc["seed"] == 1
    assert set(doc["mean_deviation_mils"]) == {"horizontal", "vertical"}
    assert isinstance(doc["dispersion_mils"], float) and isinstance(doc["linear_budget_mils"], float)
    assert set(doc["shares"]) >= {"rocket.mass", "disturbances.weight_factor_variation", "direction.thrust_offset"}
    assert all(set(v) == {"first_order", "first_order_error", "total", "total_error", "linear"} for v in doc["shares"].values())


def test_the_example_is_within_two_percent_of_its_linear_budget(doc):
    assert abs(doc["dispersion_mils"] / doc["linear_budget_mils"] - 1) < 0.02
    assert doc["difference"]["dispersion_mils"] == pytest.approx(doc["dispersion_mils"] - doc["linear_budget_mils"])
    assert abs(doc["cep_mils"] / doc["linear_budget"]["cep_mils"] - 1) < 0.03
    # the budget's shares sum to one; Sobol first-order indices of a nearly linear model too
    assert sum(v["linear"] for v in doc["shares"].values()) == pytest.approx(1, abs=1e-9)
    assert sum(v["first_order"] for v in doc["shares"].values()) == pytest.approx(1, abs=0.1)


def test_markdown_shows_the_budget_beside_the_monte_carlo(capsys):
    assert main(["montecarlo", str(DATA / "generic.toml"), "--samples", "3000", "--sobol-samples", "0"]) == 0
    text = capsys.readouterr().out
    assert "| **dispersion, 1σ in-plane**" in text and "linear budget" in text
    assert "`weathercocking_dispersion`" in text and "Rests on:" in text


def test_an_unknown_model_is_refused_with_the_models_available(capsys):
    assert main(["montecarlo", str(DATA / "generic.toml"), "--samples", "10", "--model", "nonsense"]) == 2
    err = capsys.readouterr().err
    assert "unknown model" in err and "available: linear, rolling, full" in err and "Traceback" not in err


def test_the_rolling_model_says_how_it_gets_the_two_planes(capsys):
    doc = _json(capsys, "--samples", "40", "--sobol-samples", "0", "--model", "rolling")
    assert doc["model"] == "rolling" and "one integration of the two-plane rolling model" in doc["planes"]
    assert doc["samples"] == 40 and doc["chunk_size"] == 1024
    # the budget is the same first-order prediction from assess's sources, whatever the model
    assert doc["linear_budget_mils"] == pytest.approx(3.695, abs=0.001)
    assert any("assumption 1" in a for a in doc["assumptions"])


@pytest.mark.parametrize("args, words", [(["--samples", "1"], "--samples"), (["--seed", "-1"], "--seed"),
                                         (["--workers", "0"], "--workers"),
                                         (["--samples", "100", "--sobol-samples", "500"],
                                          "--sobol-samples 500 is more than --samples 100"),
                                         (["--workers", "1", "--scheduler", "tcp://x"], "not allowed with")])
def test_bad_arguments_exit_2(args, words, capsys):
    try:
        status = main(["montecarlo", str(DATA / "generic.toml"), *args])
    except SystemExit as exit_:  # argparse's own refusals
        status = exit_.code
    assert status == 2
    assert words in capsys.readouterr().err


def test_out_writes_figures_and_the_documents(tmp_path, capsys):
    assert main(["montecarlo", str(DATA / "generic.toml"), "--samples", "3000", "--sobol-samples", "0",
                 "--out", str(tmp_path), "--format", "json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    for name in ("montecarlo_scatter.png", "montecarlo_histograms.png", "montecarlo.md"):
        assert (tmp_path / name).stat().st_size > 1000, name
    assert json.loads((tmp_path / "montecarlo.json").read_text()) == doc


def test_two_local_workers_give_the_serial_bits(doc, capsys):
    pytest.importorskip("distributed")
    dask = _json(capsys, "--samples", "20000", "--seed", "1", "--sobol-samples", "2000", "--workers", "2")
    for key in ("mean_deviation_mils", "dispersion_mils", "cep_mils", "shares", "linear_budget_mils"):
        assert dask[key] == doc[key], key
    assert dask["backend"] == "dask" and dask["workers"] == 2


@pytest.mark.parametrize("name", ["ffar-mk4.toml", "ffar-mk4-si.toml", "zuni.toml", "hvar.toml"])
def test_runs_on_every_example(name, capsys):
    # ffar-mk4 gives roll_rate = "0 rev/s": no roll (as assess), not a division by zero
    assert main(["montecarlo", str(DATA / name), "--samples", "500", "--sobol-samples", "0",
                 "--format", "json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["dispersion_mils"] > 0 and abs(doc["dispersion_mils"] / doc["linear_budget_mils"] - 1) < 0.2


def test_the_fuller_models_mean_shift_is_explained_by_what_it_flies_differently(capsys):
    """Found by review: the fuller model's vertical mean, -4.8 mils from the budget's, was blamed on the
    second-order α_A term (which moves the linear model's mean by 0.04 mils).  Most of it is the cross flow,
    flown by the fuller model as the impulse (40) where the budget takes the windowed flow: the note says so
    with the numbers, and the two parts add up to the shift."""
    import re

    doc = _json(capsys, "--model", "full", "--samples", "200", "--sobol-samples", "0")
    note = next(w for w in doc["warnings"] if "mean deviation" in w)
    assert "second-order effect (e.g. α_A" not in note
    shift = doc["mean_deviation_mils"]["vertical"] - doc["linear_budget"]["mean_deviation_mils"]["vertical"]
    numbers = re.search(r"by ([-+][\d.]+) mils .*cross_flow_deviation_window\): ([-+][\d.]+) mils of it; the rest, "
                        r"([-+][\d.]+) mils", note)
    total, flow, rest = (float(g) for g in numbers.groups())
    assert total == pytest.approx(shift, abs=0.01) and flow + rest == pytest.approx(total, abs=0.01)
    assert flow == pytest.approx(-5.11, abs=0.01) and abs(rest) < 1.0  # the flow's model, not α_A, moves it
    # The fuller flight's own Mach range beside assess's constant-mass speed check (found by review: only the
    # latter, Mach 3.59 at burnout, was said, where the fuller flight reaches 4.10, as validate prints).
    low, high = doc["full_model"]["mach_range"]
    assert low == pytest.approx(231.5 / 333.46, rel=1e-3) and high == pytest.approx(4.10, abs=0.01)
    assert any(f"nominal flight reaches Mach {low:.3g} to {high:.3g}" in w for w in doc["warnings"])
    assert any("through the transonic range" in w and f"{high:.3f}" in w for w in doc["warnings"])
