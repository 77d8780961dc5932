"""The end of a fuller flight at a range: the time where x reaches X, or why the flight never does.

:func:`to_range` finds, for each case, the time from the start of the last piece of flight at which the
downrange x reaches X.  Newton's method on x(Δt) (ẋ is its derivative) is safeguarded by the bracket known
so far (x < X at ``lo``, x >= X or a state that overflowed at ``hi``): a Newton step outside it, or after a
Newton step that did not halve the miss, bisects the bracket instead, and a piece without a bracket yet (the
open-ended coast) doubles its trial time.  It stops
where |x − X| <= ``NEWTON_TOLERANCE`` X, or where the miss has stopped shrinking within the integrator's own
accuracy (:data:`ROUNDING_FLOOR` X: the step count changes with the duration, and the rounding of the two
counts is then all that is left; a fast rocket at 2 km/s found its end to 1.6e-8 m and oscillated between
±1.6e-8 m for ever, the review's ``mass_flow_rate = "13 lb/s"``).

A flight that cannot reach X (the drag stops it, a climb turns it back, the yaw grows without bound) is
returned with its status, and :func:`refuse` makes it an :class:`~rocket_sym.errors.InputError` naming the
rocket file's inputs that slow it, with the numbers (the caller first lets a Mach table's crossing end the
piece: a segment's line carried past its points can overflow where the real flight does not).  It must
arrive within :data:`RANGE_TIME_FACTOR` times X/V₁ (a mean downrange speed of a tenth of the launch speed) it must
arrive.

Examples
--------
>>> import math
>>> import numpy as np
>>> def run(params, omega, tc, zc, dt):  # slowed by drag: x = 2500 (1 - exp(-t/25)), ẋ = 100 exp(-t/25)
...     return np.vstack([zc[0] + 2500 * -np.expm1(-dt / 25), zc[1], 100 * np.exp(-dt / 25), *zc[3:]])
>>> start = np.array([[0.0], [0.0], [100.0], [0.0], [0.0], [0.0], [1.0]])
>>> dt, z, status = to_range(run, {}, None, np.zeros(1), start, 2400.0, np.array([1000.0]))
>>> round(float(dt[0]), 9) == round(25 * math.log(25), 9), round(float(z[0, 0]), 6), bool(status[0] == FOUND)
(True, 2400.0, True)
>>> dt, z, status = to_range(run, {}, None, np.zeros(1), start, 3000.0, np.array([1000.0]))
>>> bool(status[0] == SHORT), float(dt[0])  # x tends to 2500 m: short of 3000 m at the limit
(True, 1000.0)
>>> refuse({}, 0, float(dt[0]), z[:, 0], 3000.0, int(status[0]))  # doctest: +ELLIPSIS
Traceback (most recent call last):
...
rocket_sym.errors.InputError: the fuller flight does not reach x = 3000 m: within 1000 s (10 times the range ...
"""

from __future__ import annotations

import math

import numpy as np

from rocket_sym.errors import InputError

__all__ = ["to_range", "refuse", "ran_away", "FOUND", "SHORT", "DIVERGED", "RANGE_TIME_FACTOR", "NEWTON_TOLERANCE", "ROUNDING_FLOOR", "ITERATIONS"]

NEWTON_TOLERANCE = 1e-11
"""Relative tolerance on the range at the end of a flight to a range."""

ROUNDING_FLOOR = 1e-9
"""Relative miss accepted where Newton has stopped converging (the fixed-step scheme's own accuracy)."""

FOUND, SHORT, DIVERGED = 0, 1, 2
"""The status of each case :func:`to_range` returns."""

ITERATIONS = 80
"""Most trial runs: Newton converges in 3 to 6, a bisection of a bracket closes in about 50; a case not found
by then is returned as :data:`DIVERGED`."""

RANGE_TIME_FACTOR = 10.0
"""A flight to the range X must arrive within this many times X/V₁ (a mean downrange speed of a tenth of V₁)."""


def ran_away(z) -> np.ndarray:
    """Where a state (7 x n) has run away: not finite, or tumbling (|α| = |θ − atan2(ẏ, ẋ)| > π/2, the body
    across its path, beyond any model here).

    Parameters
    ----------
    z : numpy.ndarray
        States (7 x n: x, y, ẋ, ẏ, θ, q, m).

    Returns
    -------
    numpy.ndarray of bool

    Examples
    --------
    >>> ran_away(np.array([[0.0, 0.0], [0, 0], [100, 100], [0, 0], [0.1, 2.0], [0, 0], [1, 1]])).tolist()
    [False, True]
    """
    with np.errstate(invalid="ignore"):
        return ~np.all(np.isfinite(z), axis=0) | ~(np.abs(z[4] - np.arctan2(z[3], z[2])) <= math.pi / 2)


def to_range(run, params, omega, tc, zc, value, limit, reached=None):
    """The time from ``tc`` to x = ``value`` within (0, ``limit``] for each case, and the state there.

    Parameters
    ----------
    run : callable
        ``run(params, omega, tc, zc, dt)`` -> the state (7 x n: x, y, ẋ, ẏ, θ, q, m) after ``dt`` seconds.
    params : dict of numpy.ndarray
        The piece's parameters (for the run and for a message: ``C_D``, ``delta``, ``rho_a``, ``A``, ...).
    omega, tc : numpy.ndarray
        Passed to ``run``; ``tc`` is the time at the piece's start, s.
    zc : numpy.ndarray
        The state at ``tc`` (7 x n), x < ``value``.
    value : float
        The range X, m.
    limit : numpy.ndarray
        The longest time from ``tc`` (s): the piece's end, or the flight's time limit for the open-ended
        last piece.
    reached : numpy.ndarray of bool, optional
        Where x >= X is known at ``limit`` (the piece was flown whole); default: nowhere.

    Returns
    -------
    dt, state, status : numpy.ndarray
        ``status`` :data:`FOUND` where x = X was found; :data:`SHORT` where the flight is short of X at
        ``limit`` (its state there); :data:`DIVERGED` where it overflowed before X, or where x(t) jumps across X
        so that no time within ``ITERATIONS`` trial runs ends there (its last finite state, nearest X).
        The caller decides (a Mach table's segment carried past its points can overflow; the crossing then
        ends the piece first): :func:`refuse` says why a flight cannot reach X.
    """
    n = zc.shape[1]
    limit = np.array(limit, float)
    lo, hi = np.zeros(n), limit.copy()
    known = np.broadcast_to(np.asarray(False if reached is None else reached, bool), (n,)).copy()
    # known: x >= X (or an overflow) at hi
    speed = np.hypot(zc[2], zc[3])
    dt = np.clip((value - zc[0]) / np.maximum(zc[2], 1e-3 * speed + 1e-300), 0.0, hi)
    best_dt, best_z, best_miss = dt.copy(), zc.copy(), np.full(n, np.inf)
    status = np.full(n, FOUND)
    previous, newton_step, stuck = np.full(n, np.inf), np.zeros(n, bool), np.zeros(n, bool)
    for _ in range(ITERATIONS):
        z = run(params, omega, tc, zc, dt)
        finite = ~ran_away(z)
        miss = np.where(finite, z[0] - value, np.inf)
        beyond = ~finite | (miss >= 0)
        known |= beyond
        hi, lo = np.where(beyond, np.minimum(hi, dt), hi), np.where(beyond, lo, np.maximum(lo, dt))
        better = finite & (np.abs(miss) < np.abs(best_miss)) & ~stuck
        best_dt, best_miss = np.where(better, dt, best_dt), np.where(better, miss, best_miss)
        best_z[:, better] = z[:, better]
        # Short of X at the limit, or overflowed on a bracket closed to the time's rounding: stop there.
        short = ~stuck & finite & (miss < 0) & (dt >= limit * (1 - 1e-12)) & ~known
        diverged = ~stuck & ~finite & (hi - lo <= 1e-12 * np.maximum(hi, 1.0))
        best_dt, best_z[:, short] = np.where(short, dt, best_dt), z[:, short]
        status = np.where(short, SHORT, np.where(diverged, DIVERGED, status))
        stuck |= short | diverged
        # Newton stalled (or the bracket closed) at the scheme's own accuracy: its rounding is what is left.
        slow = newton_step & (np.abs(miss) > 0.5 * np.abs(previous))
        stalled = slow | (hi - lo <= 1e-13 * np.maximum(hi, 1.0))
        done = stuck | (np.abs(best_miss) <= NEWTON_TOLERANCE * value) | (
            stalled & (np.abs(best_miss) <= ROUNDING_FLOOR * value))
        if done.all():
            return best_dt, best_z, status
        previous = np.where(finite, miss, previous)
        with np.errstate(divide="ignore", invalid="ignore"):
            newton = dt - miss / z[2]
        # Newton inside the bracket, unless its last step did not halve the miss (a steep or flat x(t): bisect).
        newton_step = finite & np.isfinite(newton) & (newton > lo) & (newton < hi) & ~(slow & known)
        # Outside the bracket: bisect it, or, with no x >= X seen yet, double the trial time (to the limit).
        widen = np.where(known, (lo + hi) / 2, np.minimum(np.maximum(2 * dt, dt + 1e-6), limit))
        dt = np.where(done, best_dt, np.where(newton_step, newton, widen))
    # Not found in ITERATIONS: x(t) jumps across X (a state running away, e.g. on a Mach segment's line carried
    # far past its points): the caller's crossing check or refuse() decides, never a traceback.
    return best_dt, best_z, np.where(done, status, DIVERGED)


def refuse(params, i: int, t: float, z, value: float, status: int) -> None:
    """Raise the InputError of case ``i`` that cannot reach X (``status`` of :func:`to_range`).

    Parameters
    ----------
    params : dict of numpy.ndarray
        The piece's parameters (``C_D``, ``delta``, ``g``, ``rho_a``, ``A``, ``C_M_q``, ``C_M_alpha``).
    i : int
        The case.
    t : float
        The time of the state ``z`` (s from launch).
    z : numpy.ndarray
        The case's state (7,) there: at the time limit, or the last finite one.
    value : float
        The range X, m.
    status : int
        :data:`SHORT` or :data:`DIVERGED`.

    Raises
    ------
    InputError
    """
    one = {k: float(np.atleast_1d(v)[i if np.size(v) > 1 else 0]) for k, v in params.items()}
    x, vx, vy, m = (float(z[k]) for k in (0, 2, 3, 6))
    causes = []
    if one.get("C_D", 0.0) > 0:
        drag_length = 2 * m / (one["rho_a"] * one["A"] * one["C_D"])
        causes.append(f"the drag: C_D = {one['C_D']:.6g} (full_model.drag_coefficient), a drag length "
                      f"2m/(ρ_a A C_D) = {drag_length:.4g} m against the {value - x:.4g} m still to go")
    if one.get("g", 0.0) > 0:
        delta = math.degrees(one.get("delta", 0.0))
        causes.append(f"the climb: δ = {delta:.4g}° (launch.dive_angle), gravity slowing it by g sin|δ| = "
                      f"{one['g'] * math.sin(math.radians(-delta)):.4g} m/s²" if delta < 0
                      else f"gravity ({one['g']:.4g} m/s²) bending its path down (launch.dive_angle = {delta:.4g}°)")
    if status == DIVERGED:
        causes.append(f"the yaw's damping and stiffness: C_mq + C_mα̇ = {one.get('C_M_q', 0.0):.6g} "
                      f"(full_model.pitch_damping), C_Mα = {one.get('C_M_alpha', 0.0):.6g} (rocket.CM_alpha)")
    gamma = math.degrees(math.atan2(vy, vx))
    # A climb that gravity turns over: the path steeper than 60° (or turned back) when the body crosses it,
    # a stall, not an unstable yaw.
    stalled = status == DIVERGED and one.get("g", 0.0) > 0 and one.get("delta", 0.0) < 0 and (vx <= 0 or abs(gamma) > 60)
    if stalled:  # the climb first: it is the cause
        causes.sort(key=lambda cause: not cause.startswith("the climb"))
    how = (f"gravity turns the climb over before the range (after t = {t:.4g} s the path is at {gamma:.3g}° and "
           "the body across it, |α| > 90°); it gets" if stalled else
           f"it runs away (overflows, or tumbles: |α| > 90°) after t = {t:.4g} s" if status == DIVERGED else
           f"within {t:.4g} s ({RANGE_TIME_FACTOR:g} times the range over the launch speed) it gets")
    raise InputError(f"the fuller flight does not reach x = {value:.6g} m: {how} to x = {x:.6g} m, "
                     f"{math.hypot(vx, vy):.4g} m/s, flight-path angle {gamma:.3g}°; what "
                     "slows it: "
                     + ("; ".join(causes) if causes else "nothing the file gives"))
