"""The fuller model's speed beside a SciPy ``solve_ivp`` loop on the same cases; prints JSON.

The generic rocket with everything on (drag, damping, gravity in a 30° dive, burnout at 1.4 s, falling
mass), flown to x = 36 λ/2π from launch:

* one flight: ``rocket_sym.numeric.full.integrate`` (warm: generated functions compiled in the cache);
* a batch of ``--batch`` flights (default 1e4) with random initial yaw angles and rates
  (|θ₁| <= 0.05 rad, |dθ/dt| <= 1 rad/s) and thrust offsets (|ε| <= 1e-3), one call;
* SciPy: ``solve_ivp`` (DOP853, rtol 1e-10, atol 1e-10) of the dimensional equations written out in NumPy,
  in two pieces at burnout, the range reached by a terminal event; timed on ``--scipy`` of the same cases
  and scaled to the batch; the largest difference of y between the two on those cases.

Run: ``python benchmarks/full_model.py [--batch N] [--scipy N]``.
"""

from __future__ import annotations

import argparse
import json
import math
import time
from importlib.resources import files

import numpy as np
from scipy.integrate import solve_ivp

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


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--batch", type=int, default=10_000)
    parser.add_argument("--scipy", type=int, default=100)
    args = parser.parse_args()
    rocket = load_rocket(files("rocket_sym.data") / "generic.toml")
    model, _ = full_model_of(rocket)
    X = 36 * rocket_parameters(rocket).lambda_m / (2 * math.pi)
    V1 = rocket.launch.speed
    rng = np.random.default_rng(12)
    n = args.batch
    theta1, rate = rng.uniform(-0.05, 0.05, n), rng.uniform(-1.0, 1.0, n)
    epsilon = rng.uniform(-1e-3, 1e-3, n)
    params = np.tile(model.vector(), (n, 1))
    params[:, PARAMETER_NAMES.index("epsilon")] = epsilon

    integrate(model, V1, theta1[:1], rate[:1], end=("range", X))  # warm: compile or load
    integrate(model, V1, theta1, rate, end=("range", X), parameters=params)
    t0 = time.perf_counter()
    repeats = 20
    for _ in range(repeats):
        one = integrate(model, V1, theta1[:1], rate[:1], end=("range", X), parameters=params[:1])
    t_one = (time.perf_counter() - t0) / repeats
    t0 = time.perf_counter()
    batch = integrate(model, V1, theta1, rate, end=("range", X), parameters=params)
    t_batch = time.perf_counter() - t0

    k = min(args.scipy, n)
    t0 = time.perf_counter()
    ys = [scipy_flight(model, V1, theta1[i], rate[i], epsilon[i], X) for i in range(k)]
    t_scipy = time.perf_counter() - t0
    diff = float(np.max(np.abs(np.array(ys) - batch.y[:k])))
    print(json.dumps({
        "range_m": X, "one_flight_s": t_one, "batch": n, "batch_s": t_batch,
        "scipy_cases_timed": k, "scipy_per_case_s": t_scipy / k, "scipy_batch_estimate_s": t_scipy / k * n,
        "speedup_batch": t_scipy / k * n / t_batch, "speedup_one": t_scipy / k / t_one,
        "max_abs_y_difference_m": diff, "max_abs_y_m": float(np.max(np.abs(batch.y[:k]))),
        "one_flight_y_m": float(one.y[0]),
    }, indent=2))


if __name__ == "__main__":
    main()
