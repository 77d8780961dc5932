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

from rocket_sym.codegen.numpy_module import Formula, cached_numpy_module

__all__ = ["generated", "unit_flight", "WindowResponse", "window_response", "planar_at", "SLOPE_STEP"]

SLOPE_STEP = 1e-4
"""Relative step in τ₁ of the central difference for e_V,w."""

STATES = ("y", "ydot", "theta", "thetadot")


def _build():
    import sympy as sp

    from rocket_sym.symbolic.forcing import derive_forcing, window_formulas
    from rocket_sym.symbolic.quantities import latex

    out = []
    for name, rhs in window_formulas().items():
        out.append(Formula(name, tuple(sorted(rhs.free_symbols, key=str)), rhs, f"{name} (rocket_sym.symbolic.forcing).",
                           latex(rhs)))
    e_V = derive_forcing()["e_V_window"].equation
    out.append(Formula("e_V_window", tuple(sorted(e_V.rhs.free_symbols, key=str)), e_V.rhs,
                       "Elasticity of the windowed cross-flow deviation with the launching speed.", latex(e_V)))
    if not all(isinstance(f.expr, sp.Expr) for f in out):
        raise ArithmeticError("window formulas are not expressions")
    return out


def generated():
    """The generated NumPy module: ``cross_flow_w_hat``, ``cross_flow_window_length``, ``gust_w_hat``,
    ``gust_window_length``, ``cross_flow_deviation_window``, ``cross_flow_dispersion_window``,
    ``gust_dispersion_window``, ``e_V_window`` (arguments named after the report's symbols, SI)."""
    return cached_numpy_module("window", _build, extra_files=[__file__],
                               expected=("cross_flow_w_hat", "gust_window_length", "e_V_window"))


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


def _difference(window: float, report: float) -> float:
    """(window − report)/report in percent."""
    return 100.0 * (window / report - 1.0) if report else float("nan")


def window_estimates(rocket, p, drift, report_mils: dict, length: float, burn=None) -> tuple[list, dict, list]:
    """The cross flow and the gust as they act, as error records beside (41)-(43).

    Parameters
    ----------
    rocket : Rocket
    p : Parameters
    drift : DriftRatios
        For the report's own values (its ``yaw_rate`` case).
    report_mils : dict
        ``{id: mils}`` of the report's records (``cross_flow_deviation``, ``cross_flow_dispersion``,
        ``gust_dispersion``) for the difference.
    length : float
        x − x₁ of the report's value (36).
    burn : Burnout, optional

    Returns
    -------
    records : list of ErrorEstimate
        ``cross_flow_deviation_window``, ``cross_flow_dispersion_window``, ``gust_dispersion_window`` as given.
    at_burnout : dict
        ``{id: {"y_over_x": mils, "flight_path_angle": mils}}``.
    warnings : list of str
    """
    from rocket_sym.numeric.assessment import ErrorEstimate

    d, g = rocket.disturbances, generated()
    records, at_burnout, warnings = [], {}, []
    burnout_of_tau1 = None
    if burn is not None:
        def burnout_of_tau1(tau1, rise=burn.tau_b - p.tau1):  # τ_b − τ₁ = k^(1/4) t_b: fixed as V₁ varies
            return ((tau1 + rise) ** 2 - tau1**2) / 2
    if d.cross_flow_angle is not None and d.cross_flow_distance is not None:
        C, lam = d.cross_flow_distance, p.lambda_m
        w_hat = float(g.cross_flow_w_hat(theta_F=d.cross_flow_angle, tau1=p.tau1))

        def ell_C(tau1):
            return float(g.cross_flow_window_length(C=C, lambda_=lam, tau1=tau1))

        r = window_response(p.K, p.J, p.tau1, ell_C, length, burnout_of_tau1, slope=True)
        dev = float(g.cross_flow_deviation_window(theta_F=d.cross_flow_angle, tau1=p.tau1, y_over_x_w=r.y_over_x))
        report = report_mils.get("cross_flow_deviation")
        inputs = {"theta_F": d.cross_flow_angle, "C": C, "lambda_": lam, "tau1": p.tau1, "w_hat": w_hat,
                  "window_length": r.window_length, "y_over_x_w": r.y_over_x,
                  "direction": "against the flow" if dev < 0 else "with the flow",
                  "report_mils": report, "difference_percent": _difference(abs(dev), report)}
        records.append(ErrorEstimate("cross_flow_deviation_window", "cross flow as it acts (sight correction), "
                                     "beside (41)", "deviation", abs(dev), "cross_flow_deviation_window", inputs))
        if burn is not None:
            at_burnout["cross_flow_deviation_window"] = {
                key: abs(float(g.cross_flow_deviation_window(theta_F=d.cross_flow_angle, tau1=p.tau1,
                                                             y_over_x_w=r.at_burnout[key])))
                for key in ("y_over_x", "flight_path_angle")}
        if d.launch_speed_variation is not None:
            e_V = float(g.e_V_window(tau1=p.tau1, y_over_x_w=r.y_over_x, dy_over_x_w_dtau1=r.slope))
            m = abs(float(g.cross_flow_dispersion_window(theta_F=d.cross_flow_angle, tau1=p.tau1, y_over_x_w=r.y_over_x,
                                                         e_V_w=e_V, dV1_over_V1=d.launch_speed_variation)))
            report = report_mils.get("cross_flow_dispersion")
            inputs = {**inputs, "dV1_over_V1": d.launch_speed_variation, "e_V_w": e_V,
                      "report_e_V": 1.0, "report_mils": report, "difference_percent": _difference(m, report),
                      "report_under_estimates": e_V > 1}
            title = "cross flow dispersion as it acts (e_V from the same model), beside (42)"
            if e_V > 1:
                title += f" — (42)'s e_V = 1 UNDER-ESTIMATES: e_V = {e_V:.3g}"
                warnings.append(f"cross flow: the dispersion slope from the windowed model is e_V = {e_V:.3g} > 1, "
                                "so the report's 'safer assumption' e_V = 1 in (42) under-estimates the dispersion "
                                f"by a factor {e_V:.3g}")
            records.append(ErrorEstimate("cross_flow_dispersion_window", title, "dispersion", m,
                                         "cross_flow_dispersion_window", inputs))
            if burn is not None:
                at_burnout["cross_flow_dispersion_window"] = {key: abs(float(g.cross_flow_dispersion_window(
                    theta_F=d.cross_flow_angle, tau1=p.tau1, y_over_x_w=r.at_burnout[key],
                    e_V_w=float(g.e_V_window(tau1=p.tau1, y_over_x_w=r.at_burnout[key],
                                             dy_over_x_w_dtau1=r.at_burnout[f"{key}_slope"])),
                    dV1_over_V1=d.launch_speed_variation))) for key in ("y_over_x", "flight_path_angle")}
    if d.gust_speed is not None and d.gust_length is not None:
        ell = float(g.gust_window_length(G=d.gust_length, lambda_=p.lambda_m))
        r = window_response(p.K, p.J, p.tau1, lambda tau1: ell, length, burnout_of_tau1)
        args = {"M": rocket.mass, "T": rocket.thrust, "lambda_": p.lambda_m, "v": d.gust_speed}
        m = float(g.gust_dispersion_window(y_over_x_w=r.y_over_x, **args))
        report = report_mils.get("gust_dispersion")
        inputs = {**args, "G": d.gust_length, "w_hat": float(g.gust_w_hat(**args)), "window_length": ell,
                  "y_over_x_w": r.y_over_x, "direction": "against the gust" if m < 0 else "with the gust",
                  "report_mils": report, "difference_percent": _difference(abs(m), report)}
        records.append(ErrorEstimate("gust_dispersion_window", "atmospheric gust as it acts, beside (43)",
                                     "dispersion", abs(m), "gust_dispersion_window", inputs))
        if burn is not None:
            at_burnout["gust_dispersion_window"] = {
                key: abs(float(g.gust_dispersion_window(y_over_x_w=r.at_burnout[key], **args)))
                for key in ("y_over_x", "flight_path_angle")}
    return records, at_burnout, warnings
