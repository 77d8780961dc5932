"""``rocket-sym figures``: the report's figures 1-13 drawn from computed trajectories.

Every figure is built as a :class:`matplotlib.figure.Figure` (no pyplot, so no global figure state) by
:func:`make_figure`; its curves carry the computed data, so tests read the data back from the lines.
What each figure shows comes from :mod:`rocket_sym.report.figure_catalog`.

Styles are shared across figures: one colour per K (:data:`K_COLORS`), J = 0 solid and J = .5 dashed,
computed values at the tables' (K, τ1) marked with circles, the values printed in Tables 1-4 with black
crosses.  The figures are 6.5 x 4.5 in, readable on a printed page.
"""

from __future__ import annotations

import io
import math
from collections.abc import Callable
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.ticker import FixedLocator, NullFormatter

from rocket_sym.errors import InputError
from rocket_sym.report.output import output_directory, write_file
from rocket_sym.report import grid
from rocket_sym.report.figure_catalog import FIGURES, FLIGHT_K, FLIGHT_TAU1, FigureSpec

__all__ = [
    "K_COLORS",
    "J_STYLES",
    "SWEEP_TAU1",
    "FORMATS",
    "make_figure",
    "flight_figure",
    "final_figure",
    "tau1_squared_figure",
    "write_figures",
    "fit_figure",
    "write_fit_figures",
]

K_COLORS = {0.0: "#0072B2", 0.05: "#D55E00", 0.10: "#009E73", 0.20: "#CC79A7"}
"""One colour per K, the same in every figure (Okabe-Ito colours, distinguishable in colour blindness)."""

J_STYLES = {0.0: "-", 0.5: "--"}
"""Line style per J: the report draws J = .5 dashed."""

SWEEP_TAU1 = tuple(np.round(np.linspace(0.3, 3.2, 146), 10))
"""τ1 of the curves of figures 7-13: 0.3 to 3.2 in steps of .02 (it contains the tables' τ1)."""

FORMATS = ("png", "pdf", "svg")
"""File formats :func:`write_figures` accepts."""

FIGSIZE = (6.5, 4.5)
DPI = 150
FLIGHT_POINTS = 721
_LOG_TICKS = (0.01, 0.02, 0.03, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0, 2.0)

_CASE_SUBTITLE = {
    "yaw_angle": r"$\theta_1 = 1$, $\dot\theta_1 = 0$, $B = 0$",
    "yaw_rate": r"$\dot\theta_1 = 1$, $\theta_1 = 0$, $B = 0$",
    "off_axis_thrust": r"$B = 1$, $\theta_1 = \dot\theta_1 = 0$",
}

_YLABEL = {
    "yaw": r"yaw angle $\theta$ (rad)",
    "drift": r"lateral drift $y/x = y/(x - x_1)$",
    "final": r"$y/x$ at $x - x_1 = 36$ (5.73 yaw cycles)",
    "tau1_squared": r"$\tau_1^2\, y/x$ at $x - x_1 = 36$",
}


def _figure(spec: FigureSpec, subtitle: str):
    fig = Figure(figsize=FIGSIZE, dpi=DPI, layout="constrained")
    fig.suptitle(spec.caption, fontsize=12, fontweight="bold")
    ax = fig.subplots()
    ax.set_title(subtitle, fontsize=9)
    ax.set_ylabel(_YLABEL[spec.kind])
    ax.grid(True, color="0.88", linewidth=0.6)
    return fig, ax


def _k_label(K: float) -> str:
    return f"$K = {K:.2f}$"


def _j_label(J: float) -> str:
    return f"$J = {J:g}$"


def flight_figure(spec: FigureSpec, tau1: float = FLIGHT_TAU1, points: int = FLIGHT_POINTS) -> Figure:
    """Figures 1-6: θ or y/x along the flight, K = .05, J = 0 (solid) and J = .5 (dashed).

    Parameters
    ----------
    spec : FigureSpec
        A figure of kind ``"yaw"`` or ``"drift"``.
    tau1 : float, optional
        Launch time (24) of the sample trajectories (the transcription does not give it; default 1).
    points : int, optional
        Samples per trajectory.

    Returns
    -------
    matplotlib.figure.Figure
        One line per J, labelled ``J = 0`` / ``J = 0.5``, x data ``x - x1`` in units of λ/2π.

    Examples
    --------
    >>> from rocket_sym.report.figure_catalog import figure
    >>> fig = flight_figure(figure(1), points=41)
    >>> [text.get_text() for text in fig.axes[0].get_legend().get_texts()]
    ['$J = 0$', '$J = 0.5$']
    """
    from rocket_sym.numeric.api import trajectory

    inputs = grid.CASES[spec.case]
    subtitle = (f"{_CASE_SUBTITLE[spec.case]};  $K = {FLIGHT_K:g}$;  $J = 0$ solid, $J = 0.5$ dashed;  "
                f"$\\tau_1 = {tau1:g}$\n"
                r"($\tau_1$ of figures 1-6 is not given in this copy of the report; chosen here)")
    fig, ax = _figure(spec, subtitle)
    for J in spec.J:
        t = trajectory(FLIGHT_K, J, inputs["B"], tau1, theta1=inputs["theta1"],
                       thetadot1=inputs["thetadot1"], length=grid.LENGTH, points=points)
        values = t.theta if spec.kind == "yaw" else t.y_over_x
        ax.plot(t.distance, values, J_STYLES[J], color=K_COLORS[FLIGHT_K], linewidth=1.4,
                label=_j_label(J))
    ax.set_xlim(0.0, grid.LENGTH)
    ax.set_xlabel(r"distance flown $x - x_1$ (units of $\lambda/2\pi$)")
    cycles = ax.secondary_xaxis("top", functions=(lambda d: d / (2 * math.pi), lambda c: c * 2 * math.pi))
    cycles.set_xlabel(r"yaw cycles $(x - x_1)/2\pi$", fontsize=9)
    if spec.kind == "yaw":
        ax.axhline(0.0, color="0.5", linewidth=0.6)
    ax.legend(title=_k_label(FLIGHT_K), loc="best", fontsize=9, title_fontsize=9)
    return fig


def _sweep(spec: FigureSpec, tau1: np.ndarray) -> np.ndarray:
    """Computed y/x of the figure's case for every K (rows) and τ1 (columns), one batched call."""
    from rocket_sym.numeric.api import drift_ratio

    inputs = grid.CASES[spec.case]
    K = np.asarray(grid.K_VALUES)[:, None]
    return np.broadcast_to(
        drift_ratio(K, spec.J[0], inputs["B"], tau1[None, :], theta1=inputs["theta1"],
                    thetadot1=inputs["thetadot1"], length=grid.LENGTH),
        (K.size, tau1.size))


def _printed_points(spec: FigureSpec):
    """The values printed in Tables 1-4 for the figure's case, when the figure is at J = 0."""
    if spec.J[0] != 0.0:
        return None
    from rocket_sym.report.fits import printed_tables_1_4

    return printed_tables_1_4()[spec.case]


def _sweep_figure(spec: FigureSpec, tau1, scale: Callable[[np.ndarray], np.ndarray], log: bool) -> Figure:
    tau1 = np.asarray(tau1, dtype=float)
    if tau1.ndim != 1 or tau1.size < 2 or np.any(tau1 <= 0):
        raise InputError(f"tau1: expected at least two positive values, got {tau1!r}")
    tables = "Tables 1-4" if spec.J[0] == 0.0 else "Tables 21-24, not in this copy of the report"
    subtitle = f"{_CASE_SUBTITLE[spec.case]};  $J = {spec.J[0]:g}$ ({tables})"
    fig, ax = _figure(spec, subtitle)
    curves = _sweep(spec, tau1)
    table_tau1 = np.asarray(grid.TAU1_VALUES)
    points = _sweep(spec, table_tau1)
    printed = _printed_points(spec)
    for i, K in enumerate(grid.K_VALUES):
        color = K_COLORS[K]
        ax.plot(tau1, scale(tau1) * curves[i], J_STYLES[spec.J[0]], color=color, linewidth=1.4,
                label=_k_label(K))
        marks, = ax.plot(table_tau1, scale(table_tau1) * points[i], "o", color=color, markersize=7,
                         label="_computed at the tables' points")
        marks.set_gid(f"table-points K={K:g}")
        if printed is not None:
            crosses, = ax.plot(table_tau1, scale(table_tau1) * printed[i], "+", color="black",
                               markersize=7, markeredgewidth=1.0, label="_printed")
            crosses.set_gid(f"printed K={K:g}")
    handles, labels = ax.get_legend_handles_labels()
    handles.append(Line2D([], [], linestyle="none", marker="o", color="0.3", markersize=7))
    labels.append(r"computed at the tables' $\tau_1$")
    if printed is not None:
        handles.append(Line2D([], [], linestyle="none", marker="+", color="black", markersize=7,
                              markeredgewidth=1.0))
        labels.append("printed in the report")
    ax.legend(handles, labels, loc="best", fontsize=9)
    ax.set_xlabel(r"launch time $\tau_1$ (dimensionless, eq. 24)")
    ax.set_xlim(tau1[0], tau1[-1])
    if log:
        ax.set_yscale("log")
        ax.yaxis.set_major_locator(FixedLocator(_LOG_TICKS))
        ax.yaxis.set_major_formatter("{x:g}")
        ax.yaxis.set_minor_formatter(NullFormatter())
    else:
        ax.set_ylim(bottom=0.0)
    return fig


def final_figure(spec: FigureSpec, tau1=SWEEP_TAU1) -> Figure:
    """Figures 7-12: final y/x against τ1 for K = 0, .05, .10, .20 (logarithmic y axis).

    Parameters
    ----------
    spec : FigureSpec
        A figure of kind ``"final"``.
    tau1 : array_like, optional
        τ1 of the curves (default :data:`SWEEP_TAU1`).

    Returns
    -------
    matplotlib.figure.Figure
        Per K: a curve (label ``K = ...``), the computed values at the tables' τ1 (circles, gid
        ``table-points K=...``) and, at J = 0, the printed values (crosses, gid ``printed K=...``).

    Examples
    --------
    >>> from rocket_sym.report.figure_catalog import figure
    >>> fig = final_figure(figure(7), tau1=[0.5, 1.0, 2.0])
    >>> fig.get_suptitle()
    'FIG. 7 INITIAL YAW ANGLE'
    """
    return _sweep_figure(spec, tau1, np.ones_like, log=True)


def tau1_squared_figure(spec: FigureSpec, tau1=SWEEP_TAU1) -> Figure:
    """Figure 13: τ1² y/x of the yaw-rate case against τ1, J = 0, one curve per K.

    The factor τ1² y/x is the one of the cross-flow deviation (41): its slope is what equation (42)'s
    dispersion estimate rests on.

    Parameters
    ----------
    spec : FigureSpec
        Figure 13.
    tau1 : array_like, optional
        τ1 of the curves (default :data:`SWEEP_TAU1`).

    Returns
    -------
    matplotlib.figure.Figure
        As :func:`final_figure`, with every value multiplied by τ1², linear axes.
    """
    return _sweep_figure(spec, tau1, np.square, log=False)


_BUILDERS = {"yaw": flight_figure, "drift": flight_figure, "final": final_figure,
             "tau1_squared": tau1_squared_figure}


def make_figure(number: int) -> Figure:
    """Build figure ``number`` (1-13) of the report from computed trajectories.

    Parameters
    ----------
    number : int
        Figure number.

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    InputError
        If ``number`` is not 1 to 13.

    Examples
    --------
    >>> make_figure(9).get_suptitle()
    'FIG. 9 INITIAL YAW RATE'
    """
    if number not in FIGURES:
        raise InputError(f"figure: {number!r} is not a figure of the report (expected 1 to 13)")
    spec = FIGURES[number]
    return _BUILDERS[spec.kind](spec)


def write_figures(out_dir, fmt: str = "png", progress: Callable[[str], None] | None = None,
                  dpi: int = DPI, numbers=None) -> list[Path]:
    """Write figures 1-13 as ``fig01.<fmt>`` ... ``fig13.<fmt>`` into ``out_dir``.

    Parameters
    ----------
    out_dir : str or Path
        Directory, created if missing.
    fmt : {"png", "pdf", "svg"}
        File format.
    progress : callable, optional
        Receives one message per figure written.
    dpi : int, optional
        Resolution of PNG files.
    numbers : iterable of int, optional
        Figures to write (default all, 1-13).

    Returns
    -------
    list of Path
        The files written, in figure order.

    Raises
    ------
    InputError
        For an unknown format or an ``out_dir`` that is a file.
    """
    if fmt not in FORMATS:
        raise InputError(f"--format: {fmt!r} is not one of {', '.join(FORMATS)}")
    numbers = sorted(FIGURES) if numbers is None else [int(n) for n in numbers]
    unknown = [n for n in numbers if n not in FIGURES]
    if unknown:
        raise InputError(f"figure: {unknown[0]!r} is not a figure of the report (expected 1 to 13)")
    out = output_directory(out_dir)
    written = []
    for number in numbers:
        path = out / f"{FIGURES[number].stem}.{fmt}"
        fig = make_figure(number)
        _save(fig, path, fmt, dpi)
        written.append(path)
        if progress is not None:
            progress(f"figure {number} -> {path}")
    return written


def fit_figure(key: str, check=None) -> Figure:
    """Relative error of an empirical formula, as printed and refitted, against the computed y/x.

    Parameters
    ----------
    key : {"28", "29", "30"}
        Equation number.
    check : rocket_sym.report.fits.FitCheck, optional
        The formula's check; computed when omitted.

    Returns
    -------
    matplotlib.figure.Figure
        Per K, against τ1 on the fine grid of the fits, in percent: formula / computed − 1 of the printed
        formula (solid, label ``K = ...``, gid ``printed-formula K=...``) and of the refit (dashed, gid
        ``refit K=...``), for the case the formula fits best; the claimed accuracy as a band if any.

    Examples
    --------
    >>> fig = fit_figure("29")
    >>> fig.get_suptitle()
    'EQUATION (29) AGAINST THE COMPUTED y/x'
    """
    from rocket_sym.report.empirical import PRINTED, evaluate_form
    from rocket_sym.report.fits import check_formula, computed_drift_ratios

    if key not in PRINTED:
        raise InputError(f"equation: {key!r} is not one of {', '.join(PRINTED)}")
    check = check_formula(PRINTED[key]) if check is None else check
    computed = computed_drift_ratios()
    case, tau1 = check.best_fit_case, computed.tau1
    fig = Figure(figsize=FIGSIZE, dpi=DPI, layout="constrained")
    fig.suptitle(f"EQUATION ({key}) AGAINST THE COMPUTED y/x", fontsize=12, fontweight="bold")
    ax = fig.subplots()
    label = ("as its label says" if check.label_consistent else
             f"its label names {_CASE_SUBTITLE[check.formula.label_case].split(',')[0]}")
    ax.set_title(f"case it fits best: {_CASE_SUBTITLE[case]}, $J = 0$ ({label})\n"
                 f"max error at the table points: printed {check.printed.table_max_rel_error:.1%}, "
                 f"refit {check.refit_errors.table_max_rel_error:.1%}", fontsize=9)
    if check.formula.claimed_accuracy is not None:
        a = 100 * check.formula.claimed_accuracy
        ax.axhspan(-a, a, color="0.9", label=f"claimed: within a few percent (±{a:g} %)")
    ax.axhline(0.0, color="0.5", linewidth=0.6)
    for i, K in enumerate(grid.K_VALUES):
        y = computed.values[case][i]
        for coefficients, style, width, name in (((check.formula.prefactor, check.formula.rate), "-", 1.4,
                                                  "printed-formula"),
                                                 ((check.refit.prefactor, check.refit.rate), "--", 1.0, "refit")):
            error = 100 * (evaluate_form(*coefficients, K, tau1) / y - 1.0)
            line, = ax.plot(tau1, error, style, color=K_COLORS[K], linewidth=width,
                            label=_k_label(K) if name == "printed-formula" else "_refit")
            line.set_gid(f"{name} K={K:g}")
    handles, labels = ax.get_legend_handles_labels()
    handles += [Line2D([], [], linestyle="-", color="0.3"), Line2D([], [], linestyle="--", color="0.3")]
    labels += [f"({key}) as printed", f"({key}) refitted (minimax)"]
    ax.legend(handles, labels, loc="best", fontsize=8, ncols=2)
    ax.set_xlim(tau1[0], tau1[-1])
    ax.set_xlabel(r"launch time $\tau_1$ (dimensionless, eq. 24)")
    ax.set_ylabel(r"formula / computed $y/x$ $-$ 1 (%)")
    ax.grid(True, color="0.88", linewidth=0.6)
    return fig


def write_fit_figures(out_dir, fmt: str = "png", dpi: int = DPI) -> list[Path]:
    """Write :func:`fit_figure` for (28), (29), (30) as ``fit28.<fmt>`` ... into ``out_dir``.

    Parameters
    ----------
    out_dir : str or Path
    fmt : {"png", "pdf", "svg"}
    dpi : int, optional

    Returns
    -------
    list of Path
    """
    from rocket_sym.report.fits import check_all

    if fmt not in FORMATS:
        raise InputError(f"--format: {fmt!r} is not one of {', '.join(FORMATS)}")
    out = output_directory(out_dir)
    written = []
    for key, check in check_all().items():
        path = out / f"fit{key}.{fmt}"
        _save(fit_figure(key, check), path, fmt, dpi)
        written.append(path)
    return written


def _save(fig, path: Path, fmt: str, dpi) -> None:
    """Draw into memory, then :func:`~rocket_sym.report.output.write_file` (a symbolic link there is
    replaced, never written through)."""
    buffer = io.BytesIO()
    fig.savefig(buffer, format=fmt, dpi=dpi)
    write_file(path, buffer.getvalue())
