"""What each of the report's figures 1-13 shows: caption, quantity plotted, case and jet damping.

This is the report's own description of its figures (section "Results of computations" and the list of
captions), held as data without matplotlib so that :mod:`rocket_sym.report.fits` can ask which case a
figure shows when it checks the labels of (28) and (29).

Figures 1-6 are sample trajectories for K = .05, J = 0 (solid) with J = .5 dashed; figures 7-12 are the
final y/x of Tables 1-4 (J = 0) and 21-24 (J = .5, the largest jet damping computed) against τ1; figure 13
is τ1² y/x of the yaw-rate case against τ1 (J = 0).
"""

from __future__ import annotations

from dataclasses import dataclass

from rocket_sym.errors import InputError

__all__ = ["FigureSpec", "FIGURES", "FLIGHT_K", "FLIGHT_J", "FLIGHT_TAU1", "JET_DAMPING_MAX", "figure"]

FLIGHT_K = 0.05
"""K of the sample trajectories of figures 1-6 (the report: "for the case K = .05, J = 0")."""

FLIGHT_J = (0.0, 0.5)
"""J of the sample trajectories: J = 0 solid, J = .5 dashed (figures 1-6)."""

FLIGHT_TAU1 = 1.0
"""τ1 of the sample trajectories.  The transcription does not say which τ1 figures 1-6 use; rocket-sym
chooses τ1 = 1 (the middle of the tables' range) and says so on every figure."""

JET_DAMPING_MAX = 0.5
"""J of figures 8, 10, 12 (Tables 21-24, "the maximum value of jet damping")."""


@dataclass(frozen=True)
class FigureSpec:
    """One figure of the report.

    The entries of :data:`FIGURES`: :mod:`rocket_sym.report.figures` draws each figure from its spec,
    ``rocket-sym reproduce`` and ``docs/figures.md`` print :meth:`commentary` under it, and
    :mod:`rocket_sym.report.fits` reads ``case`` to check the labels of (28) and (29).

    Parameters
    ----------
    number : int
        Figure number, 1 to 13.
    caption : str
        The report's caption, in matplotlib mathtext.
    kind : str
        ``"yaw"`` (θ along the flight), ``"drift"`` (y/x along the flight), ``"final"`` (final y/x against
        τ1) or ``"tau1_squared"`` (τ1² y/x against τ1).
    case : str
        ``"yaw_angle"`` (θ1 = 1), ``"yaw_rate"`` (θ̇1 = 1) or ``"off_axis_thrust"`` (B = 1), the keys of
        :data:`rocket_sym.report.grid.CASES`.
    J : tuple of float
        Jet damping of the curves: (0, .5) for figures 1-6 (solid, dashed), one value otherwise.
    title : str
        The caption in plain text (Unicode), for Markdown.
    note : str
        What the figure shows and what the report says of it, with the computed values quoted (the one
        source of the commentary under each figure in ``docs/figures.md`` and in ``rocket-sym reproduce``;
        the values are asserted by that page's examples).
    """

    number: int
    caption: str
    kind: str
    case: str
    J: tuple[float, ...]
    title: str = ""
    note: str = ""

    @property
    def stem(self) -> str:
        """File name without extension: ``fig01`` ... ``fig13``."""
        return f"fig{self.number:02d}"

    def commentary(self) -> str:
        """``**Figure N**, note`` as it stands under the figure (``docs/figures.md``, the report)."""
        return f"**Figure {self.number}**, {self.note}"


def _catalog() -> dict[int, FigureSpec]:
    specs = [
        FigureSpec(1, r"FIG. 1 YAWING MOTION ($\theta_1 = 1.0$)", "yaw", "yaw_angle", FLIGHT_J,
                   "Yawing motion (θ₁ = 1.0)",
                   "yawing motion after an initial yaw angle θ₁ = 1. The rocket swings about the direction it "
                   "ends up flying in; jet damping (J = .5) takes most of the swing out within two cycles."),
        FigureSpec(2, r"FIG. 2 LATERAL DRIFT ($\theta_1 = 1.0$)", "drift", "yaw_angle", FLIGHT_J,
                   "Lateral drift (θ₁ = 1.0)",
                   "lateral drift after θ₁ = 1. As the report says, \"y/x does not change appreciably after "
                   "the first yaw cycle\": for J = 0, y/x is .3345 after one cycle and .3319 at 5.73 cycles "
                   "(Table 2: .332)."),
        FigureSpec(3, r"FIG. 3 YAWING MOTION ($\dot{\theta}_1 = 1.0$)", "yaw", "yaw_rate", FLIGHT_J,
                   "Yawing motion (θ̇₁ = 1.0)",
                   "yawing motion after an initial yaw rate θ̇₁ = 1 (dimensionless, equation (25))."),
        FigureSpec(4, r"FIG. 4 LATERAL DRIFT ($\dot{\theta}_1 = 1.0$)", "drift", "yaw_rate", FLIGHT_J,
                   "Lateral drift (θ̇₁ = 1.0)",
                   "lateral drift after θ̇₁ = 1; the final value is Table 2's .291."),
        FigureSpec(5, "FIG. 5 YAWING MOTION WITH OFF-AXIS THRUST", "yaw", "off_axis_thrust", FLIGHT_J,
                   "Yawing motion with off-axis thrust",
                   "yawing motion with off-axis thrust B = 1: the constant thrust moment holds the yaw away "
                   "from zero and the rocket keeps turning."),
        FigureSpec(6, "FIG. 6 LATERAL DRIFT WITH OFF-AXIS THRUST", "drift", "off_axis_thrust", FLIGHT_J,
                   "Lateral drift with off-axis thrust",
                   "lateral drift with off-axis thrust. y/x keeps growing over the whole flight (the error of "
                   "off-axis thrust is never \"done\"); after one yaw cycle it is already .190 of its final "
                   ".305, more than half, as the report says (\"at least half the error of off-axis thrust "
                   "occurs at short range, within the first yaw cycle\")."),
        FigureSpec(7, "FIG. 7 INITIAL YAW ANGLE", "final", "yaw_angle", (0.0,), "Initial yaw angle",
                   "initial yaw angle, J = 0 (Tables 1-4, second column). Weathercocking falls off nearly "
                   "exponentially with τ₁, i.e. with launching speed; K hardly matters at small τ₁."),
        FigureSpec(8, "FIG. 8 INITIAL YAW ANGLE WITH JET DAMPING", "final", "yaw_angle", (JET_DAMPING_MAX,),
                   "Initial yaw angle with jet damping",
                   "the same with J = .5 (Tables 21-24, not in this copy of the report: the points are "
                   "computed only). Jet damping raises this y/x at every table point (K = .05, τ₁ = 1: .377 "
                   "against .332 at J = 0), as the printed Tables 5-12 already show for J = .10 and .18 "
                   "(.342, .349). For a yaw angle a larger y/x is a smaller error when, as (31) takes it, the "
                   "pointing is exact and α_A uncertain: the impact lies nearer the direction the rocket "
                   "points, and the weathercocking error 1000 (1 − y/x) Δα_A falls from .668 to .623 mil per "
                   "milliradian of Δα_A, the benefit conclusion 2 counts (an aiming error Δψ costs "
                   "(y/x) Δψ instead, which damping raises)."),
        FigureSpec(9, "FIG. 9 INITIAL YAW RATE", "final", "yaw_rate", (0.0,), "Initial yaw rate",
                   "initial yaw rate, J = 0 (third column of Tables 1-4). K matters much more here than for "
                   "a yaw angle."),
        FigureSpec(10, "FIG. 10 INITIAL YAW RATE WITH JET DAMPING", "final", "yaw_rate", (JET_DAMPING_MAX,),
                   "Initial yaw rate with jet damping",
                   "initial yaw rate with J = .5 (Tables 21-24, computed only). Here jet damping lowers y/x "
                   "at every table point, most at small τ₁ (K = .05: .409 against .514 at τ₁ = .5, .045 "
                   "against .048 at τ₁ = 3)."),
        FigureSpec(11, "FIG. 11 OFF-AXIS THRUST", "final", "off_axis_thrust", (0.0,), "Off-axis thrust",
                   "off-axis thrust B = 1, J = 0 (fourth column of Tables 1-4). The report reads from it "
                   "that a rocket with K = .05 launched at τ₁ = 1 \"would have a lateral error of .30 of the "
                   "range\": computed .305. Raising τ₁ to 3 brings it to .073, the \"factor of 2 or 3\" (here "
                   "about 4) the report mentions."),
        FigureSpec(12, "FIG. 12 OFF-AXIS THRUST WITH JET DAMPING", "final", "off_axis_thrust",
                   (JET_DAMPING_MAX,), "Off-axis thrust with jet damping",
                   "off-axis thrust with J = .5 (Tables 21-24, computed only): lower at every table point "
                   "(K = .05, τ₁ = 1: .276 against .305 at J = 0)."),
        FigureSpec(13, r"FIG. 13 $\tau_1^2\, y/x$ VERSUS $\tau_1$", "tau1_squared", "yaw_rate", (0.0,),
                   "τ₁² y/x versus τ₁",
                   "τ₁² y/x of the yaw-rate case (J = 0), the factor of the cross-flow deviation (41). Its "
                   "slope sets the dispersion estimate (42). For K = 0 the curve has a maximum inside the "
                   "range (at τ₁ ≈ 1.84), where, as the report says, \"there should be little dispersion, "
                   "but merely a constant correction to the sight\"; for K = .05 the maximum is near "
                   "τ₁ ≈ 2.78, and for K = .10 and .20 the curves still rise at τ₁ = 3."),
    ]
    return {s.number: s for s in specs}


FIGURES: dict[int, FigureSpec] = _catalog()
"""Figure number -> :class:`FigureSpec`, for figures 1 to 13."""


def figure(number: int) -> FigureSpec:
    """The :class:`FigureSpec` of figure ``number`` (1-13).

    Parameters
    ----------
    number : int
        The figure's number in the report, 1 to 13.

    Examples
    --------
    >>> from rocket_sym.report.figure_catalog import figure
    >>> figure(9).case
    'yaw_rate'
    """
    try:
        return FIGURES[int(number)]
    except (KeyError, ValueError, TypeError):
        raise InputError(f"figure: {number!r} is not a figure of the report (expected 1 to 13)") from None
