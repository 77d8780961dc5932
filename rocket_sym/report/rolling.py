"""Findings of the rolling rocket, computed (``docs/rolling.md``), and their figures.

Every number comes from :func:`rocket_sym.rolling_drift` / :func:`rocket_sym.rolling_trajectory`:

* :func:`reduction` -- the reduction of the off-axis-thrust error by a constant roll, unrolled over rolled,
  against ω̂ and τ₁, beside the asymptote |rolled| = B (y/x)_{θ̇₁=1}/ω̂ and where it holds to 1 %;
* :func:`phase_dependence` -- what the roll phase φ₁ does: it turns the rolled error and leaves its size
  (the model is axially symmetric), so the component in one plane ranges over ±|rolled| (arcsine
  distributed for a random phase); beside another error, the total's size moves with the phase;
* :func:`trim_resonance` -- a body-fixed trim rotating with the body: peak angle of attack over the unrolled
  one against ω̂ (resonance where ω̂ meets the yaw frequency τ during the flight) and against the roll
  acceleration from rest;
* :func:`launch_spin` -- the report's conclusion 3 tested: the off-axis-thrust error launched spinning
  against spun up from rest to the same roll rate.

Examples
--------
>>> r = reduction(K=0.05, J=0.0, tau1=[1.0], omega=[20.0])
>>> round(float(r.factor[0, 0]), 1), round(float(r.asymptote_error[0, 0]), 4)
(21.0, -0.0019)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rocket_sym.codegen.formula_modules import burnout_module
from rocket_sym.numeric.dispersion import REFERENCE_LENGTH
from rocket_sym.numeric.rolling import rolling_drift, rolling_trajectory

__all__ = ["Reduction", "reduction", "phase_dependence", "trim_resonance", "launch_spin",
           "rolling_figures", "write_rolling_figures", "FIGURE_STEMS", "ROLLING_CAPTIONS"]

OMEGA = np.geomspace(0.25, 50.0, 40)
"""Roll rates ω̂ of the sweeps."""


@dataclass(frozen=True)
class Reduction:
    """The rolled off-axis-thrust error (B = 1) over a grid of τ₁ (rows) and ω̂ (columns).

    Attributes
    ----------
    tau1, omega : numpy.ndarray
    unrolled : numpy.ndarray
        |y/x| without roll, per τ₁.
    rolled : numpy.ndarray
        |(y + iz)/x| rolled.
    factor : numpy.ndarray
        unrolled / rolled.
    asymptote : numpy.ndarray
        (y/x)_{θ̇₁=1}/ω̂.
    asymptote_error : numpy.ndarray
        rolled/asymptote − 1.
    holds_from : numpy.ndarray
        Per τ₁, the smallest ω̂ of the grid from which |asymptote_error| < 1 %.
    """

    tau1: np.ndarray
    omega: np.ndarray
    unrolled: np.ndarray
    rolled: np.ndarray
    factor: np.ndarray
    asymptote: np.ndarray
    asymptote_error: np.ndarray
    holds_from: np.ndarray


def reduction(K=0.05, J=0.0, tau1=(0.5, 1.0, 2.0, 3.0), omega=OMEGA, tolerance=0.01) -> Reduction:
    """The reduction of the off-axis-thrust error by constant roll, and its asymptote.

    Parameters
    ----------
    K, J : float
    tau1, omega : array_like
    tolerance : float
        Relative error within which the asymptote is said to hold.

    Returns
    -------
    Reduction
    """
    from rocket_sym.numeric.api import drift_ratio

    tau1 = np.asarray(tau1, float)[:, None]
    omega = np.asarray(omega, float)[None, :]
    unrolled = np.abs(drift_ratio(K, J, 1.0, tau1[:, 0]))[:, None]
    rolled = np.abs(rolling_drift(K, J, 1.0, tau1, omega))
    yaw_rate = np.asarray(drift_ratio(K, J, 0.0, tau1[:, 0], thetadot1=1.0))[:, None]
    asymptote = yaw_rate / omega
    error = rolled / asymptote - 1
    holds = []
    for row in np.abs(error):
        bad = np.nonzero(row >= tolerance)[0]
        holds.append(omega[0, bad[-1] + 1] if bad.size and bad[-1] + 1 < row.size else
                     (omega[0, 0] if not bad.size else np.nan))
    return Reduction(tau1[:, 0], omega[0], unrolled[:, 0], rolled, unrolled / rolled, asymptote, error,
                     np.array(holds))


def phase_dependence(K, J, B, tau1, omega, other=0.0, phases=np.linspace(0, 2 * np.pi, 73)) -> dict:
    """What the roll phase does to the rolled off-axis-thrust error (y/x units).

    Parameters
    ----------
    K, J, B, tau1, omega : float
    other : complex
        Another error in the same units (y/x), fixed in the inertial frame (e.g. weathercocking).
    phases : array_like

    Returns
    -------
    dict
        ``phases``, ``rolled`` (complex), ``size_spread`` (max/min − 1 of |rolled|), ``turn`` (the
        direction minus the phase, radians: constant), ``in_plane`` (its real part), ``total`` (|rolled
        + other|).
    """
    phases = np.asarray(phases, float)
    d = rolling_drift(K, J, B, tau1, omega, roll_phase=phases)
    size = np.abs(d)
    turn = np.unwrap(np.angle(d) - phases)
    return {"phases": phases, "rolled": d, "size_spread": float(size.max() / size.min() - 1),
            "turn": turn, "in_plane": d.real, "total": np.abs(d + other)}


def _peak_alpha(K, J, tau1, omega, roll_acceleration=0.0, points=721):
    t = rolling_trajectory(K, J, 0.0, tau1, omega, roll_acceleration=roll_acceleration, trim=1.0,
                           points=points)
    return float(t.angle_of_attack.max()), float(t.tau[np.argmax(t.angle_of_attack)]), abs(t.final)


def trim_resonance(K, J, tau1, omega=OMEGA, roll_acceleration=None) -> dict:
    """Peak angle of attack of a unit body-fixed trim, over the unrolled rocket's, and its drift.

    Parameters
    ----------
    K, J, tau1 : float
    omega : array_like
        Constant roll rates (used when ``roll_acceleration`` is None).
    roll_acceleration : array_like, optional
        Spun up from rest at these â instead.

    Returns
    -------
    dict
        ``x`` (ω̂ or â), ``amplification`` (peak |α| / unrolled peak), ``at_tau`` (where the peak is),
        ``drift`` (|y + iz|/x per unit trim), ``unrolled_peak``, ``unrolled_drift``, ``tau_end``.
    """
    peak0, _, drift0 = _peak_alpha(K, J, tau1, 0.0)
    xs = np.asarray(omega if roll_acceleration is None else roll_acceleration, float)
    rows = [(_peak_alpha(K, J, tau1, x) if roll_acceleration is None else _peak_alpha(K, J, tau1, 0.0, x))
            for x in xs]
    peak, where, drift = (np.array(v) for v in zip(*rows))
    return {"x": xs, "amplification": peak / peak0, "at_tau": where, "drift": drift, "unrolled_peak": peak0,
            "unrolled_drift": drift0,
            "tau_end": float(burnout_module().tau_of_distance(tau1=tau1, ell=REFERENCE_LENGTH))}


def launch_spin(K, J, B, tau1, omega, accelerations=(0.5, 1.0, 2.0, 5.0, 10.0, 30.0)) -> dict:
    """Conclusion 3: launched spinning at ω̂ against spun up from rest at â (up to ω̂, then constant).

    Parameters
    ----------
    K, J, B, tau1, omega : float
    accelerations : array_like

    Returns
    -------
    dict
        ``launched`` (|drift| launched at ω̂), ``spun_up`` (array, spun up at each â and held at ω̂),
        ``accelerations``, ``unrolled``.
    """
    from rocket_sym.numeric.advance import advance

    launched = abs(rolling_drift(K, J, B, tau1, omega))
    spun = []
    tau_end = burnout_module().tau_of_distance(tau1=tau1, ell=REFERENCE_LENGTH)
    for a in accelerations:
        reach = tau1 + omega / a
        p = {"K": K, "J": J, "B": B, "a_Omega": a, "sigma": 0.0, "delta_t": 0.0, "delta_q": 0.0}
        state = dict.fromkeys(("y", "ydot", "theta", "thetadot", "y_im", "ydot_im", "theta_im",
                               "thetadot_im", "phi", "omega_hat"), 0.0)
        if reach >= tau_end:
            end = advance("rolling", p, tau1, state, REFERENCE_LENGTH)
        else:
            first = float(burnout_module().burnout_distance(tau1=tau1, tau_b=reach))
            mid = advance("rolling", p, tau1, state, first)
            end = advance("rolling", {**p, "a_Omega": 0.0}, mid["tau"], {n: mid[n] for n in state},
                          REFERENCE_LENGTH - first)
        spun.append(abs(end["y"] + 1j * end["y_im"]) / REFERENCE_LENGTH)
    from rocket_sym.numeric.api import drift_ratio

    return {"launched": launched, "spun_up": np.array(spun), "accelerations": np.asarray(accelerations, float),
            "unrolled": abs(drift_ratio(K, J, B, tau1))}


FIGURE_STEMS = ("rolling_reduction", "rolling_phase", "rolling_trim_resonance", "rolling_launch_spin")
"""File names (without extension) of :func:`write_rolling_figures`."""

ROLLING_CAPTIONS = {
    "rolling_reduction": "**The rolled off-axis-thrust error** (B = 1, mils) against the dimensionless roll rate "
                         "ω̂ = Ω k^(−1/4), computed by the two-plane model for several τ₁, beside its large-ω̂ "
                         "asymptote 1000 B (y/x)_θ̇₁=1 / ω̂: the rolled thrust moment acts as a yaw-rate impulse "
                         "(docs/rolling.md).",
    "rolling_phase": "**The roll phase** (direction of the thrust offset at launch) turns the rolled error in the "
                     "y-z plane; its size does not change (docs/rolling.md).",
    "rolling_trim_resonance": "**Roll-yaw resonance with a body-fixed trim**: how much roll multiplies the trim's peak "
                              "angle of attack, at a constant roll rate against ω̂ and spun up from rest against "
                              "the roll acceleration; a body-fixed thrust moment alone shows no resonance.",
    "rolling_launch_spin": "**The report's conclusion 3 tested**: the off-axis-thrust error of a rocket launched "
                           "spinning against one spun up from rest at a constant roll acceleration, and unrolled.",
}
"""Caption of each figure of :func:`rolling_figures` (the reproduced report shows one under each)."""


def rolling_figures(K=0.05, J=0.0, tau1=1.0):
    """The four figures of the findings (matplotlib ``Figure`` objects, keyed by :data:`FIGURE_STEMS`).

    Parameters
    ----------
    K : float
        K of (17) of the example rocket.
    J : float
        J of (18).
    tau1 : float
        τ₁ of (24).

    Returns
    -------
    dict of str to matplotlib.figure.Figure
        Keyed by :data:`FIGURE_STEMS`.
    """
    from matplotlib.figure import Figure

    figs = {}
    r = reduction(K, J)
    fig = Figure(figsize=(7, 4.6), layout="constrained")
    ax = fig.subplots()
    for i, t1 in enumerate(r.tau1):
        line, = ax.loglog(r.omega, 1000 * r.rolled[i], label=rf"$\tau_1 = {t1:g}$")
        ax.loglog(r.omega, 1000 * r.asymptote[i], "--", color=line.get_color(), linewidth=0.8)
    ax.set_xlabel(r"roll rate $\hat\omega = \Omega k^{-1/4}$")
    ax.set_ylabel("rolled off-axis-thrust error, mils per unit B")
    ax.set_title(f"K = {K:g}, J = {J:g}: computed (solid), asymptote 1000 B (y/x)$_{{\\dot\\theta_1=1}}/\\hat\\omega$ "
                 "(dashed)", fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(True, which="both", color="0.9")
    figs["rolling_reduction"] = fig

    p = phase_dependence(K, J, 1.0, tau1, 5.0)
    fig = Figure(figsize=(7, 4.6), layout="constrained")
    ax = fig.subplots()
    ax.plot(np.degrees(p["phases"]), 1000 * np.abs(p["rolled"]), label="size |y + iz|/x")
    ax.plot(np.degrees(p["phases"]), 1000 * p["in_plane"], label="in the report's plane, y/x")
    ax.set_xlabel(r"roll phase at launch $\varphi_1$ (degrees)")
    ax.set_ylabel("mils per unit B")
    ax.set_title(rf"K = {K:g}, J = {J:g}, $\tau_1$ = {tau1:g}, $\hat\omega$ = 5: the phase turns the error, "
                 "not its size", fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(True, color="0.9")
    figs["rolling_phase"] = fig

    tr = trim_resonance(K, J, tau1, omega=np.linspace(0.5, 20, 40))
    ta = trim_resonance(K, J, tau1, roll_acceleration=np.geomspace(0.05, 5.0, 25))
    fig = Figure(figsize=(7, 6), layout="constrained")
    ax1, ax2 = fig.subplots(2, 1)
    ax1.plot(tr["x"], tr["amplification"])
    ax1.axvspan(tau1, tr["tau_end"], color="0.92", label=r"yaw frequency $\tau$ during the flight")
    ax1.set_xlabel(r"constant roll rate $\hat\omega$")
    ax1.set_ylabel("peak |α| / unrolled peak")
    ax1.set_title(f"body-fixed trim, K = {K:g}, J = {J:g}, τ₁ = {tau1:g}", fontsize=9)
    ax1.legend(fontsize=8)
    ax1.grid(True, color="0.9")
    ax2.semilogx(ta["x"], ta["amplification"])
    ax2.set_xlabel(r"roll acceleration from rest $\hat a$ (per unit $\tau^2$)")
    ax2.set_ylabel("peak |α| / unrolled peak")
    ax2.grid(True, which="both", color="0.9")
    figs["rolling_trim_resonance"] = fig

    ls = launch_spin(K, J, 1.0, tau1, 20.0)
    fig = Figure(figsize=(7, 4.6), layout="constrained")
    ax = fig.subplots()
    ax.semilogx(ls["accelerations"], 1000 * ls["spun_up"], "o-", label=r"spun up from rest at $\hat a$ to $\hat\omega$ = 20")
    ax.axhline(1000 * ls["launched"], color="C1", label=r"launched spinning at $\hat\omega$ = 20")
    ax.set_xlabel(r"roll acceleration $\hat a$")
    ax.set_ylabel("off-axis-thrust error, mils per unit B")
    ax.set_title(f"conclusion 3 tested: K = {K:g}, J = {J:g}, τ₁ = {tau1:g} (unrolled: "
                 f"{1000 * ls['unrolled']:.0f} mils)", fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(True, which="both", color="0.9")
    figs["rolling_launch_spin"] = fig
    return figs


def write_rolling_figures(out_dir, fmt: str = "png", dpi: int = 110) -> list:
    """Write :func:`rolling_figures` as ``<stem>.<fmt>`` into ``out_dir``; returns the paths.

    Parameters
    ----------
    out_dir : path-like
        The output directory (created when missing).
    fmt : str
        ``png``, ``pdf`` or ``svg``.
    dpi : int
        Resolution of raster formats.

    Returns
    -------
    list of Path
        The files written.
    """
    from rocket_sym.report.figures import _save
    from rocket_sym.report.output import output_directory

    out = output_directory(out_dir)
    written = []
    for stem, fig in rolling_figures().items():
        path = out / f"{stem}.{fmt}"
        _save(fig, path, fmt, dpi)
        written.append(path)
    return written
