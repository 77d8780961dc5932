"""Error of the fixed-step RK8 integrator against step density, for each launch time tau1; prints JSON.

The study behind the tau1-dependent step rule of :func:`rocket_sym.numeric.integrator.steps_for_span`:
for each tau1 and step density (steps per unit of xi = x + 2 tau, at least ``MIN_STEPS``, rounded up to
a multiple of ``CHUNK`` but not bucketed, so the worst case of the rule), the three unit disturbances
(theta1 = 1, thetadot1 = 1, B = 1) at the corners K in {0, 0.1, 0.3}, J in {0, 0.2, 0.6}, over flights
of one, 5.73 and 32 yaw cycles (x - x1 = 2 pi, 36, 200), against SciPy's ``solve_ivp`` (DOP853, rtol
1e-13) on the lambdified SymPy model.  Evaluated on CasADi's virtual machine (the same arithmetic as the
compiled code, no compilation per step count).

Run: ``python benchmarks/step_density_by_tau1.py [--tau1 0.1,0.3,...] [--densities 1.0,1.2,...]``.
"""

from __future__ import annotations

import argparse
import json
import math
from functools import lru_cache

import numpy as np
import sympy
from scipy.integrate import solve_ivp

from rocket_sym.codegen.numpy_backend import numpy_function
from rocket_sym.numeric import integrator as rk
from rocket_sym.symbolic.dimensionless import first_order_system

TAU1 = (0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.7, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 7.0, 10.0)
DENSITIES = (1.0, 1.2, 1.4, 1.6)
LENGTHS = (2 * math.pi, 36.0, 200.0)


@lru_cache(maxsize=None)
def _rhs():
    s = first_order_system()
    return numpy_function(sympy.Matrix(s.rhs), (s.independent, *s.states, *s.parameters))


def reference(case):
    f = _rhs()
    K, J, B, tau1, theta1, thetadot1, length = case
    tau_end = math.sqrt(tau1**2 + 2 * length)  # x = tau**2/2, (20)
    sol = solve_ivp(lambda t, z: f(t, *z, K, J, B).ravel(), (tau1, tau_end), [0, 0, theta1, thetadot1],
                    method="DOP853", rtol=1e-13, atol=1e-15)
    return sol.y[0, -1] / length


@lru_cache(maxsize=None)
def _batch(n_steps, n_cases):
    return rk.compose(rk.generated(), n_steps).map(n_cases)


def at_density(cases, density):
    cases = np.array(cases)
    spans = rk.span_of(cases[:, 3], cases[:, 6])
    needed = np.maximum(rk.MIN_STEPS, np.ceil(density * spans))
    counts = (np.ceil(needed / rk.CHUNK) * rk.CHUNK).astype(int)
    out = np.empty(len(cases))
    for n in np.unique(counts):
        index = np.nonzero(counts == n)[0]
        rows = [cases[index, k].reshape(1, -1) for k in range(7)]
        out[index] = np.asarray(_batch(int(n), index.size)(*rows), float).ravel()
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tau1", default=",".join(map(str, TAU1)))
    parser.add_argument("--densities", default=",".join(map(str, DENSITIES)))
    options = parser.parse_args()
    densities = [float(v) for v in options.densities.split(",")]
    result = {"lengths": list(LENGTHS), "max_rel_error": {}, "worst_case": {},
              "rule": {"steps_per_xi": rk.STEPS_PER_XI, "core_steps_per_xi": rk.CORE_STEPS_PER_XI,
                       "core_tau1": [rk.CORE_TAU1_MIN, rk.CORE_TAU1_MAX]}}
    for tau1 in (float(v) for v in options.tau1.split(",")):
        cases = [(K, J, u[0], tau1, u[1], u[2], L) for K in (0.0, 0.1, 0.3) for J in (0.0, 0.2, 0.6)
                 for L in LENGTHS for u in ((0, 1, 0), (0, 0, 1), (1, 0, 0))]
        ref = np.array([reference(c) for c in cases])
        row, worst = {}, {}
        for density in densities:
            relative = np.abs(at_density(cases, density) - ref) / np.abs(ref)
            row[str(density)] = float(relative.max())
            worst[str(density)] = cases[int(np.argmax(relative))]
        result["max_rel_error"][str(tau1)] = row
        result["worst_case"][str(tau1)] = worst
    print(json.dumps(result, indent=1))


if __name__ == "__main__":
    main()
