"""Monte Carlo speed: samples per second serially and on a local Dask cluster, beside a SciPy loop; JSON.

Measured in one run (the machine is shared: compare the ratios of one run, not absolute times across runs):

* ``serial``: :func:`rocket_sym.numeric.montecarlo.run` of the generic rocket's linear model, without
  Sobol indices (two integrations per sample), ``--samples`` samples;
* ``end_to_end``: a ``rocket-sym montecarlo`` process of ``--end-to-end`` samples (default 1e6; the
  target is 10 s on a 2-core machine), with the default Sobol indices and without;
* ``dask``: the same run as ``serial`` on a local cluster of 1 and of 2 worker processes (one thread
  each); the cluster's start is timed apart; speed-up = time(1 worker) / time(2 workers);
* ``scipy``: ``solve_ivp`` (DOP853, rtol 1e-10, atol 1e-12) on the lambdified SymPy right-hand side of
  the same model, looped over the two planes of the first ``--scipy-samples`` samples, with the largest
  difference from the generated integrator on them.

Run: ``python benchmarks/bench_montecarlo.py [--quick]``.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from importlib.resources import files

import numpy as np


def _scipy(model, n: int) -> dict:
    import sympy as sp
    from scipy.integrate import solve_ivp

    from rocket_sym.numeric.api import drift_ratio
    from rocket_sym.symbolic.dimensionless import first_order_system

    s = first_order_system()
    f = sp.lambdify((s.independent, s.states, s.parameters), list(s.rhs), "math")
    variates = model.draw(np.random.default_rng(np.random.SeedSequence(1)), n)
    c = model.cases(variates)
    start = time.perf_counter()
    out = []
    for i in range(2 * n):
        tau1 = float(c["tau1"][i])
        end = float(np.sqrt(tau1**2 + 72.0))  # x = τ²/2 (20): x − x₁ = 36
        params = (float(c["K"][i]), float(c["J"][i]), float(c["B"][i]))
        sol = solve_ivp(lambda t, z: f(t, z, params), (tau1, end),
                        [0.0, 0.0, float(c["theta1"][i]), float(c["thetadot1"][i])], method="DOP853", rtol=1e-10,
                        atol=1e-12)
        out.append(sol.y[0, -1] / 36.0)
    elapsed = time.perf_counter() - start
    ours = drift_ratio(c["K"], c["J"], c["B"], c["tau1"], theta1=c["theta1"], thetadot1=c["thetadot1"])
    scale = np.max(np.abs(ours))
    return {"samples": n, "seconds": elapsed, "samples_per_second": n / elapsed,
            "max_difference_over_max_y_over_x": float(np.max(np.abs(np.array(out) - ours)) / scale)}


def _process(samples: int, sobol: int | None) -> dict:
    args = [sys.executable, "-m", "rocket_sym.cli", "montecarlo", str(files("rocket_sym.data") / "generic.toml"),
            "--samples", str(samples), "--seed", "1", "--format", "json"]
    if sobol is not None:
        args += ["--sobol-samples", str(sobol)]
    start = time.perf_counter()
    done = subprocess.run(args, capture_output=True, text=True, check=True)
    elapsed = time.perf_counter() - start
    doc = json.loads(done.stdout)
    return {"samples": samples, "sobol_samples": doc["sobol_samples"], "seconds": elapsed,
            "samples_per_second": samples / elapsed, "dispersion_mils": doc["dispersion_mils"]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=200_000)
    parser.add_argument("--end-to-end", type=int, default=1_000_000)
    parser.add_argument("--scipy-samples", type=int, default=100)
    parser.add_argument("--quick", action="store_true", help="fewer samples (a smoke run)")
    args = parser.parse_args()
    if args.quick:
        args.samples, args.end_to_end, args.scipy_samples = 40_000, 100_000, 20

    from rocket_sym.numeric import montecarlo as mc
    from rocket_sym.numeric.cluster import local_client
    from rocket_sym.numeric.rocket import load_rocket
    from rocket_sym.numeric.sampling import build_model

    model = build_model(load_rocket(files("rocket_sym.data") / "generic.toml"))
    plan = mc.make_plan(model, args.samples, seed=1, sobol_samples=0)
    mc.run(mc.make_plan(model, 1000, seed=2, sobol_samples=0))  # warm: generated code loaded
    report = {"load_average_at_start": os.getloadavg(), "nproc": os.cpu_count(), "chunk": mc.CHUNK}
    start = time.perf_counter()
    serial = mc.run(plan)
    elapsed = time.perf_counter() - start
    report["serial"] = {"samples": args.samples, "seconds": elapsed, "samples_per_second": args.samples / elapsed}
    dask = {}
    for workers in (1, 2):
        start = time.perf_counter()
        client = local_client(workers)
        started = time.perf_counter() - start
        mc.run(mc.make_plan(model, 2000, seed=2, sobol_samples=0), backend="dask", client=client)  # warm
        start = time.perf_counter()
        result = mc.run(plan, backend="dask", client=client)
        elapsed = time.perf_counter() - start
        cluster = client.cluster
        client.close()
        cluster.close()
        dask[str(workers)] = {"workers": workers, "cluster_start_seconds": started, "seconds": elapsed,
                              "samples_per_second": args.samples / elapsed,
                              "same_bits_as_serial": bool(np.array_equal(result.covariance, serial.covariance)
                                                          and np.array_equal(result.mean, serial.mean))}
    dask["speed_up_2_over_1"] = dask["1"]["seconds"] / dask["2"]["seconds"]
    report["dask"] = dask
    report["end_to_end"] = {"without_sobol": _process(args.end_to_end, 0),
                            "with_default_sobol": _process(args.end_to_end, None), "target_seconds": 10.0}
    report["scipy"] = _scipy(model, args.scipy_samples)
    report["serial_over_scipy"] = report["serial"]["samples_per_second"] / report["scipy"]["samples_per_second"]
    report["load_average_at_end"] = os.getloadavg()
    print(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
