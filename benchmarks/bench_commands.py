"""How long a user waits: each command (warm cache, a new process) and drift_ratio at each batch size; JSON.

* ``rocket-sym tables``, ``examples``, ``assess`` (an example rocket), ``trajectory`` and ``derive`` as
  new processes with the cache warm (best and median of 5);
* ``drift_ratio`` on 1, 288 (the report's cases), 1e4, 1e5 and 1e6 random cases, and ``sensitivities``
  and ``trajectory`` (best and median of repeated calls in this process);
* the cold start: a new, empty cache directory, first ``drift_ratio`` call (generation from SymPy and
  compilation of the kernel for this CPU).

Run: ``python benchmarks/bench_commands.py``.
"""

from __future__ import annotations

import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from importlib.resources import files

import numpy as np

import rocket_sym
from rocket_sym.numeric import taylor
from rocket_sym.report.grid import case_arrays, report_cases


def timed_calls(function, repeats):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return {"best_seconds": min(times), "median_seconds": statistics.median(times), "calls": repeats}


def process(args, repeats=5, env=None):
    command = [sys.executable, "-m", "rocket_sym.cli", *args]
    subprocess.run(command, check=True, capture_output=True, env=env)
    return timed_calls(lambda: subprocess.run(command, check=True, capture_output=True, env=env), repeats)


def random_cases(n, seed=5):
    rng = np.random.default_rng(seed)
    return {"K": rng.uniform(0, 0.3, n), "J": rng.uniform(0, 0.6, n), "tau1": rng.uniform(0.3, 4, n),
            "B": rng.uniform(-1, 1, n), "theta1": rng.uniform(-1, 1, n), "thetadot1": rng.uniform(-1, 1, n)}


def main():
    result = {"load_average_at_start": os.getloadavg(), "kernel_level": taylor.kernel().level, "commands": {}}
    rocket = str(files("rocket_sym.data") / "ffar-mk4.toml")
    for name, args in (("tables", ["tables", "--format", "csv"]), ("examples", ["examples", "--format", "json"]),
                       ("assess", ["assess", rocket, "--format", "json"]),
                       ("trajectory", ["trajectory", "--K", "0.05", "--J", "0", "--B", "0", "--tau1", "1",
                                       "--theta1", "1", "--format", "json"]),
                       ("derive", ["derive", "--format", "json"])):
        result["commands"][name] = process(args)
    calls = {}
    arrays = case_arrays(report_cases())
    one = {k: float(v[0]) for k, v in arrays.items()}
    rocket_sym.drift_ratio(**arrays)
    calls["drift_ratio_1_case"] = timed_calls(lambda: rocket_sym.drift_ratio(**one), 500)
    calls["drift_ratio_288_report_cases"] = timed_calls(lambda: rocket_sym.drift_ratio(**arrays), 500)
    for n, repeats in ((10_000, 50), (100_000, 10), (1_000_000, 5)):
        cases = random_cases(n)
        rocket_sym.drift_ratio(**cases)
        calls[f"drift_ratio_{n}_random_cases"] = timed_calls(lambda: rocket_sym.drift_ratio(**cases), repeats)
    rocket_sym.sensitivities(**arrays)
    calls["sensitivities_288_report_cases"] = timed_calls(lambda: rocket_sym.sensitivities(**arrays), 100)
    rocket_sym.trajectory(**one)
    calls["trajectory_one_case_361_points"] = timed_calls(lambda: rocket_sym.trajectory(**one), 20)
    result["calls"] = calls
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(os.environ, ROCKET_SYM_CACHE_DIR=tmp)
        code = "import rocket_sym; print(rocket_sym.drift_ratio(0.05, 0, 0, 1.0, 1.0))"
        start = time.perf_counter()
        subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, env=env)
        result["cold_start_first_drift_ratio_seconds"] = time.perf_counter() - start
    result["load_average_at_end"] = os.getloadavg()
    print(json.dumps(result, indent=1))


if __name__ == "__main__":
    main()
