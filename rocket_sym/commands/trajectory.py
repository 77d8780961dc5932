"""``rocket-sym trajectory``: one trajectory of equations (20)-(22), as CSV or JSON.

JSON keys (the contract): ``distance, x, tau, theta, y, y_over_x`` (lists) and ``final_y_over_x``;
``distance`` is x - x1 in units of lambda/2pi.  Beyond the contract: ``thetadot, ydot, alpha`` (lists: the
yaw rate and lateral velocity d/dτ, the angle of attack), ``parameters`` (the case echoed: ``K, J, B, tau1,
theta1, thetadot1, length, points``) and, when every disturbance is zero, ``note``.  CSV: ``#`` lines
echoing the parameters (and the note), a header line, then one row per sample (``pandas.read_csv(...,
comment="#")`` reads it).  With
``--roll-rate`` (the rolling two-plane model, ``docs/rolling.md``) the contract's keys are the report's
plane (y, θ) and :data:`ROLLING_KEYS` follow (``theta_z, z, z_over_x, phi, roll_rate``, and ``final_z_over_x``).

Examples
--------
>>> import argparse
>>> args = argparse.Namespace(K=0.05, J=0.0, B=0.0, tau1=1.0, theta1=1.0, thetadot1=0.0, length=36.0,
...                           points=3, format="csv")
>>> print("\\n".join(render(compute(args), "csv").splitlines()[:2]))
# rocket-sym trajectory: K=0.05 J=0 B=0 tau1=1 theta1=1 thetadot1=0 length=36 points=3
distance,x,tau,theta,y,y_over_x,thetadot,ydot,alpha
"""

from __future__ import annotations

import csv
import io
import json
import sys

from rocket_sym.codegen.progress import quiet
from rocket_sym.errors import InputError
from rocket_sym.numeric.api import Trajectory, trajectory
from rocket_sym.numeric.input_limits import MAX_POINTS
from rocket_sym.report.output import json_text

__all__ = ["KEYS", "compute", "render", "run"]

KEYS = ("distance", "x", "tau", "theta", "y", "y_over_x")
"""The sampled quantities of the contract, in output order."""

EXTRA_KEYS = ("thetadot", "ydot", "alpha")
"""Sampled quantities after the contract's: dθ/dτ, dy/dτ and the angle of attack α = θ − ẏ/τ."""

PARAMETERS = ("K", "J", "B", "tau1", "theta1", "thetadot1", "length")
"""The case, echoed in the output."""

ZERO_NOTE = ("every disturbance (theta1, thetadot1, B) is zero: the rocket flies straight along its launch "
             "direction, theta = y = 0 throughout (the equations are linear and homogeneous)")


ROLLING_KEYS = ("theta_z", "z", "z_over_x", "phi", "roll_rate")
"""Added by ``--roll-rate`` (the rolling two-plane model): the second plane, the roll angle and rate."""

_ROLLING_OPTIONS = ("roll_acceleration", "roll_phase", "inertia_ratio", "trim")


def compute(args):
    """Integrate the case given by the parsed arguments.

    Parameters
    ----------
    args : argparse.Namespace
        ``K, J, B, tau1, theta1, thetadot1, length, points``; with ``roll_rate`` (not None) also
        ``roll_acceleration, roll_phase, inertia_ratio, trim``: the rolling model
        (:func:`rocket_sym.numeric.rolling.rolling_trajectory`).

    Returns
    -------
    Trajectory or RollingTrajectory
    """
    roll_rate = getattr(args, "roll_rate", None)
    if roll_rate is None:
        given = [f"--{n.replace('_', '-')}" for n in _ROLLING_OPTIONS if getattr(args, n, 0.0)]
        if given:
            raise InputError(f"{', '.join(given)}: only with --roll-rate (the rolling model; 0 for no roll)")
        return trajectory(args.K, args.J, args.B, args.tau1, args.theta1, args.thetadot1, args.length,
                          points=args.points)
    from rocket_sym.numeric.rolling import rolling_trajectory

    return rolling_trajectory(args.K, args.J, args.B, args.tau1, roll_rate, args.theta1, args.thetadot1,
                              args.length, roll_phase=args.roll_phase, roll_acceleration=args.roll_acceleration,
                              inertia_ratio=args.inertia_ratio, trim=args.trim, points=args.points)


def _parameters(result) -> dict:
    if not isinstance(result, Trajectory):  # the rolling model's result: its case is echoed by run()
        return {}
    return {**{n: getattr(result, n) for n in PARAMETERS}, "points": int(result.distance.size)}


def zero_disturbance(result) -> bool:
    """Whether nothing disturbs the flight (``theta1 = thetadot1 = B = 0``; the planar model's result).

    Parameters
    ----------
    result : Trajectory or RollingTrajectory
        The integrated flight (a rolling one is never reported as undisturbed here).

    Returns
    -------
    bool
    """
    if not isinstance(result, Trajectory):
        return False
    return result.theta1 == 0 and result.thetadot1 == 0 and result.B == 0


def render(result: Trajectory, fmt: str, parameters: dict | None = None) -> str:
    """Render as ``csv`` or ``json``.

    Parameters
    ----------
    result : rocket_sym.numeric.api.Trajectory
        The trajectory.
    fmt : str
        ``csv`` or ``json``.
    parameters : dict, optional
        The case to echo; by default read from a planar ``result``.

    Examples
    --------
    >>> t = trajectory(0.0, 0.0, 1.0, 1.0, points=2)
    >>> sorted(json.loads(render(t, "json")))[:8]
    ['alpha', 'distance', 'final_y_over_x', 'parameters', 'tau', 'theta', 'thetadot', 'x']
    """
    rolling = not isinstance(result, Trajectory)
    keys = KEYS + ROLLING_KEYS if rolling else KEYS + EXTRA_KEYS
    parameters = parameters or _parameters(result)
    if fmt == "json":
        data = {k: getattr(result, k).tolist() for k in keys}
        if rolling:
            data["final_y_over_x"], data["final_z_over_x"] = result.final.real, result.final.imag
        else:
            data["final_y_over_x"] = result.final_y_over_x
        data["parameters"] = parameters
        if zero_disturbance(result):
            data["note"] = ZERO_NOTE
        return json_text(data, indent=None)
    if fmt == "csv":
        buffer = io.StringIO()
        buffer.write("# rocket-sym trajectory: " + " ".join(f"{k}={v:g}" for k, v in parameters.items()) + "\n")
        if zero_disturbance(result):
            buffer.write(f"# note: {ZERO_NOTE}\n")
        writer = csv.writer(buffer, lineterminator="\n")
        writer.writerow(keys)
        for row in zip(*(getattr(result, k) for k in keys)):
            writer.writerow([repr(float(v)) for v in row])
        return buffer.getvalue()
    raise InputError(f"--format must be csv or json, got {fmt!r}")


FULL_KEYS = ("t", "x", "y", "theta", "alpha", "speed", "m", "y_over_x", "mach")
"""``--model full``: the quantities at every integration step, SI (s, m, rad, m/s, kg), in output order;
``y_over_x`` is y/x from the launch point, ``mach`` the speed over the speed of sound at launch (the one the
Mach tables are read with)."""


_LINEAR_ONLY = {
    "length": "flies to --range metres or for --time seconds (default the report's x - x1 = 36 lambda/2pi)",
    "points": "gives every integration step", "roll_rate": "has no roll (assumption 1: planar)",
    **{n: "has no roll (assumption 1: planar)" for n in _ROLLING_OPTIONS},
}
"""Options that ``--model full`` refuses when given, with what it does instead."""


def full_rows(args) -> dict:
    """``--model full``: the rocket's flight in the fuller model.

    Parameters
    ----------
    args : argparse.Namespace
        ``rocket``, ``theta1``, ``thetadot1``, ``range_m``, ``time_s``.

    Returns
    -------
    dict
        ``columns`` (of :data:`FULL_KEYS`), ``parameters`` (what was flown, echoed) and ``notes`` (the
        data's notes and the Mach-coverage warning of the fuller model's own flight).
    """
    import numpy as np

    from rocket_sym.numeric.full_rocket import KEPT, full_model_of, full_trajectory, mach_coverage
    from rocket_sym.numeric.rocket import load_rocket

    if args.rocket is None:
        raise InputError("--model full needs the rocket file: rocket-sym trajectory --model full ROCKET.toml")
    for name in ("K", "J", "B", "tau1"):
        if getattr(args, name, None) is not None:
            raise InputError(f"--{name} is a parameter of the linear model; --model full takes ROCKET.toml")
    for name in getattr(args, "given", ()):
        if name in _LINEAR_ONLY:
            raise InputError(f"--{name.replace('_', '-')} is an option of the linear and rolling models; --model "
                             f"full {_LINEAR_ONLY[name]}")
    rocket = load_rocket(args.rocket)
    model, notes = full_model_of(rocket)
    flight = full_trajectory(rocket, args.theta1, args.thetadot1, range=args.range_m, time=args.time_s, model=model)
    s = flight.steps
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(s["x"] > 0, s["y"] / s["x"], 0.0)
    columns = {"t": s["t"], "x": s["x"], "y": s["y"], "theta": s["theta"],
               "alpha": s["theta"] - np.arctan(s["vy"] / s["vx"]), "speed": np.hypot(s["vx"], s["vy"]),
               "m": s["m"], "y_over_x": ratio, "mach": np.hypot(s["vx"], s["vy"]) / model.a_s}
    rests = f"rests on {KEPT}; drops the report's others where the file gives the data (the notes say which it keeps)"
    return {"columns": columns, "parameters": _full_echo(args, model),
            "notes": [rests, *notes, *mach_coverage(model, flight)]}


def _full_echo(args, model) -> dict:
    """What the fuller flight was given: the disturbances and the forces in ``y`` (SI, as the columns)."""
    import math

    end = ({"range_m": args.range_m} if args.range_m is not None else {"time_s": args.time_s}
           if args.time_s is not None else {"range": "x-x1=36*lambda/(2*pi)"})
    return {"rocket": str(args.rocket), "theta1": args.theta1, "thetadot1": args.thetadot1, **end,
            "epsilon": model.epsilon, "dive_angle_deg": round(math.degrees(model.delta), 9), "g": model.g,
            "C_D": model.C_D, "C_M_q": model.C_M_q,
            "thrust": "curve" if model.thrust_curve is not None else model.T,
            "burn_time_s": None if model.thrust_curve is not None else model.t_b,
            "mach_tables": model.has_mach_tables(), "speed_of_sound": model.a_s}


def render_full(flight: dict, fmt: str) -> str:
    """``--model full`` as ``csv`` (``#`` lines: the parameters, then the notes) or ``json``.

    Parameters
    ----------
    flight : dict
        From :func:`full_rows`.
    fmt : str
        ``"csv"`` or ``"json"`` (with ``final_y_over_x``, ``parameters`` and ``notes`` beside the columns).

    Returns
    -------
    str
    """
    columns = flight["columns"]
    if fmt == "json":
        data = {k: columns[k].tolist() for k in FULL_KEYS}
        data["final_y_over_x"] = float(columns["y_over_x"][-1])
        data["parameters"], data["notes"] = flight["parameters"], flight["notes"]
        return json_text(data, indent=None)
    if fmt != "csv":
        raise InputError(f"--format must be csv or json, got {fmt!r}")
    buffer = io.StringIO()
    buffer.write("# rocket-sym trajectory --model full: " + " ".join(
        f"{k}={v:g}" if isinstance(v, float) else f"{k}={v}" for k, v in flight["parameters"].items()) + "\n")
    for note in flight["notes"]:
        buffer.write(f"# note: {note}\n")
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(FULL_KEYS)
    for row in zip(*(columns[k] for k in FULL_KEYS)):
        writer.writerow([repr(float(v)) for v in row])
    return buffer.getvalue()


def run(args) -> int:
    """Print the trajectory; exit status 0 (bad input raises InputError, exit 2).

    Parameters
    ----------
    args : argparse.Namespace
        ``K``, ``J``, ``B``, ``tau1``, ``theta1``, ``thetadot1``, ``length``, ``points``, ``format`` (and
        ``roll_rate``, ``roll_acceleration`` for the rolling model).
    """
    if getattr(args, "model", "linear") == "full":
        print(render_full(full_rows(args), args.format), end="")
        return 0
    if args.rocket is not None or args.range_m is not None or args.time_s is not None:
        raise InputError("ROCKET.toml, --range and --time go with --model full")
    if not 2 <= args.points <= MAX_POINTS:
        raise InputError(f"--points must be an integer from 2 to {MAX_POINTS}, got {args.points}")
    result = compute(args)
    if zero_disturbance(result) and not quiet():  # the note is in the output too
        print(f"rocket-sym trajectory: note: {ZERO_NOTE}", file=sys.stderr)
    echo = None
    if getattr(args, "roll_rate", None) is not None:
        echo = {n: getattr(args, n) for n in (*PARAMETERS, "roll_rate", *_ROLLING_OPTIONS)}
        echo["points"] = args.points
    print(render(result, args.format, echo), end="")
    return 0
