"""The contract between a model and the code generator: a first-order system in the report's time τ.

A model of the flight is handed to :mod:`rocket_sym.codegen` as one :class:`FirstOrderSystem`; the
generator builds from it, and from nothing else, the cached compiled batch integrator, its C code and
its sensitivities (``docs/architecture.md``, "How to add a model").

Examples
--------
>>> import sympy as sp
>>> tau, y, v, a = sp.symbols("tau y v a", real=True)
>>> system = FirstOrderSystem("drift", tau, (y, v), (a,), (v, a), tau**2 / 2)
>>> system.state_names, system.parameter_names
(('y', 'v'), ('a',))
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

__all__ = ["FirstOrderSystem", "RESERVED"]

RESERVED = frozenset({"tau", "tau_start", "distance", "n_steps", "w", "xi", "h", "x", "z", "p"})
"""Names no state or parameter may take (rule 2): the generated functions' own arguments and results."""


@dataclass(frozen=True)
class FirstOrderSystem:
    """A model as ``d z/d τ = f(τ, z; p)`` with the range ``x(τ)``, SymPy expressions only.

    The generator integrates ``z' = f(τ, z; p)`` from any ``τ_s > 0`` and any state ``z(τ_s)`` until the
    range has grown by a given distance, ``x(τ_e) − x(τ_s) = distance``.  Rules for a model's author:

    1. ``independent`` is the dimensionless time τ of (9) (the same τ for every model, so flights of
       different models can be chained: a forcing window of one, the free flight of another).
    2. ``states`` and ``parameters`` are distinct SymPy symbols with distinct names that are valid
       Python identifiers, not ending in ``_end`` and none of :data:`RESERVED` (the names the
       generated functions give their other arguments); their order is the order of every generated function's
       arguments and results (C included), so choose it once.  A complex quantity is two real states
       (``y_re``, ``y_im``): the generated code is real.
    3. ``rhs`` holds d/dτ of each state, one expression per state in the order of ``states``, in terms
       of ``independent``, the states and the parameters only (no functions of τ, no derivatives, no
       other symbols: substitute numbers and derived parameters before), built of the node types
       :func:`rocket_sym.codegen.casadi_walker.to_casadi` translates (its docstring lists them; any
       other fails at generation time, naming the node).
    4. ``x`` is the range x(τ) in units of λ/2π, a function of τ alone, increasing for τ > 0 with
       ``x + 2τ`` solvable for τ by SymPy (the integration variable is ξ = x + 2τ); for the report's
       linear models x = τ²/2, equation (20).
    5. ``name`` is the registration name in :data:`rocket_sym.codegen.models.MODELS` (a valid Python
       identifier): it names the cache entry and the generated functions.

    The rules are checked when the system is built (a :class:`ValueError` names the broken rule).

    Parameters
    ----------
    name : str
        Registration name of the model (rule 5).
    independent : sympy.Symbol
        τ (rule 1).
    states : tuple of sympy.Symbol
        The state, ordered (rule 2).
    parameters : tuple of sympy.Symbol
        The constant parameters, ordered (rule 2).
    rhs : tuple of sympy.Expr
        d/dτ of each state (rule 3).
    x : sympy.Expr
        The range x(τ) (rule 4).

    Examples
    --------
    >>> import sympy as sp
    >>> tau, y = sp.symbols("tau y")
    >>> FirstOrderSystem("bad", tau, (y,), (), (y * sp.Symbol("q"),), tau**2 / 2)
    Traceback (most recent call last):
    ...
    ValueError: model bad: rhs of y uses q, which is neither tau, a state nor a parameter (rule 3)
    """

    name: str
    independent: sp.Symbol
    states: tuple[sp.Symbol, ...]
    parameters: tuple[sp.Symbol, ...]
    rhs: tuple[sp.Expr, ...]
    x: sp.Expr

    def __post_init__(self):
        where = f"model {self.name}"
        if not self.name.isidentifier():
            raise ValueError(f"{where}: the name must be a Python identifier (rule 5)")
        symbols = (self.independent, *self.states, *self.parameters)
        if not all(isinstance(s, sp.Symbol) for s in symbols):
            raise ValueError(f"{where}: tau, the states and the parameters must be SymPy symbols (rules 1, 2)")
        names = [s.name for s in symbols]
        if len(set(names)) != len(names) or not all(n.isidentifier() for n in names):
            raise ValueError(f"{where}: the names {names} must be distinct Python identifiers (rule 2)")
        taken = sorted(n for n in names[1:] if n in RESERVED or n.endswith("_end"))
        if taken:
            raise ValueError(f"{where}: {', '.join(taken)} is reserved for the generated functions (rule 2)")
        if len(self.rhs) != len(self.states):
            raise ValueError(f"{where}: {len(self.rhs)} right-hand sides for {len(self.states)} states (rule 3)")
        allowed = set(symbols)
        for state, expr in zip(self.states, self.rhs):
            expr = sp.sympify(expr)
            stray = sorted(str(s) for s in expr.free_symbols - allowed)
            if stray:
                raise ValueError(f"{where}: rhs of {state} uses {', '.join(stray)}, which is neither "
                                 f"{self.independent}, a state nor a parameter (rule 3)")
            if expr.atoms(sp.Derivative) or expr.atoms(sp.core.function.AppliedUndef):
                raise ValueError(f"{where}: rhs of {state} holds a derivative or a function of tau (rule 3)")
        if sp.sympify(self.x).free_symbols - {self.independent}:
            raise ValueError(f"{where}: x must be a function of {self.independent} alone (rule 4)")

    @property
    def state_names(self) -> tuple[str, ...]:
        """Names of the states, in order."""
        return tuple(s.name for s in self.states)

    @property
    def parameter_names(self) -> tuple[str, ...]:
        """Names of the parameters, in order."""
        return tuple(s.name for s in self.parameters)
