"""The report's empirical formulas (28), (29), (30) as printed: the one place their coefficients live.

All three have the form

    y/x = P(K) exp(R(K) τ1),    P(K) = p0 + p1 K + p2 K²,   R(K) = r0 + r1 K + r2 K²,

with (30) the constant case P = 1, R = −1.  The form is built once, in SymPy
(:func:`rocket_sym.symbolic.empirical.empirical_form`): :func:`evaluate_form` runs its generated NumPy
code and :func:`form_text` fills its generated text template.  A :class:`PrintedFormula` holds the printed coefficients and
the words the report attaches to the formula (which figure it represents, for which initial condition).
:mod:`rocket_sym.report.fits` checks the formulas and the labels against computed trajectories;
``derivation/empirical.py`` builds the printed SymPy forms from these same numbers.

The label is transcribed as data (what the report *says*); which case each formula really fits is
computed in :mod:`rocket_sym.report.fits`, never written here.
"""

from __future__ import annotations

import string
from dataclasses import dataclass

import numpy as np

from rocket_sym.codegen.formula_modules import empirical_module
from rocket_sym.errors import InputError
from rocket_sym.notation import UNIT_CASES

__all__ = ["PrintedFormula", "PRINTED", "evaluate_form", "form_text", "CASE_WORDS"]

CASE_WORDS = {name: case.words for name, case in UNIT_CASES.items()}
"""The report's three cases (the ``case`` column of ``rocket-sym tables --format csv``), in words."""


@dataclass(frozen=True)
class PrintedFormula:
    """One empirical formula of the report, as printed, with its label.

    Parameters
    ----------
    id : str
        Equation number ("28", "29", "30").
    prefactor : tuple of float
        Printed coefficients of P(K) = p0 + p1 K + p2 K² + ... (ascending powers of K).
    rate : tuple of float
        Printed coefficients of R(K), the exponent's rate in τ1 (ascending powers of K).
    label : str
        The sentence introducing the formula in the report, verbatim from the transcription.
    label_case : str
        The case the label's initial condition names: ``"yaw_angle"`` for "θ1 = 1.0" or "weathercocking"
        (the report: the weathercocking part of the analysis "is that part having the initial condition
        θ1 = 1.0"), ``"yaw_rate"`` for "θ̇1 = 1.0".
    label_figure : int or None
        The figure the label says the formula represents, if any.
    claimed_accuracy : float or None
        Relative accuracy the label claims, as the number used to test it ("to within a few percent" is
        tested as 0.05), or None when no accuracy is claimed.
    """

    id: str
    prefactor: tuple[float, ...]
    rate: tuple[float, ...]
    label: str
    label_case: str
    label_figure: int | None
    claimed_accuracy: float | None = None

    def __post_init__(self):
        if self.label_case not in CASE_WORDS:
            raise ValueError(f"label_case: {self.label_case!r} is not one of {sorted(CASE_WORDS)}")
        if not self.prefactor or not self.rate:
            raise ValueError("prefactor and rate need at least one coefficient each")

    def __call__(self, K, tau1):
        """y/x of the printed formula at (K, τ1), broadcasting like NumPy."""
        return evaluate_form(self.prefactor, self.rate, K, tau1)


def evaluate_form(prefactor, rate, K, tau1):
    """Evaluate y/x = P(K) exp(R(K) τ1), the common form of (28), (29) and (30).

    Parameters
    ----------
    prefactor, rate : sequence of float
        Coefficients of P and R in ascending powers of K.
    K, tau1 : array_like
        Coupling parameter (17) and launch time τ1 (24); broadcast together.

    Returns
    -------
    numpy.ndarray
        y/x, of the broadcast shape of ``K`` and ``tau1``.

    Examples
    --------
    >>> from rocket_sym.report.empirical import PRINTED, evaluate_form
    >>> round(float(evaluate_form([1.0], [-1.0], 0.0, 1.0)), 4)  # (30) at tau1 = 1
    0.3679
    >>> round(float(PRINTED["28"](0.05, 1.0)), 3)
    0.342
    """
    K = np.asarray(K, dtype=float)
    tau1 = np.asarray(tau1, dtype=float)
    p, r = _padded(prefactor), _padded(rate)
    return np.asarray(empirical_module().empirical_form(K, tau1, *p, *r), dtype=float)


def _padded(coefficients) -> list[float]:
    """The coefficients with zeros up to the generated form's degree (refused beyond it)."""
    c = [float(v) for v in coefficients]
    template = empirical_module().FORMULA_TEXT["empirical_form"]
    degree = sum(1 for _, name, _, _ in string.Formatter().parse(template) if name and name.startswith("p")) - 1
    if not c or len(c) > degree + 1:
        raise InputError(f"coefficients: {len(c)} given; P(K) and R(K) take 1 to {degree + 1} (degree <= {degree})")
    return c + [0.0] * (degree + 1 - len(c))


class _SignedTerms(string.Formatter):
    """Fills the generated text template: ``{p1: K}`` is written ``- 0.36 K``; a missing coefficient, nothing."""

    def __init__(self, digits: int):
        super().__init__()
        self.digits = digits

    def get_value(self, key, args, kwargs):
        return kwargs.get(key)

    def format_field(self, value, format_spec):
        if value is None:
            return ""
        if not format_spec:  # the constant term, first
            return f"{value:.{self.digits}g}"
        return f" {'-' if value < 0 else '+'} {abs(value):.{self.digits}g}{format_spec}"


def form_text(prefactor, rate, digits: int = 4) -> str:
    """y/x = P(K) exp(R(K) τ1) with these coefficients as plain text, from the generated template.

    Parameters
    ----------
    prefactor, rate : sequence of float
        Coefficients of P and R in ascending powers of K.
    digits : int
        Significant digits of each coefficient.

    Returns
    -------
    str

    Examples
    --------
    >>> form_text([1.043, -0.36, -0.08], [-1.143, 0.90, 0.11])
    '(1.043 - 0.36 K - 0.08 K^2) exp[(-1.143 + 0.9 K + 0.11 K^2) τ1]'
    >>> form_text([1.0], [-1.0])
    '(1) exp[(-1) τ1]'
    """
    values = {f"p{i}": float(c) for i, c in enumerate(prefactor)} | {f"r{i}": float(c) for i, c in enumerate(rate)}
    return _SignedTerms(digits).format(empirical_module().FORMULA_TEXT["empirical_form"], **values)


PRINTED: dict[str, PrintedFormula] = {
    "28": PrintedFormula(
        "28",
        prefactor=(1.043, -0.36, -0.08),
        rate=(-1.143, 0.90, 0.11),
        label="An empirical equation which represents the data plotted in figure 7, for θ1 = 1.0, "
              "to within a few percent",
        label_case="yaw_angle",
        label_figure=7,
        claimed_accuracy=0.05,
    ),
    "29": PrintedFormula(
        "29",
        prefactor=(0.795, -0.24, 1.86),
        rate=(-1.082, 2.70, -5.02),
        label="An empirical equation which represents figure 9, for θ1 = 1.0",
        label_case="yaw_angle",
        label_figure=9,
    ),
    "30": PrintedFormula(
        "30",
        prefactor=(1.0,),
        rate=(-1.0,),
        label="A rather coarse formula which could be useful for making quick estimates of the "
              "weathercocking effect",
        label_case="yaw_angle",
        label_figure=None,
    ),
}
"""Equations (28), (29), (30) as printed in the report (section "Results of computations")."""
