"""The fuller model's speed beside a SciPy ``solve_ivp`` loop on the same cases; prints JSON.

The generic rocket with everything on (drag, damping, gravity in a 30° dive, burnout at 1.4 s, falling
mass), flown to x = 36 λ/2π from launch:

* a batch of ``--batch`` flights (default 1e4) with random initial yaw angles and rates
  (|θ₁| <= 0.05 rad, |dθ/dt| <= 1 rad/s) and thrust offsets (|ε| <= 1e-3), one call of
  ``rocket_sym.numeric.full.integrate`` (warm: compiled in the cache), through the structure-of-arrays RK8
  kernel (:mod:`rocket_sym.numeric.rk8_kernel`) and through the CasADi RK8 mapped over the cases (the
  fallback), in interleaved rounds (min and median); one flight the same two ways;
* SciPy: ``solve_ivp`` (DOP853, rtol 1e-10, atol 1e-10) of the dimensional equations written out in NumPy,
  in two pieces at burnout, the range reached by a terminal event; timed on ``--scipy`` of the same cases
  and scaled to the batch; the largest difference of y between the two on those cases (constant
  coefficients: with ``--rocket generic-mach.toml`` it times the same amount of work, but its y is not
  compared).

Run: ``python benchmarks/full_model.py [--batch N] [--scipy N] [--rounds N] [--rocket generic-mach.toml]``.
Only the ratios (measured in the same run) mean much on a shared machine.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import time
from importlib.resources import files

import numpy as np
from scipy.integrate import solve_ivp

from rocket_sym.numeric import rk8_kernel
from rocket_sym.numeric.batch import threads
from rocket_sym.numeric.full import PARAMETER_NAMES, integrate
from rocket_sym.numeric.full_rocket import full_model_of
from rocket_sym.numeric.parameters import rocket_parameters
from rocket_sym.numeric.rocket import load_rocket


def scipy_flight(m, speed, theta1, rate, epsilon, X):
    """y at x = X by solve_ivp of the dimensional equations (independent of the generated code)."""
    def rhs(burning):
        def f(t, z):
            x, y, vx, vy, th, q, mass = z
            V, gamma = math.hypot(vx, vy), math.atan2(vy, vx)
            alpha = th - gamma
            T = m.T if burning else 0.0
            dyn = 0.5 * m.rho_a * V**2 * m.A
            lift, drag = m.C_N_alpha * dyn * alpha, m.C_D * dyn
            fx = T * math.cos(th) - drag * math.cos(gamma) - lift * math.sin(gamma) + mass * m.g * math.sin(m.delta)
            fy = T * math.sin(th) - drag * math.sin(gamma) + lift * math.cos(gamma) - mass * m.g * math.cos(m.delta)
            inertia = m.I - m.kappa_I * (m.M - mass)
            moment = (-m.C_M_alpha * dyn * m.D * alpha + m.C_M_q * dyn * m.D**2 * q / (2 * V)
                      - m.eta * T * m.r_e**2 * q + T * epsilon * m.L)
            flow = m.mass_flow_curve[1][0] if (burning and m.mass_flow_curve) else 0.0
            return [vx, vy, fx / mass, fy / mass, q, moment / inertia, -m.s_m * flow]
        return f

    def hit(t, z):
        return z[0] - X
    hit.terminal = True
    z = [0.0, 0.0, speed, 0.0, theta1, rate, m.M]
    sol = solve_ivp(rhs(True), (0.0, m.t_b), z, method="DOP853", rtol=1e-10, atol=1e-10, events=hit)
    if sol.status == 0:
        sol = solve_ivp(rhs(False), (m.t_b, 100.0), sol.y[:, -1], method="DOP853", rtol=1e-10, atol=1e-10,
                        events=hit)
    return sol.y_events[0][0][1]


def _timed(function, rounds):
    """min and median wall time of ``function()`` over ``rounds`` calls, and its last result."""
    times, result = [], None
    for _ in range(rounds):
        t0 = time.perf_counter()
        result = function()
        times.append(time.perf_counter() - t0)
    return min(times), statistics.median(times), result


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--batch", type=int, default=10_000)
    parser.add_argument("--scipy", type=int, default=100)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--rocket", default="generic.toml", help="a rocket file of rocket_sym.data")
    args = parser.parse_args()
    rocket = load_rocket(files("rocket_sym.data") / args.rocket)
    model, _ = full_model_of(rocket)
    X = 36 * rocket_parameters(rocket).lambda_m / (2 * math.pi)
    V1 = rocket.launch.speed
    rng = np.random.default_rng(12)
    n = args.batch
    theta1, rate = rng.uniform(-0.05, 0.05, n), rng.uniform(-1.0, 1.0, n)
    epsilon = rng.uniform(-1e-3, 1e-3, n)
    params = np.tile(model.vector(), (n, 1))
    params[:, PARAMETER_NAMES.index("epsilon")] = epsilon
    fast_kernel = rk8_kernel.kernel("full")

    def batch():
        return integrate(model, V1, theta1, rate, end=("range", X), parameters=params)

    def one():
        return integrate(model, V1, theta1[:1], rate[:1], end=("range", X), parameters=params[:1])

    def casadi_path(function):
        def run():
            rk8_kernel.kernel = lambda model: None  # the CasADi RK8 mapped over the cases
            try:
                return function()
            finally:
                rk8_kernel.kernel = kernel_of
        return run

    kernel_of = rk8_kernel.kernel
    batch(), casadi_path(batch)(), one()  # warm: compile or load
    timings = {"kernel": [], "casadi": [], "kernel_one": [], "casadi_one": []}
    results = {}
    for _ in range(args.rounds):  # interleaved rounds: both paths see the same load
        for name, function in (("kernel", batch), ("casadi", casadi_path(batch))):
            t0 = time.perf_counter()
            results[name] = function()
            timings[name].append(time.perf_counter() - t0)
        for name, function in (("kernel_one", one), ("casadi_one", casadi_path(one))):
            timings[name].append(_timed(function, 10)[0])
    k = min(args.scipy, n)
    t0 = time.perf_counter()
    ys = [scipy_flight(model, V1, theta1[i], rate[i], epsilon[i], X) for i in range(k)]
    t_scipy = (time.perf_counter() - t0) / k * n
    fast, slow = results["kernel"], results["casadi"]
    t = {name: (min(v), statistics.median(v)) for name, v in timings.items()}
    print(json.dumps({
        "rocket": args.rocket, "range_m": X, "batch": n, "rounds": args.rounds, "threads": threads(),
        "load_average_1min": os.getloadavg()[0],
        "kernel": None if fast_kernel is None else {"level": fast_kernel.level, "lanes": fast_kernel.lanes,
                                                     "vector_math": fast_kernel.vector_math},
        "kernel_batch_s": {"min": t["kernel"][0], "median": t["kernel"][1]},
        "casadi_batch_s": {"min": t["casadi"][0], "median": t["casadi"][1]},
        "scipy_batch_estimate_s": t_scipy, "scipy_cases_timed": k,
        "kernel_one_flight_s": t["kernel_one"][0], "casadi_one_flight_s": t["casadi_one"][0],
        "ratio_casadi_over_kernel": {"min": t["casadi"][0] / t["kernel"][0],
                                     "median": t["casadi"][1] / t["kernel"][1]},
        "ratio_scipy_over_kernel": t_scipy / t["kernel"][0],
        "ratio_scipy_over_casadi": t_scipy / t["casadi"][0],
        "ratio_casadi_over_kernel_one_flight": t["casadi_one"][0] / t["kernel_one"][0],
        "max_abs_y_kernel_vs_casadi_m": float(np.max(np.abs(fast.y - slow.y))),
        # The SciPy flight here has constant coefficients: no comparison for a rocket with Mach tables.
        "max_abs_y_kernel_vs_scipy_m": None if model.has_mach_tables() else float(np.max(np.abs(np.array(ys)
                                                                                              - fast.y[:k]))),
        "max_abs_y_m": float(np.max(np.abs(fast.y))),
    }, indent=2))


if __name__ == "__main__":
    main()
