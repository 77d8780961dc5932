"""Speed and accuracy of rocket_sym.drift_ratio (the Taylor kernel) beside the previous kernel (the RK8) and a
SciPy solve_ivp loop, side by side in one run; prints JSON.

Measured in one run on the same cases, the user's path (``drift_ratio``, the generated Taylor kernel) and
the previous kernel (``rk8_drift_ratio``, the CasADi-generated fixed-step RK8) in interleaved rounds
(min and median; the machine may be shared, so compare the ratios of one run):

* the report's 288 cases (warm: cache on disk, libraries loaded), on one thread as the API runs them,
  against a SciPy ``solve_ivp`` (DOP853, rtol 1e-10, atol 1e-12) loop on the lambdified SymPy
  right-hand side; errors of all three against a tight reference (DOP853, rtol 1e-13);
* 1e5 random cases (K in [0, 0.3], J in [0, 0.6], tau1 in [0.3, 4], B and initial values in [-1, 1]):
  the SciPy loop is timed on a sample and scaled;
* 1e6 random cases (Taylor and RK8);
* sensitivities of the 288 cases (Taylor variational equations; the RK8's CasADi AD) against the value;
* the wall time of a warm ``rocket-sym tables`` process;
* ``rolling_drift`` (the rolling model's Taylor kernel) beside ``rk8_rolling_drift`` (its generated RK8),
  interleaved on the same cases: one case (as ``assess`` asks, two roll phases), 1e3 and 1e4 random
  rolling cases (the ranges above, ω̂₁ in [−45, 45], σ in [0, 0.1], â in [−0.5, 0.5], complex θ1, θ̇1 and
  trim), and the errors of both against SciPy's DOP853 (rtol 1e-13) on a sample (``--rolling`` runs
  this part alone).

Run: ``python benchmarks/bench_drift_ratio.py [--quick] [--rolling]``.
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
from rocket_sym.numeric import taylor
from rocket_sym.numeric.api import drift_ratio, rk8_drift_ratio, rk8_sensitivities, sensitivities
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


def rounds(functions, repeats):
    """Interleaved rounds: every function once per round; min and median seconds of each."""
    times = {name: [] for name in functions}
    for _ in range(repeats):
        for name, function in functions.items():
            start = time.perf_counter()
            function()
            times[name].append(time.perf_counter() - start)
    return {name: {"min": min(t), "median": float(np.median(t))} for name, t in times.items()}


def side_by_side(arrays, repeats):
    """``drift_ratio`` (Taylor) and ``rk8_drift_ratio`` on the same cases, interleaved; their ratio."""
    timing = rounds({"taylor": lambda: drift_ratio(**arrays), "rk8": lambda: rk8_drift_ratio(**arrays)},
                    repeats)
    timing["rk8_over_taylor_min"] = timing["rk8"]["min"] / timing["taylor"]["min"]
    timing["rk8_over_taylor_median"] = timing["rk8"]["median"] / timing["taylor"]["median"]
    return timing


def rolling_cases(n, seed):
    rng = np.random.default_rng(seed)
    c = random_cases(n, seed)
    return {"K": c["K"], "J": c["J"], "B": c["B"], "tau1": c["tau1"], "roll_rate": rng.uniform(-45, 45, n),
            "theta1": c["theta1"] + 1j * rng.uniform(-1, 1, n),
            "thetadot1": c["thetadot1"] + 1j * rng.uniform(-1, 1, n),
            "roll_phase": rng.uniform(0, 2 * np.pi, n), "roll_acceleration": rng.uniform(-0.5, 0.5, n),
            "inertia_ratio": rng.uniform(0, 0.1, n), "trim": 0.01 * (rng.normal(size=n) + 1j * rng.normal(size=n))}


def rolling_side_by_side(quick: bool) -> dict:
    """rolling_drift (Taylor) and rk8_rolling_drift (RK8) on the same cases, interleaved; errors against SciPy."""
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests"))
    from numeric_reference import reference_rolling_drift

    from rocket_sym.numeric.rolling import rk8_rolling_drift, rolling_drift

    out = {}
    one = dict(K=0.066, J=0.173, B=0.185, tau1=1.49, roll_rate=17.0, roll_phase=[0.0, 2.0])  # as assess asks
    sets = {"one_case_two_phases": (one, 20 if quick else 100),
            "random_1e3": (rolling_cases(1000, 3), 3 if quick else 7),
            "random_1e4": (rolling_cases(10_000, 4), 2 if quick else 3)}
    for name, (args, repeats) in sets.items():
        rolling_drift(**args), rk8_rolling_drift(**args)  # warm: every library compiled and loaded
        timing = rounds({"taylor": lambda: rolling_drift(**args), "rk8": lambda: rk8_rolling_drift(**args)}, repeats)
        timing["rk8_over_taylor_min"] = timing["rk8"]["min"] / timing["taylor"]["min"]
        timing["rk8_over_taylor_median"] = timing["rk8"]["median"] / timing["taylor"]["median"]
        out[name] = {"seconds": timing}
    sample = rolling_cases(4 if quick else 12, 5)
    reference = np.array([reference_rolling_drift(**{k: v[i] for k, v in sample.items()})
                          for i in range(len(sample["K"]))])
    for label, function in (("taylor", rolling_drift), ("rk8", rk8_rolling_drift)):
        error = np.abs(function(**sample) - reference) / np.abs(reference)
        out[f"{label}_max_rel_error_vs_scipy"] = float(np.max(error))
    out["scipy_sample"] = len(reference)
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="smaller samples")
    parser.add_argument("--rolling", action="store_true", help="only the rolling model's part")
    options = parser.parse_args()
    result = {"machine": machine()}
    if options.rolling:
        result["rolling"] = rolling_side_by_side(options.quick)
        result["machine"]["load_average_at_end"] = os.getloadavg()
        print(json.dumps(result, indent=1))
        return

    arrays = case_arrays(report_cases())
    ours, previous = drift_ratio(**arrays), rk8_drift_ratio(**arrays)  # warm: libraries loaded
    timing = side_by_side(arrays, 500)
    start = time.perf_counter()
    loop = scipy_loop(arrays, 1e-10)
    t_loop = time.perf_counter() - start
    tight = scipy_loop(arrays, 1e-13)
    result["report_288"] = {
        "seconds": timing, "scipy_dop853_loop_seconds": t_loop,
        "scipy_over_taylor": t_loop / timing["taylor"]["median"],
        "taylor_max_rel_error": float(np.max(np.abs(ours - tight) / np.abs(tight))),
        "rk8_max_rel_error": float(np.max(np.abs(previous - tight) / np.abs(tight))),
        "scipy_loop_max_rel_error": float(np.max(np.abs(loop - tight) / np.abs(tight))),
        "taylor_steps": sorted({taylor.kernel().step_count(t, LENGTH) for t in arrays["tau1"]}),
        "rk8_steps": sorted({int(n) for n, _ in api._groups(api.validate(**arrays))}),
        "targets": {"taylor_median_seconds": 1e-4, "max_rel_error": 1e-9},
    }
    k = taylor.kernel()
    columns = api.validate(**arrays).kernel_inputs()
    kernel_alone = rounds({"one_thread": lambda: taylor.evaluate(k, columns, parallel=False)}, 500)
    case_steps = sum(k.step_count(t, LENGTH) for t in arrays["tau1"])
    result["report_288"]["taylor_kernel_alone_seconds"] = kernel_alone["one_thread"]
    result["report_288"]["taylor_ns_per_case_step"] = kernel_alone["one_thread"]["min"] / case_steps * 1e9
    result["report_288"]["python_fraction_min"] = 1 - kernel_alone["one_thread"]["min"] / timing["taylor"]["min"]
    sens = rounds({"taylor": lambda: sensitivities(**arrays), "rk8_casadi_ad": lambda: rk8_sensitivities(**arrays)},
                  5 if options.quick else 20)
    result["report_288"]["sensitivities_seconds"] = sens
    result["report_288"]["sensitivities_over_value_min"] = sens["taylor"]["min"] / timing["taylor"]["min"]

    n = 100_000
    big = random_cases(n, 1)
    values = drift_ratio(**big)
    result["random_1e5"] = {"seconds": side_by_side(big, 3 if options.quick else 7)}
    sample = np.arange(0, n, n // (100 if options.quick else 400))
    start = time.perf_counter()
    loop = scipy_loop(big, 1e-10, sample)
    t_sample = time.perf_counter() - start
    tight = scipy_loop(big, 1e-13, sample)
    result["random_1e5"].update({
        "scipy_loop_sample": int(sample.size), "scipy_loop_seconds_scaled": t_sample * n / sample.size,
        "scipy_over_taylor": t_sample * n / sample.size / result["random_1e5"]["seconds"]["taylor"]["median"],
        "taylor_max_scaled_error": scaled_error(values[sample], tight, big, sample),
        "rk8_max_scaled_error": scaled_error(rk8_drift_ratio(**{k: v[sample] for k, v in big.items()}), tight,
                                             big, sample),
        "scipy_loop_max_scaled_error": scaled_error(loop, tight, big, sample),
    })

    huge = random_cases(1_000_000, 2)
    result["random_1e6"] = {"seconds": side_by_side(huge, 3 if options.quick else 5),
                            "target_taylor_seconds": 0.25, "threads": rk.threads()}

    command = [sys.executable, "-m", "rocket_sym.cli", "tables", "--format", "csv"]
    subprocess.run(command, check=True, capture_output=True)
    walls = []
    for _ in range(5):
        start = time.perf_counter()
        subprocess.run(command, check=True, capture_output=True)
        walls.append(time.perf_counter() - start)
    result["warm_tables_process"] = {"best_seconds": min(walls), "median_seconds": float(np.median(walls)),
                                     "target_seconds": 1.0}
    result["rolling"] = rolling_side_by_side(options.quick)
    result["machine"]["load_average_at_end"] = os.getloadavg()
    print(json.dumps(result, indent=1))


if __name__ == "__main__":
    main()
