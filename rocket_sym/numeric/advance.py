"""The primitive every registered model gets: its state after flying a given distance, from any state.

``advance(model, parameters, tau_start, state, distance)`` integrates the model's first-order system
(:data:`rocket_sym.codegen.models.MODELS`) from ``tau = tau_start`` and the given ``state`` until the
range has grown by ``distance`` (``x - x(tau_start) = distance``, in units of λ/2π) and returns every
state and ``tau`` there.  All states are inputs, so a flight can be chained in segments (a forcing
window, then the free flight, each with its own parameters).  Inputs broadcast like NumPy's; each case
takes the step count of the model's rule (:func:`rocket_sym.codegen.scheme.steps_for_span`), cases
are grouped by step count and evaluated by compiled C on threads (:mod:`rocket_sym.numeric.batch`).
:func:`sample` returns one flight at sample points.

Examples
--------
>>> end = advance("planar", {"K": 0.05, "J": 0.0, "B": 0.0}, 1.0,
...               {"y": 0.0, "ydot": 0.0, "theta": 1.0, "thetadot": 0.0}, 36.0)
>>> round(end["y"] / 36.0, 3)  # Table 2, theta1 = 1, tau1 = 1
0.332
>>> round(end["tau"] ** 2 / 2 - 1.0 / 2, 12)  # x - x1 = 36
36.0
"""

from __future__ import annotations

import math

import numpy as np

from rocket_sym.codegen.kernels import compiled, generated
from rocket_sym.codegen.models import model as registration
from rocket_sym.codegen.models import resolve
from rocket_sym.codegen.scheme import step_counts
from rocket_sym.errors import InputError
from rocket_sym.numeric.batch import evaluate

__all__ = ["advance", "advance_with", "sample", "names", "spans", "step_groups", "extra_spans", "real_array",
           "real_arrays", "check_bounds"]


def names(model: str) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """The parameter and state names of ``model``, in the order of its generated functions.

    Parameters
    ----------
    model : str
        A registered model.

    Returns
    -------
    tuple
        ``(parameters, states)``, each a tuple of str (read from the cached ``start``: no SymPy).

    Examples
    --------
    >>> names("planar")
    (('K', 'J', 'B'), ('y', 'ydot', 'theta', 'thetadot'))
    """
    inputs = generated(model)["start"].name_in()
    i, j = inputs.index("tau_start"), inputs.index("distance")
    return tuple(inputs[:i]), tuple(inputs[i + 1:j])


def _as_real(value) -> np.ndarray:
    """``value`` as float64; TypeError for complex values, which NumPy's cast would keep only the real part of."""
    array = np.asarray(value)
    if array.dtype.kind == "c":
        raise TypeError("complex")
    return array.astype(float, copy=False)


def real_array(name: str, value) -> np.ndarray:
    """``value`` as a float array, refused unless real and finite.

    Parameters
    ----------
    name : str
        The argument's name (for the message).
    value : array_like
        The value.

    Returns
    -------
    numpy.ndarray
        Of ``value``'s shape, dtype float64 (no copy when it is one already).

    Raises
    ------
    InputError
        Naming the argument and the value: not convertible to float (a string, a complex number or NumPy
        complex array, ragged lists), or NaN or infinite anywhere.

    Examples
    --------
    >>> real_array("K", "x")
    Traceback (most recent call last):
    ...
    rocket_sym.errors.InputError: K must be a real number or an array of them, got 'x'
    """
    try:
        array = _as_real(value)
    except (TypeError, ValueError, OverflowError):
        raise InputError(f"{name} must be a real number or an array of them, got {value!r}") from None
    # min and max propagate NaN and show an infinity: one pass each, the mask only to name the value.
    if array.size and not (np.isfinite(array.min()) and np.isfinite(array.max())):
        bad = ~np.isfinite(array)
        raise InputError(f"{name} must be finite, got {float(array[bad].flat[0])!r}")
    return array


def real_arrays(values) -> tuple[dict, dict]:
    """Several arguments as float arrays, refused unless real and finite, with their extremes.

    The smallest and largest value of every argument come from one concatenation and two
    ``reduceat`` calls (NaN propagates to both): for small batches the checks cost a few NumPy calls in
    all, not a few per argument.

    Parameters
    ----------
    values : mapping of str to array_like
        Arguments by name.

    Returns
    -------
    tuple of dict
        ``(arrays, extremes)``: float arrays by name, and ``(min, max)`` of each non-empty one.

    Raises
    ------
    InputError
        As :func:`real_array`, for the first argument refused.

    Examples
    --------
    >>> arrays, extremes = real_arrays({"a": [1.0, 3.0], "b": 2.0})
    >>> extremes
    {'a': (1.0, 3.0), 'b': (2.0, 2.0)}
    """
    arrays = {}
    for name, value in values.items():
        try:
            arrays[name] = _as_real(value)
        except (TypeError, ValueError, OverflowError):
            real_array(name, value)  # raises, naming the argument
    sized = [n for n, a in arrays.items() if a.size]
    if not sized:
        return arrays, {}
    flat = np.concatenate([arrays[n].reshape(-1) for n in sized])
    starts = np.cumsum([0] + [arrays[n].size for n in sized[:-1]])
    low, high = np.minimum.reduceat(flat, starts), np.maximum.reduceat(flat, starts)
    if not (np.isfinite(low).all() and np.isfinite(high).all()):
        for name, array in arrays.items():
            real_array(name, array)  # raises for the first non-finite argument
    return arrays, {n: (float(lo), float(hi)) for n, lo, hi in zip(sized, low, high)}


def check_bounds(model: str, arrays, extremes=None, labels=None) -> None:
    """Refuse parameters outside the ranges the model registers (:class:`~rocket_sym.codegen.models.Bound`).

    Parameters
    ----------
    model : str
        A registered model.
    arrays : mapping of str to numpy.ndarray
        Values by parameter name (names without a bound are not checked).
    extremes : mapping of str to (float, float), optional
        ``(min, max)`` of each non-empty array (from :func:`real_arrays`); computed when omitted.
    labels : mapping of str to str, optional
        The name a message gives a parameter, where the caller's argument is named otherwise
        (``{"sigma": "inertia_ratio"}``); default the parameter's own name.

    Raises
    ------
    InputError
        Naming the parameter, the bound, why, and the first value outside.

    Examples
    --------
    >>> check_bounds("planar", {"K": np.array([0.1, 3.0])})
    Traceback (most recent call last):
    ...
    rocket_sym.errors.InputError: K must be <= 2: beyond it the integrator's accuracy is not established (the report's grid reaches K = .20, J = .50), got 3.0
    """
    bounds = registration(model).bounds
    # One min and one max per array (finite, checked before); a mask only to name the value refused.
    present = {name: a for name, a in arrays.items() if name in bounds and np.size(a)}
    if extremes is None:
        extremes = {name: (a.min(), a.max()) for name, a in present.items()}
    label = (labels or {}).get
    for name, bound in bounds.items():
        if name in present and extremes[name][0] < bound.low:
            bad = float(arrays[name][arrays[name] < bound.low].flat[0])
            raise InputError(f"{label(name, name)} must be >= {bound.low:g} ({bound.why_low}), got {bad!r}")
    for name, bound in bounds.items():
        if name in present and extremes[name][1] > bound.high:
            bad = float(arrays[name][arrays[name] > bound.high].flat[0])
            raise InputError(f"{label(name, name)} must be <= {bound.high:g}: {bound.why_high}, got {bad!r}")


def spans(model: str, tau_start, distance) -> np.ndarray:
    """``xi_end - xi_start`` of flights of ``model`` (the span its step rule is applied to).

    Parameters
    ----------
    model : str
        A registered model.
    tau_start, distance : array_like
        Broadcast together.

    Returns
    -------
    numpy.ndarray
        Of the broadcast shape.

    Examples
    --------
    >>> round(float(spans("planar", 1.0, 36.0)), 6)
    51.088007
    """
    tau_start, distance = np.broadcast_arrays(np.asarray(tau_start, float), np.asarray(distance, float))
    if tau_start.size == 0:
        return np.zeros(tau_start.shape)
    # About 0.1 us per case, mostly CasADi's per-call overhead: two threads were slower than one (1e6 cases).
    flat = evaluate(compiled(model, "span", 0).function, [tau_start, distance], threaded=False)
    return flat.reshape(tau_start.shape)


def step_groups(model: str, tau_start, distance, distance_name: str = "distance", extra_span=None):
    """Split flights into groups sharing a step count, within a factor of two of each other.

    Each group integrates at the largest step count of its members (from the span of each flight and
    its launch time), so few step counts, hence few compiled functions, serve any batch.

    Parameters
    ----------
    model : str
        A registered model.
    tau_start, distance : numpy.ndarray
        1-D, of equal length.
    distance_name : str
        The name of ``distance`` in the caller's API (for the message).
    extra_span : numpy.ndarray, optional
        Added to each flight's span before the rule is applied (the registration's ``extra_span``,
        :func:`extra_spans`).

    Yields
    ------
    tuple
        ``(n_steps, index)``: a step count and the indices of the flights integrated with it.

    Raises
    ------
    InputError
        When a flight needs more steps than the rule's ``max_steps``.

    Examples
    --------
    >>> [(n, i.tolist()) for n, i in step_groups("planar", np.array([1.0, 1.0]), np.array([36.0, 3600.0]))]
    [(4608, [1]), (64, [0])]
    """
    rule = registration(model).steps
    span = spans(model, tau_start, distance)
    if extra_span is not None:
        span = span + extra_span
    counts = np.atleast_1d(step_counts(span, tau_start, rule))
    too_long = ~(counts <= rule.max_steps)  # in floating point: no integer conversion can wrap around
    if too_long.any():
        worst = int(np.argmax(np.where(too_long, np.nan_to_num(counts, nan=np.inf), -1.0)))
        needs = f"{counts[worst]:.4g}" if np.isfinite(counts[worst]) else "an unbounded number of"
        raise InputError(f"{distance_name} = {float(distance[worst])!r} is too long a flight: it needs {needs} "
                         f"integration steps, more than the limit of {rule.max_steps} (about 4e5 yaw cycles)")
    steps = counts.astype(np.int64)
    remaining = np.arange(steps.size)
    while remaining.size:
        top = int(steps[remaining].max())
        take = steps[remaining] * 2 > top
        yield top, remaining[take]
        remaining = remaining[~take]


def extra_spans(model: str, columns, names_in_order) -> np.ndarray | None:
    """The registration's ``extra_span`` of each flight (None when the model has none).

    Parameters
    ----------
    model : str
        A registered model.
    columns : sequence of numpy.ndarray
        The flights' inputs, 1-D, in the order ``names_in_order``.
    names_in_order : sequence of str
        Parameter names, ``tau_start``, state names, ``distance``.

    Returns
    -------
    numpy.ndarray or None
    """
    reference = registration(model).extra_span
    if reference is None:
        return None
    extra = np.asarray(resolve(reference)(dict(zip(names_in_order, columns))), float)
    if extra.shape != columns[0].shape or not np.all(np.isfinite(extra)) or (extra < 0).any():
        raise ValueError(f"model {model}: extra_span must give a finite value >= 0 per flight")
    return extra


def _inputs(model, parameters, tau_start, state, distance):
    """Validated, broadcast inputs in the order of the generated ``start`` (without ``n_steps``)."""
    parameter_names, state_names = names(model)
    values = {}
    for what, given, expected in (("parameters", parameters, parameter_names), ("state", state, state_names)):
        if not hasattr(given, "keys"):
            raise InputError(f"{what} must be a mapping of name to value, got {given!r}")
        missing = [n for n in expected if n not in given]
        unknown = sorted(set(given) - set(expected))
        if missing or unknown:
            raise InputError(f"{what} of model {model} are {', '.join(expected)}"
                             + (f"; missing {', '.join(missing)}" if missing else "")
                             + (f"; unknown {', '.join(map(str, unknown))}" if unknown else ""))
        values.update({n: given[n] for n in expected})
    values["tau_start"], values["distance"] = tau_start, distance
    # One pass for every argument's finiteness and extremes: the fuller model's piecewise flights call this
    # once per piece with some 35 arguments (a 500-point thrust curve: 2e4 calls).
    arrays, extremes = real_arrays(values)
    if extremes.get("tau_start", (1.0,))[0] <= 0:
        raise InputError(f"tau_start must be > 0, got {float(arrays['tau_start'][arrays['tau_start'] <= 0].flat[0])!r}")
    if extremes.get("distance", (0.0,))[0] < 0:
        raise InputError(f"distance must be >= 0, got {float(arrays['distance'][arrays['distance'] < 0].flat[0])!r}")
    check_bounds(model, arrays, extremes)
    order = [*parameter_names, "tau_start", *state_names, "distance"]
    try:
        shape = np.broadcast_shapes(*(arrays[n].shape for n in order))
    except ValueError:
        shapes = ", ".join(f"{n}: {arrays[n].shape}" for n in order if arrays[n].shape)
        raise InputError(f"the shapes of the arguments do not broadcast together ({shapes})") from None
    columns = [arrays[n].reshape(-1) if arrays[n].shape == shape else np.broadcast_to(arrays[n], shape).reshape(-1)
               for n in order]
    return columns, shape, state_names, extra_spans(model, columns, order)


def advance(model: str, parameters, tau_start, state, distance) -> dict:
    """Every state and ``tau`` of ``model`` where the range has grown by ``distance``.

    Parameters
    ----------
    model : str
        A registered model (:data:`rocket_sym.codegen.models.MODELS`).
    parameters : mapping of str to array_like
        A value (or array) for each of the model's parameters (planar: ``K``, ``J``, ``B``).
    tau_start : array_like
        Dimensionless time (9) at the start, > 0.
    state : mapping of str to array_like
        The state at ``tau_start``, every state of the model (planar: ``y``, ``ydot``, ``theta``,
        ``thetadot``).
    distance : array_like
        ``x - x(tau_start)`` at the end, in units of λ/2π, >= 0.

    Returns
    -------
    dict of str to numpy.ndarray or float
        ``tau`` and each state at the end, of the broadcast shape of the inputs (floats for scalars).

    Raises
    ------
    InputError
        Naming the argument: a missing or unknown name, a value not real or not finite,
        ``tau_start <= 0``, ``distance < 0``, a parameter outside its registered bounds, shapes that
        do not broadcast, or a flight too long for the step rule.

    Examples
    --------
    >>> window = advance("planar", {"K": 0.1, "J": 0.0, "B": 1.0}, 1.0,
    ...                  {"y": 0.0, "ydot": 0.0, "theta": 0.0, "thetadot": 0.0}, 5.0)
    >>> rest = advance("planar", {"K": 0.1, "J": 0.0, "B": 1.0}, window["tau"],
    ...                {n: window[n] for n in ("y", "ydot", "theta", "thetadot")}, 31.0)
    >>> whole = advance("planar", {"K": 0.1, "J": 0.0, "B": 1.0}, 1.0,
    ...                 {"y": 0.0, "ydot": 0.0, "theta": 0.0, "thetadot": 0.0}, 36.0)
    >>> abs(rest["y"] - whole["y"]) < 1e-9  # two segments, one flight
    True
    """
    return advance_with(model, parameters, tau_start, state, distance,
                        lambda n_steps, columns: evaluate(compiled(model, "advance", n_steps).function, columns))


def advance_with(model: str, parameters, tau_start, state, distance, run) -> dict:
    """:func:`advance` with each group of flights sharing a step count integrated by ``run``.

    Parameters
    ----------
    model, parameters, tau_start, state, distance
        As for :func:`advance`.
    run : callable
        ``run(n_steps, columns) -> (1 + n_states, n)`` array of ``tau`` and the states at the end, where
        ``columns`` are the group's 1-D inputs in the order of the generated ``start`` (without
        ``n_steps``); :func:`advance` runs CasADi's compiled ``advance``, :mod:`rocket_sym.numeric.rk8_kernel`
        its structure-of-arrays kernel.

    Returns
    -------
    dict
        As :func:`advance`.
    """
    columns, shape, state_names, extra = _inputs(model, parameters, tau_start, state, distance)
    outputs = ("tau", *state_names)
    n = math.prod(shape)
    out = np.empty((len(outputs), n))
    i_tau, i_distance = len(columns) - len(state_names) - 2, len(columns) - 1
    for n_steps, index in step_groups(model, columns[i_tau], columns[i_distance], extra_span=extra) if n else ():
        out[:, index] = run(n_steps, [c[index] for c in columns])
    values = (v.reshape(shape) for v in out)
    return {name: float(v) if v.ndim == 0 else v for name, v in zip(outputs, values)}


def sample(model: str, parameters, tau_start, state, distance, points: int = 361) -> dict:
    """One flight of ``model`` sampled at ``points`` points evenly spaced in the integration variable.

    Each interval between samples holds the same whole number of RK8 steps, at least as many in total
    as :func:`advance` takes for the flight.

    Parameters
    ----------
    model : str
        A registered model.
    parameters, tau_start, state, distance
        As for :func:`advance`, scalars (one flight).
    points : int
        Number of samples, >= 2.

    Returns
    -------
    dict
        ``tau``, ``x``, ``distance`` (``x - x(tau_start)``) and each state, arrays of ``points``
        values from the start to the end; ``n_steps``, the RK8 steps taken.

    Raises
    ------
    InputError
        As for :func:`advance`; also for arrays or ``points < 2``.

    Examples
    --------
    >>> s = sample("planar", {"K": 0.05, "J": 0.0, "B": 0.0}, 1.0,
    ...            {"y": 0.0, "ydot": 0.0, "theta": 1.0, "thetadot": 0.0}, 36.0, points=5)
    >>> round(float(s["y"][-1] / 36.0), 3), s["n_steps"]
    (0.332, 64)
    """
    columns, shape, state_names, extra = _inputs(model, parameters, tau_start, state, distance)
    if shape != ():
        raise InputError(f"sample takes one flight (scalar arguments), got shape {shape}")
    if isinstance(points, bool) or not isinstance(points, (int, np.integer)) or points < 2:
        raise InputError(f"points must be an integer >= 2, got {points!r}")
    values = [float(c[0]) for c in columns]
    tau_s, length = values[-len(state_names) - 2], values[-1]
    n_steps, _ = next(step_groups(model, np.array([tau_s]), np.array([length]), extra_span=extra))
    rule = registration(model).steps
    chunks = n_steps // rule.chunk
    per_sample = -(-chunks // (points - 1))
    n_chunks = per_sample * (points - 1)
    functions = generated(model)
    w0 = functions["start"](*values, n_chunks * rule.chunk)
    history = functions["chunk"].mapaccum(n_chunks)(w0)
    import casadi  # here, not at import: reaching the API must not load CasADi (tests/test_api_top_level.py)

    samples = casadi.horzcat(w0, history[:, per_sample - 1::per_sample])
    observed = [np.asarray(v, float).ravel() for v in functions["observe"](samples, tau_s)]
    out = dict(zip(("tau", "x", "distance", *state_names), observed))
    out["n_steps"] = n_chunks * rule.chunk
    return out
