"""The Taylor kernel's C printed and compiled in several ways, timed side by side in interleaved rounds; prints JSON.

Each variant is the generated planar kernel (:func:`rocket_sym.codegen.taylor_c.kernel_source`) with
one change: its layout (:data:`rocket_sym.codegen.taylor_c.LAYOUT`: running sums of the series, two
cases per iteration of the lane loop), cases per block (``RS_LANES``) or extra compiler flags, on top
of this CPU's level's flags (:data:`rocket_sym.numeric.taylor.FLAGS`).  All run ``drift_ratio`` on
the same random cases on one thread (one call per variant per round, in turn); the JSON gives each
variant's ns per case-step (minimum and median over the rounds), its ratio of minima to the first
variant (the kernel as shipped) and its largest difference from it, with the load average.

The machine may be shared: compare ratios within one run, not absolute times across runs.

Run: ``python benchmarks/taylor_kernel_layout.py [--rounds 15] [--cases 20000] [--level x86-64-v3]``.
"""

from __future__ import annotations

import argparse
import ctypes
import json
import os
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

from bench_peers import NAMES, random_cases
from rocket_sym.codegen import cache as disk
from rocket_sym.codegen.taylor_c import kernel_source
from rocket_sym.numeric import taylor

SHIPPED = {"running_sums": True, "two_cases": True}
VARIANTS = [  # (name, layout, RS_LANES or None for the level's, extra flags)
    ("shipped", SHIPPED, None, ()),
    ("before: no running sums, one case per iteration", {"running_sums": False, "two_cases": False}, None, ()),
    ("running sums only", {"running_sums": True, "two_cases": False}, None, ()),
    ("two cases per iteration only", {"running_sums": False, "two_cases": True}, None, ()),
    ("-funroll-loops", SHIPPED, None, ("-funroll-loops",)),
    ("-fno-semantic-interposition -fno-plt", SHIPPED, None, ("-fno-semantic-interposition", "-fno-plt")),
    ("RS_LANES=8", SHIPPED, 8, ()),
    ("RS_LANES=32", SHIPPED, 32, ()),
]


def build(directory, name, layout, lanes, extra, level):
    """Compile one variant; its ctypes function ``drift_ratio`` or None."""
    flags = [*taylor.COMMON_FLAGS, *taylor.FLAGS[level], *extra]
    if lanes is not None:
        flags = [f for f in flags if not f.startswith("-DRS_LANES")] + [f"-DRS_LANES={lanes}"]
    stem = "".join(c if c.isalnum() else "_" for c in name)
    source, library = Path(directory) / f"{stem}.c", Path(directory) / f"{stem}.so"
    source.write_text(kernel_source(taylor.PREFIX, layout=layout))
    if disk.compile_shared_library(source, library, disk.find_compiler(), tuple(flags)):
        return None
    lib = disk.load_ctypes_library(library)
    if lib is None:
        return None
    function = lib.rs_taylor_drift_ratio
    function.restype = ctypes.c_longlong
    function.argtypes = [ctypes.c_longlong, ctypes.c_longlong] + [ctypes.c_void_p] * 3
    return function


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=15)
    parser.add_argument("--cases", type=int, default=20_000)
    parser.add_argument("--level", choices=taylor.LEVELS, help="instruction-set level (the CPU's best by default)")
    options = parser.parse_args()
    level = options.level or taylor.kernel().level
    if level not in taylor.FLAGS or taylor.LEVELS.index(level) < taylor.LEVELS.index(taylor.cpu_level()):
        raise SystemExit(f"no compiled kernel at {level} on this machine")
    cases = random_cases(options.cases, 2)
    columns = [np.ascontiguousarray(cases[n]) for n in NAMES] + [np.array([36.0])]
    pointers = (ctypes.c_void_p * 7)(*[a.ctypes.data for a in columns])
    strides = (ctypes.c_longlong * 7)(*([1] * 6 + [0]))
    k = taylor.kernel()
    case_steps = sum(k.step_count(t, 36.0) for t in cases["tau1"])
    result = {"level": level, "cases": options.cases, "rounds": options.rounds,
              "load_average_at_start": os.getloadavg()}
    with tempfile.TemporaryDirectory() as tmp:
        functions = {name: build(tmp, name, *rest, level) for name, *rest in VARIANTS}
    functions = {name: f for name, f in functions.items() if f is not None}
    outputs, times = {}, {name: [] for name in functions}

    def run(function):
        out = np.empty(options.cases)
        targets = (ctypes.c_void_p * 1)(out.ctypes.data)
        start = time.perf_counter()
        function(0, options.cases, pointers, strides, targets)
        return time.perf_counter() - start, out

    for name, function in functions.items():
        outputs[name] = run(function)[1]  # warm-up
    for _ in range(options.rounds):
        for name, function in functions.items():
            times[name].append(run(function)[0] / case_steps * 1e9)
    first = next(iter(functions))
    table = {}
    for name, series in times.items():
        table[name] = {"ns_per_case_step_min": min(series), "ns_per_case_step_median": statistics.median(series),
                       "min_over_shipped": min(series) / min(times[first]),
                       "max_abs_difference": float(np.max(np.abs(outputs[name] - outputs[first])))}
    result["variants"] = table
    result["load_average_at_end"] = os.getloadavg()
    print(json.dumps(result, indent=1))


if __name__ == "__main__":
    main()
