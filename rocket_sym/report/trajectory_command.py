"""``rocket-sym trajectory``: one trajectory of equations (20)-(22), as CSV or JSON.

JSON keys (the contract): ``distance, x, tau, theta, y, y_over_x`` (lists) and ``final_y_over_x``;
``distance`` is x - x1 in units of lambda/2pi.  CSV: a header line, then one row per sample.

Examples
--------
>>> import argparse
>>> args = argparse.Namespace(K=0.05, J=0.0, B=0.0, tau1=1.0, theta1=1.0, thetadot1=0.0, length=36.0,
...                           points=3, format="csv")
>>> print(render(compute(args), "csv").splitlines()[0])
distance,x,tau,theta,y,y_over_x
"""

from __future__ import annotations

import csv
import io
import json

from rocket_sym.errors import InputError
from rocket_sym.numeric.api import Trajectory, trajectory

__all__ = ["KEYS", "compute", "render", "run"]

KEYS = ("distance", "x", "tau", "theta", "y", "y_over_x")
"""The sampled quantities, in output order."""


def compute(args) -> Trajectory:
    """Integrate the case given by the parsed arguments.

    Parameters
    ----------
    args : argparse.Namespace
        ``K, J, B, tau1, theta1, thetadot1, length, points``.

    Returns
    -------
    Trajectory
    """
    return trajectory(args.K, args.J, args.B, args.tau1, args.theta1, args.thetadot1, args.length,
                      points=args.points)


def render(result: Trajectory, fmt: str) -> str:
    """Render as ``csv`` or ``json``.

    Examples
    --------
    >>> t = trajectory(0.0, 0.0, 1.0, 1.0, points=2)
    >>> sorted(json.loads(render(t, "json")))
    ['distance', 'final_y_over_x', 'tau', 'theta', 'x', 'y', 'y_over_x']
    """
    if fmt == "json":
        data = {k: getattr(result, k).tolist() for k in KEYS}
        data["final_y_over_x"] = result.final_y_over_x
        return json.dumps(data)
    if fmt == "csv":
        buffer = io.StringIO()
        writer = csv.writer(buffer, lineterminator="\n")
        writer.writerow(KEYS)
        for row in zip(*(getattr(result, k) for k in KEYS)):
            writer.writerow([repr(float(v)) for v in row])
        return buffer.getvalue()
    raise InputError(f"--format must be csv or json, got {fmt!r}")


FULL_KEYS = ("t", "x", "y", "theta", "alpha", "speed", "m", "y_over_x")
"""``--model full``: the quantities at every integration step, SI (s, m, rad, m/s, kg), in output order;
``y_over_x`` is y/x from the launch point."""


def full_rows(args) -> dict:
    """``--model full``: the rocket's flight in the fuller model, as columns of :data:`FULL_KEYS`."""
    import numpy as np

    from rocket_sym.numeric.full_rocket import full_trajectory

    if args.rocket is None:
        raise InputError("--model full needs the rocket file: rocket-sym trajectory --model full ROCKET.toml")
    for name in ("K", "J", "B", "tau1"):
        if getattr(args, name, None) is not None:
            raise InputError(f"--{name} is a parameter of the linear model; --model full takes ROCKET.toml")
    flight = full_trajectory(args.rocket, args.theta1, args.thetadot1, range=args.range_m, time=args.time_s)
    s = flight.steps
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(s["x"] > 0, s["y"] / s["x"], 0.0)
    return {"t": s["t"], "x": s["x"], "y": s["y"], "theta": s["theta"],
            "alpha": s["theta"] - np.arctan(s["vy"] / s["vx"]), "speed": np.hypot(s["vx"], s["vy"]), "m": s["m"],
            "y_over_x": ratio}


def render_full(columns: dict, fmt: str) -> str:
    """``--model full`` as ``csv`` or ``json`` (``final_y_over_x`` too)."""
    if fmt == "json":
        data = {k: columns[k].tolist() for k in FULL_KEYS}
        data["final_y_over_x"] = float(columns["y_over_x"][-1])
        return json.dumps(data)
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(FULL_KEYS)
    for row in zip(*(columns[k] for k in FULL_KEYS)):
        writer.writerow([repr(float(v)) for v in row])
    return buffer.getvalue()


def run(args) -> int:
    """Print the trajectory; exit status 0 (bad input raises InputError, exit 2)."""
    if getattr(args, "model", "linear") == "full":
        print(render_full(full_rows(args), args.format), end="")
        return 0
    if args.rocket is not None or args.range_m is not None or args.time_s is not None:
        raise InputError("ROCKET.toml, --range and --time go with --model full")
    if args.points < 2:
        raise InputError(f"--points must be an integer >= 2, got {args.points}")
    print(render(compute(args), args.format), end="")
    return 0
