"""The rolling model rewritten as a linear system (prescribed roll, sin/cos as states) for the Taylor recurrence.

The Taylor recurrence derived from it (:func:`rocket_sym.codegen.taylor.derive_recurrence`) is integrated
here by a plain Python evaluation of the generated step program, and compared with the rolling model's
RK8 (``rk8_rolling_drift``) and SciPy on the original, unrewritten right-hand side.
"""

import math
from functools import lru_cache

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

from rocket_sym.codegen.taylor import ORDER, derive_recurrence, step_grid, step_program
from rocket_sym.codegen.taylor_linear import linear_form
from rocket_sym.symbolic.rolling import rolling_system
from rocket_sym.symbolic.system import FirstOrderSystem

INPUTS = ("tau1", "roll_phase", "roll_rate")


@lru_cache(maxsize=None)
def rolling_form():
    s = rolling_system()
    tau1, phase, rate = sp.symbols(INPUTS, real=True)
    initial = {n: sp.Symbol(f"{n}_1", real=True) for n in s.state_names}
    initial.update(phi=phase, omega_hat=rate)
    return s, linear_form(s, initial, tau1)


@lru_cache(maxsize=None)
def program():
    s, form = rolling_form()
    recurrence = derive_recurrence(form.system)
    p = step_program(recurrence, ORDER)
    arguments = [sp.Symbol("tau0", real=True), sp.Symbol("h", real=True), *form.system.parameters]
    names = [str(n) for n, _ in p.coefficients]
    # The step coefficients in order (common subexpressions first), as one Python function.
    lines = [f"    {n} = {sp.pycode(e)}" for n, e in p.coefficients]
    source = f"def coefficients({', '.join(map(str, arguments))}):\n" + "\n".join(lines)
    source += f"\n    return [{', '.join(names)}]\n"
    namespace = {"math": math}
    exec(compile(source, "<step coefficients>", "exec"), namespace)  # generated from SymPy in this test
    coefficients = namespace["coefficients"]
    initial = sp.lambdify([*form.system.parameters, *(sp.Symbol(f"{n}_1", real=True) for n in s.state_names)],
                          list(form.initial), "math")
    return form, p, names, coefficients, initial


def taylor_drift(case, n_steps):
    """y + i z over length by the derived recurrence, n_steps steps equal in ξ (Python floats)."""
    form, p, names, coefficients, initial = program()
    s = rolling_system()
    named = dict(case, a_Omega=case["roll_acceleration"], sigma=case["inertia_ratio"], delta_t=case["trim"].real,
                 delta_q=case["trim"].imag)
    params = {n: float(named[n]) for n in form.system.parameter_names}
    start = {n: 0.0 for n in s.state_names}
    start.update(theta=case["theta1"].real, theta_im=case["theta1"].imag, thetadot=case["thetadot1"].real,
                 thetadot_im=case["thetadot1"].imag, phi=case["roll_phase"], omega_hat=case["roll_rate"])
    z = dict(zip(form.system.state_names,
                 initial(*params.values(), *(start[n] for n in s.state_names))))
    grid = step_grid()
    xi = sp.lambdify(grid.tau, grid.xi_of_tau, "math")
    tau_of_xi = sp.lambdify(grid.value, grid.tau_of_xi, "math")
    tau1 = case["tau1"]
    tau_end = math.sqrt(tau1**2 + 2 * case["length"])  # (20)
    xi1, xi_end = xi(tau1), xi(tau_end)
    tau0 = tau1
    for step in range(n_steps):
        tau_next = tau_end if step == n_steps - 1 else tau_of_xi(xi1 + (step + 1) * (xi_end - xi1) / n_steps)
        values = dict(zip(names, coefficients(tau0, tau_next - tau0, *params.values())))
        values.update({f"z_{k}": v for k, v in z.items()})
        def value(name):  # a name of the program, or a number it printed (1/k of a sum)
            return values[name] if name in values else float(name)

        for r in p.recurrence:
            total = sum(value(a) * value(b) if b is not None else value(a) for a, b in r.terms)
            values[r.target] = total if r.scale is None else r.scale * total
        z = {k: values[v] for k, v in p.outputs.items()}
        tau0 = tau_next
    return (z["y"] + 1j * z["y_im"]) / case["length"]


def scipy_drift(case):
    s = rolling_system()
    f = sp.lambdify((s.independent, s.states, s.parameters), list(s.rhs), "math")
    p = [case.get(n, 0.0) for n in ("K", "J", "B")] + [case["roll_acceleration"], case["inertia_ratio"],
                                                      case["trim"].real, case["trim"].imag]
    z0 = [0, 0, case["theta1"].real, case["thetadot1"].real, 0, 0, case["theta1"].imag, case["thetadot1"].imag,
          case["roll_phase"], case["roll_rate"]]
    tau_end = math.sqrt(case["tau1"] ** 2 + 2 * case["length"])
    sol = solve_ivp(lambda t, z: f(t, z, p), (case["tau1"], tau_end), z0, method="DOP853", rtol=1e-13,
                    atol=1e-15)
    return complex(sol.y[0, -1], sol.y[4, -1]) / case["length"]


def test_the_rolling_model_becomes_linear_with_polynomial_coefficients():
    s, form = rolling_form()
    assert form.system.state_names == ("y", "ydot", "theta", "thetadot", "y_im", "ydot_im", "theta_im",
                                       "thetadot_im", "sin_phi", "cos_phi")
    tau = s.independent
    tau1, phase, rate = sp.symbols(INPUTS, real=True)
    a = sp.Symbol("a_Omega", real=True)
    # The prescribed motion is the rolling model's own roll_angle: phi' = omega_hat, omega_hat' = a_Omega.
    assert sp.simplify(sp.diff(form.prescribed["phi"], tau) - form.prescribed["omega_hat"]) == 0
    assert sp.simplify(sp.diff(form.prescribed["omega_hat"], tau) - a) == 0
    assert form.prescribed["phi"].subs(tau, tau1) == phase
    # sin/cos states obey the equations of sin(phi(tau)), cos(phi(tau)).
    phi = form.prescribed["phi"]
    S, C = form.system.states[-2:]
    for state, f, exact in ((S, form.system.rhs[-2], sp.sin(phi)), (C, form.system.rhs[-1], sp.cos(phi))):
        assert sp.simplify(f.subs({S: sp.sin(phi), C: sp.cos(phi)}) - sp.diff(exact, tau)) == 0
    # Substituting back gives the original right-hand side, term for term.
    back = {S: sp.sin(sp.Symbol("phi", real=True)), C: sp.cos(sp.Symbol("phi", real=True))}
    original = dict(zip(s.state_names, s.rhs))
    omega = sp.Symbol("omega_hat", real=True)
    for name, f in zip(form.system.state_names[:8], form.system.rhs[:8]):
        restored = f.xreplace(back)
        assert sp.expand(restored - original[name].subs(omega, form.prescribed["omega_hat"])) == 0, name
    r = derive_recurrence(form.system)
    assert r.degree == 2


def test_refuses_what_it_cannot_rewrite():
    tau, y, v = sp.symbols("tau y v", real=True)
    system = FirstOrderSystem("nl", tau, (y, v), (), (v, sp.sin(y)), tau**2 / 2)
    with pytest.raises(ValueError, match="sine or cosine of a prescribed motion"):
        linear_form(system, {"y": 0, "v": 0}, sp.Symbol("tau1"))
    system = FirstOrderSystem("ex", tau, (y, v), (), (v, sp.exp(tau)), tau**2 / 2)
    with pytest.raises(ValueError, match="exp"):
        linear_form(system, {"y": 0, "v": 0}, sp.Symbol("tau1"))


CASES = [
    dict(K=0.05, J=0.0, B=1.0, tau1=1.0, roll_rate=20.0, theta1=0j, thetadot1=0j, length=36.0, roll_phase=0.0,
         roll_acceleration=0.0, inertia_ratio=0.0, trim=0j),
    dict(K=0.2, J=0.3, B=0.5, tau1=0.5, roll_rate=3.0, theta1=0.01 + 0.02j, thetadot1=-0.01j, length=36.0,
         roll_phase=0.7, roll_acceleration=0.5, inertia_ratio=0.1, trim=0.002 - 0.001j),
    dict(K=2.0, J=2.0, B=1.0, tau1=0.1, roll_rate=-8.0, theta1=1.0 + 0j, thetadot1=0j, length=50.0,
         roll_phase=0.0, roll_acceleration=1.0, inertia_ratio=2.0, trim=0.01j),
]


@pytest.mark.parametrize("case", CASES)
def test_recurrence_integrates_the_rolling_model_within_1e_9_of_the_rk8_and_scipy(case):
    from rocket_sym.numeric.rolling import rk8_rolling_drift

    # One step per 5 units of xi plus one per 2 radians rolled (the planar rule with the roll phase).
    tau_end = math.sqrt(case["tau1"] ** 2 + 2 * case["length"])
    span = 0.5 * (tau_end**2 - case["tau1"] ** 2) + 2 * (tau_end - case["tau1"])
    flown = abs(case["roll_rate"]) * (tau_end - case["tau1"]) + 0.5 * abs(case["roll_acceleration"]) * (
        tau_end - case["tau1"]) ** 2
    n_steps = max(2, math.ceil(span / 5.0 + flown / 2.0))
    ours = taylor_drift(case, n_steps)
    scipy_value = scipy_drift(case)
    rk8 = rk8_rolling_drift(**case)
    scale = max(abs(scipy_value), 1e-300)
    assert abs(ours - scipy_value) / scale <= 1e-9, (ours, scipy_value)
    assert abs(ours - rk8) / scale <= 1e-9, (ours, rk8)
