"""The Taylor-series integrator of a linear first-order system, derived by SymPy from its right-hand side.

The planar model (20)-(22) is linear in its states with coefficients polynomial in τ::

    dz/dτ = A(τ) z + g(τ),      A, g polynomials in τ of degree ≤ D (here D = 2, g = (0, 0, 0, B)).

Around a point τ₀ write z(τ₀ + t) = Σ_k c_k t^k and A(τ₀ + t) = Σ_j A_j(τ₀) t^j (exact: a polynomial).
Equating the coefficients of t^k on both sides (a Cauchy product) gives

    (k + 1) c_{k+1} = Σ_{j=0..D} A_j c_{k-j} + g_k,

and with the coefficients scaled by the step, d_k = c_k h^k,

    d_{k+1} = [Σ_j (A_j h^{j+1}) d_{k-j} + g_k h^{k+1}] / (k + 1),      z(τ₀ + h) = Σ_{k=0..N} d_k.

:func:`taylor_recurrence` derives this from ``first_order_system().rhs``: it checks linearity
(the Jacobian is free of the states), expands ``A`` and ``g`` in ``t`` after ``τ = τ₀ + t`` with
:class:`sympy.Poly` (refusing a right-hand side that is not polynomial in τ), and returns the
step coefficients ``A_j h^{j+1}`` and the recurrence as SymPy expressions.  Nothing of the model is
typed here.  :mod:`rocket_sym.codegen.taylor_c` prints it as C with the case index innermost
(structure of arrays) and :mod:`rocket_sym.codegen.taylor_numpy` as NumPy, vectorised over cases.

**Step rule** (:data:`ORDER`, :data:`XI_PER_STEP`, :data:`MIN_STEPS`): the flight is cut into
``n = max(MIN_STEPS, ceil((ξ_end − ξ₁) / XI_PER_STEP))`` steps equal in the blended variable
``ξ = x + 2τ`` of :mod:`rocket_sym.codegen.rhs` (the yaw phase advances by at most about one radian
per unit of ξ), mapped to τ through the inverse solved by SymPy; each step is one Taylor series
of order ``ORDER`` in τ.  Chosen by ``benchmarks/taylor_convergence.py`` (``docs/numerics.md``).

Examples
--------
>>> r = taylor_recurrence()
>>> r.states, r.degree
(('y', 'ydot', 'theta', 'thetadot'), 2)
>>> r.next_expr(0)  # (k + 1) d_{k+1} of y = a d_k of ydot, where a = h
a_y_ydot_0*d_ydot_0
>>> dict(r.coefficients)[sp.Symbol("a_y_ydot_0")]
h
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from rocket_sym.codegen.step_grid import StepGrid, blended_grid, step_grid

__all__ = ["ORDER", "XI_PER_STEP", "MIN_STEPS", "MAX_STEPS", "TaylorRecurrence", "taylor_recurrence",
           "derive_recurrence", "Recurrence", "StepProgram", "step_program", "print_recurrence", "ProductPowers",
           "CASE_INPUTS", "KernelSpec", "drift_ratio_spec", "sensitivity_spec", "SENSITIVITY_INPUTS",
           "StepGrid", "step_grid", "blended_grid", "blended_family"]

ORDER = 32
"""Order of the Taylor series of each step (highest power of the step kept)."""

XI_PER_STEP = 5.0
"""Span of the blended variable ξ covered by one step."""

MIN_STEPS = 2
"""Fewest steps of any flight."""

MAX_STEPS = 2**22 // 8
"""Most steps of any flight (the same longest flight as the RK8's ``MAX_STEPS``: about 2.6e6 units of ξ)."""

tau0, h = sp.symbols("tau0 h", real=True)
"""The start of a step in τ and its length."""


@dataclass(frozen=True)
class TaylorRecurrence:
    """The recurrence of the scaled Taylor coefficients of a linear system, one step ``τ₀ → τ₀ + h``.

    Attributes
    ----------
    states : tuple of str
        The state names, in the system's order.
    parameters : tuple of str
        The parameter names, in the system's order.
    degree : int
        D, the largest degree in τ of the coefficients of the states.
    coefficients : tuple of (sympy.Symbol, sympy.Expr)
        The step coefficients ``a_<i>_<s>_<j> = A_j[i, s](τ₀) h^{j+1}`` that are not zero, as
        expressions of ``tau0``, ``h`` and the parameters.
    forcing : tuple of (int, int, sympy.Symbol, sympy.Expr)
        ``(i, k, f_<state>_<k>, g_k[i] h^{k+1})``: the state-free terms, entering ``(k + 1) d_{k+1}``
        of state ``i``.
    terms : tuple of tuple of (sympy.Symbol, str, int)
        For each state, ``(k + 1) d_{k+1}`` without the forcing as the terms ``(a, s, j)`` of
        ``Σ a · d_{k-j}[s]``, oldest lag first and the most recent (``j = 0``) last: the values
        known earliest are summed first, so a chain of fused multiply-adds can start early.
    lags : dict of str to int
        For each state, the largest ``j`` such that ``d_{k-j}`` of it appears (-1: never).
    """

    states: tuple
    parameters: tuple
    degree: int
    coefficients: tuple
    forcing: tuple
    terms: tuple
    lags: dict

    def next_expr(self, i: int) -> sp.Expr:
        """``(k + 1) d_{k+1}`` of state ``i`` as a SymPy sum, ``d_<s>_<j>`` standing for ``d_{k-j}[s]``.

        Examples
        --------
        >>> taylor_recurrence().next_expr(0)
        a_y_ydot_0*d_ydot_0
        """
        return sp.Add(*[a * sp.Symbol(f"d_{s}_{j}") for a, s, j in self.terms[i]])


def _polynomial_in_t(expr, tau, t, what):
    """Coefficients of ``expr(τ₀ + t)`` in ascending powers of ``t``; ValueError unless a polynomial."""
    shifted = sp.expand(sp.sympify(expr, strict=True).subs(tau, tau0 + t))
    try:
        poly = sp.Poly(shifted, t)
    except sp.PolynomialError:
        raise ValueError(f"{what} = {expr} is not a polynomial in the independent variable") from None
    if any(t in c.free_symbols for c in poly.coeffs()):
        raise ValueError(f"{what} = {expr} is not a polynomial in the independent variable")
    return [sp.expand(c) for c in reversed(poly.all_coeffs())]  # ascending powers of t


def derive_recurrence(system) -> TaylorRecurrence:
    """Derive the Taylor-coefficient recurrence of a linear system with coefficients polynomial in τ.

    Parameters
    ----------
    system : FirstOrderSystem
        ``independent``, ``states``, ``parameters`` and ``rhs`` (d/dτ of each state).

    Returns
    -------
    TaylorRecurrence

    Raises
    ------
    ValueError
        When the right-hand side is not linear in the states or not polynomial in τ.

    Examples
    --------
    >>> from rocket_sym.codegen.rhs import model_system
    >>> derive_recurrence(model_system()).lags
    {'y': -1, 'ydot': 1, 'theta': 2, 'thetadot': 0}
    """
    tau, t = system.independent, sp.Symbol("t", real=True)
    states = [s.name for s in system.states]
    coefficients, forcing, nexts = [], [], []
    lags = {s: -1 for s in states}
    degree = 0
    zero = {s: 0 for s in system.states}
    for i, (name, f) in enumerate(zip(states, system.rhs)):
        f = sp.expand(f)
        terms = []
        for s_sym, s_name in zip(system.states, states):
            a = sp.diff(f, s_sym)
            if a.free_symbols & set(system.states):
                raise ValueError(f"d{name}/dτ = {f} is not linear in the states ({s_name})")
            for j, a_j in enumerate(_polynomial_in_t(a, tau, t, f"∂(d{name}/dτ)/∂{s_name}")):
                if a_j == 0:
                    continue
                symbol = sp.Symbol(f"a_{name}_{s_name}_{j}")
                coefficients.append((symbol, sp.expand(a_j * h ** (j + 1))))
                terms.append((symbol, s_name, j))
                lags[s_name] = max(lags[s_name], j)
                degree = max(degree, j)
        for k, g_k in enumerate(_polynomial_in_t(f.subs(zero), tau, t, f"d{name}/dτ at zero state")):
            if g_k != 0:
                forcing.append((i, k, sp.Symbol(f"f_{name}_{k}"), sp.expand(g_k * h ** (k + 1))))
        # Oldest lags first, the most recent (j = 0) last: their values are known earliest.
        terms.sort(key=lambda term: -term[2])
        nexts.append(tuple(terms))
    return TaylorRecurrence(tuple(states), tuple(p.name for p in system.parameters), degree,
                            tuple(coefficients), tuple(forcing), tuple(nexts), lags)


@lru_cache(maxsize=None)
def taylor_recurrence() -> TaylorRecurrence:
    """The recurrence of the planar model's ``first_order_system()`` (cached).

    Returns
    -------
    TaylorRecurrence
        :func:`derive_recurrence` of the states y, ẏ, θ, θ̇ of (20)-(22), derived once per process.

    Examples
    --------
    >>> [str(c) for c, _ in taylor_recurrence().coefficients][:2]
    ['a_y_ydot_0', 'a_ydot_ydot_0']
    """
    from rocket_sym.codegen.rhs import model_system

    return derive_recurrence(model_system())


@dataclass(frozen=True)
class Recurrence:
    """One unrolled assignment of the recurrence: ``target = scale * (Σ coefficient * operand)``.

    Attributes
    ----------
    target : str
        ``<state>_<k>``, the scaled Taylor coefficient of order ``k``, or ``<state>_new``.
    scale : float or None
        ``1/k`` (``None``: no factor).
    terms : tuple of (str, str or None)
        ``(coefficient, operand)`` products in the order of evaluation (left to right);
        ``(name, None)`` adds ``name`` alone (a forcing term, or a coefficient of the sum of the series).
    """

    target: str
    scale: object
    terms: tuple


@dataclass(frozen=True)
class StepProgram:
    """One Taylor step as straight-line assignments, for every printer (C, NumPy) to print alike.

    Built by :func:`step_program`; the C kernel (:mod:`rocket_sym.codegen.taylor_c`) and the NumPy kernel
    (:mod:`rocket_sym.codegen.taylor_numpy`) print the same program, so both compute the same assignments in the
    same order.

    Attributes
    ----------
    inputs : tuple of str
        Names the assignments read: ``tau0``, ``h``, the parameters and ``z_<state>`` (the state at
        ``tau0``).
    coefficients : tuple of (sympy.Symbol, sympy.Expr)
        Common subexpressions of the step coefficients, then the coefficients ``a_*`` and forcing
        ``f_*`` of :class:`TaylorRecurrence`, as expressions of ``tau0``, ``h`` and the parameters.
    recurrence : tuple of Recurrence
        The scaled Taylor coefficients ``<state>_<k>`` for ``k = 1..order`` and the new states,
        in order of evaluation.
    outputs : dict of str to str
        The name of the new value of each state, at ``tau0 + h``.
    order : int
        The order of the series.
    """

    inputs: tuple
    coefficients: tuple
    recurrence: tuple
    outputs: dict
    order: int


def step_program(recurrence: TaylorRecurrence, order: int) -> StepProgram:
    """Unroll the recurrence into one step of a Taylor series of order ``order``.

    ``<state>_0 = z_<state>``; for ``k = 0..order-1``,
    ``<state>_{k+1} = (1/(k+1)) (Σ a · <s>_{k-j} + forcing of order k)`` with the terms whose order
    ``k - j`` is negative dropped (the series starts at 0) and a coefficient that stays zero never
    computed; the new state is ``z_<state> + <state>_1 + ... + <state>_order`` (ascending).  A state
    that no recurrence reads and whose derivative is ``a`` times another state ``s`` (here y, with
    y' = ẏ) is summed directly: ``z + a (s_0 + s_1/2 + ... + s_{order-1}/order)``.

    Parameters
    ----------
    recurrence : TaylorRecurrence
    order : int
        The highest power of the step kept, >= 1.

    Returns
    -------
    StepProgram

    Examples
    --------
    >>> p = step_program(taylor_recurrence(), 3)
    >>> p.outputs["y"]
    'y_new'
    >>> [(r.target, r.scale, r.terms) for r in p.recurrence][3]
    ('ydot_2', 0.5, (('a_ydot_ydot_1', 'z_ydot'), ('a_ydot_theta_1', 'z_theta'), ('a_ydot_ydot_0', 'ydot_1'), ('a_ydot_theta_0', 'theta_1')))
    >>> [(r.target, r.terms) for r in p.recurrence if r.target.startswith("y_")]
    [('y_sum', (('z_ydot', None), ('0.5', 'ydot_1'), ('0.3333333333333333', 'ydot_2'))), ('y_new', (('z_y', None), ('a_y_ydot_0', 'y_sum')))]
    """
    if order < 1:
        raise ValueError(f"order must be >= 1, got {order}")
    coefficient_exprs = [e for _, e in recurrence.coefficients] + [e for *_, e in recurrence.forcing]
    names = [c for c, _ in recurrence.coefficients] + [f for _, _, f, _ in recurrence.forcing]
    common, reduced = sp.cse(coefficient_exprs, symbols=sp.numbered_symbols("t_"), optimizations=None)
    coefficients = tuple(common) + tuple(zip(names, reduced))
    forcing = {(i, k): f.name for i, k, f, _ in recurrence.forcing}
    # A state that no recurrence reads and whose derivative is one coefficient times another state
    # (y' = ydot) needs no series of its own: z + a Σ_k operand_k / (k + 1), one multiply-add per order.
    integrals = {state: recurrence.terms[i][0] for i, state in enumerate(recurrence.states)
                 if recurrence.lags[state] < 0 and len(recurrence.terms[i]) == 1
                 and recurrence.terms[i][0][2] == 0 and not any(f[0] == i for f in recurrence.forcing)}
    known = {(s, 0): f"z_{s}" for s in recurrence.states}  # (state, k) -> name, coefficients not zero
    steps = []
    for k in range(order):
        new = {}
        for i, state in enumerate(recurrence.states):
            if state in integrals:
                continue
            terms = [(a.name, known[(s, k - j)]) for a, s, j in recurrence.terms[i] if (s, k - j) in known]
            if (i, k) in forcing:
                terms.insert(0, (forcing[(i, k)], None))
            if terms:
                new[(state, k + 1)] = f"{state}_{k + 1}"
                steps.append(Recurrence(new[(state, k + 1)], 1.0 / (k + 1) if k else None, tuple(terms)))
        known.update(new)
    outputs = {}
    for state in recurrence.states:
        outputs[state] = f"{state}_new"
        if state in integrals:
            a, operand, _ = integrals[state]
            parts = [(repr(1.0 / (k + 1)), known[(operand, k)]) if k else (known[(operand, k)], None)
                     for k in range(order) if (operand, k) in known]
            steps.append(Recurrence(f"{state}_sum", None, tuple(parts)))
            steps.append(Recurrence(outputs[state], None, ((f"z_{state}", None), (a.name, f"{state}_sum"))))
            continue
        parts = [(known[(state, k)], None) for k in range(order + 1) if (state, k) in known]
        steps.append(Recurrence(outputs[state], None, tuple(parts)))
    inputs = ("tau0", "h", *recurrence.parameters, *(f"z_{s}" for s in recurrence.states))
    return StepProgram(inputs, coefficients, tuple(steps), outputs, order)


def print_recurrence(r: Recurrence) -> str:
    """The right-hand side of one :class:`Recurrence` as C and Python both read it.

    Parameters
    ----------
    r : Recurrence
        One line of the derived recurrence (a Taylor coefficient of one state).

    Examples
    --------
    >>> print_recurrence(Recurrence("y_2", 0.5, (("a", "b"), ("c", None))))
    '0.5*(a*b + c)'
    """
    total = " + ".join(f"{a}*{b}" if b is not None else a for a, b in r.terms)
    return total if r.scale is None else f"{float(r.scale)!r}*({total})"


class ProductPowers:
    """Printer mixin writing integer powers 2 to 4 as products, alike in the C and the NumPy kernel.

    Examples
    --------
    >>> from sympy.printing.pycode import PythonCodePrinter
    >>> type("Printer", (ProductPowers, PythonCodePrinter), {})().doprint(sp.Symbol("h") ** 4)
    '(h*h*h*h)'
    """

    def _print_Pow(self, expr, **options):
        if expr.exp.is_Integer and 1 < expr.exp <= 4:
            base = self.parenthesize(expr.base, sp.printing.precedence.PRECEDENCE["Mul"])
            return "(" + "*".join([base] * int(expr.exp)) + ")"
        return super()._print_Pow(expr, **options)


CASE_INPUTS = ("K", "J", "B", "tau1", "theta1", "thetadot1", "length")
"""Inputs of one case of a generated kernel, in order (those of ``rocket_sym.drift_ratio``)."""


@dataclass(frozen=True)
class KernelSpec:
    """What a generated Taylor kernel computes: the system, its initial state and its outputs.

    Attributes
    ----------
    name : str
        ``"drift_ratio"`` or ``"sensitivities"``.
    recurrence : TaylorRecurrence
        Of the (possibly augmented) linear system.
    inputs : tuple of sympy.Symbol
        The case inputs, named as :data:`CASE_INPUTS` (the model's own K, J, B).
    initial : tuple of sympy.Expr
        The state at τ = τ1, one expression of the inputs per state of ``recurrence``.
    outputs : tuple of (str, sympy.Expr)
        Each output as an expression of the inputs and of the final state ``z_<state>``.
    blend : sympy.Expr or None
        The blend of the step grid ξ = x + blend τ as an expression of the inputs (a value per case,
        :func:`blended_grid`); None: the model's fixed ``BLEND`` (:func:`step_grid`).
    title : str
        What the kernel integrates, for the generated file's header.
    """

    name: str
    recurrence: TaylorRecurrence
    inputs: tuple
    initial: tuple
    outputs: tuple
    blend: object = None
    title: str = "equations (20)-(22)"


def blended_family(specs) -> bool:
    """Whether the kernels of one library take a blend per case (they must agree, and share their inputs).

    Parameters
    ----------
    specs : sequence of KernelSpec

    Returns
    -------
    bool

    Examples
    --------
    >>> blended_family([drift_ratio_spec(), sensitivity_spec()])
    False
    """
    blended = {s.blend is not None for s in specs}
    if len(blended) != 1 or len({tuple(map(str, s.inputs)) for s in specs}) != 1:
        raise ValueError("the kernels of one library must have the same inputs and the same kind of step grid")
    return blended.pop()


def _case_symbols(system):
    params = {p.name: p for p in system.parameters}
    return tuple(params.get(n, sp.Symbol(n, real=True)) for n in CASE_INPUTS)


def _initial_state(system, inputs):
    names = dict(zip(CASE_INPUTS, inputs))
    # The report's launch: y = ydot = 0 (its choice of axes), theta = theta1, thetadot = thetadot1.
    values = {"y": 0, "ydot": 0, "theta": names["theta1"], "thetadot": names["thetadot1"]}
    if tuple(s.name for s in system.states) != tuple(values):
        raise ValueError(f"the launch state is defined for (y, ydot, theta, thetadot), not {system.states}")
    return tuple(sp.sympify(values[s.name], strict=True) for s in system.states)


@lru_cache(maxsize=None)
def drift_ratio_spec() -> KernelSpec:
    """The kernel of ``y / (x - x1)`` at ``x - x1 = length``.

    Returns
    -------
    KernelSpec
        The planar model's recurrence, the report's launch (y1 = ẏ1 = 0, θ1, θ̇1) and the one output
        ``y_over_x``, of the final state and ``length``.

    Examples
    --------
    >>> drift_ratio_spec().outputs
    (('y_over_x', z_y/length),)
    """
    from rocket_sym.codegen.rhs import model_system

    system = model_system()
    inputs = _case_symbols(system)
    length = inputs[CASE_INPUTS.index("length")]
    return KernelSpec("drift_ratio", derive_recurrence(system), inputs, _initial_state(system, inputs),
                      (("y_over_x", sp.Symbol("z_y") / length),))


SENSITIVITY_INPUTS = ("tau1", "K", "J", "B")
"""The inputs :func:`sensitivity_spec` differentiates ``y_over_x`` with respect to, in output order."""


@lru_cache(maxsize=None)
def sensitivity_spec() -> KernelSpec:
    """The kernel of ``y_over_x`` and its derivatives with respect to τ1, K, J and B.

    Forward-mode differentiation of the exact equations (the variational equations), integrated by the
    same Taylor series: for a parameter p, w_p = ∂z/∂p obeys w_p' = A w_p + ∂f/∂p with w_p(τ1) = 0;
    for the launch time, w = ∂z/∂τ1 (the state at τ1 held fixed) obeys w' = A w with
    w(τ1) = −f(τ1, z1), and the end of the flight moves too: d(y/x)/dτ1 = (w_y + ẏ dτ_end/dτ1)/length,
    with τ_end from (20).  The augmented system is still linear in its states with coefficients
    polynomial in τ, so :func:`derive_recurrence` applies as it is.

    Returns
    -------
    KernelSpec

    Examples
    --------
    >>> spec = sensitivity_spec()
    >>> [name for name, _ in spec.outputs]
    ['y_over_x', 'd_tau1', 'd_K', 'd_J', 'd_B']
    >>> len(spec.recurrence.states)
    20
    """
    from rocket_sym.codegen.rhs import model_system
    from rocket_sym.symbolic.system import FirstOrderSystem

    system = model_system()
    inputs = _case_symbols(system)
    named = dict(zip(CASE_INPUTS, inputs))
    z0 = _initial_state(system, inputs)
    states, rhs, initial = list(system.states), list(system.rhs), list(z0)
    for wrt in SENSITIVITY_INPUTS:
        w = [sp.Symbol(f"{s.name}_{wrt}", real=True) for s in system.states]
        tangent = [sum(sp.diff(f, s) * w_s for s, w_s in zip(system.states, w)) for f in system.rhs]
        if wrt == "tau1":
            start = [-f.subs(dict(zip(system.states, z0))).subs(system.independent, named["tau1"])
                     for f in system.rhs]
        else:
            p = named[wrt]
            tangent = [t + sp.diff(f, p) for t, f in zip(tangent, system.rhs)]
            start = [sp.diff(v, p) for v in z0]
        states += w
        rhs += [sp.expand(t) for t in tangent]
        initial += start
    augmented = FirstOrderSystem(f"{system.name}_variational", system.independent, tuple(states),
                                 system.parameters, tuple(rhs), system.x)
    grid = step_grid()
    tau1, length = named["tau1"], named["length"]
    tau_end = grid.tau_of_x.subs(grid.value, grid.x_of_tau.subs(grid.tau, tau1) + length)
    z = {s.name: sp.Symbol(f"z_{s.name}") for s in states}
    outputs = [("y_over_x", z["y"] / length),
               ("d_tau1", (z["y_tau1"] + z["ydot"] * sp.diff(tau_end, tau1)) / length)]
    outputs += [(f"d_{p}", z[f"y_{p}"] / length) for p in SENSITIVITY_INPUTS[1:]]
    return KernelSpec("sensitivities", derive_recurrence(augmented), inputs, tuple(initial), tuple(outputs))
