"""The peers of the speed benchmark: other ways a user could integrate the same cases (bench_peers.py).

Each peer is a function ``f(arrays) -> y/(x - x1)`` on a dict of 1-D arrays ``K, J, B, tau1, theta1,
thetadot1`` (length 36), built once (compilation, JIT warm-up are done in the builder, outside the
timing).  The right-hand side of every peer comes from the same SymPy model
(``first_order_system()``), lambdified or converted (heyoka's ``from_sympy``), never typed again.
Optional peers (numba, JAX, heyoka: the ``bench`` extra) are ``None`` when not installed.
"""

from __future__ import annotations

import math

import numpy as np
import sympy as sp

from rocket_sym.codegen.rk8 import dop853_tableau
from rocket_sym.symbolic.dimensionless import first_order_system

LENGTH = 36.0
BLEND = 2.0  # xi = x + 2 tau, as the RK8 of rocket_sym.numeric.integrator
RK8_STEPS = 64  # the RK8's step count for the report's flights (docs/numerics.md)


def _lambdified(module):
    s = first_order_system()
    return sp.lambdify((s.independent, *s.states, *s.parameters), tuple(s.rhs), module)


def scipy_loop(rtol=1e-10):
    """SciPy ``solve_ivp`` (DOP853) case by case, in τ."""
    from scipy.integrate import solve_ivp

    f = _lambdified("math")

    def run(a):
        out = np.empty(a["K"].size)
        for i in range(out.size):
            K, J, B, tau1, th, thd = (float(a[k][i]) for k in ("K", "J", "B", "tau1", "theta1", "thetadot1"))
            tau_end = math.sqrt(tau1**2 + 2 * LENGTH)
            sol = solve_ivp(lambda t, z: f(t, *z, K, J, B), (tau1, tau_end), [0.0, 0.0, th, thd],
                            method="DOP853", rtol=rtol, atol=rtol * 1e-2)
            out[i] = sol.y[0, -1] / LENGTH
        return out

    return run


def casadi_cvodes(rtol=1e-10):
    """CasADi's CVODES (SUNDIALS, BDF) integrator, one call per case, on the generated CasADi rhs."""
    import casadi

    from rocket_sym.codegen.rhs import rhs_function

    rhs = rhs_function()
    s, z = casadi.SX.sym("s"), casadi.SX.sym("z", 4)
    p = casadi.SX.sym("p", 5)  # K, J, B, tau1, tau_end: s in [0, 1] -> tau = tau1 + s (tau_end - tau1)
    tau = p[3] + s * (p[4] - p[3])
    ode = {"t": s, "x": z, "p": p, "ode": (p[4] - p[3]) * rhs(tau, z, p[:3])}
    F = casadi.integrator("F", "cvodes", ode, 0.0, 1.0, {"abstol": rtol * 1e-2, "reltol": rtol})

    def run(a):
        out = np.empty(a["K"].size)
        for i in range(out.size):
            tau1 = float(a["tau1"][i])
            tau_end = math.sqrt(tau1**2 + 2 * LENGTH)
            r = F(x0=[0, 0, float(a["theta1"][i]), float(a["thetadot1"][i])],
                  p=[float(a["K"][i]), float(a["J"][i]), float(a["B"][i]), tau1, tau_end])
            out[i] = float(r["xf"][0]) / LENGTH
        return out

    return run


def numba_rk8():
    """numba: the same fixed-step RK8 as rocket-sym's previous kernel (64 steps in ξ), ``prange`` over cases."""
    try:
        import numba
    except ImportError:
        return None
    tab = dop853_tableau()
    A, b, c = np.array(tab.a), np.array(tab.b), np.array(tab.c)
    f = numba.njit(_lambdified("math"))
    n_stages = len(b)

    @numba.njit(parallel=True, fastmath=False)
    def solve(K, J, B, tau1, th, thd):
        n = K.size
        out = np.empty(n)
        for i in numba.prange(n):
            xi1 = tau1[i] ** 2 / 2 + BLEND * tau1[i]
            tau_end = math.sqrt(tau1[i] ** 2 + 2 * LENGTH)
            xi_end = tau_end ** 2 / 2 + BLEND * tau_end
            h = (xi_end - xi1) / RK8_STEPS
            z0, z1, z2, z3 = 0.0, 0.0, th[i], thd[i]
            k = np.empty((n_stages, 4))
            for step in range(RK8_STEPS):
                xi = xi1 + step * h
                for s in range(n_stages):
                    y0, y1, y2, y3 = z0, z1, z2, z3
                    for j in range(s):
                        a = h * A[s, j]
                        if a != 0.0:
                            y0 += a * k[j, 0]
                            y1 += a * k[j, 1]
                            y2 += a * k[j, 2]
                            y3 += a * k[j, 3]
                    t_s = -BLEND + math.sqrt(BLEND * BLEND + 2 * (xi + c[s] * h))
                    d0, d1, d2, d3 = f(t_s, y0, y1, y2, y3, K[i], J[i], B[i])
                    w = 1.0 / (t_s + BLEND)  # dtau/dxi
                    k[s, 0], k[s, 1], k[s, 2], k[s, 3] = d0 * w, d1 * w, d2 * w, d3 * w
                for s in range(n_stages):
                    g = h * b[s]
                    z0 += g * k[s, 0]
                    z1 += g * k[s, 1]
                    z2 += g * k[s, 2]
                    z3 += g * k[s, 3]
            out[i] = z0 / LENGTH
        return out

    def run(a):
        return solve(a["K"], a["J"], a["B"], a["tau1"], a["theta1"], a["thetadot1"])

    return run


def jax_rk8():
    """JAX: the same fixed-step RK8 (64 steps in ξ), ``jit`` of ``vmap`` over cases, float64."""
    try:
        import jax
    except ImportError:
        return None
    jax.config.update("jax_enable_x64", True)
    import jax.numpy as jnp

    tab = dop853_tableau()
    f = _lambdified(jnp)

    def one(K, J, B, tau1, th, thd):
        xi1 = tau1**2 / 2 + BLEND * tau1
        tau_end = jnp.sqrt(tau1**2 + 2 * LENGTH)
        h = (tau_end**2 / 2 + BLEND * tau_end - xi1) / RK8_STEPS

        def body(step, z):
            xi = xi1 + step * h
            ks = []
            for s in range(len(tab.b)):
                zs = z
                for j in range(s):
                    if tab.a[s][j] != 0.0:
                        zs = zs + h * tab.a[s][j] * ks[j]
                t_s = -BLEND + jnp.sqrt(BLEND * BLEND + 2 * (xi + tab.c[s] * h))
                ks.append(jnp.stack(f(t_s, *zs, K, J, B)) / (t_s + BLEND))
            for s, b_s in enumerate(tab.b):
                if b_s != 0.0:
                    z = z + h * b_s * ks[s]
            return z

        z = jax.lax.fori_loop(0, RK8_STEPS, body, jnp.stack([0.0 * th, 0.0 * th, th, thd]))
        return z[0] / LENGTH

    solve = jax.jit(jax.vmap(one))

    def run(a):
        return np.asarray(solve(*(jnp.asarray(a[k]) for k in ("K", "J", "B", "tau1", "theta1", "thetadot1"))))

    return run


def heyoka_batch(batch=16, tol=1e-15):
    """heyoka: adaptive Taylor (LLVM), batch mode, tolerance ``tol``, one thread, on ``from_sympy`` of the rhs."""
    try:
        import heyoka as hy
    except ImportError:
        return None
    s = first_order_system()
    state = hy.make_vars(*(v.name for v in s.states))
    mapping = {v: state[i] for i, v in enumerate(s.states)}
    mapping.update({p: hy.par[i] for i, p in enumerate(s.parameters)})
    mapping[s.independent] = hy.time
    sys = [(state[i], hy.from_sympy(e, mapping)) for i, e in enumerate(s.rhs)]
    ta = hy.taylor_adaptive_batch(sys, np.zeros((4, batch)), tol=tol, pars=np.zeros((3, batch)))

    def run(a):
        n = a["K"].size
        out = np.empty(n)
        for start in range(0, n, batch):
            idx = np.arange(start, start + batch) % n  # the last batch repeats cases to fill its lanes
            ta.state[:] = np.vstack([np.zeros(batch), np.zeros(batch), a["theta1"][idx], a["thetadot1"][idx]])
            ta.pars[:] = np.vstack([a["K"][idx], a["J"][idx], a["B"][idx]])
            ta.set_time(a["tau1"][idx].copy())
            ta.propagate_until(np.sqrt(a["tau1"][idx] ** 2 + 2 * LENGTH))
            out[start:start + batch] = (ta.state[0] / LENGTH)[: min(batch, n - start)]
        return out

    return run
