"""The Taylor recurrence derived from the model, and the C and NumPy code printed from it."""

import numpy as np
import pytest
import sympy as sp

from rocket_sym.codegen.taylor import (derive_recurrence, print_recurrence, step_program,
                                       taylor_recurrence)
from rocket_sym.codegen.taylor_c import kernel_source
from rocket_sym.codegen.taylor_numpy import module_source
from rocket_sym.symbolic.dimensionless import first_order_system
from rocket_sym.symbolic.system import FirstOrderSystem


def test_recurrence_reproduces_the_taylor_coefficients_of_the_right_hand_side():
    # Independent of the recurrence: put a truncated series with symbolic coefficients into the rhs,
    # expand in t, and compare each power of t with what the recurrence says (h = 1, so d_k = c_k).
    s = first_order_system()
    r = taylor_recurrence()
    t, tau0 = sp.Symbol("t"), sp.Symbol("tau0", real=True)
    M = 5
    c = {(st.name, m): sp.Symbol(f"c_{st.name}_{m}") for st in s.states for m in range(M + 1)}
    series = {st: sum(c[(st.name, m)] * t**m for m in range(M + 1)) for st in s.states}
    coefficient = {a: e.subs(sp.Symbol("h", real=True), 1) for a, e in r.coefficients}
    forcing = {(i, k): e.subs(sp.Symbol("h", real=True), 1) for i, k, _, e in r.forcing}
    for i, f in enumerate(s.rhs):
        composed = sp.expand(f.subs(series).subs(s.independent, tau0 + t))
        for k in range(M):
            expected = composed.coeff(t, k)
            recurrence = sum(coefficient[a] * c[(st, k - j)] for a, st, j in r.terms[i] if k - j >= 0)
            recurrence += forcing.get((i, k), 0)
            assert sp.expand(expected - recurrence) == 0, (s.states[i], k)


def test_recurrence_terms_of_the_planar_model():
    r = taylor_recurrence()
    assert r.states == ("y", "ydot", "theta", "thetadot") and r.parameters == ("K", "J", "B")
    assert r.degree == 2
    # y' = ydot: one term, coefficient h; the forcing is B h in the theta-equation only.
    assert [(a.name, st, j) for a, st, j in r.terms[0]] == [("a_y_ydot_0", "ydot", 0)]
    assert [(i, k, str(e)) for i, k, _, e in r.forcing] == [(3, 0, "B*h")]
    # Oldest lags first, the newest last.
    assert all([j for *_, j in terms] == sorted((j for *_, j in terms), reverse=True) for terms in r.terms)


def test_not_linear_or_not_polynomial_is_refused():
    tau, y, v = sp.symbols("tau y v")
    K = sp.Symbol("K")
    nonlinear = FirstOrderSystem("nonlinear", tau, (y, v), (K,), (v, -y**2), tau**2 / 2)
    with pytest.raises(ValueError, match="not linear"):
        derive_recurrence(nonlinear)
    not_polynomial = FirstOrderSystem("trig", tau, (y, v), (K,), (v, -sp.sin(tau) * y), tau**2 / 2)
    with pytest.raises(ValueError, match="not a polynomial"):
        derive_recurrence(not_polynomial)
    rational = FirstOrderSystem("rational", tau, (y, v), (K,), (v, -y / tau), tau**2 / 2)
    with pytest.raises(ValueError, match="not a polynomial"):
        derive_recurrence(rational)


def test_step_program_is_the_taylor_polynomial_of_a_simple_oscillator():
    # y'' = -y (K = 0 makes no difference to the form): one step of order N from (1, 0) is the
    # truncated series of cos and -sin.
    tau, y, v = sp.symbols("tau y v")
    system = FirstOrderSystem("oscillator", tau, (y, v), (), (v, -y), tau**2 / 2)
    program = step_program(derive_recurrence(system), 12)
    env = {"h": 0.7, "tau0": 0.0, "z_y": 1.0, "z_v": 0.0}
    for symbol, expr in program.coefficients:
        env[str(symbol)] = float(expr.subs({sp.Symbol(k, real=True): v for k, v in env.items()}))
    for step in program.recurrence:
        env[step.target] = eval(print_recurrence(step), {}, dict(env))  # noqa: S307 (generated, trusted)
    cos_series = sum((-1) ** m * 0.7 ** (2 * m) / float(sp.factorial(2 * m)) for m in range(7))
    assert env["y_new"] == pytest.approx(cos_series, rel=1e-15)
    assert env["y_new"] == pytest.approx(np.cos(0.7), abs=1e-10)


def test_printed_code_reads_no_pow_and_has_the_lanes_innermost():
    source = kernel_source("rs_taylor_", order=8)
    assert "pow(" not in source
    assert "for (i = 0; i < RS_LANES; ++i)" in source
    assert "long long rs_taylor_drift_ratio(long long first, long long n" in source
    text = module_source(order=8)
    assert "import sympy" not in text and "**" not in text.split("def steps")[1]


def test_running_sums_give_the_same_step_to_the_last_bit_and_keep_every_dependency():
    # The C kernel prints the step with its sums split into running partial sums (taylor_c.running_sums):
    # evaluated in Python (IEEE doubles, no fused multiply-add) both orders must agree exactly.
    from rocket_sym.codegen.taylor import Recurrence
    from rocket_sym.codegen.taylor_c import running_sums

    program = step_program(taylor_recurrence(), 32)
    reordered = running_sums(program.recurrence)
    assert {r.target for r in program.recurrence} <= {r.target for r in reordered}
    env = {"h": 0.37, "tau0": 1.3, "K": 0.2, "J": 0.5, "B": 0.7, "z_y": 0.01, "z_ydot": -0.3, "z_theta": 0.9,
           "z_thetadot": -0.4}
    for symbol, expr in program.coefficients:
        env[str(symbol)] = float(expr.subs({x: env[x.name] for x in expr.free_symbols}))
    results = []
    for steps in (program.recurrence, reordered):
        values = dict(env)
        for step in steps:  # a NameError here would be a value read before it is computed
            values[step.target] = eval(print_recurrence(step), {}, values)  # noqa: S307 (generated, trusted)
        results.append([values[program.outputs[s]] for s in ("y", "ydot", "theta", "thetadot")])
    assert results[0] == results[1]
    # The sums start as soon as their first terms exist: the last partial of theta's sum right after theta_32.
    targets = [r.target for r in reordered]
    assert targets.index("theta_new") == targets.index("theta_32") + 1
    with pytest.raises(ValueError, match="u_2 reads a value not computed before it"):  # out of order
        running_sums((Recurrence("u_2", 0.5, (("a", "u_3"),)), Recurrence("u_3", 0.5, (("a", "z"),))))
    with pytest.raises(ValueError, match="never computed"):  # two sums reading each other
        running_sums((Recurrence("u_new", None, (("z", None), ("v_new", None), ("w", None))),
                      Recurrence("v_new", None, (("z", None), ("u_new", None), ("w", None)))))
