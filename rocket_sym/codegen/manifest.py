"""The manifest of every function generated from the SymPy model: name, argument order, units, recipe.

One table read by every backend:

* :data:`FUNCTIONS` -- the derived formulas.  Each :class:`Generated` names its NumPy module
  (:mod:`rocket_sym.codegen.formula_modules` generates one module per entry of :data:`RECIPES`, and
  checks that it defines exactly these names), the symbolic record it prints (the ``name`` of a
  :class:`rocket_sym.symbolic.formulas.FormulaRecord` of the module's recipe), its argument order (one of
  :data:`ARGUMENT_ORDERS`, the same in NumPy and in C) and, for the functions of the standalone C library,
  its :class:`CFunction` (the targets :mod:`rocket_sym.codegen.c_parameters` and
  :mod:`rocket_sym.codegen.c_dispersion` emit exactly these).
* :data:`KERNELS` -- the CasADi functions generated for every registered model
  (:mod:`rocket_sym.codegen.flight`, cached by :mod:`rocket_sym.codegen.kernels`), with their inputs and
  outputs in order; ``"parameters"`` and ``"states"`` stand for the model's own, in its order.

Units: every argument and result is the SI value of the quantity it names
(:data:`rocket_sym.symbolic.quantities.QUANTITIES`: kg, m, s, N; angles in radians, coefficients per
radian), results in mils where the formula gives mils (1000 × radians, as in the report); the C
library prints each argument's unit from the declaration, the NumPy module's docstrings its order.
This module imports nothing of SymPy: the numeric layer reads it.

Examples
--------
>>> [f.name for f in entries("parameters")][:3]
['lambda_', 'k', 'K']
>>> expand(KERNEL["start"].inputs, parameters=("K", "J", "B"), states=("y", "ydot"))
('K', 'J', 'B', 'tau_start', 'y', 'ydot', 'distance', 'n_steps')
"""

from __future__ import annotations

from dataclasses import dataclass

from rocket_sym.codegen.names import function_name

__all__ = ["CFunction", "Generated", "FUNCTIONS", "RECIPES", "ARGUMENT_ORDERS", "entries", "argument_order",
           "PARAMETER_NAMES", "Kernel", "KERNELS", "KERNEL", "KERNEL_NAMES", "expand"]

RECIPES = {
    "parameters": "rocket_sym.symbolic.formulas:parameter_formulas",
    "dispersion": "rocket_sym.symbolic.formulas:dispersion_formulas",
    "burnout": "rocket_sym.symbolic.formulas:burnout_formulas",
    "rocket_options": "rocket_sym.symbolic.formulas:rocket_option_formulas",
    "empirical": "rocket_sym.symbolic.formulas:empirical_formulas",
    "fuller": "rocket_sym.symbolic.formulas:fuller_formulas",
}
"""Generated NumPy module -> ``"module:function"`` returning its symbolic records (imported, with SymPy,
only when the module must be generated)."""

ARGUMENT_ORDERS = {
    "primary": "the primary inputs (rocket_sym.notation.PRIMARY_INPUTS), in order, with the unknown an "
               "inverse solves for replaced by what it is given (the record's own arguments)",
    "stated": "the order the derivation states (the record's own arguments)",
    "declared": "y_over_x first, then the formula's other symbols in the order the quantities are declared "
                "(rocket_sym.symbolic.quantities), then any undeclared symbol by name",
}
"""The argument orders a generated function may have.  NumPy takes every argument of the order; C only
those its formula contains, in the same order."""


@dataclass(frozen=True)
class CFunction:
    """A generated function's place in the standalone C library.

    Parameters
    ----------
    target : str
        The C target (``"parameters"`` or ``"dispersion"``): the source ``<prefix><target>.c``.
    name : str
        The C name without the prefix.
    equation : str
        The report's equation, as the comments and README show it (``"eq. (17)"``).
    result : str or None
        The quantity computed (a name in ``QUANTITIES``, for its unit and description); ``None``: the
        derivation record's own (what it is solved for), or the target describes it.
    title : str or None
        What the function computes; ``None``: the derivation record's title.
    """

    target: str
    name: str
    equation: str
    result: str | None = None
    title: str | None = None


@dataclass(frozen=True)
class Generated:
    """One generated function of a derived formula.

    Parameters
    ----------
    name : str
        Its name in the NumPy module (and in C unless :attr:`CFunction.name` says otherwise).
    module : str
        The generated NumPy module it is in (a key of :data:`RECIPES`).
    record : str
        The name of the symbolic record it prints.
    arguments : str
        Its argument order (a key of :data:`ARGUMENT_ORDERS`).
    c : CFunction or None
        Its place in the C library, or ``None`` when only NumPy has it.
    """

    name: str
    module: str
    record: str
    arguments: str
    c: CFunction | None = None


def _parameter(name, c_name, result, title, equation):
    return Generated(name, "parameters", name, "primary", CFunction("parameters", c_name, equation, result, title))


def _dispersion(eq_id, c_equation=None, arguments="declared"):
    name = function_name(eq_id)
    c = CFunction("dispersion", name, c_equation) if c_equation else None
    return Generated(name, "dispersion", eq_id, arguments, c)


def _eq(eq_id):
    return _dispersion(eq_id, f"eq. ({eq_id})")


FUNCTIONS: tuple[Generated, ...] = (
    _parameter("lambda_", "lambda", "lambda_", "yaw wavelength", "eq. (5)"),
    _parameter("k", "k", "k", "the substitution k = (2 pi T/(lambda M))^2", "eq. (8)"),
    _parameter("K", "K", "K", "coupling parameter between the y and theta equations", "eq. (17)"),
    _parameter("J", "J", "J", "jet damping parameter", "eq. (18)"),
    _parameter("B", "B", "B", "thrust moment bias parameter", "eq. (19)"),
    _parameter("tau1", "tau1", "tau1", "dimensionless launch time", "eq. (24)"),
    _parameter("thetadot_factor", "thetadot_factor", None,
               "factor turning a physical yaw rate (dtheta/dt)_1 [rad/s] into thetadot1 = d theta/d tau", "eq. (25)"),
    Generated("V_1_for_tau1", "parameters", "V_1_for_tau1", "primary"),
    Generated("epsilon_for_B", "parameters", "epsilon_for_B", "primary"),
    # The dispersion formulas, in the derivation's order (rocket_sym.symbolic.dispersion.DISPERSION_ORDER).
    *(_dispersion(i) for i in ("off_axis_thrust_error", "roll_angular_impulse", "roll_reduction",
                               "off_axis_thrust_rolled", "yaw_frequency_in_flight", "flight_time")),
    _eq("31"), _eq("32"), _eq("33"), _dispersion("aircraft_angle_of_attack"), _eq("34"), _eq("35"),
    _eq("36"), _eq("37"), _eq("38"), _eq("39"), _eq("40"), _eq("41"),
    _dispersion("cross_flow_dispersion_general", "the variation of eq. (41) with V_1, before (42)"),
    _eq("42"), _dispersion("gust_yaw_rate"), _eq("43"), _dispersion("yaw_rate_deviation"),
    _dispersion("e_V", arguments="stated"),
    _dispersion("angle_of_attack", arguments="stated"),
    _dispersion("time_of_tau", arguments="stated"),
    # The cross flow and the gust as they act (rocket_sym.symbolic.forcing).
    *(_dispersion(i) for i in ("cross_flow_w_hat", "cross_flow_window_length", "gust_w_hat", "gust_window_length",
                               "cross_flow_deviation_window", "cross_flow_dispersion_window",
                               "gust_dispersion_window", "e_V_window")),
    *(Generated(i, "burnout", i, "declared") for i in ("burnout_tau", "burnout_distance", "burnout_speed",
                                                       "burnt_mass_fraction", "flight_path_angle",
                                                       "tau_of_distance")),
    Generated("epsilon_from_misalignment", "rocket_options", "thrust_misalignment", "declared"),
    Generated("C_M_alpha_from_margin", "rocket_options", "static_margin", "declared"),
    Generated("empirical_form", "empirical", "empirical_form", "stated"),
    *(Generated(i, "fuller", i, "stated") for i in ("isa_temperature", "isa_density", "isa_altitude",
                                                    "isa_stratosphere_density", "isa_stratosphere_altitude",
                                                    "speed_of_sound", "mach_segment_intercept", "mach_segment_slope")),
)
"""Every generated function of a derived formula, module by module, in the order generated."""


PARAMETER_NAMES = tuple(f.name for f in FUNCTIONS if f.c is not None and f.c.target == "parameters")
"""The dimensionless parameters (5)-(25) of a rocket: λ, k, K, J, B, τ₁ and the θ̇₁ factor (NumPy names)."""


def entries(module: str | None = None, c_target: str | None = None) -> tuple[Generated, ...]:
    """The manifest's functions of one generated NumPy module, or of one target of the C library, in order.

    Parameters
    ----------
    module : str, optional
        A key of :data:`RECIPES`: the functions of that module.
    c_target : str, optional
        ``"parameters"`` or ``"dispersion"``: the functions of that C target (instead of ``module``).

    Returns
    -------
    tuple of Generated

    Examples
    --------
    >>> [f.name for f in entries("rocket_options")]
    ['epsilon_from_misalignment', 'C_M_alpha_from_margin']
    >>> [f.c.name for f in entries(c_target="parameters")][:2]
    ['lambda', 'k']
    """
    if c_target is not None:
        return tuple(f for f in FUNCTIONS if f.c is not None and f.c.target == c_target)
    if module not in RECIPES:
        raise KeyError(f"no generated module {module!r}; the modules are {', '.join(RECIPES)}")
    return tuple(f for f in FUNCTIONS if f.module == module)


def argument_order(entry: Generated, stated, free, declared) -> tuple[str, ...]:
    """The argument names of ``entry`` in its order (:data:`ARGUMENT_ORDERS`).

    Parameters
    ----------
    entry : Generated
        The function.
    stated : sequence of str
        The record's own arguments, in the derivation's order.
    free : iterable of str
        The names of the formula's free symbols.
    declared : sequence of str
        The declared quantities' names, in declaration order.

    Returns
    -------
    tuple of str
        Every argument; a formula symbol missing from a ``"primary"`` or ``"stated"`` order is an error.

    Examples
    --------
    >>> e = Generated("f", "dispersion", "f", "declared")
    >>> argument_order(e, (), {"M", "y_over_x", "w"}, ("T", "M"))
    ('y_over_x', 'M', 'w')
    """
    free = set(free)
    if entry.arguments in ("primary", "stated"):
        order = tuple(stated)
        if not free <= set(order):
            raise ValueError(f"{entry.name}: symbols {sorted(free - set(order))} are not among its arguments")
        return order
    if entry.arguments != "declared":
        raise ValueError(f"{entry.name}: argument order {entry.arguments!r} is not one of {', '.join(ARGUMENT_ORDERS)}")
    first = ("y_over_x",) if "y_over_x" in free else ()
    known = tuple(n for n in declared if n in free and n != "y_over_x")
    return (*first, *known, *sorted(free - set(first) - set(known)))


@dataclass(frozen=True)
class Kernel:
    """One CasADi function generated for every model.

    Parameters
    ----------
    name : str
        Its name (and its cache file's).
    inputs, outputs : tuple of str
        Names in order; ``"parameters"`` and ``"states"`` stand for the model's (:func:`expand`).
    """

    name: str
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]


KERNELS: tuple[Kernel, ...] = (
    Kernel("start", ("parameters", "tau_start", "states", "distance", "n_steps"), ("w",)),
    Kernel("chunk", ("w",), ("w_next",)),
    Kernel("span", ("tau_start", "distance"), ("span",)),
    Kernel("observe", ("w", "tau_start"), ("tau", "x", "distance", "states")),
)
"""The generated SX functions of every model (:mod:`rocket_sym.codegen.flight`), in the order they are
cached.  ``w`` is the vector ``(*states, xi, h, *parameters)`` that ``chunk`` advances."""

KERNEL = {k.name: k for k in KERNELS}
"""The kernels by name."""

KERNEL_NAMES = tuple(KERNEL)
"""Their names, in order."""


def expand(names, parameters, states) -> tuple[str, ...]:
    """A kernel's input or output names with ``"parameters"`` and ``"states"`` replaced by the model's.

    Parameters
    ----------
    names : sequence of str
        :attr:`Kernel.inputs` or :attr:`Kernel.outputs`.
    parameters, states : sequence of str
        The model's parameter and state names, in order.

    Returns
    -------
    tuple of str
    """
    groups = {"parameters": tuple(parameters), "states": tuple(states)}
    return tuple(n for name in names for n in groups.get(name, (name,)))
