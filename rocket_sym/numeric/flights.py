"""How a Monte Carlo sample is flown: the linear, rolling and fuller models, and their two planes.

A sample's parameters and disturbances come from :meth:`rocket_sym.numeric.sampling.Model.cases`; each
function of :data:`FLIGHTS` returns the impact angles from the pointing direction, horizontal u and
vertical w, in mils.  The sources are those ``assess`` takes (:func:`rocket_sym.numeric.assessment.total_sources`):
the cross flow and the gust **as they act** (the windowed model of :mod:`rocket_sym.numeric.window`),
the off-axis thrust with roll by the two-plane rolling model.

``linear``: the report's planar model (20)-(22).  It is symmetric under rotation about the flight direction
(a disturbance turned by φ turns the deviation by φ), so the two planes are the same model with their own
disturbances: per sample two cases of the Taylor kernel (:func:`rocket_sym.drift_ratio`) for θ₁ = α_A, the
yaw rate at firing and B (without roll), plus the windowed responses (y/x)_w of the cross flow and the gust
(one unit flight each, shared by the planes: the model is linear in ŵ) and, with a roll rate, the off-axis
thrust's rolled drift per unit B of the two-plane model, B ρ(K, J, τ₁, ω̂) e^{iφ}.  The windowed responses and
ρ are second-order Taylor expansions about the nominal rocket (:class:`Expansion`, in K, J, τ₁ and ℓ_w or ω̂,
with the diagonal second derivatives; a window by its Δτ), because a unit flight costs about 19 µs and a rolled flight about
0.6 ms per case on this machine, against 0.6 µs for a Taylor-kernel case; :func:`expansion_error` compares
them with the exact flights on a run's first samples (``montecarlo`` reports it).

``rolling``: the two-plane model of :mod:`rocket_sym.numeric.rolling` per sample, exactly: one complex
integration gives both planes, (w + i u)/(x − x₁) (the report's plane is the vertical; roll from the
vertical toward the horizontal), with the thrust offset at its roll phase, θ₁ = α_A and the yaw rate at
firing as complex initial conditions and the gyroscopic term σ = I_x/I.  The cross flow and the gust are the
planar windowed flights, exact per sample, added by superposition (exact for σ = 0: without a body-fixed
force roll does not touch them).

``full``: the fuller planar model (:func:`rocket_sym.numeric.full.integrate`): not symmetric under rotation
(gravity acts in the vertical plane, the forces are not linear), so each plane is its own flight: the
vertical one with gravity, the horizontal one without, each with its components of the disturbances, to the
nominal rocket's range X = 36 λ/2π (the target is at a fixed range); 1000 (Δy/X) with Δy from the nominal
rocket's undisturbed flight (its gravity drop, which the sight corrects: a sample's own drop differs and
counts).  The planes are not coupled (the planar model's: an angle's cross-plane effect is of second
order).  The fuller model has no air-velocity forcing and no roll: the cross flow and the gust enter as the
short-window impulses −(40) and −(43) on θ̇₁ along the flow, and with a roll rate the thrust offset is
scaled and turned by the two-plane model's ρ/(y/x)_B at the nominal rocket.

Examples
--------
>>> e = Expansion.fit(lambda x, y: x**2 + 3 * y, (1.0, 2.0))
>>> round(float(e(1.1, 2.0)), 12), round(float(e(1.0, 1.0)), 12)
(7.21, 4.0)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rocket_sym.codegen.formula_modules import burnout_module
from rocket_sym.numeric.dispersion import REFERENCE_LENGTH, metres

__all__ = ["FLIGHTS", "Expansion", "prepare", "expansion_error", "PLANES_NOTE", "RELATIVE_STEP"]

MILS = 1000.0

RELATIVE_STEP = 0.05
"""Step of the expansions' central differences, relative to each nominal value (0.05 for a zero one): about
the spread the samples cover, so the quadratic fits over it rather than at a point."""

PLANES_NOTE = {
    "linear": "the planar linear model is symmetric under rotation about the flight direction: each plane is the "
              "same model with that plane's components of the disturbances (two Taylor-kernel cases per sample)",
    "rolling": "one integration of the two-plane rolling model per sample gives both planes, (w + i u)/(x − x₁); "
               "the cross flow and the gust are added by superposition of the planar windowed flights",
    "full": "the fuller model is not symmetric under rotation (gravity in the vertical plane, nonlinear "
            "forces): two flights per sample, the vertical with gravity and the horizontal without, each with "
            "its components of the disturbances, uncoupled",
}
"""How each model gives the two planes (said in ``montecarlo``'s output)."""


@dataclass(frozen=True)
class Expansion:
    """f(x) ≈ f(c) + Σ f_i (x_i − c_i) + ½ Σ f_ii (x_i − c_i)², from central differences about c.

    Attributes
    ----------
    centre, steps : tuple of float
    value : complex or float
    first, second : tuple
        f_i and f_ii.
    """

    centre: tuple
    steps: tuple
    value: complex
    first: tuple
    second: tuple

    @classmethod
    def fit(cls, f, centre) -> "Expansion":
        """Evaluate ``f`` (vectorised over its arguments) at c and c ± h_i in one call, and fit.

        Parameters
        ----------
        f : callable
            ``f(*arrays) -> array``.
        centre : tuple of float

        Returns
        -------
        Expansion
        """
        c = np.array(centre, float)
        h = np.where(c != 0, RELATIVE_STEP * np.abs(c), RELATIVE_STEP)
        points = [c] + [c + s * h[i] * np.eye(len(c))[i] for i in range(len(c)) for s in (1.0, -1.0)]
        values = np.asarray(f(*np.array(points).T))
        f0, plus, minus = values[0], values[1::2], values[2::2]
        return cls(tuple(c), tuple(h), f0, tuple((plus - minus) / (2 * h)), tuple((plus - 2 * f0 + minus) / h**2))

    def __call__(self, *x):
        """The expansion at ``x`` (arrays, broadcast)."""
        out = self.value
        for xi, c, a, b in zip(x, self.centre, self.first, self.second):
            d = np.asarray(xi) - c
            out = out + d * (a + 0.5 * b * d)
        return out


def _unit_window(K, J, tau1, rise):
    """(y/x)_w at x − x₁ = 36 of ŵ = 1 over a window from τ₁ to τ₁ + ``rise`` (the windowed model, exact)."""
    from rocket_sym.numeric.window import unit_flight

    length = burnout_module().burnout_distance(tau1=tau1, tau_b=tau1 + rise)  # (20): x(τ₁ + Δτ) − x₁
    return np.asarray(unit_flight(K, J, tau1, length, REFERENCE_LENGTH)["y"]) / REFERENCE_LENGTH


def _rise(c: dict, name: str):
    """The window's Δτ, where (20) reaches its length ℓ_w: the cross flow's is fixed by C and λ, not by τ₁."""
    return burnout_module().tau_of_distance(tau1=c["tau1"], ell=c[name]["length"]) - c["tau1"]


def _rolled_per_unit_B(sigma):
    """ρ(K, J, τ₁, ω̂): the two-plane model's (y + iz)/(x − x₁) of B = 1 at roll phase 0."""
    from rocket_sym.numeric.rolling import rolling_drift

    return lambda K, J, tau1, omega_hat: rolling_drift(K, J, 1.0, tau1, omega_hat, inertia_ratio=sigma)


def prepare(model, full_model=None) -> dict:
    """What a model computes once per run, at the nominal rocket.

    Parameters
    ----------
    model : Model
    full_model : FullModel, optional
        For ``"full"`` (default :func:`~rocket_sym.numeric.full_rocket.full_model_of` of the rocket).

    Returns
    -------
    dict
        ``nominal`` (the nominal sample's cases), ``sigma`` (I_x/I), and for ``"linear"`` the expansions
        (``cross_flow``, ``gust``, ``rolled``), for ``"full"`` ``full_model``, ``range``, ``drop`` and
        ``thrust_factor``.
    """
    if model.kind not in FLIGHTS:
        raise KeyError(f"unknown model {model.kind!r}; expected one of {', '.join(FLIGHTS)}")
    nominal = model.cases(np.zeros((model.columns, 1)))
    scalar = {k: float(nominal[k][0]) for k in ("K", "J", "tau1", "omega_hat")}
    rocket = model.rocket
    sigma = rocket.axial_inertia / rocket.transverse_inertia if rocket is not None else 0.0
    out = {"sigma": sigma}
    rolled = model.disturbances["roll_rate"] is not None
    if model.kind == "linear":
        for name in ("cross_flow", "gust"):
            if nominal[name] is not None:
                centre = (scalar["K"], scalar["J"], scalar["tau1"], float(_rise(nominal, name)[0]))
                out[name] = Expansion.fit(_unit_window, centre)
        if rolled:
            out["rolled"] = Expansion.fit(_rolled_per_unit_B(sigma), (scalar["K"], scalar["J"], scalar["tau1"],
                                                                      scalar["omega_hat"]))
    elif model.kind == "full":
        out.update(_prepare_full(model, nominal, scalar, sigma, rolled, full_model))
    return out


def _window_terms(c: dict, responses: dict) -> np.ndarray:
    """(2, n) y/x of the cross flow and the gust as they act, by the generated formulas ``assess`` uses."""
    f = c["formulas"]
    out = np.zeros((2, len(c["tau1"])))
    if c["cross_flow"] is not None:
        out += f.cross_flow_deviation_window(theta_F=c["cross_flow"]["theta_F"], tau1=c["tau1"],
                                             y_over_x_w=responses["cross_flow"]) / MILS
    if c["gust"] is not None:
        v = c["primary"]
        out += f.gust_dispersion_window(y_over_x_w=responses["gust"], M=v["M"], T=v["T"], lambda_=c["lambda_"],
                                        v=c["gust"]["v"]) / MILS
    return out


def _responses(model, c: dict, exact: bool) -> dict:
    """(y/x)_w of each window: the expansions, or (``exact``) the unit flights."""
    out = {}
    for name in ("cross_flow", "gust"):
        if c[name] is not None:
            args = (c["K"], c["J"], c["tau1"], _rise(c, name))
            out[name] = _unit_window(*args) if exact else model.extras[name](*args)
    return out


def _rolled(model, c: dict, exact: bool) -> np.ndarray:
    """(2, n) y/x of the off-axis thrust with roll: B ρ e^{iφ} as (u, w)."""
    args = (c["K"], c["J"], c["tau1"], c["omega_hat"])
    rho = _rolled_per_unit_B(model.extras["sigma"])(*args) if exact else model.extras["rolled"](*args)
    d = c["B"] * rho * np.exp(1j * c["thrust_direction"])  # w + i u
    return np.stack([d.imag, d.real])


def _linear(model, c: dict) -> tuple[np.ndarray, np.ndarray]:
    """The planar linear model: two Taylor-kernel cases per sample, the windows, the rolled off-axis thrust."""
    from rocket_sym.numeric.api import drift_ratio

    rolled = "rolled" in model.extras
    b = np.zeros((2, len(c["B"]))) if rolled else c["B"] * _unit(c["thrust_direction"])
    y = drift_ratio(np.tile(c["K"], 2), np.tile(c["J"], 2), b.ravel(), np.tile(c["tau1"], 2),
                    theta1=c["theta1"].ravel(), thetadot1=c["thetadot1"].ravel(),
                    length=REFERENCE_LENGTH).reshape(2, -1)
    y = y + _window_terms(c, _responses(model, c, exact=False))
    if rolled:
        y = y + _rolled(model, c, exact=False)
    return MILS * y[0], MILS * (y[1] - c["alpha"])


def _rolling(model, c: dict) -> tuple[np.ndarray, np.ndarray]:
    """The two-plane rolling model per sample (one complex integration), the windows added exactly."""
    from rocket_sym.numeric.rolling import rolling_drift

    # The report's plane (real axis) is the vertical; roll turns +y (vertical) toward +z (horizontal).
    d = rolling_drift(c["K"], c["J"], c["B"], c["tau1"], c["omega_hat"], theta1=c["theta1"][1] + 1j * c["theta1"][0],
                      thetadot1=c["thetadot1"][1] + 1j * c["thetadot1"][0], length=REFERENCE_LENGTH,
                      roll_phase=c["thrust_direction"], inertia_ratio=model.extras["sigma"])
    y = np.stack([d.imag, d.real]) + _window_terms(c, _responses(model, c, exact=True))
    return MILS * y[0], MILS * (y[1] - c["alpha"])


def _prepare_full(model, nominal, scalar, sigma, rolled, full_model) -> dict:
    from rocket_sym.numeric.full import PARAMETER_NAMES, integrate
    from rocket_sym.numeric.full_rocket import full_model_of, mach_coverage

    fm = full_model_of(model.rocket)[0] if full_model is None else full_model
    X = metres(float(nominal["lambda_"][0]))
    factor = 1.0 + 0j
    if rolled:  # the fuller model has no roll: the two-plane model's ρ/(y/x)_B at the nominal rocket
        from rocket_sym.numeric.api import drift_ratio

        rho = _rolled_per_unit_B(sigma)(scalar["K"], scalar["J"], scalar["tau1"], scalar["omega_hat"])
        factor = complex(rho) / float(drift_ratio(scalar["K"], scalar["J"], 1.0, scalar["tau1"]))
    p = fm.vector().copy()
    p[PARAMETER_NAMES.index("epsilon")] = 0.0
    flight = integrate(fm, model.primary["V_1"], 0.0, 0.0, end=("range", X), parameters=p[None, :])
    return {"full_model": fm, "range": X, "drop": float(flight.y[0]), "thrust_factor": factor,
            "mach": (float(flight.mach_min[0]), float(flight.mach_max[0])), "mach_notes": mach_coverage(fm, flight)}


_FULL_COLUMNS = ("rho_a", "A", "D", "L", "C_N_alpha", "C_M_alpha", "M", "I", "r_e")


def _full(model, c: dict) -> tuple[np.ndarray, np.ndarray]:
    """The fuller planar model: a vertical flight with gravity and a horizontal one without, per sample."""
    from rocket_sym.numeric.full import PARAMETER_NAMES, integrate

    x = model.extras
    fm, X = x["full_model"], x["range"]
    v = c["primary"]
    n = len(c["tau1"])
    p = np.tile(fm.vector(), (n, 1))
    col = PARAMETER_NAMES.index
    for name in _FULL_COLUMNS:
        p[:, col(name)] = v[name]
    if fm.thrust_curve is None:  # a thrust curve's own thrust is not varied
        p[:, col("T")] = v["T"]
        if fm.eta and model.primary["mu"] > 0:  # η = μ/T, as full_model_of
            p[:, col("eta")] = v["mu"] / v["T"]
    epsilon = v["epsilon"] * abs(x["thrust_factor"]) * _unit(c["thrust_direction"] + np.angle(x["thrust_factor"]))
    rate = (c["thetadot1"] + c["impulse"]) / c["factor"]  # the physical (dθ/dt)₁, rad/s
    out = []
    for plane in (0, 1):
        q = p.copy()
        q[:, col("epsilon")] = epsilon[plane]
        if plane == 0:
            q[:, col("g")] = 0.0  # gravity acts in the vertical plane only
        flight = integrate(fm, v["V_1"], c["theta1"][plane], rate[plane], end=("range", X), parameters=q)
        out.append(np.asarray(flight.y) - (x["drop"] if plane == 1 else 0.0))
    return MILS * out[0] / X, MILS * (out[1] / X - c["alpha"])


def expansion_error(model, variates: np.ndarray) -> dict:
    """Largest difference (mils) between the linear model's expansions and the exact flights, per term.

    Parameters
    ----------
    model : Model
        ``kind == "linear"``.
    variates : numpy.ndarray
        A few samples (each exact rolled flight costs about 0.6 ms).

    Returns
    -------
    dict
        ``{"cross_flow"|"gust"|"rolled": mils}`` of the terms the model has.
    """
    c = model.cases(variates)
    out = {}
    approx, exact = _responses(model, c, False), _responses(model, c, True)
    for name in approx:
        one = {**c, **{k: None for k in ("cross_flow", "gust") if k != name}}
        diff = _window_terms(one, {name: approx[name]}) - _window_terms(one, {name: exact[name]})
        out[name] = float(MILS * np.abs(diff).max())
    if "rolled" in model.extras:
        out["rolled"] = float(MILS * np.abs(_rolled(model, c, False) - _rolled(model, c, True)).max())
    return out


def _unit(angle):
    """(u, w) of the direction at roll angle φ from the vertical towards the horizontal."""
    return np.stack([np.sin(angle), np.cos(angle)])


FLIGHTS = {"linear": _linear, "rolling": _rolling, "full": _full}
"""Model name (``--model``) -> the function flying a chunk of samples: ``f(model, c) -> (u, w)``, with ``model``
the :class:`~rocket_sym.numeric.sampling.Model` and ``c`` its
:meth:`~rocket_sym.numeric.sampling.Model.cases` of the chunk; u, w the impact angles in mils."""
