"""A system whose non-linear part is a prescribed motion, rewritten as a linear one for the Taylor recurrence.

The recurrence of :mod:`rocket_sym.codegen.taylor` needs ``dz/dτ = A(τ) z + g(τ)`` with ``A`` and ``g``
polynomial in τ.  The rolling model (:mod:`rocket_sym.symbolic.rolling`) is not of that form as it
stands: its roll rate ω̂ and roll angle φ are states, ω̂ multiplies the yaw rates (the gyroscopic term)
and φ enters through sin φ and cos φ (the body-fixed thrust moment and trim).  But their motion is
prescribed — ω̂' = â, φ' = ω̂ do not depend on the yaw — so :func:`linear_form` rewrites it, by SymPy:

1. a state whose derivative depends only on τ, the parameters and states already found so is
   *prescribed*: its motion is ``s(τ) = s(τ₁) + ∫_{τ₁}^{τ} s' dτ``, a polynomial in τ (here
   ω̂ = ω̂₁ + â(τ − τ₁) and φ = φ₁ + ω̂₁(τ − τ₁) + â(τ − τ₁)²/2), substituted into the other equations
   and dropped from the states;
2. each ``sin u`` and ``cos u`` of a polynomial ``u(τ)`` that remains becomes a pair of states
   ``S = sin u``, ``C = cos u`` with the standard Taylor recurrence of sine and cosine, itself linear
   with coefficients polynomial in τ: ``S' = u' C``, ``C' = −u' S``, ``S(τ₁) = sin u(τ₁)``,
   ``C(τ₁) = cos u(τ₁)``.

The result is linear in its states with coefficients polynomial in τ, so
:func:`rocket_sym.codegen.taylor.derive_recurrence` applies to it unchanged; the launch time and the
initial values of the prescribed states become parameters.  Nothing of the model is typed here.

Examples
--------
>>> import sympy as sp
>>> from rocket_sym.symbolic.system import FirstOrderSystem
>>> tau, y, phi, om, a, t1, p1, om1 = sp.symbols("tau y phi om a tau1 phi1 om1", real=True)
>>> s = FirstOrderSystem("spin", tau, (y, phi, om), (a,), (sp.cos(phi), om, a), tau**2 / 2)
>>> form = linear_form(s, {"y": 0, "phi": p1, "om": om1}, t1)
>>> form.system.state_names, form.prescribed["om"]
(('y', 'sin_phi', 'cos_phi'), a*tau - a*tau1 + om1)
>>> form.system.rhs
(cos_phi, a*cos_phi*tau - a*cos_phi*tau1 + cos_phi*om1, -a*sin_phi*tau + a*sin_phi*tau1 - om1*sin_phi)
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from rocket_sym.symbolic.system import FirstOrderSystem

__all__ = ["LinearForm", "linear_form"]


@dataclass(frozen=True)
class LinearForm:
    """A system rewritten by :func:`linear_form`.

    Attributes
    ----------
    system : FirstOrderSystem
        The linear system: the states that are not prescribed, then ``sin_<name>``, ``cos_<name>`` pairs;
        parameters: the original ones, the launch time, and the initial values the prescribed motion reads.
    initial : tuple of sympy.Expr
        The state of ``system`` at the launch time, one expression per state.
    prescribed : dict of str to sympy.Expr
        The motion of each prescribed state, a polynomial in τ.
    """

    system: FirstOrderSystem
    initial: tuple
    prescribed: dict


def _is_polynomial(expr, tau) -> bool:
    try:
        poly = sp.Poly(sp.expand(expr), tau)
    except sp.PolynomialError:
        return False
    return not any(tau in c.free_symbols for c in poly.coeffs())


def linear_form(system: FirstOrderSystem, initial: dict, tau_start: sp.Symbol) -> LinearForm:
    """Rewrite ``system`` with its prescribed motions substituted and sin/cos of them as states.

    Parameters
    ----------
    system : FirstOrderSystem
    initial : dict of str to sympy.Expr
        The state at ``τ = tau_start`` by state name, in terms of symbols (the case's inputs).
    tau_start : sympy.Symbol
        The launch time.

    Returns
    -------
    LinearForm

    Raises
    ------
    ValueError
        When a function other than sin or cos of a polynomial in τ remains, or a state is missing from
        ``initial``.
    """
    tau = system.independent
    missing = [s for s in system.state_names if s not in initial]
    if missing:
        raise ValueError(f"no initial value for {missing}")
    start = {s: sp.sympify(initial[s.name], strict=True) for s in system.states}
    rhs = dict(zip(system.states, system.rhs))
    prescribed = {}
    found = True
    while found:
        found = False
        for s in system.states:
            if s in prescribed:
                continue
            f = sp.expand(rhs[s].subs(prescribed))
            if f.free_symbols & (set(system.states) - set(prescribed)) or not _is_polynomial(f, tau):
                continue
            prescribed[s] = sp.expand(start[s] + sp.integrate(f, (tau, tau_start, tau)))
            found = True
    kept = [s for s in system.states if s not in prescribed]
    equations = [sp.expand(rhs[s].subs(prescribed)) for s in kept]
    names = {sp.expand(motion): s.name for s, motion in prescribed.items()}
    pairs = {}  # u -> (S, C)
    for f in equations:
        for atom in sorted(f.atoms(sp.sin, sp.cos), key=sp.default_sort_key):
            u = sp.expand(atom.args[0])
            if u.free_symbols & set(kept) or not _is_polynomial(u, tau):
                raise ValueError(f"{atom} is not a sine or cosine of a prescribed motion")
            if u not in pairs:
                label = names.get(u, f"u{len(pairs)}")
                pairs[u] = (sp.Symbol(f"sin_{label}", real=True), sp.Symbol(f"cos_{label}", real=True))
    replace = {}
    for u, (S, C) in pairs.items():
        replace[sp.sin(u)] = S
        replace[sp.cos(u)] = C
    equations = [sp.expand(f.xreplace(replace)) for f in equations]
    for f in equations:
        others = [a for a in f.atoms(sp.Function)]
        if others:
            raise ValueError(f"{others[0]} remains: only sines and cosines of prescribed motions are rewritten")
    states, initial_values = list(kept), [start[s] for s in kept]
    for u, (S, C) in pairs.items():
        rate = sp.expand(sp.diff(u, tau))
        states += [S, C]
        equations += [sp.expand(rate * C), sp.expand(-rate * S)]
        at_start = u.subs(tau, tau_start)
        initial_values += [sp.sin(at_start), sp.cos(at_start)]
    extra = set().union(*(m.free_symbols for m in prescribed.values())) - set(system.parameters) - {tau}
    parameters = tuple(system.parameters) + tuple(sorted(extra, key=lambda p: p.name))
    linear = FirstOrderSystem(f"{system.name}_linear", tau, tuple(states), parameters, tuple(equations), system.x)
    return LinearForm(linear, tuple(initial_values), {s.name: m for s, m in prescribed.items()})
