"""Convergence of the fixed-step RK8 integrator: error against step density, prints JSON.

For a set of step densities (steps per unit of xi = x + 2 tau) the script integrates the report's 288
cases and extreme cases (tau1 = 0.1 and 10, flights of 1 and 100 yaw cycles) at exactly that density
and compares them with SciPy's ``solve_ivp`` (DOP853, rtol 1e-13) on the lambdified SymPy model.  The
error is that of the discrete solution, as used by ``drift_ratio`` (which adds the bucketing of
:func:`rocket_sym.numeric.integrator.steps_for_span`, always rounding the step count up).

Run: ``python benchmarks/convergence.py``.
"""

from __future__ import annotations

import json
import math
from functools import lru_cache

import numpy as np
import sympy
from scipy.integrate import solve_ivp

from rocket_sym.codegen.numpy_backend import numpy_function
from rocket_sym.numeric import integrator as rk
from rocket_sym.report.grid import case_arrays, report_cases
from rocket_sym.symbolic.dimensionless import first_order_system

DENSITIES = (0.8, 1.0, 1.2, 1.4, 1.6, 2.0)


def reference(case):
    s = first_order_system()
    f = numpy_function(sympy.Matrix(s.rhs), (s.independent, *s.states, *s.parameters))
    K, J, B, tau1, theta1, thetadot1, length = case
    tau_end = math.sqrt(tau1**2 + 2 * length)
    sol = solve_ivp(lambda t, z: f(t, *z, K, J, B).ravel(), (tau1, tau_end), [0, 0, theta1, thetadot1],
                    method="DOP853", rtol=1e-13, atol=1e-15)
    return sol.y[0, -1] / length


@lru_cache(maxsize=None)
def _function(n_steps):
    # CasADi's virtual machine: same arithmetic as the compiled code, no compilation per step count.
    return rk.compose(rk.generated(), n_steps)


def at_density(cases, density):
    out = []
    for case in cases:
        span = float(rk.span_of(case[3], case[6]))
        n_steps = max(rk.CHUNK, int(math.ceil(density * span / rk.CHUNK)) * rk.CHUNK)
        out.append(float(_function(n_steps)(*case)))
    return np.array(out)


def main():
    grid = case_arrays(report_cases())
    report = [tuple(float(grid[k][i]) for k in ("K", "J", "B", "tau1", "theta1", "thetadot1")) + (36.0,)
              for i in range(288)]
    # The three unit cases of the worst corners of the accepted range.
    extreme = []
    for tau1 in (0.1, 10.0):
        for length in (2 * math.pi, 36.0, 200 * math.pi):
            for unit in ((0, 1, 0), (0, 0, 1), (1, 0, 0)):
                extreme.append((0.3, 0.6, unit[0], tau1, unit[1], unit[2], length))
                extreme.append((0.0, 0.0, unit[0], tau1, unit[1], unit[2], length))
    sets = {"report_288": report, "extreme": extreme}
    refs = {name: np.array([reference(c) for c in cases]) for name, cases in sets.items()}
    result = {"densities": {}}
    for density in DENSITIES:
        row = {}
        for name, cases in sets.items():
            values = at_density(cases, density)
            row[f"{name}_max_rel_error"] = float(np.max(np.abs(values - refs[name]) / np.abs(refs[name])))
        result["densities"][str(density)] = row
    result["chosen_steps_per_xi"] = rk.STEPS_PER_XI
    print(json.dumps(result, indent=1))


if __name__ == "__main__":
    main()
