"""Convergence of the Taylor kernel: error against order and step length over the whole accepted range; JSON.

For each order of the series and each span of ξ per step (the step rule of
:mod:`rocket_sym.codegen.taylor`), the generated C kernel is compiled at exactly that setting and run
on

* 405 extreme cases: τ1 ∈ {0.1, 0.3, 1, 4, 10}, K ∈ {0, 1, 2}, J ∈ {0, 1, 2}, flights of one,
  5.73 and 100 yaw cycles (x − x1 = 2π, 36, 200π), the three unit disturbances;
* 40 random cases over the accepted range (K, J uniform in [0, 2], τ1 log-uniform in [0.1, 10], flights
  log-uniform from one to 200 yaw cycles, B, θ1, θ̇1 uniform in [−1, 1]), whose error is scaled by
  |θ1| r_θ + |θ̇1| r_θ̇ + |B| r_B (the unit responses), since y/x may pass through zero;

against SciPy's DOP853 (for the random cases the combination of the three unit responses, y/x
being linear in B, θ1 and θ̇1) (``scipy.integrate.ode``, the Fortran-loop interface of the same method as
``solve_ivp``) at rtol 1e-13, atol 1e-16, on the lambdified SymPy right-hand side.  The reference values
are kept in ``$ROCKET_SYM_CACHE_DIR/taylor_reference.json`` (they take a few minutes).  The cost of each
setting is the measured time of one thread on 2e4 random cases, and the model's count of operations
(order / ξ per step, series terms per unit of ξ).

Run: ``python benchmarks/taylor_convergence.py [--orders 16,24,32] [--xi 3,4,5,6]``.
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import os
import tempfile
import time
from pathlib import Path

import numpy as np
import sympy as sp
from scipy.integrate import ode

from rocket_sym.codegen import cache as disk
from rocket_sym.codegen.taylor_c import kernel_source
from rocket_sym.numeric import taylor as runtime
from rocket_sym.symbolic.dimensionless import first_order_system

UNITS = ((0.0, 1.0, 0.0), (0.0, 0.0, 1.0), (1.0, 0.0, 0.0))  # (B, theta1, thetadot1)


def extreme_cases():
    cases = []
    for tau1, K, J, length, (B, th, thd) in itertools.product(
            (0.1, 0.3, 1.0, 4.0, 10.0), (0.0, 1.0, 2.0), (0.0, 1.0, 2.0),
            (2 * math.pi, 36.0, 200 * math.pi), UNITS):
        cases.append((K, J, B, tau1, th, thd, length))
    return cases


def random_flight(rng, cycles=200):
    """K, J uniform in [0, 2], τ1 log-uniform in [0.1, 10], x − x1 log-uniform from one to ``cycles`` yaw cycles."""
    K, J = rng.uniform(0, 2, 2)
    tau1 = 10 ** rng.uniform(-1, 1)
    return K, J, tau1, 2 * math.pi * 10 ** rng.uniform(0, math.log10(cycles))


def random_cases(n=40, seed=14):
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        K, J, tau1, length = random_flight(rng)
        B, th, thd = rng.uniform(-1, 1, 3)
        out.append((K, J, B, tau1, th, thd, length))
    return out


def dop853_end(f, z0, tau1, tau_end, what):
    """The state at ``tau_end`` by SciPy's DOP853 (``scipy.integrate.ode``) at rtol 1e-13, atol 1e-16."""
    solver = ode(f).set_integrator("dop853", rtol=1e-13, atol=1e-16, nsteps=10**9)
    solver.set_initial_value(z0, tau1)
    z = solver.integrate(tau_end)
    if not solver.successful():
        raise RuntimeError(f"reference failed for {what}")
    return z


def _reference_one(case, f):
    K, J, B, tau1, th, thd, length = case
    z = dop853_end(lambda t, z: f(t, z, (K, J, B)), [0.0, 0.0, th, thd], tau1, math.sqrt(tau1**2 + 2 * length), case)
    return float(z[0] / length)


def cached(name, cases, compute):
    """``compute(case)`` (JSON-serialisable) of each case, kept in ``$ROCKET_SYM_CACHE_DIR/<name>``."""
    path = disk.cache_dir() / name
    known = json.loads(path.read_text()) if path.exists() else {}
    missing = [c for c in cases if repr(c) not in known]
    for i, case in enumerate(missing):
        known[repr(case)] = compute(case)
        if i % 10 == 9 or i == len(missing) - 1:
            path.parent.mkdir(parents=True, exist_ok=True)
            disk.atomic_write_bytes(path, json.dumps(known).encode())
            print(f"{name}: {i + 1} of {len(missing)}", file=os.sys.stderr, flush=True)
    return [known[repr(c)] for c in cases]


def references(cases):
    s = first_order_system()
    f = sp.lambdify((s.independent, s.states, s.parameters), list(s.rhs), "math")
    return np.array(cached("taylor_reference.json", cases, lambda case: _reference_one(case, f)))


def build(source: Path, text: str, *family):
    """Compile the kernel source ``text`` at ``source`` for this CPU's level and load it (verified, content-named)."""
    source.write_text(text)
    library = source.with_suffix(".so")
    level = runtime.cpu_level()
    error = disk.compile_shared_library(source, library, disk.find_compiler(),
                                        (*runtime.COMMON_FLAGS, *runtime.FLAGS[level]))
    if error:
        raise RuntimeError(error)
    return runtime._load_library(disk.load_ctypes_library(library), level, *family)


def compiled(order, xi_per_step, directory):
    return build(Path(directory) / f"k_{order}_{xi_per_step}.c",
                 kernel_source(runtime.PREFIX, order=order, xi_per_step=xi_per_step))


def run(k, cases):
    columns = [np.ascontiguousarray([c[i] for c in cases], dtype=float) for i in range(7)]
    return runtime.evaluate(k, columns, parallel=False)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--orders", default="16,20,24,28,32,36")
    parser.add_argument("--xi", default="2,3,4,5,6,8")
    options = parser.parse_args()
    orders = [int(v) for v in options.orders.split(",")]
    spans = [float(v) for v in options.xi.split(",")]

    extreme = extreme_cases()
    rand = random_cases()
    unit_of_random = [(K, J, B_, tau1, th_, thd_, L) for (K, J, B, tau1, th, thd, L) in rand
                      for (B_, th_, thd_) in UNITS]
    start = time.perf_counter()
    ref_extreme = references(extreme)
    ref_units = references(unit_of_random).reshape(-1, 3)  # columns: theta1, thetadot1, B unit cases
    seconds_reference = time.perf_counter() - start
    signed = np.array([[c[4], c[5], c[2]] for c in rand])  # theta1, thetadot1, B
    ref_random = np.sum(signed * ref_units, axis=1)
    scale = np.sum(np.abs(signed) * np.abs(ref_units), axis=1)

    rng = np.random.default_rng(0)
    n_time = 20000
    timing = [rng.uniform(0, 2, n_time), rng.uniform(0, 2, n_time), rng.uniform(-1, 1, n_time),
              rng.uniform(0.3, 4, n_time), rng.uniform(-1, 1, n_time), rng.uniform(-1, 1, n_time),
              np.full(n_time, 36.0)]
    result = {"reference": "scipy.integrate.ode dop853, rtol 1e-13, atol 1e-16",
              "reference_seconds": seconds_reference, "n_extreme": len(extreme), "n_random": len(rand),
              "load_average": os.getloadavg(), "settings": []}
    with tempfile.TemporaryDirectory() as tmp:
        for order, xi in itertools.product(orders, spans):
            k = compiled(order, xi, tmp)
            v_ext = run(k, extreme)
            v_rand = run(k, rand)
            rel = np.abs(v_ext - ref_extreme) / np.abs(ref_extreme)
            worst = int(np.argmax(rel))
            runtime.evaluate(k, timing, parallel=False)
            best = min(timed(lambda: runtime.evaluate(k, timing, parallel=False)) for _ in range(3))
            result["settings"].append({
                "order": order, "xi_per_step": xi, "terms_per_unit_xi": order / xi,
                "extreme_max_rel_error": float(rel.max()),
                "extreme_max_abs_error": float(np.max(np.abs(v_ext - ref_extreme))),
                "extreme_worst_case": dict(zip(("K", "J", "B", "tau1", "theta1", "thetadot1", "length"),
                                               extreme[worst])),
                "random_max_scaled_error": float(np.max(np.abs(v_rand - ref_random) / scale)),
                "seconds_2e4_cases_one_thread": best,
            })
            print(json.dumps(result["settings"][-1]), flush=True, file=os.sys.stderr)
    print(json.dumps(result, indent=1))


def timed(function):
    """Seconds one call of ``function`` takes."""
    start = time.perf_counter()
    function()
    return time.perf_counter() - start


if __name__ == "__main__":
    main()
