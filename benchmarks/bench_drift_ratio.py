"""Speed and accuracy of rocket_sym.drift_ratio against a SciPy solve_ivp loop, side by side; prints JSON.

Measured in one run on the same cases:

* the report's 288 cases: the generated RK8 integrator (warm: cache on disk, functions loaded) against
  a SciPy ``solve_ivp`` (DOP853, rtol 1e-10, atol 1e-12) loop on the lambdified SymPy right-hand side;
  errors of both against a tight reference (DOP853, rtol 1e-13);
* 1e5 random cases (K in [0, 0.3], J in [0, 0.6], tau1 in [0.3, 4], B and initial values in [-1, 1]):
  the SciPy loop is timed on a sample and scaled;
* 1e6 random cases (ours only);
* sensitivities of the 288 cases (forward AD) against the value;
* the wall time of a warm ``rocket-sym tables`` process.

Run: ``python benchmarks/bench_drift_ratio.py [--quick]``.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import time

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp

from rocket_sym.numeric import integrator as rk
from rocket_sym.numeric import api
from rocket_sym.numeric.api import drift_ratio, sensitivities
from rocket_sym.report.grid import LENGTH, case_arrays, report_cases
from rocket_sym.symbolic.dimensionless import first_order_system

NAMES = ("K", "J", "B", "tau1", "theta1", "thetadot1")


def machine() -> dict:
    model = "unknown"
    try:
        with open("/proc/cpuinfo") as handle:
            for line in handle:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return {"nproc": os.cpu_count(), "threads_used": rk.threads(), "cpu": model,
            "python": platform.python_version(), "platform": platform.platform(),
            "load_average_at_start": os.getloadavg()}


def scipy_loop(arrays, rtol, index=None):
    s = first_order_system()
    f = sp.lambdify((s.independent, s.states, s.parameters), list(s.rhs), "math")
    n = len(arrays["K"])
    index = range(n) if index is None else index
    out = []
    for i in index:
        K, J, B, tau1, theta1, thetadot1 = (float(arrays[k][i]) for k in NAMES)
        tau_end = np.sqrt(tau1**2 + 2 * LENGTH)  # from (20), x = tau**2/2
        sol = solve_ivp(lambda t, z: f(t, z, (K, J, B)), (tau1, tau_end), [0.0, 0.0, theta1, thetadot1],
                        method="DOP853", rtol=rtol, atol=rtol * 1e-2)
        out.append(sol.y[0, -1] / LENGTH)
    return np.array(out)


def best_time(function, repeats):
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        best = min(best, time.perf_counter() - start)
    return best


def random_cases(n, seed):
    rng = np.random.default_rng(seed)
    return {"K": rng.uniform(0, 0.3, n), "J": rng.uniform(0, 0.6, n), "tau1": rng.uniform(0.3, 4, n),
            "B": rng.uniform(-1, 1, n), "theta1": rng.uniform(-1, 1, n), "thetadot1": rng.uniform(-1, 1, n)}


def scaled_error(values, reference, arrays, index):
    """Relative error, scaled by the sum of the three unit responses' magnitudes (y/x may cross 0)."""
    sub = {k: arrays[k][index] for k in NAMES}
    scale = np.zeros(len(index))
    for name, unit in (("theta1", (0, 1, 0)), ("thetadot1", (0, 0, 1)), ("B", (1, 0, 0))):
        u = dict(sub, B=np.full(len(index), unit[0]), theta1=np.full(len(index), unit[1]),
                 thetadot1=np.full(len(index), unit[2]))
        scale += np.abs(sub[name]) * np.abs(drift_ratio(**u))
    return float(np.max(np.abs(values - reference) / scale))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="smaller samples")
    options = parser.parse_args()
    result = {"machine": machine()}

    arrays = case_arrays(report_cases())
    drift_ratio(**arrays)  # warm: load or build the compiled functions
    ours = drift_ratio(**arrays)
    t_ours = best_time(lambda: drift_ratio(**arrays), 50)
    start = time.perf_counter()
    loop = scipy_loop(arrays, 1e-10)
    t_loop = time.perf_counter() - start
    tight = scipy_loop(arrays, 1e-13)
    result["report_288"] = {
        "rocket_sym_seconds": t_ours, "scipy_dop853_loop_seconds": t_loop, "ratio": t_loop / t_ours,
        "rocket_sym_max_rel_error": float(np.max(np.abs(ours - tight) / np.abs(tight))),
        "scipy_loop_max_rel_error": float(np.max(np.abs(loop - tight) / np.abs(tight))),
        "n_steps": sorted({int(n) for n, _ in api._groups(api.validate(**arrays))}),
        "targets": {"seconds": 2e-3, "ratio": 2000, "max_rel_error": 1e-9},
    }
    # The compiled function alone, one thread and two (the API uses one thread below THREAD_MIN_CASES).
    (n_steps, _), = api._groups(api.validate(**arrays))
    single = rk.compiled_drift_ratio(n_steps).function
    rows = api.validate(**arrays).rows()
    for label, mapped in (("serial", single.map(288)), ("threads", single.map(288, "thread", rk.threads()))):
        mapped(*rows)
        result["report_288"][f"kernel_{label}_seconds"] = best_time(lambda: mapped(*rows), 50)
    result["report_288"]["ns_per_case_step_serial"] = (
        result["report_288"]["kernel_serial_seconds"] / 288 / n_steps * 1e9)
    t_sens = best_time(lambda: sensitivities(**arrays), 5)
    result["report_288"]["sensitivities_seconds"] = t_sens
    result["report_288"]["sensitivities_over_value"] = t_sens / t_ours

    n = 100_000
    big = random_cases(n, 1)
    drift_ratio(**big)
    start = time.perf_counter()
    values = drift_ratio(**big)
    t_big = time.perf_counter() - start
    sample = np.arange(0, n, n // (100 if options.quick else 400))
    start = time.perf_counter()
    loop = scipy_loop(big, 1e-10, sample)
    t_sample = time.perf_counter() - start
    tight = scipy_loop(big, 1e-13, sample)
    result["random_1e5"] = {
        "rocket_sym_seconds": t_big, "scipy_loop_sample": int(sample.size),
        "scipy_loop_seconds_scaled": t_sample * n / sample.size, "ratio": t_sample * n / sample.size / t_big,
        "rocket_sym_max_scaled_error": scaled_error(values[sample], tight, big, sample),
        "scipy_loop_max_scaled_error": scaled_error(loop, tight, big, sample),
    }

    huge = random_cases(1_000_000, 2)
    drift_ratio(**{k: v[:1000] for k, v in huge.items()})
    start = time.perf_counter()
    drift_ratio(**huge)
    result["random_1e6"] = {"rocket_sym_seconds": time.perf_counter() - start, "target_seconds": 5.0}

    command = [sys.executable, "-m", "rocket_sym.cli", "tables", "--format", "csv"]
    subprocess.run(command, check=True, capture_output=True)
    walls = []
    for _ in range(5):
        start = time.perf_counter()
        subprocess.run(command, check=True, capture_output=True)
        walls.append(time.perf_counter() - start)
    result["warm_tables_process"] = {"best_seconds": min(walls), "median_seconds": float(np.median(walls)),
                                     "target_seconds": 1.0}
    result["machine"]["load_average_at_end"] = os.getloadavg()
    print(json.dumps(result, indent=1))


if __name__ == "__main__":
    main()
