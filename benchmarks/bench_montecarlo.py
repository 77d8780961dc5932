"""Monte Carlo speed per model: samples per second serially and on a local Dask cluster, beside SciPy; JSON.

Measured in one run (the machine is shared: compare the ratios of one run, not absolute times across runs;
the load average is printed at the start and the end):

* per model (``linear``, ``rolling``, ``full``) of the generic rocket, without Sobol indices:
  ``serial`` (:func:`rocket_sym.numeric.montecarlo.run`), and the same plan on a local cluster of 1 and of 2
  worker processes of one thread each (the clusters' start timed apart, each warmed by a small run first),
  ``speed_up`` = time(1 worker) / time(2 workers), ``microseconds_per_sample`` serially, and whether the
  bits equal the serial run's;
* ``scipy`` per model, on the first ``--scipy-samples`` samples: ``solve_ivp`` (DOP853, rtol 1e-10,
  atol 1e-12) of the lambdified SymPy right-hand side of the planar model (linear: its two planes, without
  the windowed flows and the rolled drift, which the linear model adds) and of the two-plane rolling model
  (one complex flight), and ``benchmarks/full_model.py``'s SciPy flight of the dimensional equations
  (full: the vertical plane, with gravity); each with the largest difference from the generated integrator;
* ``end_to_end``: a ``rocket-sym montecarlo`` process of ``--end-to-end`` linear samples (default 1e6; the
  target is 10 s on a 2-core machine), without and with the default Sobol indices, and (a what-if) with the
  installed distributions' versions looked up once per process instead of at every generated-module lookup
  (``rocket_sym.codegen.cache.model_key``).

Run: ``python benchmarks/bench_montecarlo.py [--quick]``.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
import time
from importlib.resources import files
from pathlib import Path

import numpy as np

SAMPLES = {"linear": 200_000, "rolling": 4096, "full": 1024}
"""Samples per model of the serial and cluster runs."""


def _scipy_linear(model, c, n: int) -> dict:
    import sympy as sp
    from scipy.integrate import solve_ivp

    from rocket_sym.codegen.formula_modules import burnout_module
    from rocket_sym.numeric.api import drift_ratio
    from rocket_sym.numeric.flights import _unit
    from rocket_sym.symbolic.dimensionless import first_order_system

    s = first_order_system()
    f = sp.lambdify((s.independent, s.states, s.parameters), list(s.rhs), "math")
    b = c["B"] * _unit(c["thrust_direction"]) if "rolled" not in model.extras else np.zeros((2, n))
    start = time.perf_counter()
    out = []
    for plane in (0, 1):
        for i in range(n):
            tau1 = float(c["tau1"][i])
            params = (float(c["K"][i]), float(c["J"][i]), float(b[plane][i]))
            sol = solve_ivp(lambda t, z: f(t, z, params), (tau1, float(burnout_module().tau_of_distance(tau1=tau1, ell=36.0))),
                            [0.0, 0.0, float(c["theta1"][plane][i]), float(c["thetadot1"][plane][i])],
                            method="DOP853", rtol=1e-10, atol=1e-12)
            out.append(sol.y[0, -1] / 36.0)
    elapsed = time.perf_counter() - start
    ours = drift_ratio(np.tile(c["K"], 2), np.tile(c["J"], 2), b.ravel(), np.tile(c["tau1"], 2),
                       theta1=c["theta1"].ravel(), thetadot1=c["thetadot1"].ravel())
    return {"samples": n, "what": "the planar model's two planes per sample (the windows and roll not included)",
            "seconds": elapsed, "samples_per_second": n / elapsed,
            "max_difference_over_max_y_over_x": float(np.max(np.abs(np.array(out) - ours)) / np.max(np.abs(ours)))}


def _scipy_rolling(model, c, n: int) -> dict:
    import sympy as sp
    from scipy.integrate import solve_ivp

    from rocket_sym.codegen.formula_modules import burnout_module
    from rocket_sym.numeric.rolling import rolling_drift
    from rocket_sym.symbolic.rolling import rolling_system

    s = rolling_system()
    f = sp.lambdify((s.independent, s.states, s.parameters), list(s.rhs), "math")
    sigma = model.extras["sigma"]
    start = time.perf_counter()
    out = []
    for i in range(n):
        tau1 = float(c["tau1"][i])
        params = (float(c["K"][i]), float(c["J"][i]), float(c["B"][i]), 0.0, sigma, 0.0, 0.0)
        z0 = [0.0, 0.0, float(c["theta1"][1][i]), float(c["thetadot1"][1][i]), 0.0, 0.0, float(c["theta1"][0][i]),
              float(c["thetadot1"][0][i]), float(c["thrust_direction"][i]), float(c["omega_hat"][i])]
        sol = solve_ivp(lambda t, z: f(t, z, params), (tau1, float(burnout_module().tau_of_distance(tau1=tau1, ell=36.0))), z0, method="DOP853",
                        rtol=1e-10, atol=1e-12)
        out.append((sol.y[0, -1] + 1j * sol.y[4, -1]) / 36.0)
    elapsed = time.perf_counter() - start
    ours = rolling_drift(c["K"][:n], c["J"][:n], c["B"][:n], c["tau1"][:n], c["omega_hat"][:n],
                         theta1=c["theta1"][1][:n] + 1j * c["theta1"][0][:n],
                         thetadot1=c["thetadot1"][1][:n] + 1j * c["thetadot1"][0][:n],
                         roll_phase=c["thrust_direction"][:n], inertia_ratio=sigma)
    return {"samples": n, "what": "the two-plane rolling model, one complex flight per sample (windows not included)",
            "seconds": elapsed, "samples_per_second": n / elapsed,
            "max_difference_over_max_drift": float(np.max(np.abs(np.array(out) - ours)) / np.max(np.abs(ours)))}


def _scipy_full(model, c, n: int) -> dict:
    sys.path.insert(0, str(Path(__file__).parent))
    from full_model import scipy_flight

    from rocket_sym.numeric.flights import _unit
    from rocket_sym.numeric.full import integrate

    x = model.extras
    fm, X = x["full_model"], x["range"]
    v = c["primary"]
    rate = (c["thetadot1"] + c["impulse"]) / c["factor"]
    eps = v["epsilon"] * abs(x["thrust_factor"]) * _unit(c["thrust_direction"] + np.angle(x["thrust_factor"]))
    start = time.perf_counter()
    theirs = []
    for i in range(n):
        m = fm.with_changes(**{k: float(v[k][i]) for k in ("rho_a", "A", "D", "L", "C_N_alpha", "C_M_alpha", "M", "I",
                                                           "r_e", "T")}, epsilon=float(eps[1][i]))
        theirs.append(scipy_flight(m, float(v["V_1"][i]), float(c["theta1"][1][i]), float(rate[1][i]),
                                   float(eps[1][i]), X))
    elapsed = time.perf_counter() - start
    ours = []
    for i in range(n):
        m = fm.with_changes(**{k: float(v[k][i]) for k in ("rho_a", "A", "D", "L", "C_N_alpha", "C_M_alpha", "M", "I",
                                                           "r_e", "T")}, epsilon=float(eps[1][i]))
        ours.append(float(integrate(m, float(v["V_1"][i]), float(c["theta1"][1][i]), float(rate[1][i]),
                                    end=("range", X)).y[0]))
    ours, theirs = np.array(ours), np.array(theirs, float)
    return {"samples": n, "what": "the fuller model's vertical plane (gravity, drag, burnout) per sample",
            "seconds": elapsed, "samples_per_second": n / elapsed,
            "max_difference_over_max_y": float(np.max(np.abs(ours - theirs)) / np.max(np.abs(ours)))}


_MEMOISED = ("import functools, sys; import rocket_sym.codegen.cache as c; c._version = functools.cache(c._version); "
             "from rocket_sym.cli import main; sys.exit(main(sys.argv[1:]))")
"""The command line with the installed distributions' versions looked up once per process (a what-if: each
lookup of a generated module re-hashes its cache key, and importlib.metadata's version lookups are most of it)."""


def _process(samples: int, sobol: int | None, memoised: bool = False) -> dict:
    start_args = [sys.executable, "-c", _MEMOISED] if memoised else [sys.executable, "-m", "rocket_sym.cli"]
    args = [*start_args, "montecarlo", str(files("rocket_sym.data") / "generic.toml"),
            "--samples", str(samples), "--seed", "1", "--format", "json"]
    if sobol is not None:
        args += ["--sobol-samples", str(sobol)]
    load = os.getloadavg()[0]
    start = time.perf_counter()
    done = subprocess.run(args, capture_output=True, text=True, check=True)
    elapsed = time.perf_counter() - start
    doc = json.loads(done.stdout)
    return {"samples": samples, "sobol_samples": doc["sobol_samples"], "seconds": elapsed,
            "samples_per_second": samples / elapsed, "dispersion_mils": doc["dispersion_mils"],
            "load_average_1min_before": load}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--end-to-end", type=int, default=1_000_000)
    parser.add_argument("--scipy-samples", type=int, default=20)
    parser.add_argument("--models", default="linear,rolling,full")
    parser.add_argument("--quick", action="store_true", help="fewer samples (a smoke run)")
    args = parser.parse_args()
    samples = dict(SAMPLES)
    if args.quick:
        samples = {"linear": 40_000, "rolling": 2048, "full": 512}
        args.end_to_end, args.scipy_samples = 100_000, 5

    from rocket_sym.numeric import montecarlo as mc
    from rocket_sym.numeric.cluster import local_client
    from rocket_sym.numeric.rocket import load_rocket
    from rocket_sym.numeric.sampling import build_model

    rocket = load_rocket(files("rocket_sym.data") / "generic.toml")
    report = {"load_average_at_start": os.getloadavg(), "nproc": os.cpu_count(), "models": {}}
    plans, serial = {}, {}
    for kind in args.models.split(","):
        model = build_model(rocket, kind=kind)
        plans[kind] = mc.make_plan(model, samples[kind], seed=1, sobol_samples=0)
        mc.run(mc.make_plan(model, 16, seed=2, sobol_samples=0, budget=plans[kind].budget))  # warm
        start = time.perf_counter()
        serial[kind] = mc.run(plans[kind])
        elapsed = time.perf_counter() - start
        c = model.cases(model.draw(np.random.default_rng(np.random.SeedSequence(1)), args.scipy_samples))
        scipy = {"linear": _scipy_linear, "rolling": _scipy_rolling, "full": _scipy_full}[kind](
            model, c, args.scipy_samples)
        report["models"][kind] = {
            "samples": samples[kind], "chunk": plans[kind].chunk, "serial_seconds": elapsed,
            "serial_samples_per_second": samples[kind] / elapsed, "microseconds_per_sample": 1e6 * elapsed
            / samples[kind], "scipy": scipy, "serial_over_scipy": samples[kind] / elapsed / scipy["samples_per_second"],
            "load_average_after_serial": os.getloadavg()}
    for workers in (1, 2):
        start = time.perf_counter()
        client = local_client(workers)
        started = time.perf_counter() - start
        for kind, plan in plans.items():
            mc.run(mc.make_plan(plan.model, 2 * plan.chunk, seed=2, sobol_samples=0, budget=plan.budget),
                   backend="dask", client=client)  # warm: each worker loads the generated code
            start = time.perf_counter()
            result = mc.run(plan, backend="dask", client=client)
            elapsed = time.perf_counter() - start
            report["models"][kind][f"dask_{workers}"] = {
                "workers": workers, "cluster_start_seconds": started, "seconds": elapsed,
                "samples_per_second": plan.samples / elapsed, "load_average": os.getloadavg(),
                "same_bits_as_serial": bool(np.array_equal(result.covariance, serial[kind].covariance)
                                            and np.array_equal(result.mean, serial[kind].mean))}
        cluster = client.cluster
        client.close()
        cluster.close()
    for kind, r in report["models"].items():
        r["speed_up_2_over_1"] = r["dask_1"]["seconds"] / r["dask_2"]["seconds"]
    if "linear" in plans:
        report["end_to_end_linear"] = {"without_sobol": _process(args.end_to_end, 0),
                                       "with_default_sobol": _process(args.end_to_end, None),
                                       "with_default_sobol_versions_memoised": _process(args.end_to_end, None, True),
                                       "target_seconds": 10.0}
    report["load_average_at_end"] = os.getloadavg()
    print(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
