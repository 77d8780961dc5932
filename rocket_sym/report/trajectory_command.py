"""``rocket-sym trajectory``: one trajectory of equations (20)-(22), as CSV or JSON.

JSON keys (the contract): ``distance, x, tau, theta, y, y_over_x`` (lists) and ``final_y_over_x``;
``distance`` is x - x1 in units of lambda/2pi.  Beyond the contract: ``thetadot, ydot, alpha`` (lists: the
yaw rate and lateral velocity d/dτ, the angle of attack), ``parameters`` (the case echoed: ``K, J, B, tau1,
theta1, thetadot1, length, points``) and, when every disturbance is zero, ``note``.  CSV: ``#`` lines
echoing the parameters (and the note), a header line, then one row per sample (``pandas.read_csv(...,
comment="#")`` reads it).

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

__all__ = ["KEYS", "compute", "render", "run"]

KEYS = ("distance", "x", "tau", "theta", "y", "y_over_x")
"""The sampled quantities of the contract, in output order."""

EXTRA_KEYS = ("thetadot", "ydot", "alpha")
"""Sampled quantities after the contract's: dθ/dτ, dy/dτ and the angle of attack α = θ − ẏ/τ."""

PARAMETERS = ("K", "J", "B", "tau1", "theta1", "thetadot1", "length")
"""The case, echoed in the output."""

ZERO_NOTE = ("every disturbance (theta1, thetadot1, B) is zero: the rocket flies straight along its launch "
             "direction, theta = y = 0 throughout (the equations are linear and homogeneous)")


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


def _parameters(result: Trajectory) -> dict:
    return {**{n: getattr(result, n) for n in PARAMETERS}, "points": int(result.distance.size)}


def zero_disturbance(result: Trajectory) -> bool:
    """Whether nothing disturbs the flight (``theta1 = thetadot1 = B = 0``)."""
    return result.theta1 == 0 and result.thetadot1 == 0 and result.B == 0


def render(result: Trajectory, fmt: str) -> str:
    """Render as ``csv`` or ``json``.

    Examples
    --------
    >>> t = trajectory(0.0, 0.0, 1.0, 1.0, points=2)
    >>> sorted(json.loads(render(t, "json")))[:8]
    ['alpha', 'distance', 'final_y_over_x', 'parameters', 'tau', 'theta', 'thetadot', 'x']
    """
    keys = KEYS + EXTRA_KEYS
    parameters = _parameters(result)
    if fmt == "json":
        data = {k: getattr(result, k).tolist() for k in keys}
        data["final_y_over_x"] = result.final_y_over_x
        data["parameters"] = parameters
        if zero_disturbance(result):
            data["note"] = ZERO_NOTE
        return json.dumps(data)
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


def run(args) -> int:
    """Print the trajectory; exit status 0 (bad input raises InputError, exit 2)."""
    if args.points < 2:
        raise InputError(f"--points must be an integer >= 2, got {args.points}")
    result = compute(args)
    if zero_disturbance(result) and not quiet():  # the note is in the output too
        print(f"rocket-sym trajectory: note: {ZERO_NOTE}", file=sys.stderr)
    print(render(result, args.format), end="")
    return 0
