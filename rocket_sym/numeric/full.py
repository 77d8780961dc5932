"""The fuller planar model integrated: physical units, exact angles, burnout, drag, damping, gravity.

The equations are :mod:`rocket_sym.symbolic.full`'s; the integrator is the generator's, for the model
registered as ``"full"`` (:func:`rocket_sym.symbolic.full.generator_system`,
:mod:`rocket_sym.codegen.models`), called through :func:`rocket_sym.numeric.advance.advance`.  This module
holds the physical data (:class:`FullModel`, SI floats) and cuts a flight into the pieces the generator
integrates.

**Pieces.** Between two breakpoints of the thrust (each point of a thrust curve, the burnout) the thrust
and the propellant flow are linear in t and the right-hand side is smooth: each piece is one ``advance``,
with its own T₀ + T₁ t and μ₀ + μ₁ t, so no step straddles a kink or the jump at burnout.  The time is
scaled per piece, τ = 1 + ω_s t, by a bound ω_s of the yaw frequency (λ of (5) at the smallest inertia, the
speed bounded by all the impulse so far on the lightest mass), so the generator's step rule (4 steps per
radian) serves any rocket.  A flight to a range X ends in the piece where x passes X: the time to X from the
piece's start is found by Newton's method on x(Δt) (ẋ is the derivative), to ``NEWTON_TOLERANCE``, safeguarded
by bisection (:mod:`rocket_sym.numeric.full_range`); a flight that does not arrive within
``RANGE_TIME_FACTOR`` X/V₁ is refused, naming what slows it.

**Mach tables.** A coefficient given as a table of the Mach number Ma = V/a_s is piecewise linear in Ma:
on one segment of the table it is C₀ + (dC/dMa) Ma, and the generated system takes C₀ and dC/dMa as
parameters (:func:`rocket_sym.symbolic.full.derive_mach_table`), so the table is data, not code: one
compiled integrator serves every table.  A piece of flight ends where Ma reaches a point of the table
(found by regula falsi on the time, to ``MACH_TOLERANCE``) and the next piece takes the next segment's
line: no integration step straddles a kink of the table, and the fixed-step scheme keeps its order.
Outside the table the end values hold; the flight's Mach range is returned (``mach_min``, ``mach_max``)
so that a caller can say so.

Examples
--------
>>> model = FullModel.report(M=8.39, I=1.016, L=1.28, A=3.83e-3, D=0.0699, T=5783.0, C_N_alpha=8.0,
...                          C_M_alpha=6.0, rho_a=1.03, mu=2.49, r_e=0.51)
>>> flight = integrate(model, speed=231.5, end=("range", 500.0))
>>> abs(float(flight.x[0]) - 500.0) < 1e-8
True
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace

import numpy as np

from rocket_sym.errors import InputError
from rocket_sym.numeric.full_range import FOUND, NEWTON_TOLERANCE, RANGE_TIME_FACTOR, ran_away, refuse, to_range

__all__ = ["FullModel", "FullFlight", "integrate", "STANDARD_GRAVITY", "PARAMETER_NAMES", "NEWTON_TOLERANCE"]


STANDARD_GRAVITY = 9.80665
"""g, m/s² (the standard value, used when a rocket file does not give another)."""

PARAMETER_NAMES = ("rho_a", "A", "D", "L", "epsilon", "C_N_alpha", "C_M_alpha", "C_D", "C_M_q", "M", "I",
                   "kappa_I", "eta", "r_e", "g", "delta", "a_s", "s_m", "T", "t_b")
"""The order of the generated functions' parameter vector (checked against the symbolic model's)."""

_STATES = {"time": ("x", "y", "vx", "vy", "theta", "q", "m"), "range": ("t", "y", "vx", "vy", "theta", "q", "m")}


@dataclass(frozen=True)
class FullModel:
    """A rocket's data for the fuller model, SI floats (the parameters of :mod:`rocket_sym.symbolic.full`).

    Attributes
    ----------
    rho_a, A, D, L, epsilon, C_N_alpha, C_M_alpha : float
        As in the report (kg/m³, m², m, m, 1, per rad, per rad).
    C_D : float
        Drag coefficient (0: no drag).
    C_M_q : float
        C_mq + C_mα̇ per unit q D/(2V), negative = damping (0: none).
    M, I : float
        Mass (kg) and transverse inertia (kg m²) at launch.
    kappa_I : float
        dI/dm, m²: inertia lost per kg of propellant burnt.
    eta : float
        μ/T, s/m: mass flow per unit thrust (the jet damping is η T(t) r_e²).
    r_e : float
        Jet-damping radius, m.
    g : float
        Gravity, m/s² (0: none).
    delta : float
        Dive angle below the horizon at launch, rad (negative: a climb); the yaw plane is vertical, y up.
    a_s : float
        Speed of sound, m/s (the Mach number V/a_s of the tables; from the atmosphere at launch,
        :mod:`rocket_sym.numeric.atmosphere`).
    s_m : float
        1: the mass falls with the propellant burnt; 0: constant mass (assumption 5).
    T : float
        Constant thrust, N (used when ``thrust_curve`` is None).
    t_b : float
        Burning time of the constant thrust, s (``inf``: thrust throughout, assumption 7).
    thrust_curve : tuple or None
        ``(times_s, thrusts_N)`` from launch, piecewise linear, zero outside.
    mass_flow_curve : tuple or None
        ``(times_s, flows_kg_per_s)``: the propellant flow the mass loses, when it is not η T(t) (the
        thrust continued beyond burnout while the propellant is spent).
    C_N_alpha_table, C_M_alpha_table, C_D_table : tuple or None
        ``(mach_numbers, values)``: piecewise linear in Ma = V/a_s, held at the end values outside the
        table; None: the constant of the same name (which the linear theory uses).
    """

    rho_a: float
    A: float
    D: float
    L: float
    epsilon: float
    C_N_alpha: float
    C_M_alpha: float
    C_D: float
    C_M_q: float
    M: float
    I: float
    kappa_I: float
    eta: float
    r_e: float
    g: float
    delta: float
    a_s: float
    s_m: float
    T: float
    t_b: float
    thrust_curve: tuple | None = None
    mass_flow_curve: tuple | None = None
    C_N_alpha_table: tuple | None = None
    C_M_alpha_table: tuple | None = None
    C_D_table: tuple | None = None
    extra: dict = field(default_factory=dict, compare=False)

    @classmethod
    def report(cls, M, I, L, A, D, T, C_N_alpha, C_M_alpha, rho_a, mu=0.0, r_e=0.0, epsilon=0.0):
        """The report's rocket: assumptions 2-7 (no drag, damping or gravity; constant everything).

        Parameters
        ----------
        M, I, L, A, D, T, C_N_alpha, C_M_alpha, rho_a, mu, r_e, epsilon : float
            SI values as in :meth:`rocket_sym.numeric.rocket.Rocket.symbol_values`.

        Returns
        -------
        FullModel
        """
        return cls(rho_a=rho_a, A=A, D=D, L=L, epsilon=epsilon, C_N_alpha=C_N_alpha, C_M_alpha=C_M_alpha,
                   C_D=0.0, C_M_q=0.0, M=M, I=I, kappa_I=0.0, eta=mu / T, r_e=r_e, g=0.0, delta=0.0,
                   a_s=340.0, s_m=0.0, T=T, t_b=math.inf)

    def vector(self) -> np.ndarray:
        """The parameter vector in :data:`PARAMETER_NAMES` order."""
        return np.array([getattr(self, n) for n in PARAMETER_NAMES], float)

    def tables(self) -> dict:
        """The generation-time tables, keyword arguments of :func:`rocket_sym.codegen.full_model.full_rhs`."""
        return {"thrust": self.thrust_curve, "mass_flow": self.mass_flow_curve, "C_N_alpha": self.C_N_alpha_table,
                "C_M_alpha": self.C_M_alpha_table, "C_D": self.C_D_table}

    def breakpoints(self) -> tuple[float, ...]:
        """Times (s, > 0) where the right-hand side has a kink or a jump: thrust points, burnout."""
        points = set()
        for curve in (self.thrust_curve, self.mass_flow_curve):
            if curve is not None:
                points.update(float(v) for v in curve[0])
        if self.thrust_curve is None and math.isfinite(self.t_b):
            points.add(self.t_b)
        return tuple(sorted(p for p in points if p > 0))

    def impulse(self, until: float = math.inf) -> float:
        """Impulse of the thrust from launch to ``until`` (N s; inf for a thrust that never stops)."""
        if self.thrust_curve is not None:
            times, values = (np.asarray(v, float) for v in self.thrust_curve)
            if until < times[-1]:
                cut = np.searchsorted(times, until)
                values = np.append(values[:cut], np.interp(until, times, values))
                times = np.append(times[:cut], until)
            return float(np.sum(np.diff(times) * (values[1:] + values[:-1]) / 2))
        return self.T * min(self.t_b, until) if self.T else 0.0

    def with_changes(self, **changes) -> "FullModel":
        """A copy with some fields changed."""
        return replace(self, **changes)

    def max_thrust(self) -> float:
        """The largest thrust, N."""
        if self.thrust_curve is not None:
            return float(max(self.thrust_curve[1]))
        return self.T

    def has_mach_tables(self) -> bool:
        """Whether any coefficient is given as a table of the Mach number."""
        return any(t is not None for t in (self.C_N_alpha_table, self.C_M_alpha_table, self.C_D_table))

    def largest_C_M_alpha(self) -> float:
        """The largest C_Mα, constant or over the table."""
        if self.C_M_alpha_table is not None:
            return float(max(self.C_M_alpha_table[1]))
        return self.C_M_alpha

    def smallest_inertia(self) -> float:
        """The inertia at the smallest mass the flight can reach (burnout), kg m²."""
        return self.I - self.kappa_I * self.mass_lost()

    def mass_lost(self) -> float:
        """Mass (kg) the rocket loses over the whole flight: none with s_m = 0, at most M."""
        return min(self.propellant_spent(), self.M) if self.s_m else 0.0

    def propellant_spent(self) -> float:
        """Mass (kg) the propellant flow removes over the whole flight (inf for a flow that never stops)."""
        if self.mass_flow_curve is not None:
            times, values = (np.asarray(v, float) for v in self.mass_flow_curve)
            return float(np.sum(np.diff(times) * (values[1:] + values[:-1]) / 2))
        if self.thrust_curve is not None:
            return self.eta * self.impulse()
        return self.eta * self.T * self.t_b if self.eta and self.T else 0.0


@dataclass(frozen=True)
class FullFlight:
    """A batch of flights of the fuller model, sampled at the end (or along, with ``points``).

    Attributes
    ----------
    t, x, y, vx, vy, theta, q, m : numpy.ndarray
        Shape ``(n_cases,)`` at the end, or ``(n_samples, n_cases)`` with samples.
    alpha_max : numpy.ndarray or None
        With ``record=True``: the largest |α| (rad) over the samples of the first flight; else None.
    steps : dict or None
        With ``record=True``: ``t, x, y, vx, vy, theta, q, m`` of the first case at launch and after every
        integration step (arrays).
    mach_min, mach_max : numpy.ndarray or None
        The smallest and largest Mach number V/a_s of each flight at the ends of its pieces (and, for the
        first flight with ``record=True``, over its samples).
    """

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    vx: np.ndarray
    vy: np.ndarray
    theta: np.ndarray
    q: np.ndarray
    m: np.ndarray
    alpha_max: np.ndarray | None
    steps: dict | None = None
    mach_min: np.ndarray | None = None
    mach_max: np.ndarray | None = None

    @property
    def speed(self) -> np.ndarray:
        """V = (ẋ² + ẏ²)^(1/2), m/s."""
        return np.hypot(self.vx, self.vy)

    @property
    def alpha(self) -> np.ndarray:
        """α = θ − atan(ẏ/ẋ), rad."""
        return self.theta - np.arctan(self.vy / self.vx)

    def to_dict(self) -> dict:
        """Plain lists for JSON."""
        out = {f.name: np.asarray(getattr(self, f.name)).tolist() for f in fields(self) if f.name != "steps"}
        if self.steps is not None:
            out["steps"] = {k: v.tolist() for k, v in self.steps.items()}
        return out


_GENERATOR_STATES = ("downrange", "y", "vx", "vy", "theta", "q", "m")
_GENERATOR_CONSTANTS = ("rho_a", "A", "D", "L", "epsilon", "C_N_alpha", "C_M_alpha", "C_D", "a_s", "C_M_q", "M", "I",
                        "kappa_I", "eta", "r_e", "g", "delta", "s_m")
_COEFFICIENTS = (("C_N_alpha", "dC_N_dMa"), ("C_M_alpha", "dC_M_dMa"), ("C_D", "dC_D_dMa"))
MACH_TOLERANCE = 1e-12
"""Tolerance on the Mach number where a flight crosses a point of a Mach table (the piece ends there)."""
MACH_ITERATIONS = 40
MAX_MACH_CROSSINGS = 64
"""Crossings of table points allowed within one piece of thrust (a flight oscillating about a point)."""


def _piece(curve, t0, t1):
    """(c0, c1) of the linear c0 + c1 t equal to the piecewise-linear ``curve`` on (t0, t1), zero outside."""
    times, values = (np.asarray(v, float) for v in curve)
    if t0 >= times[-1] or t1 <= times[0]:
        return 0.0, 0.0
    middle = 0.5 * (t0 + t1)
    k = int(np.clip(np.searchsorted(times, middle) - 1, 0, len(times) - 2))
    slope = (values[k + 1] - values[k]) / (times[k + 1] - times[k])
    return values[k] - slope * times[k], slope


class _MachTable:
    """The model's Mach tables on their common points: per segment j (−1 below, n − 1 above) C₀ and dC/dMa.

    Each table is piecewise linear on the union of the tables' points (np.interp there is exact), and
    held at its end values outside (dC/dMa = 0); the lines come from the generated
    ``mach_segment_intercept`` and ``mach_segment_slope`` (:func:`rocket_sym.symbolic.full.derive_mach_table`).
    """

    def __init__(self, model: "FullModel"):
        tables = {"C_N_alpha": model.C_N_alpha_table, "C_M_alpha": model.C_M_alpha_table, "C_D": model.C_D_table}
        tables = {k: (np.asarray(v[0], float), np.asarray(v[1], float)) for k, v in tables.items() if v is not None}
        self._tables = tables
        self._lines(np.unique(np.concatenate([mach for mach, _ in tables.values()])))
        # A point where no coefficient's line changes is no kink: the flight need not stop there (a constant
        # table then flies exactly as the constant).
        kink = np.zeros(self.points.size, bool)
        for intercept, slope in self.lines.values():
            kink |= (intercept[1:] != intercept[:-1]) | (slope[1:] != slope[:-1])
        if not kink.all():
            self._lines(self.points[kink])

    def _lines(self, points):
        from rocket_sym.codegen.formula_modules import fuller_module

        generated = fuller_module()
        self.points, self.lines = points, {}
        for name, (mach, values) in self._tables.items():
            at = np.interp(points, mach, values) if points.size else np.interp([mach[0]], mach, values)
            ends = dict(C_k=at[:-1], C_k1=at[1:], Ma_k=points[:-1], Ma_k1=points[1:])
            self.lines[name] = (np.concatenate([[at[0]], generated.mach_segment_intercept(**ends), [at[-1]]]),
                                np.concatenate([[0.0], generated.mach_segment_slope(**ends), [0.0]]))
            if not points.size:  # constant: one segment
                self.lines[name] = (at[:1], np.zeros(1))

    def segment(self, mach):
        """The segment of each Mach number: −1 below the first point, n − 1 at or above the last."""
        return np.searchsorted(self.points, mach, side="right") - 1

    def bounds(self, segment):
        """Lower and upper Mach number of each segment (±inf outside the table)."""
        padded = np.concatenate([[-np.inf], self.points, [np.inf]])
        return padded[segment + 1], padded[segment + 2]

    def parameters(self, segment) -> dict:
        """C₀ and dC/dMa of each tabulated coefficient on the given segments."""
        out = {}
        for (name, slope_name) in _COEFFICIENTS:
            if name in self.lines:
                out[name], out[slope_name] = (a[segment + 1] for a in self.lines[name])
        return out


def _pieces_params(model: FullModel, p, t0, t1, table=None, segment=None):
    """The generator's parameters (arrays over the cases) for the piece (t0, t1) of the flight."""
    params = {n: p[:, PARAMETER_NAMES.index(n)] for n in _GENERATOR_CONSTANTS}
    params.update({slope: np.zeros(len(p)) for _, slope in _COEFFICIENTS})
    if table is not None:
        params.update(table.parameters(segment))
    if model.thrust_curve is not None:
        T0, T1 = _piece(model.thrust_curve, t0, t1)
        thrust = (np.full(len(p), T0), np.full(len(p), T1))
    else:
        on = (t0 < p[:, PARAMETER_NAMES.index("t_b")]).astype(float)
        thrust = (on * p[:, PARAMETER_NAMES.index("T")], np.zeros(len(p)))
    if model.mass_flow_curve is not None:
        mu0, mu1 = _piece(model.mass_flow_curve, t0, t1)
        flow = (np.full(len(p), mu0), np.full(len(p), mu1))
    else:
        flow = (params["eta"] * thrust[0], params["eta"] * thrust[1])
    params.update(T0=thrust[0], T1=thrust[1], mu0=flow[0], mu1=flow[1])
    return params


def _run(params, omega, t0, z, duration, record=None):
    """``advance`` the generator's model "full" by ``duration`` seconds from time t0 and state z (7 x n)."""
    from rocket_sym.numeric.advance import sample
    from rocket_sym.numeric.rk8_kernel import advance

    state = dict(zip(_GENERATOR_STATES, z))
    params = {**params, "omega_s": omega}
    tau0 = 1.0 + omega * t0
    if record is not None:
        one = {k: float(np.atleast_1d(v)[0]) for k, v in params.items()}
        trace = sample("full", one, float(tau0[0]), {k: float(v[0]) for k, v in state.items()},
                       float(omega[0] * duration[0]), points=33)
        t = (trace["tau"] - 1.0) / one["omega_s"]
        record.extend(np.array([t[k], *(trace[n][k] for n in _GENERATOR_STATES)]) for k in range(1, len(t)))
    end = advance("full", params, tau0, state, omega * duration)
    return np.vstack([np.atleast_1d(end[n]) for n in _GENERATOR_STATES])


def _omega(model, wave, v_launch, m_min, t_end):
    """A bound of the yaw frequency (rad/s) up to ``t_end``: all the impulse so far on the lightest mass."""
    v_bound = v_launch + model.impulse(t_end) / max(m_min, 1e-300) + model.g * t_end
    return max(wave * v_bound, 1e-6)


def _subset(params, mask):
    return {k: v[mask] for k, v in params.items()}


def _to_mach(params, omega, tc, zc, dt_end, mach_end, boundary, a_s):
    """The time from tc where the Mach number V/a_s reaches ``boundary`` within (0, dt_end): (dt, state).

    Regula falsi with the Illinois modification on the bracket [0, dt_end] (Ma − boundary changes sign on
    it); the flight's Mach number with the segment's own coefficients is smooth in the time.
    """
    lo, hi = np.zeros_like(dt_end), dt_end.copy()
    f_lo = np.hypot(zc[2], zc[3]) / a_s - boundary
    f_hi = mach_end - boundary
    side = np.zeros(dt_end.size, int)
    # A flight that has just crossed a point and turns back (a speed peak at the point) starts on it: its
    # crossing is where it is (dt = 0), and the bracket would hold no change of sign.
    at_start = np.abs(f_lo) <= MACH_TOLERANCE
    dt, z_try = hi.copy(), None
    for iteration in range(MACH_ITERATIONS + 64):
        # A case whose bracket has closed (f_hi = f_lo) takes the midpoint, not 0/0; past MACH_ITERATIONS
        # (a bracket that regula falsi shrinks from one side only) every case bisects, which closes it.
        den = f_hi - f_lo
        step = np.divide(f_hi * (hi - lo), den, out=(hi - lo) / 2, where=den != 0)
        if iteration >= MACH_ITERATIONS:
            step = (hi - lo) / 2
        dt = np.where(at_start, 0.0, np.clip(hi - step, lo, hi))
        z_try = _run(params, omega, tc, zc, dt)
        f = np.hypot(z_try[2], z_try[3]) / a_s - boundary
        # Done where Ma is at the point, or where the bracket has closed to the time's rounding: there the
        # integrator's own rounding (its step count changes with the duration) is all that is left of f.
        closed = (hi - lo) <= 1e-13 * np.maximum(hi, 1.0)
        if np.all((np.abs(f) <= MACH_TOLERANCE) | closed | at_start):
            return dt, z_try
        low_side = np.sign(f) == np.sign(f_lo)
        # Illinois: halve the function value kept at the end that stays twice in a row.
        f_hi = np.where(low_side & (side == 1), f_hi / 2, f_hi)
        f_lo = np.where(~low_side & (side == -1), f_lo / 2, f_lo)
        lo, f_lo = np.where(low_side, dt, lo), np.where(low_side, f, f_lo)
        hi, f_hi = np.where(low_side, hi, dt), np.where(low_side, f_hi, f)
        side = np.where(low_side, 1, -1)
    raise ArithmeticError(f"the crossing of Mach {float(boundary[0]):.6g} was not found in {MACH_ITERATIONS + 64} "
                          "iterations")


def _cross(params, omega, tc, zc, dt, z_end, table, segment, a_s):
    """End the piece where Ma reaches the point of the table beyond which its end lies (no step on a kink).

    Returns
    -------
    dt, z_end, crossing, step
        The ends (changed where ``crossing``) and the segment's step there (+1 up, −1 down).
    """
    mach_end = np.hypot(z_end[2], z_end[3]) / a_s
    low, high = table.bounds(segment)
    up, down = mach_end > high + MACH_TOLERANCE, mach_end < low - MACH_TOLERANCE
    crossing = up | down
    if crossing.any():
        dt, z_end = dt.copy(), z_end.copy()
        dt[crossing], z_end[:, crossing] = _to_mach(
            _subset(params, crossing), omega[crossing], tc[crossing], zc[:, crossing], dt[crossing],
            mach_end[crossing], np.where(up, high, low)[crossing], a_s[crossing])
    return dt, z_end, crossing, np.where(up, 1, -1)


def _shorten_past_table(params, omega, tc, zc, dt, z_end, table, segment, a_s):
    """Shorten the trial run of a piece where the segment's line, carried far past its points, blew it up.

    A piece is first flown whole with its segment's coefficients; a fast flight can go so far past the
    segment that the extrapolated line makes the rocket unstable and the state overflows or tumbles
    (:func:`~rocket_sym.numeric.full_range.ran_away`).  For those cases a
    shorter run that still ends past a point of the table is found (halving, then bisection between a run
    inside the segment and one that overflowed), so that the crossing is located as usual.
    """
    bad = ran_away(z_end)  # overflowed, or tumbling (a finite but wild end would misplace the crossing)
    if not bad.any():
        return dt, z_end
    dt, z_end = dt.copy(), z_end.copy()
    low, high = table.bounds(segment)
    for i in np.flatnonzero(bad):
        one = {k: np.atleast_1d(v)[i:i + 1] for k, v in params.items()}
        ok, nan = 0.0, float(dt[i])
        for _ in range(60):
            trial = nan / 2 if ok == 0.0 and nan > dt[i] * 2.0 ** -20 else (ok + nan) / 2
            z = _run(one, omega[i:i + 1], tc[i:i + 1], zc[:, i:i + 1], np.array([trial]))
            if ran_away(z).any():
                nan = trial
                continue
            mach = float(np.hypot(z[2, 0], z[3, 0]) / a_s[i])
            if mach > high[i] + MACH_TOLERANCE or mach < low[i] - MACH_TOLERANCE:
                dt[i], z_end[:, i] = trial, z[:, 0]
                break
            ok = trial
        else:
            raise InputError(f"the fuller flight runs away (overflow or tumbling) inside the Mach table's segment "
                             f"{low[i]:.6g} to {high[i]:.6g} (speed {float(np.hypot(zc[2, i], zc[3, i])):.6g} m/s at "
                             f"{float(tc[i]):.6g} s): full_model.mach_table's C_Mα there or full_model.pitch_damping "
                             "does not hold the yaw")
    return dt, z_end


def integrate(model: FullModel, speed, theta1=0.0, thetadot1=0.0, end=("range", 1000.0), parameters=None,
              record=False):
    """Integrate flights of the fuller model from launch to a range or a time.

    Parameters
    ----------
    model : FullModel
        The rocket (its tables are shared by the batch).
    speed : array_like
        Launching speed V₁, m/s (along x: the report's axes).
    theta1 : array_like
        Initial yaw angle θ₁, rad.
    thetadot1 : array_like
        Initial yaw rate (dθ/dt)₁, rad/s.
    end : ("range", X) or ("time", T)
        X in m from the launch point, T in s from launch.
    parameters : numpy.ndarray, optional
        ``(n_cases, 20)`` parameter vectors (:data:`PARAMETER_NAMES`) instead of the model's, for batches
        that vary the constants; the tables and breakpoints stay the model's.
    record : bool
        Also return the first flight sampled along (32 samples per piece, ``FullFlight.steps``) and its
        largest angle of attack.

    Returns
    -------
    FullFlight
        The states at the end (and with ``record``, the first flight along).

    Raises
    ------
    InputError
        For a non-positive speed, end or a non-finite input.
    """
    kind, value = end
    if kind not in ("range", "time"):
        raise InputError(f"end must be ('range', metres) or ('time', seconds), got {end!r}")
    if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
        raise InputError(f"the {kind} to fly must be a finite number > 0, got {value!r}")
    speed, theta1, thetadot1 = np.broadcast_arrays(*(np.atleast_1d(np.asarray(a, float))
                                                     for a in (speed, theta1, thetadot1)))
    if not np.all(np.isfinite(speed)) or np.any(speed <= 0):
        raise InputError("speed (the launching speed V1) must be finite and > 0 m/s")
    n = speed.size
    p = np.tile(model.vector(), (n, 1)) if parameters is None else np.asarray(parameters, float).reshape(n, -1)
    table = _MachTable(model) if model.has_mach_tables() else None
    z = np.vstack([np.zeros(n), np.zeros(n), speed.ravel(), np.zeros(n), theta1.ravel(), thetadot1.ravel(),
                   p[:, PARAMETER_NAMES.index("M")]])
    a_s = p[:, PARAMETER_NAMES.index("a_s")]
    wave = math.sqrt(max(model.largest_C_M_alpha(), 0.0) * model.rho_a * model.A * model.D
                     / (2 * max(model.smallest_inertia(), 1e-300)))  # rad of yaw phase per metre
    m_min = model.M - model.mass_lost()
    v_launch = float(np.max(speed))
    trace = [np.concatenate([[0.0], z[:, 0]])] if record else None
    t_now = np.zeros(n)
    done = np.zeros(n, bool)
    mach = speed.ravel() / a_s
    segment = table.segment(mach) if table is not None else None
    mach_range = [mach.copy(), mach.copy()]
    breaks = [b for b in model.breakpoints() if kind == "range" or b < value]
    pieces = list(zip([0.0] + breaks, breaks + [value if kind == "time" else math.inf]))
    t_limit = RANGE_TIME_FACTOR * value / float(np.min(speed))
    for t0, t1 in pieces:
        last = not math.isfinite(t1)
        omega_piece = _omega(model, wave, v_launch, m_min, t1 if not last else t0 + 60.0)
        pending = ~done
        for _ in range(MAX_MACH_CROSSINGS):
            idx = np.flatnonzero(pending)
            if not idx.size:
                break
            params = _pieces_params(model, p[idx], t0, t1, table, None if table is None else segment[idx])
            omega = np.full(idx.size, omega_piece)
            zc, tc = z[:, idx], t_now[idx]
            if last:
                dt, z_end = np.maximum(t_limit - tc, 0.0), np.empty_like(zc)
                reach = np.ones(idx.size, bool)
            else:
                dt = t1 - tc
                z_end = _run(params, omega, tc, zc, dt)
                if table is not None:
                    dt, z_end = _shorten_past_table(params, omega, tc, zc, dt, z_end, table, segment[idx],
                                                    a_s[idx])
                reach = (z_end[0] >= value) if kind == "range" else np.zeros(idx.size, bool)
            status = np.full(idx.size, FOUND)
            if reach.any():  # the flight reaches x = value in this piece
                dt[reach], z_end[:, reach], status[reach] = to_range(
                    _run, _subset(params, reach), omega[reach], tc[reach], zc[:, reach], value, dt[reach],
                    reached=not last)
            crossing = np.zeros(idx.size, bool)
            if table is not None:  # a crossing before the end: the piece ends there (no step on a kink)
                dt, z_end, crossing, step = _cross(params, omega, tc, zc, dt, z_end, table, segment[idx], a_s[idx])
                segment[idx[crossing]] += step[crossing]
                reach &= ~crossing
            for k in np.flatnonzero(reach & (status != FOUND))[:1]:  # cannot reach X (no crossing ends it first)
                refuse(params, int(k), float(tc[k] + dt[k]), z_end[:, k], value, int(status[k]))
            if record and idx[0] == 0:
                _run(_subset(params, slice(0, 1)), omega[:1], tc[:1], zc[:, :1], dt[:1], trace)
            z[:, idx] = z_end
            t_now[idx] = np.where(crossing | reach, tc + dt, t1)
            done[idx[reach]] = True
            pending[idx[~crossing]] = False
            speed_now = np.hypot(z_end[2], z_end[3]) / a_s[idx]
            mach_range[0][idx] = np.minimum(mach_range[0][idx], speed_now)
            mach_range[1][idx] = np.maximum(mach_range[1][idx], speed_now)
        else:
            raise ArithmeticError(f"more than {MAX_MACH_CROSSINGS} crossings of the Mach table's points in one "
                                  f"piece of thrust ({t0:.6g} s to {t1:.6g} s)")
        if done.all():
            break
    alpha_max = steps = None
    if record:
        rows = np.array(trace)
        steps = {name: rows[:, i] for i, name in enumerate(("t", "x", "y", "vx", "vy", "theta", "q", "m"))}
        alpha_max = np.array([np.max(np.abs(rows[:, 5] - np.arctan(rows[:, 4] / rows[:, 3])))])
        first = np.hypot(rows[:, 3], rows[:, 4]) / a_s[0]
        mach_range[0][0] = min(mach_range[0][0], first.min())
        mach_range[1][0] = max(mach_range[1][0], first.max())
    return FullFlight(t=t_now, x=z[0], y=z[1], vx=z[2], vy=z[3], theta=z[4], q=z[5], m=z[6], alpha_max=alpha_max,
                      steps=steps, mach_min=mach_range[0], mach_max=mach_range[1])
