"""``rocket-sym fits``: the empirical formulas (28), (29), (30) checked against computed trajectories.

For each printed formula (:data:`rocket_sym.report.empirical.PRINTED`) this module computes, with
:func:`rocket_sym.drift_ratio` at J = 0 and x − x1 = 36:

* its relative error against each of the report's three cases (θ1 = 1, θ̇1 = 1, B = 1) at the 16 table
  points (K ∈ {0, .05, .10, .20}, τ1 ∈ {.5, 1, 2, 3}) and on a fine grid τ1 ∈ [0.5, 3] (step .05);
* the case it fits best: the smallest root-mean-square of ln(formula / computed) over the fine grid
  (a symmetric measure of relative error that weights all points, so one bad corner does not decide);
* whether that case is the one its label names (``label_consistent``); a disagreement is an erratum;
* a refit of the same functional form, P(K) exp(R(K) τ1) with P, R of the printed degree, to the
  best-fit case on the fine grid: least squares (:func:`scipy.optimize.least_squares`) on relative
  residuals, then Lawson's reweighting towards the smallest maximum relative error;
* for (28), a verdict on the claim "to within a few percent", tested as a maximum relative error of at
  most :attr:`PrintedFormula.claimed_accuracy` (5 %) over the 16 table points.

The printed coefficients are read from :mod:`rocket_sym.report.empirical`, never repeated here.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from rocket_sym.report.empirical import CASE_WORDS, PRINTED, PrintedFormula, evaluate_form, form_text
from rocket_sym.report import grid
from rocket_sym.report.figure_catalog import FIGURES

__all__ = [
    "TABLE_K",
    "TABLE_TAU1",
    "FINE_TAU1",
    "CASES",
    "ComputedDriftRatios",
    "CaseError",
    "Refit",
    "FitCheck",
    "printed_tables_1_4",
    "computed_drift_ratios",
    "check_formula",
    "refit",
    "check_all",
    "fits_report",
    "render_markdown",
]

TABLE_K = grid.K_VALUES
"""K of Tables 1-4 (J = 0)."""

TABLE_TAU1 = grid.TAU1_VALUES
"""τ1 of every table."""

FINE_TAU1 = tuple(np.round(np.linspace(0.5, 3.0, 51), 10))
"""The fine τ1 grid of the checks: 0.5 to 3 in steps of .05 (it contains the table's τ1)."""

CASES = tuple(grid.CASES)
"""The cases each formula is tested against."""

LAWSON_ITERATIONS = 60
"""Reweighting passes of the minimax refit (:func:`refit`)."""

LENGTH = grid.LENGTH
"""x − x1 at which the tables give y/x (5.73 yaw cycles)."""


@dataclass(frozen=True)
class ComputedDriftRatios:
    """Computed y/x at J = 0 for every case, K of the tables and τ1 of the fine grid.

    Attributes
    ----------
    K : numpy.ndarray
        Shape (nK,), :data:`TABLE_K`.
    tau1 : numpy.ndarray
        Shape (nτ,), :data:`FINE_TAU1`.
    values : dict of str to numpy.ndarray
        Case -> y/x of shape (nK, nτ).
    """

    K: np.ndarray
    tau1: np.ndarray
    values: dict[str, np.ndarray]

    def table_mask(self) -> np.ndarray:
        """Boolean mask over ``tau1`` selecting the tables' τ1."""
        return np.isin(np.round(self.tau1, 10), np.round(TABLE_TAU1, 10))


@lru_cache(maxsize=4)
def computed_drift_ratios(length: float = LENGTH) -> ComputedDriftRatios:
    """y/x of the three cases at J = 0 on the fine grid, in one batched :func:`rocket_sym.drift_ratio` call.

    Parameters
    ----------
    length : float
        Distance flown x − x1 in units of λ/2π (36 for the tables).

    Returns
    -------
    ComputedDriftRatios
    """
    from rocket_sym.numeric.api import drift_ratio

    K = np.asarray(TABLE_K)[None, :, None]
    tau1 = np.asarray(FINE_TAU1)[None, None, :]
    per_case = {name: np.asarray([grid.CASES[c][name] for c in CASES])[:, None, None]
                for name in ("B", "theta1", "thetadot1")}
    y = np.asarray(drift_ratio(K, 0.0, per_case["B"], tau1, theta1=per_case["theta1"],
                               thetadot1=per_case["thetadot1"], length=length))
    y = np.broadcast_to(y, (len(CASES), len(TABLE_K), len(FINE_TAU1)))
    values = {case: _frozen(y[i]) for i, case in enumerate(CASES)}
    return ComputedDriftRatios(_frozen(TABLE_K), _frozen(FINE_TAU1), values)


def _frozen(values) -> np.ndarray:
    """A read-only copy: results of cached functions must not be changed by a caller."""
    array = np.array(values, dtype=float)
    array.setflags(write=False)
    return array


@lru_cache(maxsize=1)
def printed_tables_1_4() -> dict[str, np.ndarray]:
    """The y/x printed in Tables 1-4 (J = 0), case -> array (K, τ1) in the order of the grid.

    Taken from :func:`rocket_sym.report.tables.printed_values` (package data ``tables-1-12.csv``).

    Returns
    -------
    dict of str to numpy.ndarray
        Shape (4, 4) per case.

    Examples
    --------
    >>> float(printed_tables_1_4()["yaw_angle"][0, 0])  # Table 1, tau1 = .5
    0.593
    """
    from rocket_sym.report.tables import printed_values

    printed = printed_values()
    return {case: _frozen([[float(printed[(grid.table_of(K, 0.0), t, case)]) for t in TABLE_TAU1]
                           for K in TABLE_K])
            for case in CASES}


@dataclass(frozen=True)
class CaseError:
    """Errors of a formula against one case.

    :func:`check_formula` builds one per case for the printed formula (:attr:`FitCheck.errors`) and one
    for the refit.  Relative errors are fractions (0.05 is 5 %); the fine grid is :data:`TABLE_K` ×
    :data:`FINE_TAU1`.

    Attributes
    ----------
    case : str
        The case compared with, one of :data:`CASES`.
    table_max_rel_error : float
        max |formula / computed − 1| over the 16 table points.
    report_table_max_rel_error : float
        max |formula / printed value − 1| over the same points, against the numbers printed in Tables 1-4
        (a check that a disagreement is the formula's, not the integrator's).
    fine_max_rel_error : float
        The same over the fine grid.
    fine_rms_log_error : float
        sqrt(mean(ln(formula / computed)²)) over the fine grid: the measure that picks the best-fit case.
    worst_K, worst_tau1 : float
        Table point of the largest relative error.
    """

    case: str
    table_max_rel_error: float
    report_table_max_rel_error: float
    fine_max_rel_error: float
    fine_rms_log_error: float
    worst_K: float
    worst_tau1: float


def _case_error(prefactor, rate, computed: ComputedDriftRatios, case: str) -> CaseError:
    K = computed.K[:, None]
    y = computed.values[case]
    formula = evaluate_form(prefactor, rate, K, computed.tau1[None, :])
    rel = formula / y - 1.0
    table = np.abs(rel[:, computed.table_mask()])
    i, j = np.unravel_index(np.argmax(table), table.shape)
    ratio = formula / y
    rms_log = float(np.sqrt(np.mean(np.log(ratio) ** 2))) if np.all(ratio > 0) else float("inf")
    printed = printed_tables_1_4()[case]
    on_table = evaluate_form(prefactor, rate, K, np.asarray(TABLE_TAU1)[None, :])
    report = float(np.abs(on_table / printed - 1.0).max())
    return CaseError(case, float(table.max()), report, float(np.abs(rel).max()), rms_log,
                     float(computed.K[i]), float(computed.tau1[computed.table_mask()][j]))


@dataclass(frozen=True)
class Refit:
    """Refitted coefficients of P(K) exp(R(K) τ1) (ascending powers of K) and the fit's maximum relative error
    on the fine grid."""

    prefactor: tuple[float, ...]
    rate: tuple[float, ...]
    max_rel_error: float


def refit(formula: PrintedFormula, computed: ComputedDriftRatios, case: str,
          iterations: int = LAWSON_ITERATIONS) -> Refit:
    """Refit the printed form (same degrees in K) to the computed y/x of ``case`` on the fine grid.

    The residuals are relative, r = formula / computed − 1.  A least-squares fit
    (:func:`scipy.optimize.least_squares`, started from the printed coefficients) is followed by
    Lawson's iteration: weighted least squares with each point's weight multiplied by its |r| after every
    pass, which drives the fit towards the smallest *maximum* relative error, the measure the report's
    claim is about.  The pass with the smallest maximum is kept.

    Parameters
    ----------
    formula : PrintedFormula
        The formula whose form (degrees of P and R in K) is refitted; its coefficients start the fit.
    computed : ComputedDriftRatios
        Computed y/x on the fine grid (:func:`computed_drift_ratios`).
    case : str
        One of :data:`CASES`.
    iterations : int
        Lawson passes after the plain least-squares fit (0 gives the least-squares fit).

    Returns
    -------
    Refit
        The coefficients of the pass with the smallest maximum relative error, and that error.

    Examples
    --------
    >>> from rocket_sym.report.fits import computed_drift_ratios, refit
    >>> from rocket_sym.report.empirical import PRINTED
    >>> fit = refit(PRINTED["30"], computed_drift_ratios(), "yaw_angle")
    >>> len(fit.prefactor), len(fit.rate)
    (1, 1)
    """
    from scipy.optimize import least_squares

    n_p = len(formula.prefactor)
    K = computed.K[:, None]
    tau1 = computed.tau1[None, :]
    y = computed.values[case]

    def relative(c):
        return (evaluate_form(c[:n_p], c[n_p:], K, tau1) / y - 1.0).ravel()

    coefficients = np.concatenate([formula.prefactor, formula.rate])
    weights = np.full(y.size, 1.0 / y.size)
    best = None
    for _ in range(iterations + 1):
        root_w = np.sqrt(weights)
        result = least_squares(lambda c: root_w * relative(c), coefficients, method="lm",
                               xtol=1e-12, ftol=1e-12)
        if not result.success:
            raise ArithmeticError(f"refit of ({formula.id}) did not converge: {result.message}")
        coefficients = result.x
        r = np.abs(relative(coefficients))
        if best is None or r.max() < best[0]:
            best = (float(r.max()), coefficients)
        weights = weights * r
        weights = weights / weights.sum()
    c = best[1]
    return Refit(tuple(float(v) for v in c[:n_p]), tuple(float(v) for v in c[n_p:]), best[0])


@dataclass(frozen=True)
class FitCheck:
    """The check of one empirical formula.

    Attributes
    ----------
    formula : PrintedFormula
        The formula checked: a printed one, or a modified one to test the check itself.
    errors : dict of str to CaseError
        Errors of the printed formula against every case.
    best_fit_case : str
        Case with the smallest ``fine_rms_log_error``.
    figure_case : str or None
        Case of the figure the label names (from :mod:`rocket_sym.report.figure_catalog`).
    refit : Refit
        Refit against ``best_fit_case``.
    refit_errors : CaseError
        Errors of the refit against ``best_fit_case``.
    """

    formula: PrintedFormula
    errors: dict[str, CaseError]
    best_fit_case: str
    figure_case: str | None
    refit: Refit
    refit_errors: CaseError

    @property
    def printed(self) -> CaseError:
        """Errors of the printed formula against the case it fits best."""
        return self.errors[self.best_fit_case]

    @property
    def label_consistent(self) -> bool:
        """True when the case the formula fits best is the case its label names."""
        return self.best_fit_case == self.formula.label_case

    @property
    def claim_holds(self) -> bool | None:
        """The accuracy claim tested on the table points, or None when there is none."""
        if self.formula.claimed_accuracy is None:
            return None
        return self.printed.table_max_rel_error <= self.formula.claimed_accuracy

    def verdict(self) -> str:
        """One paragraph: accuracy (and claim), best-fit case against the label, the refit."""
        f, p = self.formula, self.printed
        words = []
        if f.claimed_accuracy is not None:
            holds = "holds" if self.claim_holds else "does not hold"
            words.append(
                f"The claim ({f.label!r}) {holds}, tested as a maximum relative error of at most "
                f"{f.claimed_accuracy:.0%} over the 16 table points: the printed formula is off by up to "
                f"{p.table_max_rel_error:.1%} there (worst at K = {p.worst_K:g}, τ1 = {p.worst_tau1:g}; "
                f"{p.report_table_max_rel_error:.1%} against the values printed in Tables 1-4) "
                f"and {p.fine_max_rel_error:.1%} on τ1 ∈ [0.5, 3].")
        else:
            words.append(
                f"The printed formula is off by up to {p.table_max_rel_error:.1%} over the 16 table points "
                f"(worst at K = {p.worst_K:g}, τ1 = {p.worst_tau1:g}) and {p.fine_max_rel_error:.1%} on "
                f"τ1 ∈ [0.5, 3], against the {CASE_WORDS[self.best_fit_case]} case.")
        rms = ", ".join(f"{c} {e.fine_rms_log_error:.3f}" for c, e in self.errors.items())
        if self.label_consistent:
            words.append(f"It fits the {CASE_WORDS[self.best_fit_case]} case best (rms log error {rms}), "
                         "as its label says.")
        else:
            figure = ""
            if self.figure_case is not None:
                agrees = "agrees with the fit" if self.figure_case == self.best_fit_case else "does not"
                figure = (f" The figure it names (figure {f.label_figure}, the "
                          f"{CASE_WORDS[self.figure_case]} case) {agrees}.")
            words.append(
                f"Erratum in the label: it names the {CASE_WORDS[f.label_case]} case, but the formula fits "
                f"the {CASE_WORDS[self.best_fit_case]} case (rms log error {rms}).{figure}")
        r = self.refit_errors
        words.append(f"A minimax refit of the same form reaches {r.table_max_rel_error:.1%} over the "
                     f"table points ({r.fine_max_rel_error:.1%} on the fine grid).")
        return " ".join(words)

    def to_json(self) -> dict:
        """The contract's JSON record (docs/contracts.md, ``fits --format json``)."""
        f = self.formula
        return {
            "printed_max_rel_error": self.printed.table_max_rel_error,
            "printed_vs_report_tables_max_rel_error": self.printed.report_table_max_rel_error,
            "refit_max_rel_error": self.refit_errors.table_max_rel_error,
            "coefficients": {"prefactor": list(self.refit.prefactor), "rate": list(self.refit.rate)},
            "printed_coefficients": {"prefactor": list(f.prefactor), "rate": list(f.rate)},
            "fine_grid_max_rel_error": self.printed.fine_max_rel_error,
            "refit_fine_grid_max_rel_error": self.refit_errors.fine_max_rel_error,
            "best_fit_case": self.best_fit_case,
            "label_case": f.label_case,
            "label_figure": f.label_figure,
            "figure_case": self.figure_case,
            "label_consistent": self.label_consistent,
            "claimed_accuracy": f.claimed_accuracy,
            "claim_holds": self.claim_holds,
            "worst_point": {"K": self.printed.worst_K, "tau1": self.printed.worst_tau1},
            "errors_by_case": {
                c: {"table_max_rel_error": e.table_max_rel_error,
                    "report_table_max_rel_error": e.report_table_max_rel_error,
                    "fine_grid_max_rel_error": e.fine_max_rel_error,
                    "fine_grid_rms_log_error": e.fine_rms_log_error}
                for c, e in self.errors.items()
            },
            "label": f.label,
            "verdict": self.verdict(),
        }


def check_formula(formula: PrintedFormula, computed: ComputedDriftRatios | None = None) -> FitCheck:
    """Check one printed formula: errors per case, best-fit case against its label, refit.

    Parameters
    ----------
    formula : PrintedFormula
        A printed formula (or a modified one, to test the check itself).
    computed : ComputedDriftRatios, optional
        Computed y/x; :func:`computed_drift_ratios` when omitted.

    Returns
    -------
    FitCheck
        The errors against every case, the best-fit case beside the label's, and the refit.

    Examples
    --------
    >>> from rocket_sym.report.fits import check_formula
    >>> from rocket_sym.report.empirical import PRINTED
    >>> check = check_formula(PRINTED["29"])
    >>> check.best_fit_case, check.formula.label_case, check.label_consistent
    ('yaw_rate', 'yaw_angle', False)
    """
    computed = computed_drift_ratios() if computed is None else computed
    errors = {c: _case_error(formula.prefactor, formula.rate, computed, c) for c in CASES}
    best = min(errors, key=lambda c: errors[c].fine_rms_log_error)
    figure_case = FIGURES[formula.label_figure].case if formula.label_figure is not None else None
    fitted = refit(formula, computed, best)
    return FitCheck(formula, errors, best, figure_case, fitted,
                    _case_error(fitted.prefactor, fitted.rate, computed, best))


def check_all(formulas: dict[str, PrintedFormula] = PRINTED) -> dict[str, FitCheck]:
    """:func:`check_formula` for (28), (29), (30) (or the given formulas), sharing one computation.

    Parameters
    ----------
    formulas : dict of str to PrintedFormula
        The printed formulas to check (default: (28), (29), (30)).
    """
    computed = computed_drift_ratios()
    return {key: check_formula(f, computed) for key, f in formulas.items()}


def fits_report() -> dict:
    """The ``fits --format json`` document: ``{"28": {...}, "29": {...}, "30": {...}}``.

    Examples
    --------
    >>> from rocket_sym.report.fits import fits_report
    >>> report = fits_report()
    >>> sorted(report)
    ['28', '29', '30']
    >>> report["29"]["label_consistent"]
    False
    """
    return {key: check.to_json() for key, check in check_all().items()}


def render_markdown(checks: dict[str, FitCheck]) -> str:
    """Markdown summary of :func:`check_all`: one table and a verdict per formula.

    Parameters
    ----------
    checks : dict of str to FitCheck
        From :func:`check_all`.
    """
    lines = [
        "# Empirical formulas (28)-(30)",
        "",
        "Computed y/x at x − x1 = 36, J = 0, K ∈ {0, .05, .10, .20}; table points τ1 ∈ {.5, 1, 2, 3}, "
        "fine grid τ1 = 0.5 to 3 in steps of .05. Relative error = formula / computed − 1.",
        "",
        "| eq. | label names | fits best | printed max error (table / fine) "
        "| refit max error (table / fine) | label |",
        "|---|---|---|---|---|---|",
    ]
    for key, c in checks.items():
        lines.append(
            f"| ({key}) | {c.formula.label_case} | {c.best_fit_case} | "
            f"{c.printed.table_max_rel_error:.1%} / {c.printed.fine_max_rel_error:.1%} | "
            f"{c.refit_errors.table_max_rel_error:.1%} / {c.refit_errors.fine_max_rel_error:.1%} | "
            f"{'consistent' if c.label_consistent else '**erratum**'} |")
    for key, c in checks.items():
        lines += [
            "", f"## ({key})", "",
            f"- printed: y/x = {form_text(c.formula.prefactor, c.formula.rate)}",
            f"- refit ({c.best_fit_case}): y/x = {form_text(c.refit.prefactor, c.refit.rate)}",
            "", c.verdict(),
        ]
    return "\n".join(lines) + "\n"
