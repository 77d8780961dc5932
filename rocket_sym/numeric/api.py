"""The batch API: drift ratio y/(x - x1), whole trajectories and sensitivities of equations (20)-(22).

All three take the report's dimensionless case: the parameters ``K`` (17), ``J`` (18), ``B`` (19),
the launch time ``tau1`` (24), the initial yaw angle ``theta1`` and yaw rate ``thetadot1`` (25), with
``y1 = ydot1 = 0`` (the report's choice of axes), and the distance flown ``length`` = ``x - x1`` in
units of ``lambda / 2 pi`` (the report's tables use 36, 5.73 yaw wavelengths).

Examples
--------
>>> import numpy as np
>>> from rocket_sym.numeric.api import drift_ratio
>>> np.round(drift_ratio(K=0.0, J=0.0, B=0.0, tau1=[0.5, 1.0], theta1=1.0), 3)  # Table 1
array([0.593, 0.324])
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from functools import cache

import numpy as np

from rocket_sym.errors import InputError
from rocket_sym.notation import CASE, CASE_INPUTS
from rocket_sym.numeric import integrator as rk
from rocket_sym.numeric import taylor
from rocket_sym.numeric.advance import check_bounds, real_arrays, sample, step_groups
from rocket_sym.numeric.batch import evaluate
from rocket_sym.numeric.input_limits import MAX_POINTS

__all__ = ["drift_ratio", "trajectory", "sensitivities", "Trajectory", "Sensitivities", "Case",
           "rk8_drift_ratio", "rk8_sensitivities"]

_ARGUMENTS = rk.CASE_INPUTS


@dataclass(frozen=True)
class Case:
    """Validated, broadcast inputs: one float array per argument, all of ``shape`` (read-only views)."""

    K: np.ndarray
    J: np.ndarray
    B: np.ndarray
    tau1: np.ndarray
    theta1: np.ndarray
    thetadot1: np.ndarray
    length: np.ndarray
    shape: tuple

    def columns(self, index=None):
        """The seven inputs as contiguous 1-D float arrays (all cases, or those selected by ``index``)."""
        arrays = [getattr(self, n).reshape(-1) for n in _ARGUMENTS]
        return arrays if index is None else [a[index] for a in arrays]

    def kernel_inputs(self):
        """The seven inputs for the Taylor kernel: a value shared by every case as one element (the
        kernel reads it with stride 0), else a contiguous 1-D array of all cases (copied only when the
        caller's array was not already one)."""
        n = math.prod(self.shape)
        out = []
        for name in _ARGUMENTS:
            a = getattr(self, name)
            if n > 1 and a.size and not any(a.strides):
                out.append(np.ascontiguousarray(a.reshape(-1)[:1]))
            else:
                out.append(np.ascontiguousarray(a).reshape(-1))
        return out


def validate(K, J, B, tau1, theta1=0.0, thetadot1=0.0, length=36.0) -> Case:
    """Check and broadcast the inputs of :func:`drift_ratio`.

    Parameters
    ----------
    K, J, B, tau1, theta1, thetadot1, length : array_like
        See :func:`drift_ratio`.

    Returns
    -------
    Case
        Float arrays of the common shape.

    Raises
    ------
    InputError
        Naming the argument: not real, not finite, ``length <= 0``, ``K`` or ``J`` outside ``[0, 2]``,
        ``tau1`` outside ``[0.1, 10]`` (the bounds of :mod:`rocket_sym.notation`), shapes that do not broadcast.

    Examples
    --------
    >>> validate(0, 0, 0, [1.0, 2.0]).shape
    (2,)
    >>> validate(0, 0, 0, -1.0)
    Traceback (most recent call last):
    ...
    rocket_sym.errors.InputError: tau1 must be > 0 (the launch time of (24)), got -1.0
    """
    values = dict(zip(_ARGUMENTS, (K, J, B, tau1, theta1, thetadot1, length)))
    arrays, extremes = real_arrays(values)  # every min and max in a few NumPy calls
    for c in CASE_INPUTS:  # tau1 > 0, length > 0 (rocket_sym.notation)
        a = arrays[c.name]
        if c.positive and a.size and extremes[c.name][0] <= 0:  # the mask only to name the value
            bad = a <= 0
            raise InputError(f"{c.name} must be > 0 ({c.why_positive}), got {float(a[bad].flat[0])!r}")
    check_bounds(rk.MODEL, arrays, extremes)  # K and J in [0, 2] (the planar registration's, from rocket_sym.notation)
    tau1_range = CASE["tau1"]  # where the step rule's accuracy is established
    low, high = extremes.get("tau1", (tau1_range.low, tau1_range.high))
    if low < tau1_range.low or high > tau1_range.high:
        for bad in (arrays["tau1"] < tau1_range.low, arrays["tau1"] > tau1_range.high):
            if bad.any():
                raise InputError(f"tau1 must be >= {tau1_range.low:g} and <= {tau1_range.high:g}: "
                                 f"{tau1_range.why_low}, got {float(arrays['tau1'][bad].flat[0])!r}")
    try:
        shape = np.broadcast_shapes(*(a.shape for a in arrays.values()))
    except ValueError:
        shapes = ", ".join(f"{n}: {a.shape}" for n, a in arrays.items() if a.shape)
        raise InputError(f"the shapes of the arguments do not broadcast together ({shapes})") from None
    # Read-only views: broadcasting copies nothing (the Taylor kernel reads a shared value with stride 0).
    broadcast = {n: a if a.shape == shape else np.broadcast_to(a, shape) for n, a in arrays.items()}
    return Case(**broadcast, shape=shape)


def _groups(case: Case):
    """Groups of cases sharing a step count (:func:`rocket_sym.numeric.advance.step_groups`)."""
    return step_groups(rk.MODEL, case.tau1.ravel(), case.length.ravel(), distance_name="length")


def drift_ratio(K, J, B, tau1, theta1=0.0, thetadot1=0.0, length=36.0):
    """Lateral drift as a fraction of range, ``y / (x - x1)`` at ``x - x1 = length``.

    Integrates (21)-(22) from ``tau = tau1`` (``y = ydot = 0``, ``theta = theta1``,
    ``thetadot = thetadot1``) to ``tau_end = sqrt(tau1**2 + 2 length)`` (from (20)) with the generated
    Taylor-series kernel (:mod:`rocket_sym.numeric.taylor`, order 32, one step per 5 units of the
    blended variable): relative error within 3.3e-11 over the accepted range (tau1 0.1 to 10, K and J
    0 to 2, up to 100 yaw cycles); where disturbances cancel, within 1e-9 of the size of their separate
    effects (``docs/numerics.md``).  Batches from ``taylor.PARALLEL_MIN_CASES`` cases use every CPU.

    Parameters
    ----------
    K : array_like
        Coupling parameter (17).
    J : array_like
        Jet damping parameter (18).
    B : array_like
        Thrust moment bias parameter (19).
    tau1 : array_like
        Dimensionless launch time (24), 0.1 to 10 (where the integrator's accuracy is established).
    theta1 : array_like, optional
        Initial yaw angle, radians.
    thetadot1 : array_like, optional
        Initial dimensionless yaw rate (25).
    length : array_like, optional
        Distance flown ``x - x1`` in units of ``lambda / 2 pi``, > 0 (default 36, 5.73 wavelengths).

    Returns
    -------
    numpy.ndarray or float
        ``y / (x - x1)``, of the broadcast shape of the inputs (a float for scalar inputs).

    Raises
    ------
    InputError
        For non-finite values, ``tau1`` outside ``[0.1, 10]``, ``K`` or ``J`` outside ``[0, 2]``,
        ``length <= 0``, too long a flight or shapes that do not broadcast.

    Examples
    --------
    >>> round(drift_ratio(K=0.2, J=0.1, B=1.0, tau1=2.0), 3)  # Table 8, off-axis thrust
    0.278
    """
    args = (K, J, B, tau1, theta1, thetadot1, length)
    flat, shape = _kernel_run(args, "drift_ratio")
    result = flat.reshape(shape)
    if not np.isfinite(result).all():
        _refuse_non_finite("y/(x - x1)", result, validate(*args))
    return float(result) if result.ndim == 0 else result


@cache
def _accepted() -> tuple:
    """``(low, high)`` of each case input for the kernel's own check, from :mod:`rocket_sym.notation` (the
    ranges :func:`validate` enforces: ``> 0`` as the smallest positive double, unbounded as ±inf)."""
    low = [c.low if c.low is not None else -np.inf for c in CASE_INPUTS]
    low = [max(v, np.nextafter(0.0, 1.0)) if c.positive else v for v, c in zip(low, CASE_INPUTS)]
    high = [c.high if c.high is not None else np.inf for c in CASE_INPUTS]
    if tuple(c.name for c in CASE_INPUTS) != tuple(_ARGUMENTS):
        raise RuntimeError("the case inputs of rocket_sym.notation and of the kernels are not in one order")
    return np.array(low), np.array(high)


def _plain_batch(args):
    """The inputs as the kernel reads them when they are a plain batch, else None.

    Plain: each argument a Python float or int (one value for every case) or a C-contiguous float64
    array, the arrays all of one non-empty shape.  Such a batch is handed to the kernel as it is (no
    copy, no broadcast) and checked there (:func:`rocket_sym.numeric.taylor.evaluate`'s ``bounds``); any
    other goes through :func:`validate`.
    """
    shape, inputs = None, []
    for a in args:
        kind = type(a)
        if kind is np.ndarray and a.dtype == np.float64 and a.flags.c_contiguous:
            if shape is None:
                shape = a.shape
            elif a.shape != shape:
                return None
            inputs.append(a.reshape(-1))
        elif kind is float or (kind is int and -2**53 <= a <= 2**53):
            inputs.append(np.array([a], dtype=np.float64))
        else:
            return None
    shape = () if shape is None else shape
    n = math.prod(shape)
    return (inputs, n, shape) if n else None


def _kernel_run(args, kind: str):
    """The Taylor kernel ``kind`` on the seven arguments: flat outputs and the broadcast shape.

    A plain batch (:func:`_plain_batch`) is checked by the compiled kernel itself in the same call;
    a refused one, and any other input, goes through :func:`validate` (which names the field and value).
    """
    k = taylor.kernel()
    plain = _plain_batch(args) if k.compiled else None
    if plain is not None:
        inputs, n, shape = plain
        try:
            return taylor.evaluate(k, inputs, n=n, kind=kind, bounds=_accepted()), shape
        except (taylor.Invalid, taylor.TooLong):
            pass  # validate and _taylor below say which field and value
    case = validate(*args)
    return _taylor(case, kind), case.shape


def _taylor(case: Case, kind: str) -> np.ndarray:
    """Evaluate the Taylor kernel ``kind`` on validated cases (flat outputs)."""
    k = taylor.kernel()
    try:
        return taylor.evaluate(k, case.kernel_inputs(), n=math.prod(case.shape), kind=kind)
    except taylor.TooLong as err:
        length = float(np.broadcast_to(case.length, case.shape).flat[err.index])
        steps = k.step_count(float(np.broadcast_to(case.tau1, case.shape).flat[err.index]), length)
        needs = f"{steps} integration steps" if steps >= 0 else "more integration steps than a count can hold"
        raise InputError(f"length = {length!r} is too long a flight: it needs {needs}, more than the limit of "
                         f"{k.max_steps} (about 4e5 yaw cycles)") from None


def rk8_drift_ratio(K, J, B, tau1, theta1=0.0, thetadot1=0.0, length=36.0):
    """:func:`drift_ratio` by the previous kernel, the CasADi-generated fixed-step RK8.

    The independent second integrator of the tests (a different method, variable and step grid) and
    the "previous kernel" of ``benchmarks/bench_peers.py``; same inputs, checks and output.

    Parameters
    ----------
    K, J, B, tau1, theta1, thetadot1, length : array_like
        As for :func:`drift_ratio`.

    Returns
    -------
    numpy.ndarray or float
        As :func:`drift_ratio`'s, to about the RK8's accuracy (``docs/numerics.md``).

    Examples
    --------
    >>> round(rk8_drift_ratio(K=0.2, J=0.1, B=1.0, tau1=2.0), 3)  # Table 8, off-axis thrust
    0.278
    """
    out, case = _rk8((K, J, B, tau1, theta1, thetadot1, length), "drift_ratio")
    result = out[0].reshape(case.shape)
    _refuse_non_finite("y/(x - x1)", result, case)
    return float(result) if result.ndim == 0 else result


def _rk8(args, kind: str, outputs: int = 1):
    """The RK8 function ``kind`` on the validated ``args``, one compiled step count per group of cases.

    Returns ``(out, case)``: output ``i`` (of ``outputs``) of case ``j`` at ``out[i, j]``, and the :class:`Case`.
    """
    case = validate(*args)
    out = np.empty((outputs, math.prod(case.shape)))
    for n_steps, index in _groups(case) if out.size else ():
        f = rk.compiled_drift_ratio(n_steps, kind).function
        if index.size == out.shape[1]:  # one step count for all: no gathering, results written in place
            out[:] = evaluate(f, case.columns())
        else:
            out[:, index] = evaluate(f, case.columns(index))
    return out, case


def _refuse_non_finite(what: str, values, case: Case) -> None:
    """An overflow (e.g. theta1 = 1e308) gives inf or NaN: refuse it, naming the case's inputs."""
    bad = ~np.isfinite(np.asarray(values, dtype=float))
    if bad.any():
        where = np.unravel_index(int(np.argmax(bad.ravel())), bad.shape) if bad.ndim else ()
        flat = np.asarray(values, dtype=float)[where]
        inputs = ", ".join(f"{n} = {float(getattr(case, n)[where] if case.shape else getattr(case, n))!r}"
                           for n in _ARGUMENTS)
        raise InputError(f"{what} is {float(flat)!r} (not finite: it overflowed floating point) for {inputs}; "
                         "scale B, theta1 and thetadot1 down (the motion is linear in them)")


@dataclass(frozen=True)
class Trajectory:
    """One trajectory of (20)-(22), sampled at points evenly spaced in the integration variable xi.

    Attributes
    ----------
    K, J, B, tau1, theta1, thetadot1, length : float
        The case.
    distance : numpy.ndarray
        ``x - x1``, units of ``lambda / 2 pi``; from 0 to ``length``.
    x : numpy.ndarray
        ``x = tau**2 / 2`` (20).
    tau : numpy.ndarray
        Dimensionless time (9).
    theta : numpy.ndarray
        Yaw angle, radians.
    y : numpy.ndarray
        Lateral displacement, units of ``lambda / 2 pi`` (12).
    y_over_x : numpy.ndarray
        ``y / (x - x1)``; its first value is the limit at launch, ``ydot1 / tau1 = 0``.
    final_y_over_x : float
        ``y / (x - x1)`` at ``x - x1 = length`` (what :func:`drift_ratio` returns).
    n_steps : int
        RK8 steps taken.
    thetadot : numpy.ndarray
        Dimensionless yaw rate ``d theta / d tau`` (25), an integrated state.
    ydot : numpy.ndarray
        Dimensionless lateral velocity ``d y / d tau``, an integrated state.
    alpha : numpy.ndarray
        Angle of attack ``alpha = theta - ydot / tau``, radians, by the generated formula of
        :func:`rocket_sym.numeric.dispersion.formulas` (``angle_of_attack``).

    Examples
    --------
    >>> t = trajectory(K=0.05, J=0.0, B=0.0, tau1=1.0, theta1=1.0, points=5)
    >>> t  # doctest: +ELLIPSIS
    Trajectory(K=0.05, J=0, B=0, tau1=1, theta1=1, thetadot1=0, length=36; 5 samples, ...)
    >>> float(t.alpha[0]) == t.theta1  # no lateral velocity at launch: alpha = theta
    True
    """

    K: float
    J: float
    B: float
    tau1: float
    theta1: float
    thetadot1: float
    length: float
    distance: np.ndarray
    x: np.ndarray
    tau: np.ndarray
    theta: np.ndarray
    y: np.ndarray
    y_over_x: np.ndarray
    final_y_over_x: float
    n_steps: int
    thetadot: np.ndarray
    ydot: np.ndarray
    alpha: np.ndarray

    SAMPLED = ("distance", "x", "tau", "theta", "thetadot", "y", "ydot", "y_over_x", "alpha")
    """Names of the sampled arrays, in the order of :meth:`records` and :meth:`to_dict`."""

    def __repr__(self) -> str:
        case = ", ".join(f"{n}={getattr(self, n):g}" for n in _ARGUMENTS)
        return (f"Trajectory({case}; {self.distance.size} samples, final y/(x - x1) = "
                f"{self.final_y_over_x:.6g}, {self.n_steps} RK8 steps)")

    def to_dict(self) -> dict:
        """Plain lists and floats, with the JSON keys of the ``rocket-sym trajectory`` contract.

        Returns
        -------
        dict
            ``distance, x, tau, theta, y, y_over_x`` (lists) and ``final_y_over_x`` (float) of the contract,
            ``thetadot, ydot, alpha`` (lists), the case and ``n_steps``.  ``pandas.DataFrame(t.to_dict())``
            fails on the scalars: use :meth:`records`.

        Examples
        --------
        >>> sorted(trajectory(0, 0, 1, 1.0, points=3).to_dict())[:4]
        ['B', 'J', 'K', 'alpha']
        """
        out = {}
        for key, value in asdict(self).items():
            out[key] = value.tolist() if isinstance(value, np.ndarray) else value
        return out

    def records(self) -> list[dict]:
        """One dict per sample, keys :attr:`SAMPLED`: ``pandas.DataFrame(t.records())`` is a table.

        Returns
        -------
        list of dict

        Examples
        --------
        >>> rows = trajectory(0.05, 0.0, 0.0, 1.0, theta1=1.0, points=3).records()
        >>> len(rows), rows[-1]["distance"]
        (3, 36.0)
        """
        columns = [getattr(self, name).tolist() for name in self.SAMPLED]
        return [dict(zip(self.SAMPLED, row)) for row in zip(*columns)]

    def plot(self, quantities=("theta", "y_over_x"), ax=None):
        """Plot sampled quantities against the distance flown ``x - x1`` with matplotlib.

        Parameters
        ----------
        quantities : sequence of str, optional
            Names from :attr:`SAMPLED` (default yaw angle and drift ratio), one line each.
        ax : matplotlib.axes.Axes, optional
            Axes to draw into; a new figure (without pyplot's global state) when omitted.

        Returns
        -------
        matplotlib.axes.Axes

        Raises
        ------
        InputError
            For a name not in :attr:`SAMPLED`.

        Examples
        --------
        >>> ax = trajectory(0.05, 0.0, 0.0, 1.0, theta1=1.0, points=50).plot()
        >>> [line.get_label() for line in ax.get_lines()]
        ['theta', 'y_over_x']
        """
        unknown = [q for q in quantities if q not in self.SAMPLED]
        if unknown:
            raise InputError(f"quantities: {unknown[0]!r} is not one of {', '.join(self.SAMPLED)}")
        if ax is None:
            from matplotlib.figure import Figure

            ax = Figure(figsize=(6.5, 4.0), layout="constrained").subplots()
        for name in quantities:
            ax.plot(self.distance, getattr(self, name), label=name)
        ax.set_xlabel("distance flown x - x1 (units of lambda/2pi)")
        ax.set_title(f"K = {self.K:g}, J = {self.J:g}, B = {self.B:g}, tau1 = {self.tau1:g}, "
                     f"theta1 = {self.theta1:g}, thetadot1 = {self.thetadot1:g}", fontsize=9)
        ax.grid(True, color="0.88", linewidth=0.6)
        ax.legend()
        return ax


def trajectory(K, J, B, tau1, theta1=0.0, thetadot1=0.0, length=36.0, points=361) -> Trajectory:
    """Integrate one case and return the flight sampled at ``points`` points.

    The samples are evenly spaced in the integration variable ``xi = tau**2/2 + 2 tau`` (denser early
    in the flight, where the motion is fastest in ``x``); each interval between samples holds the same
    whole number of RK8 steps, at least as many in total as :func:`drift_ratio` takes.

    Parameters
    ----------
    K, J, B, tau1, theta1, thetadot1, length : float
        As for :func:`drift_ratio`, scalars.
    points : int, optional
        Number of samples, >= 2 (default 361).

    Returns
    -------
    Trajectory
        The sampled flight.

    Raises
    ------
    InputError
        As for :func:`drift_ratio`; also for arrays (use :func:`drift_ratio` for batches), for ``points``
        outside 2 to :data:`~rocket_sym.numeric.input_limits.MAX_POINTS`, or a result that overflows.

    Examples
    --------
    >>> t = trajectory(K=0.05, J=0.0, B=0.0, tau1=1.0, theta1=1.0)
    >>> round(t.final_y_over_x, 3), float(t.distance[0]), float(t.distance[-1])
    (0.332, 0.0, 36.0)
    """
    case = validate(K, J, B, tau1, theta1, thetadot1, length)
    if case.shape != ():
        raise InputError(f"trajectory takes one case (scalar arguments), got shape {case.shape}; "
                         "use drift_ratio for batches")
    if (isinstance(points, bool) or not isinstance(points, (int, np.integer))
            or not 2 <= points <= MAX_POINTS):
        raise InputError(f"points must be an integer from 2 to {MAX_POINTS}, got {points!r}")
    next(_groups(case))  # refuses flights longer than the integrator's limit, naming length
    tau1_f, length_f = float(case.tau1), float(case.length)
    flight = sample(rk.MODEL, {n: float(getattr(case, n)) for n in ("K", "J", "B")}, tau1_f,
                    {"y": 0.0, "ydot": 0.0, "theta": float(case.theta1), "thetadot": float(case.thetadot1)},
                    length_f, points)
    tau, x, distance, y, theta, ydot, thetadot = (
        flight[n] for n in ("tau", "x", "distance", "y", "theta", "ydot", "thetadot"))
    # The ends are where the flight starts and was asked to end (the last sample equals them to rounding):
    # x1 from the generated observe at launch, then x - x1 = length exactly.
    x1 = float(x[0] - distance[0])
    x[0], x[-1] = x1, x1 + length_f
    distance[0] = 0.0
    distance[-1] = length_f
    with np.errstate(divide="ignore", invalid="ignore"):
        y_over_x = np.where(distance > 0, y / np.where(distance > 0, distance, 1.0), 0.0)
    for what, values in (("theta", theta), ("y", y), ("y/(x - x1)", y_over_x)):
        _refuse_non_finite(what, values, case)
    return Trajectory(
        *(float(getattr(case, n)) for n in _ARGUMENTS),
        distance=distance, x=x, tau=tau, theta=theta, y=y, y_over_x=y_over_x,
        final_y_over_x=float(y[-1] / length_f), n_steps=flight["n_steps"],
        thetadot=thetadot, ydot=ydot, alpha=_angle_of_attack(theta, ydot, tau),
    )


def _angle_of_attack(theta, ydot, tau):
    from rocket_sym.numeric.dispersion import formulas

    return np.asarray(formulas().angle_of_attack(theta=theta, ydot=ydot, tau=tau), dtype=float)


@dataclass(frozen=True)
class Sensitivities:
    """``y / (x - x1)`` and its derivatives in ``tau1``, ``K``, ``J``, ``B`` (Taylor or RK8 forward mode).

    Attributes
    ----------
    y_over_x : numpy.ndarray or float
        As :func:`drift_ratio`.
    d_tau1, d_K, d_J, d_B : numpy.ndarray or float
        ``d(y/x)/d tau1``, ``d(y/x)/dK``, ``d(y/x)/dJ``, ``d(y/x)/dB``, of the same shape.
    """

    y_over_x: object
    d_tau1: object
    d_K: object
    d_J: object
    d_B: object


def sensitivities(K, J, B, tau1, theta1=0.0, thetadot1=0.0, length=36.0) -> Sensitivities:
    """Derivatives of the drift ratio with respect to ``tau1``, ``K``, ``J`` and ``B``.

    Forward-mode Taylor integration of the variational equations alongside (20)-(22), by the same
    recurrence and step grid as :func:`drift_ratio` (:func:`rocket_sym.codegen.taylor.sensitivity_spec`);
    checked against finite differences and CasADi's forward AD through the RK8
    (:func:`rk8_sensitivities`).

    Parameters
    ----------
    K, J, B, tau1, theta1, thetadot1, length : array_like
        As for :func:`drift_ratio`.

    Returns
    -------
    Sensitivities
        Value and the four derivatives, each of the broadcast shape (floats for scalars).

    Raises
    ------
    InputError
        As for :func:`drift_ratio`.

    Examples
    --------
    >>> s = sensitivities(K=0.0, J=0.0, B=1.0, tau1=1.0)
    >>> round(s.y_over_x, 3), round(s.d_B, 3)  # linear in B: d(y/x)/dB = y/x at B = 1
    (0.234, 0.234)
    """
    flat, shape = _kernel_run((K, J, B, tau1, theta1, thetadot1, length), "sensitivities")
    return _sensitivities_of(flat, shape)


def _sensitivities_of(rows, shape) -> Sensitivities:
    """Five rows (value, d/dτ₁, d/dK, d/dJ, d/dB) over the flat cases, as :class:`Sensitivities` of ``shape``."""
    values = [v.reshape(shape) for v in rows]
    return Sensitivities(*[float(v) if v.ndim == 0 else v for v in values])


def rk8_sensitivities(K, J, B, tau1, theta1=0.0, thetadot1=0.0, length=36.0) -> Sensitivities:
    """:func:`sensitivities` by CasADi's forward automatic differentiation through the RK8.

    The derivative of the discrete RK8 solution (equal to the exact one to about the integrator's
    accuracy): the independent check of :func:`sensitivities`.

    Parameters
    ----------
    K, J, B, tau1, theta1, thetadot1, length : array_like
        As for :func:`drift_ratio`.

    Returns
    -------
    Sensitivities
        As :func:`sensitivities`' (the derivatives of the discrete solution).

    Examples
    --------
    >>> round(rk8_sensitivities(K=0.0, J=0.0, B=1.0, tau1=1.0).d_B, 3)
    0.234
    """
    out, case = _rk8((K, J, B, tau1, theta1, thetadot1, length), "sensitivities", outputs=5)
    return _sensitivities_of(out, case.shape)
