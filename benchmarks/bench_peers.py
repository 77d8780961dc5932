"""rocket-sym's Taylor kernel against its peers, side by side in one process, interleaved rounds; prints JSON.

Same random cases for all (K in [0, 0.3], J in [0, 0.6], tau1 in [0.3, 4], B, theta1, thetadot1 in
[-1, 1], x - x1 = 36).  Each round times every method once, in turn, on its own sample (slow peers on a
few cases), and the time is scaled to 1e6 cases; the JSON gives the minimum and median over the
rounds and each method's ratios (of the minima, of the medians) to rocket-sym's end-to-end ``drift_ratio``
measured in the same rounds.
Methods: rocket-sym ``drift_ratio`` (the Taylor kernel, 1e6 cases, two threads), the kernel alone
(one thread, for ns per case-step), the previous kernel (CasADi-generated RK8 through the same
batching), numba and JAX (the same RK8; optional ``bench`` extra), heyoka (adaptive Taylor, batch mode,
optional), CasADi CVODES and the SciPy ``solve_ivp`` (DOP853) loop.  Also: the 288 report cases through
the API on one thread (median of many calls), the core's attainable rate (an FMA loop compiled with
the kernel's flags) and the kernel's fraction of it (``fraction_of_attainable``); the roofline of the
kernel's own instruction mix (``fraction_of_attainable_for_mix``: independent chains of the fused
multiply-adds, multiplications and additions one order of the generated step program has, compiled
and timed alike; its operations per ns against the kernel's); the load average.

The machine may be shared: compare ratios within one run, not absolute times across runs.

Run: ``python benchmarks/bench_peers.py [--rounds 3] [--quick]``.
"""

from __future__ import annotations

import argparse
import ctypes
import json
import os
import platform
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

import peers
import rocket_sym
from rocket_sym.codegen import cache as disk
from rocket_sym.codegen.taylor import ORDER, step_program, taylor_recurrence
from rocket_sym.numeric import taylor
from rocket_sym.report.grid import case_arrays, report_cases

NAMES = ("K", "J", "B", "tau1", "theta1", "thetadot1")
PEAK_TEMPLATE = r"""
#ifndef RS_LANES
#define RS_LANES 8
#endif
#define CHAINS 8
/* CHAINS x RS_LANES independent chains per iteration: @WHAT@. */
double @SIGNATURE@
{
    double a[CHAINS][RS_LANES];@CONSTANTS@
    double total = 0.0;
    long long it;
    int i, j;
    for (j = 0; j < CHAINS; ++j)
        for (i = 0; i < RS_LANES; ++i) a[j][i] = 1.0 + 1e-3 * (i + RS_LANES * j);
    for (it = 0; it < iterations; ++it)
@LOOP@
    for (j = 0; j < CHAINS; ++j)
        for (i = 0; i < RS_LANES; ++i) total += a[j][i];
    return total;
}
"""
"""The peak loops: ``@LOOP@`` is one iteration's work on the chains ``a[j][i]``."""


def peak_source(what, signature, loop, constants=""):
    """C of a peak loop from :data:`PEAK_TEMPLATE`."""
    text = PEAK_TEMPLATE
    for key, value in (("@WHAT@", what), ("@SIGNATURE@", signature), ("@LOOP@", loop), ("@CONSTANTS@", constants)):
        text = text.replace(key, value)
    return text


PEAK_C = peak_source("multiply-adds, the attainable rate of the core",
                     "rs_peak(long long iterations, double m, double c)",
                     "        for (j = 0; j < CHAINS; ++j)\n"
                     "            for (i = 0; i < RS_LANES; ++i) a[j][i] = a[j][i] * m + c;")


def random_cases(n, seed):
    rng = np.random.default_rng(seed)
    return {"K": rng.uniform(0, 0.3, n), "J": rng.uniform(0, 0.6, n), "tau1": rng.uniform(0.3, 4, n),
            "B": rng.uniform(-1, 1, n), "theta1": rng.uniform(-1, 1, n), "thetadot1": rng.uniform(-1, 1, n)}


def sample(arrays, n):
    return {k: np.ascontiguousarray(v[:n]) for k, v in arrays.items()}


def timed(function, *args):
    start = time.perf_counter()
    value = function(*args)
    return time.perf_counter() - start, value


def operation_mix(order=ORDER):
    """Vector operations of one Taylor step of one case by kind, counted on the generated step program.

    Each assignment ``scale * (t1 + t2 + ...)`` of the recurrence has its products fused into the
    additions where there is one to fuse with (as the compiler contracts them: a sum of p products
    and q plain terms is min(p, n - 1) fused multiply-adds for n = p + q terms, the products left over
    are multiplications, the additions left over plain additions) and one multiplication by ``1/k``.
    The coefficients of the step (SymPy's ``count_ops``) and the step grid (6) are counted as
    ``other`` (one of them a square root).
    """
    import sympy as sp

    program = step_program(taylor_recurrence(), order)
    mix = {"fma": 0, "mul": 0, "add": 0}
    for r in program.recurrence:
        products = sum(1 for _, b in r.terms if b is not None)
        fused = min(products, len(r.terms) - 1)
        mix["fma"] += fused
        mix["mul"] += products - fused + (1 if r.scale is not None else 0)
        mix["add"] += len(r.terms) - 1 - fused
    mix["other"] = int(sum(sp.count_ops(e) for _, e in program.coefficients)) + 6  # xi_next 2, tau_of_xi 3, h 1
    return mix


def flops_per_step(order=ORDER):
    """Floating-point operations of one Taylor step of one case, counted on the generated step program
    (a fused multiply-add counts two)."""
    mix = operation_mix(order)
    return 2 * mix["fma"] + mix["mul"] + mix["add"] + mix["other"]


def mix_pattern(mix, order=ORDER):
    """The per-order mix of the series (fused multiply-adds, multiplications, additions), rounded, as a
    sequence of operations for the peak loop: spread evenly, no addition right after a multiplication
    (the compiler would fuse the two and change the mix)."""
    counts = {kind: round(mix[kind] / order) for kind in ("fma", "mul", "add")}
    sequence, left = [], dict(counts)
    while any(left.values()):
        ranked = sorted((k for k in left if left[k]), key=lambda k: -left[k] / counts[k])
        kind = next((k for k in ranked if not (k == "add" and sequence and sequence[-1] == "mul")), "fma")
        if kind == "fma" and not left["fma"]:
            raise ValueError(f"no order of {counts} avoids an addition after a multiplication")
        sequence.append(kind)
        left[kind] -= 1
    return counts, sequence


def mix_peak_source(sequence):
    """C of a loop of CHAINS x RS_LANES independent chains, each applying ``sequence`` per iteration.

    A fused multiply-add is ``x*m + c`` (m = 0.999999, c = 1e-6: x stays near 1), the multiplications
    alternate between u and 1/u, the additions between +d and -d, so that nothing overflows, underflows
    or can be simplified by the compiler (no -ffast-math: IEEE operations kept as written).
    """
    ops, mul, add = [], 0, 0
    for kind in sequence:
        if kind == "fma":
            ops.append("x = x * m + c;")
        elif kind == "mul":
            ops.append("x = x * u;" if mul % 2 == 0 else "x = x * v;")
            mul += 1
        else:
            ops.append("x = x + d;" if add % 2 == 0 else "x = x - d;")
            add += 1
    chains = 8
    load = " ".join(f"double x{j} = a[{j}][i];" for j in range(chains))
    store = " ".join(f"a[{j}][i] = x{j};" for j in range(chains))
    steps = "\n".join("            " + " ".join(op.replace("x", f"x{j}") for j in range(chains)) for op in ops)
    loop = f"        for (i = 0; i < RS_LANES; ++i) {{\n            {load}\n{steps}\n            {store}\n        }}"
    return peak_source("the kernel's per-order operation mix",
                       "rs_peak_mix(long long iterations, double m, double c, double u, double d)", loop,
                       "\n    const double v = 1.0 / u;")


def _peak_library(level, source_text):
    """The peak loop ``source_text`` compiled with the kernel's flags for ``level``: (library, lanes) or None."""
    flags = (*taylor.COMMON_FLAGS, *taylor.FLAGS[level]) if level in taylor.FLAGS else taylor.COMMON_FLAGS
    lanes = int(dict(f.split("=") for f in flags if f.startswith("-DRS_LANES")).get("-DRS_LANES", 8))
    with tempfile.TemporaryDirectory() as tmp:
        source = Path(tmp) / "peak.c"
        source.write_text(source_text)
        library = Path(tmp) / "peak.so"
        if disk.compile_shared_library(source, library, disk.find_compiler(), flags):
            return None
        lib = disk.load_ctypes_library(library)  # the cache's layout: a content-named file and its manifest
    return None if lib is None else (lib, lanes)


def attainable_rate(level):
    """Flops per second of one thread on independent fused multiply-adds, compiled like the kernel."""
    built = _peak_library(level, PEAK_C)
    if built is None:
        return None
    lib, lanes = built
    lib.rs_peak.restype = ctypes.c_double
    lib.rs_peak.argtypes = [ctypes.c_longlong, ctypes.c_double, ctypes.c_double]
    iterations = 20_000_000
    best = min(timed(lib.rs_peak, iterations, 0.999999, 1e-6)[0] for _ in range(5))
    return iterations * 8 * lanes * 2 / best


def attainable_rate_for_mix(level, sequence):
    """Operations and flops per second of one thread on independent chains of ``sequence`` (see
    :func:`mix_pattern`), compiled like the kernel: the roofline of an instruction mix."""
    built = _peak_library(level, mix_peak_source(sequence))
    if built is None:
        return None
    lib, lanes = built
    lib.rs_peak_mix.restype = ctypes.c_double
    lib.rs_peak_mix.argtypes = [ctypes.c_longlong] + [ctypes.c_double] * 4
    iterations = max(1, 40_000_000 // len(sequence))
    best = min(timed(lib.rs_peak_mix, iterations, 0.999999, 1e-6, 1.000001, 1e-6)[0] for _ in range(5))
    per_iteration = iterations * 8 * lanes / best
    flops = sum(2 if kind == "fma" else 1 for kind in sequence)
    return {"ops_per_second": per_iteration * len(sequence), "flops_per_second": per_iteration * flops}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--quick", action="store_true", help="smaller samples (1e5 cases end to end)")
    options = parser.parse_args()
    n_big = 100_000 if options.quick else 1_000_000
    big = random_cases(n_big, 2)
    k = taylor.kernel()
    result = {"machine": {"nproc": os.cpu_count(), "cpu_level": taylor.cpu_level(), "kernel_level": k.level,
                          "lanes": k.lanes, "python": platform.python_version(),
                          "load_average_at_start": os.getloadavg()}}

    # Peers: (name, builder, sample size); each time is scaled to 1e6 cases.
    plan = [
        ("rocket_sym_drift_ratio", lambda: (lambda a: rocket_sym.drift_ratio(**a)), n_big),
        ("taylor_kernel_one_thread", lambda: _kernel_alone(k), n_big // 10),
        ("previous_rk8_casadi", _previous_rk8, n_big // 10),
        ("numba_rk8_prange", peers.numba_rk8, 20_000),
        ("jax_rk8_vmap", peers.jax_rk8, 20_000),
        ("heyoka_batch16_tol1e-15", peers.heyoka_batch, 4_000),
        ("casadi_cvodes", peers.casadi_cvodes, 40),
        ("scipy_dop853_loop", peers.scipy_loop, 20),
    ]
    runners, build_seconds = {}, {}
    for name, builder, n in plan:
        seconds, run = timed(builder)
        if run is None:
            result.setdefault("absent", []).append(name)
            continue
        run(sample(big, min(n, 64)))  # JIT warm-up
        runners[name] = (run, sample(big, n))
        build_seconds[name] = seconds
    times = {name: [] for name in runners}
    loads = []
    values = {}
    for _ in range(options.rounds):
        for name, (run, cases) in runners.items():
            seconds, values[name] = timed(run, cases)
            times[name].append(seconds * 1e6 / cases["K"].size)
        loads.append(os.getloadavg()[0])

    reference = peers.scipy_loop(rtol=1e-13)(sample(big, 20))
    ours = statistics.median(times["rocket_sym_drift_ratio"])
    ours_min = min(times["rocket_sym_drift_ratio"])
    table = {}
    for name, series in times.items():
        table[name] = {"sample": runners[name][1]["K"].size, "seconds_per_1e6_min": min(series),
                       "seconds_per_1e6_median": statistics.median(series),
                       "min_over_rocket_sym": min(series) / ours_min,
                       "median_over_rocket_sym": statistics.median(series) / ours,
                       "max_abs_error_first_20": float(np.max(np.abs(values[name][:20] - reference))),
                       "build_seconds": build_seconds[name]}
    result["methods_1e6_random_cases"] = table
    result["load_average_per_round"] = loads

    # ns per case-step and the fraction of the attainable rate (one thread).
    steps = taylor.kernel("numpy").steps(big["tau1"][: n_big // 10], np.full(n_big // 10, peers.LENGTH))
    case_steps_per_1e6 = float(np.mean(steps)) * 1e6
    ns = min(times["taylor_kernel_one_thread"]) / case_steps_per_1e6 * 1e9
    mix = operation_mix()
    flops, ops = flops_per_step(), sum(mix.values())
    peak = attainable_rate(k.level)
    per_order, sequence = mix_pattern(mix)
    mix_peak = attainable_rate_for_mix(k.level, sequence)
    result["kernel"] = {"order": ORDER, "mean_steps_per_case": float(np.mean(steps)), "ns_per_case_step": ns,
                        "flops_per_case_step": flops, "gflops_one_thread": flops / ns,
                        "attainable_gflops_one_thread": None if peak is None else peak / 1e9,
                        "fraction_of_attainable": None if peak is None else flops / ns / (peak / 1e9),
                        # The roofline of the kernel's own instruction mix: a loop of independent chains
                        # of its per-order fused multiply-adds, multiplications and additions.
                        "operations_per_case_step": {**mix, "total": ops},
                        "mix_per_order_in_peak_loop": per_order,
                        "ops_per_ns_one_thread": ops / ns,
                        "attainable_ops_per_ns_for_mix": None if mix_peak is None else mix_peak["ops_per_second"] / 1e9,
                        "attainable_gflops_for_mix": None if mix_peak is None else mix_peak["flops_per_second"] / 1e9,
                        "fraction_of_attainable_for_mix":
                            None if mix_peak is None else ops / ns / (mix_peak["ops_per_second"] / 1e9)}
    rk8 = table.get("previous_rk8_casadi")
    if rk8:
        result["kernel"]["previous_rk8_ns_per_case_step_two_threads"] = rk8["seconds_per_1e6_min"] / 64e6 * 1e9

    # Python's share of the end-to-end time at 1e6 (two threads): the kernel on prepared arrays alone.
    columns = [np.ascontiguousarray(big[n]) for n in NAMES] + [np.array([peers.LENGTH])]
    kernel_two = min(timed(taylor.evaluate, k, columns)[0] for _ in range(3))
    api = min(timed(lambda: rocket_sym.drift_ratio(**big))[0] for _ in range(3))
    result["end_to_end_1e6" if not options.quick else "end_to_end_1e5"] = {
        "api_seconds_best": api, "kernel_two_threads_seconds_best": kernel_two,
        "python_fraction": (api - kernel_two) / api, "target_seconds": 0.25 if not options.quick else None}

    arrays = case_arrays(report_cases())
    rocket_sym.drift_ratio(**arrays)
    calls = [timed(lambda: rocket_sym.drift_ratio(**arrays))[0] for _ in range(500)]
    result["report_288_one_call"] = {"median_ms": statistics.median(calls) * 1e3, "best_ms": min(calls) * 1e3,
                                     "target_median_ms": 0.1}
    result["machine"]["load_average_at_end"] = os.getloadavg()
    print(json.dumps(result, indent=1))


def _kernel_alone(k):
    def run(a):
        columns = [np.ascontiguousarray(a[n]) for n in NAMES] + [np.array([peers.LENGTH])]
        return taylor.evaluate(k, columns, parallel=False)
    return run


def _previous_rk8():
    from rocket_sym.numeric.api import rk8_drift_ratio

    return lambda a: rk8_drift_ratio(**a)


if __name__ == "__main__":
    main()
