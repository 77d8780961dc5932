"""Convergence of the rolling model's Taylor kernel: error against order and step rule over the accepted range; JSON.

For each order of the series, span of ξ per step and weight of the roll in the blend of the step grid
(:mod:`rocket_sym.codegen.taylor_rolling`), the generated C kernel is compiled at exactly that setting
and run on

* extreme cases: τ1 ∈ {0.1, 1, 10}, (K, J) at the corners of [0, 2]², flights of one and 100 yaw cycles
  (x − x1 = 2π, 200π), the roll (ω̂₁, â) ∈ {(0, 0), (5, 0), (50, 0), (−50, 0), (−50, 100/(τ_end − τ1)):
  spun from −50 through zero to +50}, σ ∈ {0, 2} (the gyroscopic term's nutation at σω̂, up to 100
  per unit τ), each with the seven unit disturbances (B, θ1, i θ1, θ̇1, i θ̇1, δ_t, δ_q) alone;
* random cases over the accepted range (K, J uniform in [0, 2], τ1 log-uniform in [0.1, 10], flights
  log-uniform from one to 100 yaw cycles, ω̂₁ uniform in [−50, 50], half of them with a roll
  acceleration to a final rate uniform in [−50, 50], σ uniform in [0, 2], φ₁ uniform, the seven
  disturbances uniform in [−1, 1]), whose error is scaled by Σ |w_i| |r_i| (the unit responses r_i),
  since the drift is linear in the disturbances and may pass through zero;
* the error of an extreme unit response is given relative to itself (all of them, and those at least
  1e-3 of the largest response of their flight) and relative to the largest unit response of its flight
  (``scaled``): with strong damping and fast nutation a response (the trim's at J = 2, σω̂ = 100) can be
  1e-4 of the others, the residue of large oscillations, and there the reference's own digits run out
  (SciPy's value moves by 2e-9 of it between rtol 1e-11 and 1e-14);

against SciPy's DOP853 (``scipy.integrate.ode``) at rtol 1e-13, atol 1e-16 on the lambdified SymPy
right-hand side of the rolling model as derived (``rolling_system()``: φ and ω̂ as states, sin φ and
cos φ as functions, not the kernel's linear form), the seven unit disturbances of a case integrated
side by side.  The references are kept in ``$ROCKET_SYM_CACHE_DIR/taylor_rolling_reference.json``.
The cost of each setting is the mean number of steps and the time of one thread on the random cases.

Run: ``python benchmarks/taylor_rolling_convergence.py [--orders 24,32] [--xi 3,4,5] [--roll 0.5,1,2]``.
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import sympy as sp
from taylor_convergence import build, cached, dop853_end, random_flight, timed

from rocket_sym.codegen.taylor_c import kernel_source
from rocket_sym.codegen.taylor_rolling import MAX_STEPS, MIN_STEPS, ROLLING_INPUTS, rolling_drift_spec
from rocket_sym.numeric import taylor as runtime
from rocket_sym.symbolic.rolling import rolling_system

DISTURBANCES = ("B", "theta1", "theta1_im", "thetadot1", "thetadot1_im", "delta_t", "delta_q")
"""The unit disturbances, the drift being linear in them."""

RATE = 50.0
"""The largest accepted |ω̂| (rocket_sym.numeric.rolling.ROLL_RATE_MAX)."""


def _span(tau1, length):
    return math.sqrt(tau1**2 + 2 * length) - tau1


def extreme_cases():
    """(K, J, tau1, length, roll_rate, a_Omega, sigma, roll_phase) of the extreme grid."""
    cases = []
    for tau1, (K, J), length in itertools.product((0.1, 1.0, 10.0), ((0, 0), (2, 0), (0, 2), (2, 2)),
                                                  (2 * math.pi, 200 * math.pi)):
        T = _span(tau1, length)
        for rate, accel in ((0.0, 0.0), (5.0, 0.0), (RATE, 0.0), (-RATE, 0.0), (-RATE, 2 * RATE / T)):
            for sigma in ((0.0,) if rate == 0 else (0.0, 2.0)):
                cases.append((float(K), float(J), tau1, length, rate, accel, sigma, 0.3))
    return cases


def random_cases(n=40, seed=1414):
    """Random parameters and the weights of the seven disturbances."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        K, J, tau1, length = random_flight(rng, cycles=100)
        rate = rng.uniform(-RATE, RATE)
        accel = (rng.uniform(-RATE, RATE) - rate) / _span(tau1, length) if rng.uniform() < 0.5 else 0.0
        params = (K, J, tau1, length, rate, accel, rng.uniform(0, 2), rng.uniform(0, 2 * math.pi))
        out.append((tuple(float(v) for v in params), tuple(rng.uniform(-1, 1, len(DISTURBANCES)))))
    return out


def _rhs():
    s = rolling_system()
    f = sp.lambdify((s.independent, s.states, s.parameters), list(s.rhs), "numpy")
    n = len(DISTURBANCES)

    def rhs(t, z, p):
        columns = z.reshape(len(s.states), n)
        return np.array([np.broadcast_to(row, (n,)) for row in f(t, columns, p)]).ravel()

    return s, rhs


def _reference_one(case, s, rhs):
    """The complex drift of each unit disturbance, by SciPy on the model's own right-hand side."""
    K, J, tau1, length, rate, accel, sigma, phase = case
    n = len(DISTURBANCES)
    unit = {d: np.eye(n)[i] for i, d in enumerate(DISTURBANCES)}
    p = [K, J, unit["B"], accel, sigma, unit["delta_t"], unit["delta_q"]]
    if tuple(map(str, s.parameters)) != ("K", "J", "B", "a_Omega", "sigma", "delta_t", "delta_q"):
        raise RuntimeError(f"unexpected parameters {s.parameters}")
    start = {name: np.zeros(n) for name in s.state_names}
    start.update(theta=unit["theta1"], theta_im=unit["theta1_im"], thetadot=unit["thetadot1"],
                 thetadot_im=unit["thetadot1_im"], phi=np.full(n, phase), omega_hat=np.full(n, rate))
    z0 = np.concatenate([start[name] for name in s.state_names])
    z = dop853_end(lambda t, z: rhs(t, z, p), z0, tau1, math.sqrt(tau1**2 + 2 * length), case)
    z = z.reshape(len(s.states), n)
    names = list(s.state_names)
    return (z[names.index("y")] + 1j * z[names.index("y_im")]) / length


def references(cases):
    s, rhs = _rhs()
    values = cached("taylor_rolling_reference.json", cases,
                    lambda case: [[v.real, v.imag] for v in _reference_one(case, s, rhs)])
    return np.array([[complex(*v) for v in row] for row in values])  # (cases, 7 unit disturbances)


def compiled(order, xi_per_step, roll_blend, directory):
    text = kernel_source("rs_rolling_", order=order, xi_per_step=xi_per_step, min_steps=MIN_STEPS,
                         max_steps=MAX_STEPS, specs=[rolling_drift_spec(roll_blend)])
    return build(Path(directory) / f"r_{order}_{xi_per_step}_{roll_blend}.c", text, "rolling")


def columns(rows):
    """rows: dicts of ROLLING_INPUTS -> value."""
    return [np.ascontiguousarray([r[n] for r in rows], dtype=float) for n in ROLLING_INPUTS]


def case_row(case, weights):
    K, J, tau1, length, rate, accel, sigma, phase = case
    row = dict(K=K, J=J, tau1=tau1, length=length, roll_rate=rate, a_Omega=accel, sigma=sigma, roll_phase=phase)
    row.update(zip(DISTURBANCES, weights))
    return row


def run(k, rows):
    out = runtime.evaluate(k, columns(rows), parallel=False, kind="rolling_drift")
    return out[0] + 1j * out[1]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--orders", default="24,32")
    parser.add_argument("--xi", default="3,4,5")
    parser.add_argument("--roll", default="0.5,1,2")
    parser.add_argument("--random", type=int, default=40)
    options = parser.parse_args()
    orders = [int(v) for v in options.orders.split(",")]
    spans = [float(v) for v in options.xi.split(",")]
    blends = [float(v) for v in options.roll.split(",")]

    extreme = extreme_cases()
    rand = random_cases(options.random)
    start = time.perf_counter()
    ref_extreme = references(extreme)
    ref_random_units = references([c for c, _ in rand])
    seconds_reference = time.perf_counter() - start
    weights = np.array([w for _, w in rand])
    ref_random = np.sum(weights * ref_random_units, axis=1)
    scale = np.sum(np.abs(weights) * np.abs(ref_random_units), axis=1)
    unit_rows = [case_row(c, np.eye(len(DISTURBANCES))[i]) for c in extreme for i in range(len(DISTURBANCES))]
    random_rows = [case_row(c, w) for c, w in rand]
    reference_flat = ref_extreme.ravel()
    result = {"reference": "scipy.integrate.ode dop853, rtol 1e-13, atol 1e-16, rolling_system() as derived",
              "reference_seconds": seconds_reference, "n_extreme_unit_cases": len(unit_rows),
              "n_random": len(rand), "load_average": os.getloadavg(), "settings": []}
    with tempfile.TemporaryDirectory() as tmp:
        for order, xi, blend in itertools.product(orders, spans, blends):
            k = compiled(order, xi, blend, tmp)
            v_ext = run(k, unit_rows)
            v_rand = run(k, random_rows)
            # Per unit response: relative to it, and relative to the largest response of its flight (a
            # response far below the others is the small residue of large oscillations, whose last
            # digits no double-precision integrator, the reference included, keeps).
            largest = np.max(np.abs(ref_extreme), axis=1).repeat(len(DISTURBANCES))
            error = np.abs(v_ext - reference_flat)
            rel = error / np.abs(reference_flat)
            scaled = error / largest
            sizable = np.abs(reference_flat) >= 1e-3 * largest
            worst = int(np.argmax(scaled))
            steps = [k.step_count(r["tau1"], r["length"], _blend(r, blend)) for r in random_rows]
            best = min(timed(lambda: run(k, random_rows)) for _ in range(3))
            result["settings"].append({
                "order": order, "xi_per_step": xi, "roll_blend": blend,
                "extreme_max_scaled_error": float(scaled.max()),
                "extreme_max_rel_error_sizable": float(rel[sizable].max()),
                "extreme_max_rel_error": float(rel.max()),
                "extreme_max_rel_error_case": case_row(extreme[int(np.argmax(rel)) // len(DISTURBANCES)],
                                                       np.eye(len(DISTURBANCES))[int(np.argmax(rel)) % len(DISTURBANCES)]),
                "extreme_worst_scaled_case": case_row(extreme[worst // len(DISTURBANCES)],
                                                      np.eye(len(DISTURBANCES))[worst % len(DISTURBANCES)]),
                "random_max_scaled_error": float(np.max(np.abs(v_rand - ref_random) / scale)),
                "random_mean_steps": float(np.mean(steps)),
                "seconds_random_cases_one_thread": best,
            })
            print(json.dumps(result["settings"][-1]), flush=True, file=sys.stderr)
    print(json.dumps(result, indent=1))


def _blend(row, roll_blend):
    """The setting's blend of the step grid for one case, from its spec's own SymPy expression."""
    spec = rolling_drift_spec(roll_blend)
    return float(sp.lambdify(spec.inputs, spec.blend, "math")(*(row[n] for n in ROLLING_INPUTS)))


if __name__ == "__main__":
    main()
