"""The rolling rocket's drift in two planes: its Taylor kernel, and the generated RK8 of the ``"rolling"`` model.

:func:`rolling_drift` returns the complex drift (y + i z)/(x − x₁) of the two-plane equations of
:mod:`rocket_sym.symbolic.rolling` (the report's plane is the real axis), integrated by the rolling
model's Taylor kernel (:mod:`rocket_sym.codegen.taylor_rolling`: the recurrence derived from the model's
linear form, structure-of-arrays C, or generated NumPy without a compiler, :mod:`rocket_sym.numeric.taylor`);
:func:`rk8_rolling_drift` is the same by the generator's RK8 ``advance`` (:mod:`rocket_sym.numeric.advance`),
the independent second integrator of the tests; :func:`rolling_trajectory` samples one flight (RK8).

Conventions (``docs/rolling.md``): roll Ω > 0 turns the body from +y toward +z; the thrust offset's
direction is φ = ``roll_phase`` + ∫ω̂ dτ (ω̂ = ``roll_rate`` + ``roll_acceleration`` (τ − τ₁)); at φ = 0
the thrust moment is the report's B toward +y.  ``theta1`` and ``thetadot1`` are the complex initial yaw
angle and rate in the inertial frame (real: in the report's plane); ``trim`` is the complex trim angle
δ_t + i δ_q fixed in the body, measured from the thrust offset's direction (imaginary part 90° ahead in
roll).  ``roll_rate`` is per unit τ (ω̂ = Ω k^(−1/4)), ``roll_acceleration`` per unit τ² (Ω̇ k^(−1/2)).

Examples
--------
>>> from rocket_sym.numeric.api import drift_ratio, rk8_drift_ratio
>>> d = rolling_drift(K=0.05, J=0.0, B=1.0, tau1=1.0, roll_rate=0.0)
>>> abs(d - drift_ratio(K=0.05, J=0.0, B=1.0, tau1=1.0)) < 1e-13  # the planar Taylor kernel, same steps
True
>>> abs(rk8_rolling_drift(K=0.05, J=0.0, B=1.0, tau1=1.0, roll_rate=0.0) - rk8_drift_ratio(K=0.05, J=0.0, B=1.0,
...     tau1=1.0)) < 1e-12  # the two RK8s, the same steps at zero roll
True
>>> round(abs(rolling_drift(K=0.05, J=0.0, B=1.0, tau1=1.0, roll_rate=20.0)), 4)
0.0145
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rocket_sym.codegen.formula_modules import burnout_module
from rocket_sym.errors import InputError
from rocket_sym.notation import CASE
from rocket_sym.numeric import taylor
from rocket_sym.numeric.advance import advance, check_bounds, real_array, sample

__all__ = ["rolling_drift", "rk8_rolling_drift", "rolling_trajectory", "RollingTrajectory", "ROLL_RATE_MAX",
           "MODEL"]

MODEL = "rolling"
"""The registration of :mod:`rocket_sym.symbolic.rolling` in :data:`rocket_sym.codegen.models.MODELS`."""

ROLL_RATE_MAX = 50.0
"""Largest |ω̂| anywhere in the flight: the Taylor kernel's step rule holds 1e-9 up to it (its steps shrink
with the roll and nutation rates: :mod:`rocket_sym.codegen.taylor_rolling`; the RK8's step count adds the
roll phase: :mod:`rocket_sym.codegen.rolling`)."""

ROLL_PHASE_MAX = 1e6
"""Largest |φ₁|, rad: beyond it a float's rounding of the phase exceeds 1e-10 rad (give it modulo 2π)."""

_STATES = ("y", "ydot", "theta", "thetadot", "y_im", "ydot_im", "theta_im", "thetadot_im", "phi", "omega_hat")
_REAL = ("K", "J", "B", "tau1", "roll_rate", "length", "roll_phase", "roll_acceleration", "inertia_ratio")
_COMPLEX = ("theta1", "thetadot1", "trim")


def _complex_array(name, value):
    try:
        array = np.asarray(value, dtype=complex)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be a (complex) number or an array of them, got {value!r}") from None
    bad = ~np.isfinite(array)
    if bad.any():
        raise InputError(f"{name} must be finite, got {complex(array[bad].flat[0])!r}")
    return array


def _validate(values: dict) -> dict:
    arrays = {}
    for name in _REAL:
        arrays[name] = real_array(name, values[name])
    for name in _COMPLEX:
        arrays[name] = _complex_array(name, values[name])
    tau1 = CASE["tau1"]  # the planar model's accepted range (rocket_sym.notation), where 1e-9 is established
    bad = (arrays["tau1"] < tau1.low) | (arrays["tau1"] > tau1.high)
    if bad.any():
        raise InputError(f"tau1 must be >= {tau1.low:g} and <= {tau1.high:g}: {tau1.why_high}, "
                         f"got {float(arrays['tau1'][bad].flat[0])!r}")
    bad = arrays["length"] <= 0
    if bad.any():
        raise InputError(f"length must be > 0 (the distance x - x1 flown), got "
                         f"{float(arrays['length'][bad].flat[0])!r}")
    check_bounds(MODEL, {"K": arrays["K"], "J": arrays["J"], "sigma": arrays["inertia_ratio"]},
                 labels={"sigma": "inertia_ratio"})
    try:
        shape = np.broadcast_shapes(*(a.shape for a in arrays.values()))
    except ValueError:
        shapes = ", ".join(f"{n}: {a.shape}" for n, a in arrays.items() if a.shape)
        raise InputError(f"the shapes of the arguments do not broadcast together ({shapes})") from None
    arrays = {n: np.broadcast_to(a, shape) for n, a in arrays.items()}
    tau_end = burnout_module().tau_of_distance(tau1=arrays["tau1"], ell=arrays["length"])  # (20)
    with np.errstate(over="ignore"):  # an overflow to inf is refused just below
        end_rate = arrays["roll_rate"] + arrays["roll_acceleration"] * (tau_end - arrays["tau1"])
    for name, rate in (("roll_rate", arrays["roll_rate"]), ("roll_acceleration", end_rate)):
        bad = np.abs(rate) > ROLL_RATE_MAX
        if bad.any():
            what = "" if name == "roll_rate" else " (the roll rate it reaches at the end of the flight)"
            raise InputError(f"{name}: |roll rate| must be <= {ROLL_RATE_MAX:g} per unit τ{what}, where the "
                             f"integrator's 1e-9 is established; got {float(np.abs(rate)[bad].flat[0])!r}")
    bad = np.abs(arrays["roll_phase"]) > ROLL_PHASE_MAX
    if bad.any():
        raise InputError(f"roll_phase must be within ±{ROLL_PHASE_MAX:g} rad (a direction: give it modulo 2π; "
                         f"beyond, its rounding exceeds 1e-10 rad), got {float(arrays['roll_phase'][bad].flat[0])!r}")
    arrays["shape"] = shape
    return arrays


def _refuse_non_finite(values, a) -> None:
    """An overflow (e.g. trim = 1e308) gives inf or NaN: refuse it, naming the disturbances to scale."""
    if not np.all(np.isfinite(np.asarray(values))):
        raise InputError("the rolling model's result is not finite (it overflowed floating point) for B = "
                         f"{_first(a['B'])!r}, theta1 = {_first(a['theta1'])!r}, thetadot1 = "
                         f"{_first(a['thetadot1'])!r}, trim = {_first(a['trim'])!r}; scale B, theta1, thetadot1 "
                         "and trim down (the motion is linear in them)")


def _first(array):
    value = np.asarray(array).flat[int(np.argmax(np.abs(np.asarray(array)).ravel()))]
    return complex(value) if np.iscomplexobj(value) and value.imag else float(np.real(value))


def _start(a):
    parameters = {"K": a["K"], "J": a["J"], "B": a["B"], "a_Omega": a["roll_acceleration"],
                  "sigma": a["inertia_ratio"], "delta_t": a["trim"].real, "delta_q": a["trim"].imag}
    state = dict.fromkeys(_STATES, 0.0)
    state.update(theta=a["theta1"].real, theta_im=a["theta1"].imag, thetadot=a["thetadot1"].real,
                 thetadot_im=a["thetadot1"].imag, phi=a["roll_phase"], omega_hat=a["roll_rate"])
    return parameters, state


def rolling_drift(K, J, B, tau1, roll_rate, theta1=0.0, thetadot1=0.0, length=36.0, roll_phase=0.0,
                  roll_acceleration=0.0, inertia_ratio=0.0, trim=0.0):
    """Complex lateral drift (y + i z)/(x − x₁) of the rolling rocket at ``x − x₁ = length``.

    Integrated by the rolling model's Taylor kernel (order 32, steps equal in ξ = x + blend τ, the blend
    growing with the roll and nutation rates: :mod:`rocket_sym.codegen.taylor_rolling`): within 1.4e-11
    of SciPy's DOP853 at rtol 1e-13 over the accepted range, relative to the largest unit response of the
    flight (``docs/rolling.md``).

    Parameters
    ----------
    K, J, B : array_like
        (17), (18), (19); B is the thrust moment, fixed in the body.
    tau1 : array_like
        Launch time (24), 0.1 to 10 (the planar model's range, where the accuracy is established).
    roll_rate : array_like
        ω̂₁ = Ω₁ k^(−1/4) at launch, per unit τ; |ω̂| <= :data:`ROLL_RATE_MAX` over the flight.
    theta1, thetadot1 : array_like, complex allowed
        Initial yaw angle and rate (25) in the inertial frame; real values lie in the report's plane.
    length : array_like
        x − x₁ in units of λ/2π, > 0 (default 36).
    roll_phase : array_like
        φ₁, the thrust offset's direction at launch, radians from +y toward +z.
    roll_acceleration : array_like
        â = Ω̇ k^(−1/2), per unit τ².
    inertia_ratio : array_like
        σ = I_x/I in [0, 2] (the gyroscopic term).
    trim : array_like, complex allowed
        Body-fixed trim angle δ_t + i δ_q, radians, from the thrust offset's direction.

    Returns
    -------
    complex or numpy.ndarray of complex
        (y + i z)/(x − x₁), of the broadcast shape of the inputs.

    Raises
    ------
    InputError
        Naming the argument: not a number, not finite, tau1 outside [0.1, 10], length <= 0, too long a
        flight, K, J or inertia_ratio outside [0, 2], a roll rate beyond :data:`ROLL_RATE_MAX`, shapes that
        do not broadcast.

    Examples
    --------
    >>> d = rolling_drift(K=0.05, J=0.0, B=1.0, tau1=1.0, roll_rate=10.0, roll_phase=[0.0, 1.0])
    >>> bool(np.allclose(abs(d[1]), abs(d[0]), rtol=1e-9))  # the phase turns the drift, not its size
    True
    """
    a = _validate(dict(K=K, J=J, B=B, tau1=tau1, roll_rate=roll_rate, theta1=theta1, thetadot1=thetadot1,
                       length=length, roll_phase=roll_phase, roll_acceleration=roll_acceleration,
                       inertia_ratio=inertia_ratio, trim=trim))
    columns = _kernel_inputs(a)
    k = taylor.kernel(family="rolling")
    try:
        out = taylor.evaluate(k, columns, n=int(np.prod(a["shape"], dtype=np.int64)), kind="rolling_drift")
    except taylor.TooLong as err:
        length = float(np.ravel(a["length"])[err.index])
        raise InputError(f"length = {length!r} is too long a flight: it needs more than the limit of "
                         f"{k.max_steps} integration steps (their number grows with the roll rate)") from None
    result = (out[0] + 1j * out[1]).reshape(a["shape"])
    _refuse_non_finite(result, a)
    return complex(result) if np.ndim(result) == 0 else result


def _kernel_inputs(a) -> list:
    """The validated arguments as the rolling Taylor kernel reads them (``ROLLING_INPUTS``: 1-D float64)."""
    values = {"K": a["K"], "J": a["J"], "B": a["B"], "tau1": a["tau1"], "roll_rate": a["roll_rate"],
              "theta1": a["theta1"].real, "theta1_im": a["theta1"].imag, "thetadot1": a["thetadot1"].real,
              "thetadot1_im": a["thetadot1"].imag, "length": a["length"], "roll_phase": a["roll_phase"],
              "a_Omega": a["roll_acceleration"], "sigma": a["inertia_ratio"], "delta_t": a["trim"].real,
              "delta_q": a["trim"].imag}
    return [np.ascontiguousarray(np.reshape(values[n], -1), dtype=np.float64) for n in KERNEL_INPUTS]


KERNEL_INPUTS = ("K", "J", "B", "tau1", "roll_rate", "theta1", "theta1_im", "thetadot1", "thetadot1_im",
                 "length", "roll_phase", "a_Omega", "sigma", "delta_t", "delta_q")
"""The rolling kernel's inputs in order (``rocket_sym.codegen.taylor_rolling.ROLLING_INPUTS``, checked by
the tests: this module imports no code generator)."""


def rk8_rolling_drift(K, J, B, tau1, roll_rate, theta1=0.0, thetadot1=0.0, length=36.0, roll_phase=0.0,
                      roll_acceleration=0.0, inertia_ratio=0.0, trim=0.0):
    """:func:`rolling_drift` by the generated RK8 of the ``"rolling"`` model (the previous integrator).

    The independent second integrator of the tests (a different method, variable and step grid, on the
    model's own right-hand side, not its linear form); the same inputs, checks and result.

    Parameters
    ----------
    K, J, B, tau1, roll_rate, theta1, thetadot1, length, roll_phase, roll_acceleration, inertia_ratio, trim
        As for :func:`rolling_drift`.

    Returns
    -------
    complex or numpy.ndarray of complex

    Examples
    --------
    >>> d = rk8_rolling_drift(K=0.05, J=0.0, B=1.0, tau1=1.0, roll_rate=20.0)
    >>> bool(abs(d - rolling_drift(K=0.05, J=0.0, B=1.0, tau1=1.0, roll_rate=20.0)) < 1e-9 * abs(d))
    True
    """
    a = _validate(dict(K=K, J=J, B=B, tau1=tau1, roll_rate=roll_rate, theta1=theta1, thetadot1=thetadot1,
                       length=length, roll_phase=roll_phase, roll_acceleration=roll_acceleration,
                       inertia_ratio=inertia_ratio, trim=trim))
    parameters, state = _start(a)
    end = advance(MODEL, parameters, a["tau1"], state, a["length"])
    result = (np.asarray(end["y"]) + 1j * np.asarray(end["y_im"])) / a["length"]
    _refuse_non_finite(result, a)
    return complex(result) if np.ndim(result) == 0 else result


@dataclass(frozen=True)
class RollingTrajectory:
    """One flight of the rolling rocket, sampled.

    Attributes
    ----------
    distance, x, tau : numpy.ndarray
        x − x₁, x = τ²/2 (20), τ.
    theta, theta_z, y, z : numpy.ndarray
        Yaw angles toward +y and +z (radians) and lateral displacements (units of λ/2π).
    y_over_x, z_over_x : numpy.ndarray
        y/(x − x₁), z/(x − x₁) (0 at launch).
    phi, roll_rate : numpy.ndarray
        Roll angle φ and ω̂ along the flight.
    angle_of_attack : numpy.ndarray
        |α| = |θ̃ − ζ′/τ|, radians (the linearised forces need it small).
    final : complex
        (y + i z)/(x − x₁) at the end (what :func:`rolling_drift` returns).
    """

    distance: np.ndarray
    x: np.ndarray
    tau: np.ndarray
    theta: np.ndarray
    theta_z: np.ndarray
    y: np.ndarray
    z: np.ndarray
    y_over_x: np.ndarray
    z_over_x: np.ndarray
    phi: np.ndarray
    roll_rate: np.ndarray
    angle_of_attack: np.ndarray
    final: complex


def rolling_trajectory(K, J, B, tau1, roll_rate, theta1=0.0, thetadot1=0.0, length=36.0, roll_phase=0.0,
                       roll_acceleration=0.0, inertia_ratio=0.0, trim=0.0, points=361) -> RollingTrajectory:
    """One flight of :func:`rolling_drift`'s model at ``points`` samples (scalar arguments).

    Parameters
    ----------
    K, J, B, tau1, roll_rate, theta1, thetadot1, length, roll_phase, roll_acceleration, inertia_ratio, trim
        As for :func:`rolling_drift`, scalars.
    points : int
        Samples, >= 2.

    Returns
    -------
    RollingTrajectory

    Examples
    --------
    >>> t = rolling_trajectory(0.05, 0.0, 1.0, 1.0, roll_rate=5.0, points=5)
    >>> bool(abs(t.final - rolling_drift(0.05, 0.0, 1.0, 1.0, 5.0)) < 1e-9), float(t.distance[-1])
    (True, 36.0)
    """
    a = _validate(dict(K=K, J=J, B=B, tau1=tau1, roll_rate=roll_rate, theta1=theta1, thetadot1=thetadot1,
                       length=length, roll_phase=roll_phase, roll_acceleration=roll_acceleration,
                       inertia_ratio=inertia_ratio, trim=trim))
    if a["shape"] != ():
        raise InputError(f"rolling_trajectory takes one case (scalar arguments), got shape {a['shape']}")
    parameters, state = _start(a)
    s = sample(MODEL, {k: float(v) for k, v in parameters.items()}, float(a["tau1"]),
               {k: float(v) for k, v in state.items()}, float(a["length"]), points=points)
    distance = s["distance"].copy()
    distance[0], distance[-1] = 0.0, float(a["length"])
    with np.errstate(divide="ignore", invalid="ignore"):
        safe = np.where(distance > 0, distance, 1.0)
        y_over_x = np.where(distance > 0, s["y"] / safe, 0.0)
        z_over_x = np.where(distance > 0, s["y_im"] / safe, 0.0)
    alpha = np.abs(s["theta"] + 1j * s["theta_im"] - (s["ydot"] + 1j * s["ydot_im"]) / s["tau"])
    _refuse_non_finite([s[k] for k in ("theta", "theta_im", "y", "y_im")], a)
    final = complex((s["y"][-1] + 1j * s["y_im"][-1]) / float(a["length"]))
    return RollingTrajectory(distance, s["x"], s["tau"], s["theta"], s["theta_im"], s["y"], s["y_im"], y_over_x,
                             z_over_x, s["phi"], s["omega_hat"], alpha, final)
