"""The cross flow and the gust as they act: the windowed model of :mod:`rocket_sym.symbolic.forcing`, flown.

A flight in a cross flow or a gust is two segments of the generated integrator
(:func:`rocket_sym.numeric.advance.advance`): the registered model ``window`` (the planar model with the
air velocity ŵ as a fourth parameter) from launch at rest to the end of the window, x − x₁ = ℓ_w, then the
report's ``planar`` model from the state reached.  Everything is linear in ŵ, so one unit flight (ŵ = 1)
per window serves; the deviation is ŵ times its y/x.  The closed-form pieces (ŵ and ℓ_w of each flow, the
deviations in mils, e_V,w) are the generated formulas of :func:`generated`.

The elasticity e_V,w = 1 + τ₁ (y/x)_w′/(y/x)_w is taken at a fixed window in τ (C, λ, T/M fixed), by a
central difference in τ₁ (relative step :data:`SLOPE_STEP`; with the integrator's 1e-9 the slope is good to
about 1e-5).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rocket_sym.numeric.dispersion import formulas

__all__ = ["generated", "unit_flight", "WindowResponse", "window_response", "planar_at", "SLOPE_STEP"]

SLOPE_STEP = 1e-4
"""Relative step in τ₁ of the central difference for e_V,w."""

STATES = ("y", "ydot", "theta", "thetadot")


def generated():
    """The generated formulas of the windowed flows: those of :data:`rocket_sym.codegen.manifest.FUNCTIONS`
    (``cross_flow_w_hat``, ``cross_flow_window_length``, ``gust_w_hat``, ``gust_window_length``, the deviations
    in mils, ``e_V_window``), in the one generated module of the dispersion formulas."""
    return formulas()


def unit_flight(K, J, tau1, window_length, end) -> dict:
    """The state at x − x₁ = ``end`` after ŵ = 1 from launch (at rest, B = 0) to x − x₁ = ``window_length``.

    Parameters
    ----------
    K, J, tau1, window_length, end : array_like
        Broadcast together; the window may outlast ``end``.

    Returns
    -------
    dict
        ``tau`` and each state at ``end``.
    """
    from rocket_sym.numeric.advance import advance

    K, J, tau1, window_length, end = np.broadcast_arrays(*(np.asarray(v, float) for v in
                                                           (K, J, tau1, window_length, end)))
    inside = advance("window", {"K": K, "J": J, "B": 0.0, "w_hat": 1.0}, tau1,
                     {s: 0.0 for s in STATES}, np.minimum(window_length, end))
    return advance("planar", {"K": K, "J": J, "B": 0.0}, inside["tau"], {s: inside[s] for s in STATES},
                   np.maximum(end - window_length, 0.0))


def planar_at(K, J, B, tau1, theta1, thetadot1, end) -> dict:
    """The report's model from launch (y = ẏ = 0) to x − x₁ = ``end``: ``tau`` and every state.

    Parameters
    ----------
    K, J, B, tau1, theta1, thetadot1, end : array_like

    Returns
    -------
    dict
    """
    from rocket_sym.numeric.advance import advance

    return advance("planar", {"K": K, "J": J, "B": B}, tau1,
                   {"y": 0.0, "ydot": 0.0, "theta": theta1, "thetadot": thetadot1}, end)


@dataclass(frozen=True)
class WindowResponse:
    """The unit-ŵ flight of one window.

    Attributes
    ----------
    window_length : float
        ℓ_w, x − x₁ at the end of the window (units of λ/2π).
    y_over_x : float
        (y/x)_w at x − x₁ = 36.
    slope : float or None
        d(y/x)_w/dτ₁ at a fixed window in τ (cross flow only).
    at_burnout : dict or None
        ``{"y_over_x", "flight_path_angle"}`` of the unit flight at burnout, and with the slope
        ``{"y_over_x_slope", "flight_path_angle_slope"}`` (t_b fixed, so ℓ_b moves with τ₁).
    """

    window_length: float
    y_over_x: float
    slope: float | None
    at_burnout: dict | None


def window_response(K, J, tau1, window_of_tau1, length, burnout_of_tau1=None, slope=False) -> WindowResponse:
    """(y/x)_w at ``length``, its slope in τ₁ and the burnout values, for one window.

    Parameters
    ----------
    K, J, tau1 : float
    window_of_tau1 : callable
        ℓ_w as a function of τ₁ (at a fixed window in τ for the cross flow; constant for the gust).
    length : float
        x − x₁ of the report's value (36).
    burnout_of_tau1 : callable, optional
        ℓ_b as a function of τ₁ (t_b fixed): adds y/x and the flight-path angle there.
    slope : bool
        Also the slopes in τ₁ (central differences, :data:`SLOPE_STEP`).

    Returns
    -------
    WindowResponse
    """
    from rocket_sym.numeric.budget import generated as burnout_formulas

    h = SLOPE_STEP * tau1
    tau1s = [tau1, tau1 - h, tau1 + h] if slope else [tau1]
    cases = [(t, length) for t in tau1s]
    if burnout_of_tau1 is not None:
        cases += [(t, burnout_of_tau1(t)) for t in tau1s]
    t1, ends = (np.array(c, float) for c in zip(*cases))
    end = unit_flight(K, J, t1, np.array([window_of_tau1(t) for t in t1]), ends)
    y_over_x = np.asarray(end["y"]) / ends
    gamma = np.asarray(burnout_formulas().flight_path_angle(ydot=end["ydot"], tau=end["tau"]), float)
    n = len(tau1s)

    def diff(values, i):
        return float((values[i + 2] - values[i + 1]) / (2 * h)) if slope else None

    at_burnout = None
    if burnout_of_tau1 is not None:
        at_burnout = {"y_over_x": float(y_over_x[n]), "flight_path_angle": float(gamma[n]),
                      "y_over_x_slope": diff(y_over_x, n), "flight_path_angle_slope": diff(gamma, n)}
    return WindowResponse(float(window_of_tau1(tau1)), float(y_over_x[0]), diff(y_over_x, 0), at_burnout)

