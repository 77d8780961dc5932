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
piece's start is found by Newton's method on x(Δt) (ẋ is the derivative), to ``NEWTON_TOLERANCE``.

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
        Dive angle below the horizon at launch, rad; the yaw plane is vertical, y up.
    a_s : float
        Speed of sound, m/s (used by Mach tables only).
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
        ``(mach_numbers, values)``; None: the constants.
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
_GENERATOR_CONSTANTS = ("rho_a", "A", "D", "L", "epsilon", "C_N_alpha", "C_M_alpha", "C_D", "C_M_q", "M", "I",
                        "kappa_I", "eta", "r_e", "g", "delta", "s_m")
NEWTON_TOLERANCE = 1e-11
"""Relative tolerance on the range at the end of a flight to a range (Newton on the last piece's time)."""
NEWTON_ITERATIONS = 12


def _piece(curve, t0, t1):
    """(c0, c1) of the linear c0 + c1 t equal to the piecewise-linear ``curve`` on (t0, t1), zero outside."""
    times, values = (np.asarray(v, float) for v in curve)
    if t0 >= times[-1] or t1 <= times[0]:
        return 0.0, 0.0
    middle = 0.5 * (t0 + t1)
    k = int(np.clip(np.searchsorted(times, middle) - 1, 0, len(times) - 2))
    slope = (values[k + 1] - values[k]) / (times[k + 1] - times[k])
    return values[k] - slope * times[k], slope


def _pieces_params(model: FullModel, p, t0, t1):
    """The generator's parameters (arrays over the cases) for the piece (t0, t1) of the flight."""
    params = {n: p[:, PARAMETER_NAMES.index(n)] for n in _GENERATOR_CONSTANTS}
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
    from rocket_sym.numeric.advance import advance, sample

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
    if any(t is not None for t in (model.C_N_alpha_table, model.C_M_alpha_table, model.C_D_table)):
        raise InputError("Mach-number tables are derived (rocket_sym.symbolic.full.specialise) but the generated "
                         "integrator takes constant coefficients: give C_Nα, C_Mα, C_D as numbers")
    z = np.vstack([np.zeros(n), np.zeros(n), speed.ravel(), np.zeros(n), theta1.ravel(), thetadot1.ravel(),
                   p[:, PARAMETER_NAMES.index("M")]])
    wave = math.sqrt(max(model.largest_C_M_alpha(), 0.0) * model.rho_a * model.A * model.D
                     / (2 * max(model.smallest_inertia(), 1e-300)))  # rad of yaw phase per metre
    m_min = model.M - model.mass_lost()
    v_launch = float(np.max(speed))
    trace = [np.concatenate([[0.0], z[:, 0]])] if record else None
    t_now = np.zeros(n)
    done = np.zeros(n, bool)
    breaks = [b for b in model.breakpoints() if kind == "range" or b < value]
    pieces = list(zip([0.0] + breaks, breaks + [value if kind == "time" else math.inf]))
    for t0, t1 in pieces:
        active = np.flatnonzero(~done)
        if not active.size:
            break
        params = _pieces_params(model, p[active], t0, t1)
        last = not math.isfinite(t1)
        omega = np.full(active.size, _omega(model, wave, v_launch, m_min, t1 if not last else t0 + 60.0))
        zc = z[:, active]
        if not last:
            z_end = _run(params, omega, np.full(active.size, t0), zc, np.full(active.size, t1 - t0))
            crossing = (z_end[0] >= value) if kind == "range" else np.zeros(active.size, bool)
            keep = ~crossing
            if record and active[0] == 0 and keep[0]:
                _run(params, omega[:1], np.full(1, t0), zc[:, :1], np.full(1, t1 - t0), trace)
            z[:, active[keep]] = z_end[:, keep]
            t_now[active[keep]] = t1
            if not crossing.any():
                continue
            which = active[crossing]
            params = {k: v[crossing] for k, v in params.items()}
            omega = omega[crossing]
            zc = zc[:, crossing]
        else:
            which = active
        # The flight reaches x = value in this piece: Newton on the time from the piece's start.
        dt = np.maximum((value - zc[0]) / zc[2], 0.0)
        limit = (t1 - t0) if not last else math.inf
        for _ in range(NEWTON_ITERATIONS):
            dt = np.minimum(dt, limit)
            z_try = _run(params, omega, np.full(which.size, t0), zc, dt)
            miss = z_try[0] - value
            if np.all(np.abs(miss) <= NEWTON_TOLERANCE * value):
                break
            dt = dt - miss / z_try[2]
        else:
            raise ArithmeticError(f"the end at x = {value} m was not found in {NEWTON_ITERATIONS} iterations")
        if record and which[0] == 0:
            _run(params, omega[:1], np.full(1, t0), zc[:, :1], dt[:1], trace)
        z[:, which] = z_try
        t_now[which] = t0 + dt
        done[which] = True
        if not last and done.all():
            break
    alpha_max = steps = None
    if record:
        rows = np.array(trace)
        steps = {name: rows[:, i] for i, name in enumerate(("t", "x", "y", "vx", "vy", "theta", "q", "m"))}
        alpha_max = np.array([np.max(np.abs(rows[:, 5] - np.arctan(rows[:, 4] / rows[:, 3])))])
    return FullFlight(t=t_now, x=z[0], y=z[1], vx=z[2], vy=z[3], theta=z[4], q=z[5], m=z[6], alpha_max=alpha_max,
                      steps=steps)
