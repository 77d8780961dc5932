"""The report's empirical formulas (28), (29), (30) ("Results of computations"), as printed.

They are fitted to computed trajectories, not derived, so this section uses the numerical check of the
section interface (:mod:`derivation`, item 4): :func:`numerical_check` takes its discrepancies from
:mod:`rocket_sym.report.fits`, which computes each formula's error against the three cases and which
case it fits best, and compares that with the case its label names.  The printed coefficients come from
:data:`rocket_sym.report.empirical.PRINTED` (the one place they are held), the form from
:func:`rocket_sym.symbolic.empirical.empirical_form` (the one place it is built); the LaTeX below is the
transcription's text.

Examples
--------
>>> [p.id for p in printed_equations()]
['28', '29', '30']
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from derivation.check import Discrepancy
from derivation.printed import PrintedEquation, Section
from rocket_sym.report.empirical import CASE_WORDS, PRINTED
from rocket_sym.symbolic.derived import Derived, Step
from rocket_sym.symbolic.empirical import empirical_form
from rocket_sym.symbolic.quantities import S

__all__ = ["TITLE", "PRINTED_LATEX", "printed_equations", "derived_equations", "numerical_check", "SECTION"]

TITLE = "Results of computations"

PRINTED_LATEX = {
    "28": r"y/x = (1.043 - .36K - .08K^2) \exp \left[ (-1.143 + .90K + .11K^2) \tau_1 \right]",
    "29": r"y/x = (.795 - .24K + 1.86K^2) \exp \left[ (-1.082 + 2.70 K - 5.02K^2) \tau_1 \right]",
    "30": r"y/x = \exp (-\tau_1)",
}
"""The printed LaTeX of (28)-(30), copied from the transcription."""

_TITLES = {
    "28": "Empirical y/x for an initial yaw angle (figure 7)",
    "29": "Empirical y/x labelled 'figure 9, for θ₁ = 1.0'",
    "30": "Coarse estimate of the weathercocking effect",
}


def printed_equations() -> tuple[PrintedEquation, ...]:
    """(28), (29), (30) as printed, with the report's label in the note.

    Returns
    -------
    tuple of PrintedEquation
        Ids ``"28"``, ``"29"``, ``"30"``, each with the members ``y/x`` and the printed form.
    """
    return tuple(
        PrintedEquation(key, _TITLES[key], PRINTED_LATEX[key],
                        (S.y_over_x, empirical_form(f.prefactor, f.rate)),
                        f"label: '{f.label}'")
        for key, f in PRINTED.items())


@lru_cache(maxsize=1)
def _checks():
    from rocket_sym.report.fits import check_all

    return check_all()


def derived_equations() -> dict[str, Derived]:
    """The computed counterparts: each formula refitted (same form) to the case it fits best.

    Returns
    -------
    dict of str to Derived
        Keyed by ``"28"``, ``"29"``, ``"30"``: the refitted formula, with two steps (which case the
        printed form fits best, and the refit).
    """
    out = {}
    for key, check in _checks().items():
        f = check.formula
        refit = sp.Eq(S.y_over_x, empirical_form(check.refit.prefactor, check.refit.rate, digits=4))
        steps = (
            Step(f"y/x computed by rocket_sym.drift_ratio (J = 0, x − x₁ = 36, K ∈ {{0, .05, .10, .20}}, "
                 f"τ₁ = 0.5 to 3 in steps of .05) for the three cases; the printed form fits the "
                 f"{CASE_WORDS[check.best_fit_case]} case best (root-mean-square of ln(formula/computed): "
                 + ", ".join(f"{c} {e.fine_rms_log_error:.3f}" for c, e in check.errors.items()) + ")",
                 sp.Eq(S.y_over_x, empirical_form(f.prefactor, f.rate))),
            Step(f"minimax refit of the same form to that case (maximum relative error "
                 f"{check.refit_errors.fine_max_rel_error:.1%}, printed {check.printed.fine_max_rel_error:.1%})",
                 refit),
        )
        out[key] = Derived(key, _TITLES[key], refit, S.y_over_x, steps, TITLE)
    return out


def numerical_check(printed: PrintedEquation) -> tuple[tuple[Discrepancy, ...], str]:
    """The label and accuracy checks of one formula, from :mod:`rocket_sym.report.fits`.

    Parameters
    ----------
    printed : PrintedEquation
        (28), (29) or (30), one of :func:`printed_equations`; its ``id`` selects the check.

    Returns
    -------
    (tuple of Discrepancy, str)
        ``label`` when the formula fits another case than the one its label names; ``accuracy`` when a
        claimed accuracy is refuted by the table points; and the verdict as the remark.

    Examples
    --------
    >>> found, remark = numerical_check(printed_equations()[1])
    >>> [d.kind for d in found]
    ['label']
    """
    check = _checks()[printed.id]
    f, p = check.formula, check.printed
    found = []
    if not check.label_consistent:
        figure = ""
        if f.label_figure is not None:
            figure = (f"; figure {f.label_figure}, which the label also names, shows the "
                      f"{CASE_WORDS[check.figure_case]} case")
        rms = ", ".join(f"{c} {e.fine_rms_log_error:.3f}" for c, e in check.errors.items())
        found.append(Discrepancy(
            "label", f"the label names the {CASE_WORDS[f.label_case]} case, but computation shows the "
                     f"formula fits the {CASE_WORDS[check.best_fit_case]} case (rms ln error {rms}; max "
                     f"relative error {check.errors[f.label_case].table_max_rel_error:.1%} against the "
                     f"named case, {p.table_max_rel_error:.1%} against the fitted one){figure}"))
    if check.claim_holds is False:
        found.append(Discrepancy(
            "accuracy", f"the text claims it holds 'to within a few percent' (tested as at most "
                        f"{f.claimed_accuracy:.0%}); it is off by up to {p.table_max_rel_error:.1%} at the 16 "
                        f"table points (K = {p.worst_K:g}, $\\tau_1$ = {p.worst_tau1:g}), "
                        f"{p.report_table_max_rel_error:.1%} against the values printed in Tables 1-4; a "
                        f"refit of the same form reaches {check.refit_errors.table_max_rel_error:.1%}"))
    return tuple(found), check.verdict()


SECTION = Section(__name__, TITLE, printed_equations, derived_equations, numerical_check)
