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

    Parameters
    ----------
    result : rocket_sym.numeric.api.Trajectory
        The trajectory.
    fmt : str
        ``csv`` or ``json``.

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


def run(args) -> int:
    """Print the trajectory; exit status 0 (bad input raises InputError, exit 2).

    Parameters
    ----------
    args : argparse.Namespace
        ``K``, ``J``, ``B``, ``tau1``, ``theta1``, ``thetadot1``, ``length``, ``points``, ``format``.
    """
    if args.points < 2:
        raise InputError(f"--points must be an integer >= 2, got {args.points}")
    print(render(compute(args), args.format), end="")
    return 0
