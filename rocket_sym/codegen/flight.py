"""The generic integrator of any registered model: CasADi graphs of the scheme of :mod:`.scheme`.

From a :class:`~rocket_sym.symbolic.system.FirstOrderSystem` with ``n`` states and ``m`` parameters,
:func:`library_functions` generates four SX functions (cached on disk by
:func:`rocket_sym.codegen.kernels.generated`):

* ``start(p_1..p_m, tau_start, z_1..z_n, distance, n_steps) -> w``, the state vector at the start;
* ``chunk(w) -> w``, ``CHUNK`` RK8 steps;
* ``span(tau_start, distance) -> xi_end - xi_start``;
* ``observe(w, tau_start) -> (tau, x, distance, z_1..z_n)``.

The state vector is ``w = [z_1..z_n, xi, h, p_1..p_m]``: carrying the step ``h`` and the parameters
along makes ``chunk`` a function of one argument, which ``fold``/``mapaccum`` repeat.  From them,
for a fixed step count, :func:`advance_function` composes ``advance(p, tau_start, z, distance) ->
(tau_end, z_end)`` at the end of the flight and :func:`forward_derivatives` adds forward-mode derivatives of
any composed function.  Model-specific read-outs (the planar drift ratio) are compositions of the same
functions (:mod:`rocket_sym.codegen.planar`).

Examples
--------
>>> from rocket_sym.codegen.models import model_system
>>> f = library_functions(model_system("planar"))
>>> f["start"].name_in()
['K', 'J', 'B', 'tau_start', 'y', 'ydot', 'theta', 'thetadot', 'distance', 'n_steps']
>>> advance = advance_function(f, 64)
>>> [round(float(v), 6) for v in advance(0.05, 0, 0, 1.0, 0, 0, 1.0, 0, 36.0)][:2]
[8.544004, 11.948982]
"""

from __future__ import annotations

import casadi

from rocket_sym.codegen.manifest import KERNEL, KERNEL_NAMES, expand
from rocket_sym.codegen.rk8 import rk8_step
from rocket_sym.codegen.scheme import CHUNK

__all__ = ["library_functions", "layout", "advance_function", "end_state", "forward_derivatives", "FUNCTION_NAMES"]

FUNCTION_NAMES = KERNEL_NAMES
"""The generated SX functions of every model, in the order they are cached
(:data:`rocket_sym.codegen.manifest.KERNELS`)."""


def layout(states, parameters) -> tuple[str, ...]:
    """Names of the entries of the state vector ``w`` that ``chunk`` advances.

    Parameters
    ----------
    states, parameters : sequence of str
        The model's state and parameter names, in order.

    Returns
    -------
    tuple of str
        ``(*states, "xi", "h", *parameters)``.

    Examples
    --------
    >>> layout(["y", "v"], ["a"])
    ('y', 'v', 'xi', 'h', 'a')
    """
    return (*states, "xi", "h", *parameters)


def library_functions(system) -> dict[str, casadi.Function]:
    """Generate ``start``, ``chunk``, ``span`` and ``observe`` for ``system``.

    Parameters
    ----------
    system : rocket_sym.symbolic.system.FirstOrderSystem
        The model.

    Returns
    -------
    dict of str to casadi.Function
        The four SX functions of the module's docstring.

    Examples
    --------
    >>> from rocket_sym.codegen.models import model_system
    >>> sorted(library_functions(model_system("planar")))
    ['chunk', 'observe', 'span', 'start']
    """
    # Here, not at the top: the translation imports SymPy, which a cache hit must not.
    from rocket_sym.codegen.rhs import kinematics_functions, rhs_function

    states = [s.name for s in system.states]
    parameters = [s.name for s in system.parameters]
    n_z, n_p = len(states), len(parameters)
    rhs = rhs_function(system)
    kin = kinematics_functions(system)

    xi, z, p = casadi.SX.sym("xi"), casadi.SX.sym("z", n_z), casadi.SX.sym("p", n_p)
    tau = kin.tau_of_xi(xi)
    # dz/dxi = (dz/dtau)(tau(xi)) * dtau/dxi; the factor is folded into the RK coefficients.
    f_tau = casadi.Function("f_tau", [xi, z, p], [rhs(tau, z, p)], ["xi", "z", "p"], ["dz"])
    dtau_dxi = casadi.Function("dtau_dxi", [xi], [kin.dtau_dxi(tau)], ["xi"], ["dtau_dxi"])
    step = rk8_step(f_tau, n_z, scale=dtau_dxi)

    w = casadi.SX.sym("w", n_z + 2 + n_p)
    z_c, xi_c, h, p_c = w[0:n_z], w[n_z], w[n_z + 1], w[n_z + 2:]
    for _ in range(CHUNK):
        z_c = step(xi_c, z_c, h, p_c)
        xi_c = xi_c + h
    p_in = [casadi.SX.sym(n) for n in parameters]
    z_in = [casadi.SX.sym(n) for n in states]
    tau_start, distance, n_steps = casadi.SX.sym("tau_start"), casadi.SX.sym("distance"), casadi.SX.sym("n_steps")
    xi_start = kin.xi_of_tau(tau_start)
    xi_end = kin.xi_of_tau(kin.tau_of_x(kin.x_of_tau(tau_start) + distance))
    tau_w = kin.tau_of_xi(w[n_z])
    x_w = kin.x_of_tau(tau_w)
    inputs = {**dict(zip(parameters, p_in)), **dict(zip(states, z_in)), "tau_start": tau_start,
              "distance": distance, "n_steps": n_steps, "w": w}
    outputs = {
        "start": {"w": casadi.vertcat(*z_in, xi_start, (xi_end - xi_start) / n_steps, *p_in)},
        "chunk": {"w_next": casadi.vertcat(z_c, xi_c, h, p_c)},
        "span": {"span": xi_end - xi_start},
        "observe": {"tau": tau_w, "x": x_w, "distance": x_w - kin.x_of_tau(tau_start),
                    **{n: w[i] for i, n in enumerate(states)}},
    }
    functions = {}
    for name in FUNCTION_NAMES:  # inputs and outputs in the manifest's order
        names_in = expand(KERNEL[name].inputs, parameters, states)
        names_out = expand(KERNEL[name].outputs, parameters, states)
        functions[name] = casadi.Function(name, [inputs[n] for n in names_in], [outputs[name][n] for n in names_out],
                                          names_in, names_out, {"cse": True} if name == "chunk" else {})
    return functions


def _states_of(functions) -> list[str]:
    names = functions["start"].name_in()
    return names[names.index("tau_start") + 1:names.index("distance")]


def advance_function(functions, n_steps: int, name: str = "advance") -> casadi.Function:
    """Compose ``advance(p, tau_start, z, distance) -> (tau_end, z_end)`` at ``n_steps`` steps.

    Parameters
    ----------
    functions : dict of str to casadi.Function
        From :func:`library_functions` (or the cache).
    n_steps : int
        RK8 steps, equal in ξ from ``tau_start`` to the end, a positive multiple of ``CHUNK`` (else
        :func:`end_state` raises a ``ValueError``).
    name : str
        Name of the returned function.

    Returns
    -------
    casadi.Function
        MX function of the scalars ``start`` takes (without ``n_steps``), returning ``tau_end`` and
        every state (``<state>_end``) where ``x - x(tau_start) = distance``.

    Examples
    --------
    >>> from rocket_sym.codegen.models import model_system
    >>> advance_function(library_functions(model_system("planar")), 16).name_out()
    ['tau_end', 'y_end', 'ydot_end', 'theta_end', 'thetadot_end']
    """
    names = functions["start"].name_in()[:-1]
    inputs = [casadi.MX.sym(n) for n in names]
    observed = functions["observe"](end_state(functions, inputs, n_steps), inputs[names.index("tau_start")])
    states = _states_of(functions)
    return casadi.Function(name, inputs, [observed[0], *observed[3:]], names,
                           ["tau_end", *(f"{s}_end" for s in states)])


def end_state(functions, start_arguments, n_steps: int):
    """The state vector ``w`` after ``n_steps`` RK8 steps from ``start(*start_arguments, n_steps)``.

    Parameters
    ----------
    functions : dict of str to casadi.Function
        A model's ``start`` and ``chunk``.
    start_arguments : sequence
        ``start``'s arguments without ``n_steps`` (MX symbols or numbers).
    n_steps : int
        A positive multiple of ``CHUNK`` (else a :class:`ValueError`).

    Returns
    -------
    casadi.MX
        ``chunk`` folded ``n_steps / CHUNK`` times over the initial state (a ``mapaccum`` keeping only
        the last state).

    Examples
    --------
    >>> end_state({}, [], 10)
    Traceback (most recent call last):
    ...
    ValueError: n_steps must be a positive multiple of 4, got 10
    """
    if n_steps <= 0 or n_steps % CHUNK:
        raise ValueError(f"n_steps must be a positive multiple of {CHUNK}, got {n_steps}")
    return functions["chunk"].fold(n_steps // CHUNK)(functions["start"](*start_arguments, n_steps))


def forward_derivatives(function: casadi.Function, wrt, name: str) -> casadi.Function:
    """``function``'s outputs and their derivatives with respect to the inputs ``wrt``, by forward AD.

    Parameters
    ----------
    function : casadi.Function
        A function of scalars (for example from :func:`advance_function`).
    wrt : sequence of str
        Names of inputs to differentiate with respect to.
    name : str
        Name of the returned function.

    Returns
    -------
    casadi.Function
        The same inputs; outputs: ``function``'s, then for each output ``o`` and each ``v`` in ``wrt``
        the derivative ``d_v`` (one output) or ``d_o_d_v`` (several), forward directional derivatives
        (``casadi.jtimes`` with unit seeds) of the discrete solution.

    Examples
    --------
    >>> x, y = casadi.SX.sym("x"), casadi.SX.sym("y")
    >>> f = forward_derivatives(casadi.Function("f", [x, y], [x * y], ["x", "y"], ["q"]), ["x"], "g")
    >>> f.name_out(), float(f(2.0, 3.0)[1])
    (['q', 'd_x'], 3.0)
    """
    names = function.name_in()
    inputs = {n: casadi.MX.sym(n) for n in names}
    values = function.call(list(inputs.values()))
    wrt_vector = casadi.vertcat(*[inputs[n] for n in wrt])
    seeds = casadi.DM.eye(len(wrt))
    outputs, out_names = list(values), list(function.name_out())
    single = function.n_out() == 1
    for value, value_name in zip(values, function.name_out()):
        derivatives = casadi.jtimes(value, wrt_vector, seeds, False)
        for i, n in enumerate(wrt):
            outputs.append(derivatives[:, i])
            out_names.append(f"d_{n}" if single else f"d_{value_name}_d_{n}")
    return casadi.Function(name, list(inputs.values()), outputs, names, out_names)
