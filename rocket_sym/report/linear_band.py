"""The figure of where the linear theory's y/x stays within 5 % of the fuller model's (``reproduce``).

The numbers are :func:`rocket_sym.numeric.linear_band.band_panels`'s; this module draws them: four
panels (burn length, drag, gravity, disturbance size), each the ratio linear/fuller of y/x for the
report's three unit cases against the factor (the gravity panel: the same flight without gravity over the
flight with it, at the rocket's dive and burnout), the ±5 % band shaded and each case's boundary marked.
"""

from __future__ import annotations

from rocket_sym.numeric.linear_band import BAND, CASES

__all__ = ["STEM", "caption", "band_figure", "write_band_figure"]

STEM = "linear_within_5_percent"
"""File name (without extension) of the figure."""

_NAMES = {"yaw_angle": "θ₁ = δ", "yaw_rate": "θ̇₁ = δ", "off_axis_thrust": "B = δ"}


def _where(panel) -> str:
    parts = [f"{_NAMES[c]} at {panel.boundary[c]:.3g}" for c in CASES if panel.boundary[c] is not None]
    return ", ".join(parts) if parts else "none leaves it"


def caption(data: dict) -> str:
    """The caption under the figure, with the computed boundaries.

    Parameters
    ----------
    data : dict
        :func:`~rocket_sym.numeric.linear_band.band_panels`'s result.

    Returns
    -------
    str
        Markdown.
    """
    p = data["panels"]
    g = p["gravity"]
    at_g0 = ", ".join(f"{_NAMES[c]} {100 * (float(g.ratio(c)[list(g.values).index(1.0)]) - 1):+.2f} %" for c in CASES) \
        if 1.0 in list(g.values) else ""
    return (f"**Where the linear y/x stays within {BAND:.0%} of the fuller model's**: the ratio linear/fuller of "
            f"y/(x − x₁) at 36 for the report's three unit cases (scaled by δ), for {data['rocket']} "
            f"(K = {data['K']:.3g}, J = {data['J']:.3g}, τ₁ = {data['tau1']:.3g}) with the report's assumptions, "
            "one factor at a time moved outwards (docs/full_model.md). The band is shaded; a dotted line marks "
            f"where a case leaves it. Burn length: {_where(p['burn_length'])} yaw cycles; drag: "
            f"{_where(p['drag'])}; gravity ({g.flies}): {_where(g)}"
            + (f" (at g₀: {at_g0})" if at_g0 else "") + f"; disturbance size: {_where(p['size'])}.")


def band_figure(data: dict):
    """The four-panel figure: per panel the three cases' ratio, the band shaded, the boundaries dotted.

    Parameters
    ----------
    data : dict
        The panels (``data["panels"]``) and the rocket's name and K, J, τ₁, as
        :func:`~rocket_sym.numeric.linear_band.band_panels` returns them.

    Returns
    -------
    matplotlib.figure.Figure
    """
    from matplotlib.figure import Figure

    fig = Figure(figsize=(9, 6.4), layout="constrained")
    axes = fig.subplots(2, 2).ravel()
    for ax, (key, panel) in zip(axes, data["panels"].items()):
        ax.axhspan(1 - BAND, 1 + BAND, color="0.9", label=f"±{BAND:.0%}")
        ax.axhline(1.0, color="0.6", linewidth=0.6)
        for i, c in enumerate(CASES):
            ax.plot(panel.values, panel.ratio(c), "o-", markersize=3, color=f"C{i}", label=_NAMES[c])
            if panel.boundary[c] is not None:
                ax.axvline(panel.boundary[c], color=f"C{i}", linestyle=":", linewidth=1.2)
        if key in ("burn_length", "size"):
            ax.set_xscale("log")
        if key == "burn_length":
            from matplotlib.ticker import FixedLocator, NullFormatter, ScalarFormatter

            ax.xaxis.set_major_locator(FixedLocator([0.25, 0.5, 1, 2, 5, 8]))
            ax.xaxis.set_major_formatter(ScalarFormatter())
            ax.xaxis.set_minor_formatter(NullFormatter())
            ax.invert_xaxis()  # from the report's (thrust throughout) outwards
        ax.set_xlabel(panel.label, fontsize=9)
        ax.set_ylabel("linear y/x ÷ fuller y/x", fontsize=9)
        ax.grid(True, which="both", color="0.93")
    axes[0].legend(fontsize=8)
    fig.suptitle(f"{data['rocket']}: where the linear theory stays within {BAND:.0%} of the fuller model",
                 fontsize=10)
    return fig


def write_band_figure(out_dir, fmt: str = "png", data: dict | None = None):
    """Compute (unless ``data`` is given) and write the figure as ``<STEM>.<fmt>``; returns (path, data).

    Parameters
    ----------
    out_dir : path-like
    fmt : str
        ``png``, ``pdf`` or ``svg``.
    data : dict, optional

    Returns
    -------
    (Path, dict)
    """
    from rocket_sym.numeric.linear_band import band_panels
    from rocket_sym.report.figures import DPI, _save
    from rocket_sym.report.output import output_directory

    data = band_panels() if data is None else data
    path = output_directory(out_dir) / f"{STEM}.{fmt}"
    _save(band_figure(data), path, fmt, DPI)
    return path, data
