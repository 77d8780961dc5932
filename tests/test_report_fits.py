"""The empirical formulas (28)-(30): errors computed, refits, the label check, the command line."""

import argparse
import dataclasses
import json
import subprocess
import sys

import numpy as np
import pytest
from scipy.optimize import minimize

import rocket_sym
from rocket_sym.commands import fits as fits_command
from rocket_sym.errors import InputError
from rocket_sym.report import fits, grid
from rocket_sym.report.empirical import PRINTED, evaluate_form

CONTRACT_KEYS = {"printed_max_rel_error", "refit_max_rel_error", "coefficients", "printed_coefficients",
                 "fine_grid_max_rel_error", "best_fit_case", "label_case", "label_consistent", "verdict"}


@pytest.fixture(scope="module")
def checks():
    return fits.check_all()


def independent_table_values(case):
    """y/x of ``case`` at the 16 table points by a separate drift_ratio call (one point at a time)."""
    inputs = grid.CASES[case]
    return np.array([[rocket_sym.drift_ratio(K, 0.0, inputs["B"], t, theta1=inputs["theta1"],
                                             thetadot1=inputs["thetadot1"])
                      for t in grid.TAU1_VALUES] for K in grid.K_VALUES])


@pytest.mark.parametrize("key", ["28", "29", "30"])
def test_printed_formula_error_equals_an_independent_computation(checks, key):
    check = checks[key]
    for case, error in check.errors.items():
        y = independent_table_values(case)
        formula = PRINTED[key](np.asarray(grid.K_VALUES)[:, None], np.asarray(grid.TAU1_VALUES)[None, :])
        expected = np.abs(formula / y - 1).max()
        assert error.table_max_rel_error == pytest.approx(expected, rel=1e-8), case


def test_printed_formula_values_at_one_point_by_hand():
    # (28) at K = .1, tau1 = 2: (1.043 - .036 - .0008) exp((-1.143 + .09 + .0011) 2) = 1.0062 exp(-2.1038)
    assert PRINTED["28"](0.1, 2.0) == pytest.approx(1.0062 * np.exp(-2.1038), rel=1e-12)
    assert PRINTED["30"](0.2, 3.0) == pytest.approx(np.exp(-3.0), rel=1e-12)


def test_claim_28_within_a_few_percent_does_not_hold(checks):
    """The report: (28) represents figure 7 "to within a few percent". Tested at 5 %, it does not."""
    check = checks["28"]
    assert check.formula.claimed_accuracy == 0.05
    assert check.claim_holds is False
    assert check.printed.table_max_rel_error > 0.10, check.printed
    # The disagreement is the report's own: against the values printed in Tables 1-4 too.
    assert check.printed.report_table_max_rel_error > 0.10
    assert "does not hold" in check.verdict() and "5%" in check.verdict()


def test_claim_check_can_pass():
    """A formula that does fit within its claimed accuracy is found to hold."""
    computed = fits.computed_drift_ratios()
    refitted = fits.refit(PRINTED["28"], computed, "yaw_angle")
    planted = dataclasses.replace(PRINTED["28"], prefactor=refitted.prefactor, rate=refitted.rate,
                                  claimed_accuracy=0.07)
    check = fits.check_formula(planted, computed)
    assert check.claim_holds is True
    assert "holds" in check.verdict() and "does not hold" not in check.verdict()


@pytest.mark.parametrize("key", ["28", "29", "30"])
def test_refit_is_better_than_the_printed_formula(checks, key):
    check = checks[key]
    assert check.refit_errors.case == check.best_fit_case
    assert check.refit_errors.table_max_rel_error < check.printed.table_max_rel_error
    assert check.refit_errors.fine_max_rel_error < check.printed.fine_max_rel_error
    assert len(check.refit.prefactor) == len(check.formula.prefactor)
    assert len(check.refit.rate) == len(check.formula.rate)


@pytest.mark.parametrize("key, case", [("28", "yaw_angle"), ("29", "yaw_rate"), ("30", "yaw_angle")])
def test_refit_reaches_the_minimax_error_found_by_slsqp(key, case):
    """Lawson's reweighted least squares against a direct minimax (SLSQP: min t, |r_i| <= t)."""
    computed = fits.computed_drift_ratios()
    fit = fits.refit(PRINTED[key], computed, case)
    n = len(PRINTED[key].prefactor)
    y = computed.values[case]

    def rel(p):
        return (evaluate_form(p[:n], p[n:-1], computed.K[:, None], computed.tau1[None, :]) / y - 1).ravel()

    start = np.r_[fits.refit(PRINTED[key], computed, case, iterations=0).prefactor,
                  fits.refit(PRINTED[key], computed, case, iterations=0).rate, 0.3]
    result = minimize(lambda p: p[-1], start, method="SLSQP", options={"maxiter": 500, "ftol": 1e-12},
                      constraints=[{"type": "ineq", "fun": lambda p: p[-1] - rel(p)},
                                   {"type": "ineq", "fun": lambda p: p[-1] + rel(p)}])
    minimax = np.abs(rel(result.x)).max()
    assert fit.max_rel_error == pytest.approx(minimax, abs=2e-3)
    assert fit.max_rel_error >= minimax - 1e-6


def test_label_check_finds_29_fits_the_yaw_rate_case_not_the_yaw_angle_it_names(checks):
    check = checks["29"]
    assert check.formula.label_case == "yaw_angle"  # "represents figure 9, for θ1 = 1.0"
    assert check.best_fit_case == "yaw_rate"
    assert check.figure_case == "yaw_rate"  # figure 9 is the initial yaw rate case
    assert check.label_consistent is False
    rms = {c: e.fine_rms_log_error for c, e in check.errors.items()}
    assert rms["yaw_rate"] < rms["yaw_angle"] / 2, rms
    assert "Erratum" in check.verdict() and "figure 9" in check.verdict()


@pytest.mark.parametrize("key", ["28", "30"])
def test_label_check_passes_28_and_30(checks, key):
    check = checks[key]
    assert check.best_fit_case == check.formula.label_case == "yaw_angle"
    assert check.label_consistent is True
    assert "as its label says" in check.verdict()


def test_a_planted_wrong_label_is_caught_and_a_corrected_one_passes():
    computed = fits.computed_drift_ratios()
    wrong = fits.check_formula(dataclasses.replace(PRINTED["28"], label_case="yaw_rate"), computed)
    assert wrong.best_fit_case == "yaw_angle" and wrong.label_consistent is False
    corrected = fits.check_formula(dataclasses.replace(PRINTED["29"], label_case="yaw_rate"), computed)
    assert corrected.label_consistent is True


def test_printed_formula_rejects_an_unknown_case():
    with pytest.raises(ValueError, match="label_case"):
        dataclasses.replace(PRINTED["28"], label_case="gust")


def test_fits_report_has_the_contract_keys_with_computed_numbers(checks):
    report = fits.fits_report()
    assert sorted(report) == ["28", "29", "30"]
    for key, entry in report.items():
        assert CONTRACT_KEYS <= set(entry), key
        assert isinstance(entry["printed_max_rel_error"], float)
        assert entry["printed_max_rel_error"] == checks[key].printed.table_max_rel_error
        assert entry["printed_coefficients"] == {"prefactor": list(PRINTED[key].prefactor),
                                                 "rate": list(PRINTED[key].rate)}
    assert report["29"]["label_consistent"] is False
    json.dumps(report)  # serialisable


def test_printed_tables_1_4_are_read_from_package_data():
    printed = fits.printed_tables_1_4()
    assert printed["yaw_rate"][3, 2] == 0.166  # Table 4, tau1 = 2
    assert printed["off_axis_thrust"][0, 3] == 0.0375  # Table 1, tau1 = 3


def test_run_rejects_an_unknown_format():
    with pytest.raises(InputError, match="--format: 'xml'"):
        fits_command.run(argparse.Namespace(format="xml"))


def test_command_json_gives_28_29_30():
    result = subprocess.run([sys.executable, "-m", "rocket_sym.cli", "fits", "--format", "json"],
                            capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    document = json.loads(result.stdout)
    assert sorted(document) == ["28", "29", "30"]
    for entry in document.values():
        assert CONTRACT_KEYS <= set(entry)
        assert 0 < entry["refit_max_rel_error"] < entry["printed_max_rel_error"] < 1


def test_command_markdown_names_the_erratum():
    result = subprocess.run([sys.executable, "-m", "rocket_sym.cli", "fits"], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    assert "| (29) | yaw_angle | yaw_rate |" in result.stdout
    assert "**erratum**" in result.stdout
