"""The dimension checker: every term of every sum, every argument of every function.

Dimensions are ``sympy.physics.units`` :class:`~sympy.physics.units.Dimension` objects compared through
``dimsys_SI``.  Symbols take their dimension from :func:`~rocket_sym.symbolic.quantities.symbol_dimensions`,
the unknown functions x(t), y(t), θ(t), x′(τ), y′(τ), θ(τ) from
:data:`~rocket_sym.symbolic.quantities.FUNCTION_DIMENSIONS`.

Two traps are avoided on purpose:

* substituting dimensions into a sum can cancel terms silently (``length - length`` is 0), so each term
  of each :class:`~sympy.Add` is given its own dimension and all of them are compared, recursively;
* a derivative is the dimension of what is differentiated over the variable's dimension to the order,
  computed on the :class:`~sympy.Derivative` node itself, before any function is replaced.

Arguments of exp, log, sin, cos, atan (any elementary function) must be dimensionless; exponents must be
dimensionless, and a dimensional base needs a numeric exponent.  Literal zero fits any dimension (so
``Eq(expr, 0)`` is checked as ``expr`` alone).  Matrix equations are checked elementwise.

Examples
--------
>>> import sympy as sp
>>> from rocket_sym.symbolic.quantities import S
>>> dimension_name(dimension_of(S.T / S.M))
'length*time**-2'
>>> check_equation(sp.Eq(S.V, S.T / S.M)).consistent
False
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp
from sympy.core.function import AppliedUndef
from sympy.physics.units import Dimension
from sympy.physics.units.systems.si import dimsys_SI

from rocket_sym.symbolic.quantities import DIMENSIONLESS, FUNCTION_DIMENSIONS, symbol_dimensions

__all__ = [
    "DimensionError",
    "DimensionCheck",
    "DefinedDimension",
    "dimension_of",
    "dimension_name",
    "dimension_text",
    "SI_UNITS",
    "same_dimension",
    "check_equation",
    "defined_dimensions",
]

_BASE_ORDER = ("mass", "length", "time", "current", "temperature", "amount_of_substance",
               "luminous_intensity", "angle", "information")


class DimensionError(ValueError):
    """An expression whose terms (or function arguments) have incompatible dimensions.

    Parameters
    ----------
    message : str
        Names the offending terms and their dimensions.
    terms : tuple of (sympy.Basic, Dimension)
        The offending terms with their dimensions.
    """

    def __init__(self, message: str, terms=()):
        super().__init__(message)
        self.terms = tuple(terms)


SI_UNITS = {"mass": "kg", "length": "m", "time": "s", "current": "A", "temperature": "K",
            "amount_of_substance": "mol", "luminous_intensity": "cd"}
"""The SI base unit of each base dimension (:func:`dimension_text` with ``units=SI_UNITS``)."""


def dimension_text(dimension: Dimension, units: dict[str, str] | None = None) -> str:
    """A dimension as text: by the names of its base dimensions, or in the units given for them.

    The one writer of dimensions as text: :func:`dimension_name` (the derivation report, the dimension
    checker's messages) and the generated C's units (:func:`rocket_sym.codegen.c_printer.si_unit`).

    Parameters
    ----------
    dimension : Dimension
        A dimension in SI's base dimensions.
    units : dict of str to str, optional
        Unit of each base dimension (e.g. :data:`SI_UNITS`): the text is those units separated by spaces
        with powers ``^n`` (``"kg m s^-2"``).  Without it, the base dimensions' names joined by ``*`` with
        powers ``**n`` or ``**(p/q)`` (``"mass*length*time**-2"``).

    Returns
    -------
    str
        Base dimensions in the order mass, length, time, ...; ``"1"`` for a dimensionless quantity.

    Examples
    --------
    >>> from sympy.physics.units import length, mass, time
    >>> dimension_text(mass * length / time**2), dimension_text(mass * length / time**2, SI_UNITS)
    ('mass*length*time**-2', 'kg m s^-2')
    >>> dimension_text(length**sp.Rational(1, 2)), dimension_text(length / length, SI_UNITS)
    ('length**(1/2)', '1')
    """
    deps = _dependencies(dimension)
    parts = []
    for name in sorted(deps, key=lambda n: (_BASE_ORDER.index(n) if n in _BASE_ORDER else 99, n)):
        exponent = sp.Rational(deps[name])
        if units is not None:
            parts.append(units.get(name, name) + ("" if exponent == 1 else f"^{exponent}"))
        elif exponent == 1:
            parts.append(name)
        elif exponent.q == 1:
            parts.append(f"{name}**{exponent.p}")
        else:
            parts.append(f"{name}**({exponent.p}/{exponent.q})")
    return (" " if units is not None else "*").join(parts) or "1"


def dimension_name(dimension: Dimension) -> str:
    """Canonical text of a dimension: ``"1"``, ``"length"``, ``"time**-4"``, ``"mass*length**2"``.

    Parameters
    ----------
    dimension : Dimension
        A dimension in SI's base dimensions (as :func:`dimension_of` gives it).

    Returns
    -------
    str
        :func:`dimension_text` by the base dimensions' names.

    Examples
    --------
    >>> from sympy.physics.units import length, time
    >>> dimension_name(length / time**2)
    'length*time**-2'
    """
    return dimension_text(dimension)


def _dependencies(dimension: Dimension) -> dict[str, sp.Rational]:
    raw = dimsys_SI.get_dimensional_dependencies(dimension)
    return {str(base.name): sp.nsimplify(exp) for base, exp in raw.items() if exp != 0}


def same_dimension(a: Dimension, b: Dimension) -> bool:
    """True when two dimensions have the same SI base-dimension exponents.

    Parameters
    ----------
    a, b : sympy.physics.units.Dimension
        The two dimensions.
    """
    return _dependencies(a) == _dependencies(b)


def _is_zero(expr) -> bool:
    return isinstance(expr, sp.Expr) and expr.is_zero is True and not expr.free_symbols


@dataclass(frozen=True)
class _Context:
    symbols: dict
    functions: dict
    function_heads: dict


def _context(symbols=None, functions=None) -> _Context:
    sym = dict(symbol_dimensions())
    if symbols:
        sym.update(symbols)
    fun = dict(FUNCTION_DIMENSIONS)
    if functions:
        fun.update(functions)
    heads = {f.func: d for f, d in fun.items()}
    return _Context(sym, fun, heads)


def dimension_of(expr: sp.Basic, symbols: dict | None = None, functions: dict | None = None) -> Dimension:
    """The dimension of an expression, checking every term of every sum on the way.

    Parameters
    ----------
    expr : sympy.Expr
        Expression in the declared symbols, the unknown functions and their derivatives.
    symbols : dict, optional
        Extra or overriding ``{Symbol: Dimension}`` (e.g. symbols that only the printed report uses).
    functions : dict, optional
        Extra ``{applied function: Dimension}``.

    Returns
    -------
    Dimension

    Raises
    ------
    DimensionError
        If a sum has terms of different dimensions, a function argument or exponent is not
        dimensionless, or a symbol has no declared dimension.  The message names the terms.

    Examples
    --------
    >>> from rocket_sym.symbolic.quantities import S
    >>> dimension_name(dimension_of(S.rho_a * S.V**2 * S.A))
    'mass*length*time**-2'
    >>> dimension_of(S.V + S.T)
    Traceback (most recent call last):
    ...
    rocket_sym.symbolic.dimensions.DimensionError: terms of different dimensions in T + V: T has mass*length*time**-2; V has length*time**-1
    """
    return _dim(sp.sympify(expr, strict=True), _context(symbols, functions))


def _dim(expr, ctx: _Context) -> Dimension:  # noqa: C901 - one branch per node type
    if isinstance(expr, sp.Symbol):
        if expr not in ctx.symbols:
            raise DimensionError(f"no dimension declared for symbol {expr}", [(expr, None)])
        return ctx.symbols[expr]
    if isinstance(expr, (sp.Number, sp.NumberSymbol)) or expr in (sp.E, sp.I):
        return DIMENSIONLESS
    if isinstance(expr, sp.Derivative):
        dimension = _dim(expr.expr, ctx)
        for variable, order in expr.variable_count:
            dimension = dimension / _dim(variable, ctx) ** order
        return dimension
    if isinstance(expr, sp.Subs):
        for variable, point in zip(expr.variables, expr.point):
            _require_same([variable, point], [_dim(variable, ctx), _dim(point, ctx)],
                          f"evaluation point of {expr}")
        return _dim(expr.expr, ctx)
    if isinstance(expr, AppliedUndef):
        if expr in ctx.functions:
            return ctx.functions[expr]
        if expr.func in ctx.function_heads:
            return ctx.function_heads[expr.func]
        raise DimensionError(f"no dimension declared for function {expr}", [(expr, None)])
    if isinstance(expr, sp.Add):
        terms = sp.Add.make_args(expr)
        dims = [_dim(term, ctx) for term in terms]
        _require_same(terms, dims, f"terms of different dimensions in {expr}")
        return dims[0]
    if isinstance(expr, sp.Mul):
        result = DIMENSIONLESS
        for factor in expr.args:
            result = result * _dim(factor, ctx)
        return result
    if isinstance(expr, sp.Pow):
        base, exponent = expr.args
        exponent_dim = _dim(exponent, ctx)
        if not same_dimension(exponent_dim, DIMENSIONLESS):
            raise DimensionError(
                f"exponent {exponent} of {expr} has dimension {dimension_name(exponent_dim)}, not 1",
                [(exponent, exponent_dim)])
        base_dim = _dim(base, ctx)
        if same_dimension(base_dim, DIMENSIONLESS):
            return DIMENSIONLESS
        if not exponent.is_number:
            raise DimensionError(
                f"symbolic exponent {exponent} of a base with dimension {dimension_name(base_dim)} "
                f"in {expr}", [(base, base_dim)])
        return base_dim ** sp.nsimplify(exponent)
    if isinstance(expr, sp.Abs):
        return _dim(expr.args[0], ctx)
    if isinstance(expr, (sp.Min, sp.Max)):
        dims = [_dim(a, ctx) for a in expr.args]
        _require_same(expr.args, dims, f"arguments of different dimensions in {expr}")
        return dims[0]
    if isinstance(expr, sp.Piecewise):
        dims = [_dim(e, ctx) for e, _ in expr.args]
        _require_same([e for e, _ in expr.args], dims, f"branches of different dimensions in {expr}")
        return dims[0]
    if isinstance(expr, sp.Function):
        for argument in expr.args:
            argument_dim = _dim(argument, ctx)
            if not same_dimension(argument_dim, DIMENSIONLESS):
                raise DimensionError(
                    f"argument {argument} of {expr.func} has dimension {dimension_name(argument_dim)}; "
                    f"it must be dimensionless", [(argument, argument_dim)])
        return DIMENSIONLESS
    raise DimensionError(f"cannot give a dimension to {expr!r} (type {type(expr).__name__})", [(expr, None)])


def _require_same(terms, dims, what: str) -> None:
    """Raise DimensionError naming every term when the dimensions are not all the same (zero fits any)."""
    pairs = [(term, dim) for term, dim in zip(terms, dims) if not _is_zero(term)]
    if not pairs:
        return
    names = {dimension_name(dim) for _, dim in pairs}
    if len(names) > 1:
        listing = "; ".join(f"{term} has {dimension_name(dim)}" for term, dim in
                            sorted(pairs, key=lambda p: str(p[0])))
        raise DimensionError(f"{what}: {listing}", pairs)


@dataclass(frozen=True)
class DimensionCheck:
    """The result of checking one equation.

    Attributes
    ----------
    consistent : bool
        True when both sides (every element, for a matrix equation) are homogeneous and agree.
    lhs : Dimension or None
        Dimension of the left side (None when it could not be computed; for a matrix, of the first
        element).
    rhs : Dimension or None
        Dimension of the right side.
    message : str
        Empty when consistent; otherwise names the offending terms and their dimensions.
    """

    consistent: bool
    lhs: Dimension | None
    rhs: Dimension | None
    message: str

    @property
    def dimension(self) -> str:
        """Text of the (common) dimension, or ``"?"`` when inconsistent."""
        if not self.consistent or self.lhs is None:
            return "?"
        return dimension_name(self.lhs)


def check_equation(equation, symbols: dict | None = None, functions: dict | None = None) -> DimensionCheck:
    """Check an equation (or a matrix equation, elementwise) for dimensional homogeneity.

    Parameters
    ----------
    equation : sympy.Eq
        The equation; its sides may be matrices of equal shape.
    symbols, functions : dict, optional
        Extra dimensions, as for :func:`dimension_of`.

    Returns
    -------
    DimensionCheck

    Examples
    --------
    >>> import sympy as sp
    >>> from rocket_sym.symbolic.quantities import S
    >>> check_equation(sp.Eq(S.V_1 * S.t_1, S.lambda_)).consistent
    True
    """
    ctx = _context(symbols, functions)
    lhs, rhs = equation.lhs, equation.rhs
    if isinstance(lhs, sp.MatrixBase) or isinstance(rhs, sp.MatrixBase):
        if not (isinstance(lhs, sp.MatrixBase) and isinstance(rhs, sp.MatrixBase)) or lhs.shape != rhs.shape:
            return DimensionCheck(False, None, None, f"matrix equation with unequal shapes: {equation}")
        results = [_check_sides(a, b, ctx) for a, b in zip(lhs, rhs)]
        bad = [r.message for r in results if not r.consistent]
        first = results[0] if results else DimensionCheck(True, DIMENSIONLESS, DIMENSIONLESS, "")
        return DimensionCheck(not bad, first.lhs, first.rhs, "; ".join(bad))
    return _check_sides(lhs, rhs, ctx)


def _check_sides(lhs, rhs, ctx) -> DimensionCheck:
    try:
        lhs_dim = _dim(sp.sympify(lhs, strict=True), ctx)
        rhs_dim = _dim(sp.sympify(rhs, strict=True), ctx)
    except DimensionError as err:
        return DimensionCheck(False, None, None, str(err))
    if _is_zero(lhs) or _is_zero(rhs) or same_dimension(lhs_dim, rhs_dim):
        common = rhs_dim if _is_zero(lhs) else lhs_dim
        return DimensionCheck(True, common, common, "")
    message = (f"left side {lhs} has {dimension_name(lhs_dim)}; right side {rhs} has "
               f"{dimension_name(rhs_dim)}")
    return DimensionCheck(False, lhs_dim, rhs_dim, message)


@dataclass(frozen=True)
class DefinedDimension:
    """The dimension of a quantity computed from its defining expression, beside the declared one.

    Attributes
    ----------
    name : str
        Key (``"K"``, ``"lambda"``, ``"x'"``).
    expression : sympy.Expr
        The defining expression the dimension is computed from.
    source : str
        Where the expression comes from (``"parameter_definitions()['K'], eq. (17)"``).
    computed : Dimension
        Dimension of ``expression``.
    declared : Dimension
        Dimension declared in :mod:`rocket_sym.symbolic.quantities`.
    """

    name: str
    expression: sp.Expr
    source: str
    computed: Dimension
    declared: Dimension

    @property
    def agrees(self) -> bool:
        """True when the computed and the declared dimension agree."""
        return same_dimension(self.computed, self.declared)


@lru_cache(maxsize=None)
def defined_dimensions() -> dict[str, DefinedDimension]:
    """Dimensions of λ, k, K, J, B, τ, τ₁, x′, y′ computed from their definitions.

    K, J, B, τ₁, λ and k come from
    :func:`~rocket_sym.symbolic.parameters.parameter_definitions` (eqs. (5), (8), (17)-(19), (24));
    τ from the right side of (9), x′ and y′ from the right sides of (13) and (12).

    Returns
    -------
    dict of str to DefinedDimension
        Keys ``"K"``, ``"J"``, ``"B"``, ``"tau"``, ``"tau1"``, ``"x'"``, ``"y'"``, ``"k"``, ``"lambda"``,
        ``"thetadot_factor"``, and the rolling rocket's ``"omega_hat"``, ``"a_Omega"``, ``"sigma"``.

    Examples
    --------
    >>> dimension_name(defined_dimensions()["k"].computed)
    'time**-4'
    """
    from rocket_sym.symbolic.model import derive_all
    from rocket_sym.symbolic.parameters import parameter_definitions
    from rocket_sym.symbolic.quantities import Q, S, tau

    definitions = parameter_definitions()
    derived = derive_all()
    entries = [
        ("K", definitions["K"], "parameter_definitions()['K'], eq. (17)", Q.K.dimension),
        ("J", definitions["J"], "parameter_definitions()['J'], eq. (18)", Q.J.dimension),
        ("B", definitions["B"], "parameter_definitions()['B'], eq. (19)", Q.B.dimension),
        ("tau", derived["9"].equation.rhs, "right side of eq. (9)", symbol_dimensions()[tau]),
        ("tau1", definitions["tau1"], "parameter_definitions()['tau1'], eq. (24)", Q.tau1.dimension),
        ("x'", derived["13"].equation.rhs, "right side of eq. (13)",
         FUNCTION_DIMENSIONS[derived["13"].equation.lhs]),
        ("y'", derived["12"].equation.rhs, "right side of eq. (12)",
         FUNCTION_DIMENSIONS[derived["12"].equation.lhs]),
        ("k", definitions["k"], "parameter_definitions()['k'], list of symbols and eq. (8)", Q.k.dimension),
        ("lambda", definitions["lambda_"], "parameter_definitions()['lambda_'], eq. (5)",
         Q.lambda_.dimension),
        ("thetadot_factor", definitions["thetadot_factor"], "factor of (dθ/dt)₁ in eq. (25)",
         symbol_dimensions()[S.thetadot1] / symbol_dimensions()[S.thetadot_t1]),
        ("omega_hat", derived["roll_rate_dimensionless"].equation.rhs,
         "derive_all()['roll_rate_dimensionless'], ω̂ = Ω k^(-1/4)", Q.omega_hat.dimension),
        ("a_Omega", derived["roll_acceleration_dimensionless"].equation.rhs,
         "derive_all()['roll_acceleration_dimensionless'], â = Ω̇ k^(-1/2)", Q.a_Omega.dimension),
        ("sigma", derived["inertia_ratio"].equation.rhs, "derive_all()['inertia_ratio'], σ = I_x/I",
         Q.sigma.dimension),
    ]
    return {name: DefinedDimension(name, expr, source, dimension_of(expr), declared)
            for name, expr, source, declared in entries}
