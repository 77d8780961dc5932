"""The fuller planar model integrated: physical units, exact angles, burnout, drag, damping, gravity.

The equations are :mod:`rocket_sym.symbolic.full`'s, generated to CasADi by
:mod:`rocket_sym.codegen.full_model`; this module holds the physical data (:class:`FullModel`, SI floats),
and integrates a batch of flights with the fixed-step 8th-order Runge-Kutta method of
:mod:`rocket_sym.numeric.rk8`.

**Segments.** The right-hand side is smooth between the breakpoints of the thrust (each point of a thrust
curve, the burnout), which are known times: the flight is cut there and each piece is integrated in time t
with its own step count, so no step straddles a kink.  A flight ending at a range X is integrated in time
up to the last breakpoint before it reaches X, then in range x (d/dx = (1/ẋ) d/dt, the second form of
the same system) from there to X exactly.  Mach tables are piecewise linear: a step that crosses one of
their points is only second-order accurate there (keep the tables smooth, or fine).

**Steps.** The yaw phase advances by 2π/λ per unit of range whatever the speed (λ of (5), at the largest
C_Mα and the smallest inertia): a piece of range Δx gets ``STEPS_PER_RADIAN`` steps per radian of phase,
a piece of time Δt the same at a bound of the speed.

Examples
--------
>>> model = FullModel.report(M=8.39, I=1.016, L=1.28, A=3.83e-3, D=0.0699, T=5783.0, C_N_alpha=8.0,
...                          C_M_alpha=6.0, rho_a=1.03, mu=2.49, r_e=0.51)
>>> flight = integrate(model, speed=231.5, end=("range", 500.0))
>>> round(float(flight.x[-1]), 9)
500.0
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace
from functools import lru_cache

import casadi
import numpy as np

from rocket_sym.errors import InputError

__all__ = ["FullModel", "FullFlight", "integrate", "STEPS_PER_RADIAN", "MIN_STEPS", "STANDARD_GRAVITY",
           "PARAMETER_NAMES", "MAX_STEPS"]

STEPS_PER_RADIAN = 4.0
"""RK8 steps per radian of yaw phase: at 4 the report's θ₁ case at 1e-4 rad is within 2e-10 of the linear model,
the quadratic departure itself (at 2 steps per radian, 2.5e-9)."""

MIN_STEPS = 4
"""Fewest steps of any piece of a flight."""

MAX_STEPS = 200_000
"""Most steps of one piece (some 50,000 radians of yaw phase); longer flights are refused."""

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
    alpha_max : numpy.ndarray
        Largest |α| along each flight (rad), from the step points.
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
    alpha_max: np.ndarray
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


@lru_cache(maxsize=64)
def _stepper(form: str, n_steps: int, key):
    """``n_steps`` RK8 steps of the generated right-hand side on ``w = [z, s, h, p, s_hi]``, all steps' states.

    In time, the stage times are held below ``s_hi`` (just short of the piece's end): the last stage of a
    piece ending at burnout sees the thrust still on, the thrust of the piece it belongs to.
    """
    from rocket_sym.codegen.full_model import full_parameter_names, full_rhs, full_state_names
    from rocket_sym.numeric.rk8 import rk8_step

    if full_parameter_names() != PARAMETER_NAMES or full_state_names(form) != _STATES[form]:
        raise ArithmeticError("the fuller model's parameters or states changed order")
    rhs = full_rhs(form, **dict(key))
    n_z, n_p = rhs.size1_in(1), rhs.size1_in(2)
    s_, z_, p_, hi_ = casadi.SX.sym("s"), casadi.SX.sym("z", n_z), casadi.SX.sym("p", n_p), casadi.SX.sym("hi")
    inside = casadi.fmin(s_, hi_) if form == "time" else s_
    f = casadi.Function("f", [s_, z_, p_, hi_], [rhs(inside, z_, p_)], ["s", "z", "p", "hi"], ["dz"])
    step = rk8_step(f, n_z)
    w = casadi.SX.sym("w", n_z + 3 + n_p)
    z, s, h, p, hi = w[:n_z], w[n_z], w[n_z + 1], w[n_z + 2:n_z + 2 + n_p], w[-1]
    one = casadi.Function("one", [w], [casadi.vertcat(step(s, z, h, p, hi), s + h, h, p, hi)])
    return one.mapaccum(n_steps)


def _key(model: FullModel):
    def freeze(table):
        return None if table is None else (tuple(map(float, table[0])), tuple(map(float, table[1])))
    return tuple((k, freeze(v)) for k, v in model.tables().items())


def _advance(models, form, w0, n_steps):
    """Advance each column of ``w0`` by ``n_steps``; returns all step states (n_w, n_steps, n_cases)."""
    f = _stepper(form, n_steps, _key(models))
    n_w, n = w0.shape
    flat = _mapped(f, n)(w0).full()  # (n_w, n * n_steps), case after case
    return flat.reshape(n_w, n, n_steps).transpose(0, 2, 1)


@lru_cache(maxsize=128)
def _mapped(f, n):
    return f.map(n)


def _steps(phase: float) -> int:
    return max(MIN_STEPS, int(math.ceil(STEPS_PER_RADIAN * phase)))


def _alpha(z, form):
    vx, vy, theta = z[2], z[3], z[4]
    return np.abs(theta - np.arctan(vy / vx))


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
        Also return the states at every integration step of the first case (``FullFlight.steps``).

    Returns
    -------
    FullFlight
        The states at the end, and the largest |α| along each flight.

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
    z = np.vstack([np.zeros(n), np.zeros(n), speed.ravel(), np.zeros(n), theta1.ravel(), thetadot1.ravel(),
                   p[:, PARAMETER_NAMES.index("M")]])
    s = np.zeros(n)
    wave = math.sqrt(max(model.largest_C_M_alpha(), 0.0) * model.rho_a * model.A * model.D
                     / (2 * max(model.smallest_inertia(), 1e-300)))  # rad of yaw phase per metre
    m_min = model.M - model.mass_lost()
    v_launch = float(np.max(speed))
    alpha_max = _alpha(z, "time")
    trace = [np.concatenate([[0.0], z[:, 0]])] if record else None
    done = np.zeros(n, bool)
    breaks = [b for b in model.breakpoints() if kind == "range" or b < value]
    t_now = 0.0
    for t_next in breaks + ([value] if kind == "time" else []):
        active = ~done
        dt = t_next - t_now
        # A bound of the speed over the piece: all the impulse so far on the lightest mass, and gravity.
        v_bound = v_launch + model.impulse(t_next) / max(m_min, 1e-300) + model.g * t_next
        n_steps = _steps(wave * v_bound * dt)
        if n_steps > MAX_STEPS:
            raise InputError(f"the flight needs {n_steps} steps in one piece (more than {MAX_STEPS}): the "
                             f"speed bound {v_bound:.4g} m/s over {dt:.4g} s is beyond the model's use")
        hi = np.full(active.sum(), t_next - 4 * np.spacing(t_next))
        w0 = np.vstack([z[:, active], s[active], np.full(active.sum(), dt / n_steps), p[active].T, hi])
        states = _advance(model, "time", w0, n_steps)
        x_end = states[0, -1]
        crossing = np.zeros(n, bool)
        if kind == "range":
            crossing[active] = x_end >= value
        keep = active & ~crossing
        sel = ~crossing[active]
        z[:, keep] = states[:7, -1, sel]
        s[keep] = t_next  # exactly: the next piece starts on the breakpoint, not a rounding short of it
        alpha_max[keep] = np.maximum(alpha_max[keep], _alpha(states[:7, :, sel], "time").max(axis=0))
        if record and keep[0]:
            trace.extend(np.concatenate([[states[7, k, 0]], states[:7, k, 0]]) for k in range(n_steps))
        if np.any(crossing):
            _finish_in_range(model, z, s, p, crossing, value, wave, alpha_max, trace if crossing[0] else None)
            done |= crossing
        t_now = t_next
        if done.all():
            break
    if kind == "range" and not done.all():
        rest = ~done
        _finish_in_range(model, z, s, p, rest, value, wave, alpha_max, trace if rest[0] else None)
    steps = None
    if record:
        rows = np.array(trace)
        steps = {name: rows[:, i] for i, name in enumerate(("t", "x", "y", "vx", "vy", "theta", "q", "m"))}
    return FullFlight(t=s.copy(), x=z[0], y=z[1], vx=z[2], vy=z[3], theta=z[4],
                      q=z[5], m=z[6], alpha_max=alpha_max, steps=steps)


def _finish_in_range(model, z, s, p, which, X, wave, alpha_max, trace=None):
    """From the time-form state of the cases ``which``, integrate in range to x = X (in place)."""
    x0 = z[0, which]
    span = float(np.max(X - x0))
    n_steps = _steps(wave * span)
    if n_steps > MAX_STEPS:
        raise InputError(f"the flight to x = {X:.6g} m needs {n_steps} steps (more than {MAX_STEPS})")
    zr = np.vstack([s[which], z[1:, which]])  # t replaces x as a state
    w0 = np.vstack([zr, x0, (X - x0) / n_steps, p[which].T, np.full(which.sum(), np.inf)])
    states = _advance(model, "range", w0, n_steps)
    end = states[:, -1]
    z[0, which] = end[7]
    z[1:, which] = end[1:7]
    s[which] = end[0]
    alpha_max[which] = np.maximum(alpha_max[which], _alpha(states[:7], "range").max(axis=0))
    if trace is not None:  # the first case is among ``which``: it is the first column
        trace.extend(np.concatenate([[states[0, k, 0], states[7, k, 0]], states[1:7, k, 0]])
                     for k in range(n_steps))
