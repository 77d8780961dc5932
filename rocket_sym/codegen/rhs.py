"""A model's right-hand side and change of variable as CasADi functions, generated from its SymPy system.

The only source of the equations is the model's :class:`~rocket_sym.symbolic.system.FirstOrderSystem`
(for the planar model (21)-(22), :func:`rocket_sym.symbolic.dimensionless.first_order_system`);
this module translates its ``rhs`` with :func:`rocket_sym.codegen.casadi_walker.to_casadi` and
names the inputs and outputs after the model's own symbols, in the model's order.

Examples
--------
>>> f = rhs_function()
>>> f.name_in()
['tau', 'z', 'p']
>>> f(1.0, [0, 0, 1, 0], [0, 0, 0]).full().ravel().tolist()  # theta = 1 at tau = 1: y'' = 1, theta'' = -1
[0.0, 1.0, 0.0, -1.0]
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi

from rocket_sym.codegen.casadi_walker import to_casadi
from rocket_sym.codegen.scheme import BLEND

__all__ = ["rhs_function", "model_system", "kinematics_functions", "Kinematics", "BLEND"]



def model_system():
    """Return the planar model's first-order system of equations (20)-(22).

    Returns
    -------
    FirstOrderSystem
        :func:`rocket_sym.codegen.models.model_system` of ``"planar"`` (imported lazily: SymPy).

    Examples
    --------
    >>> [s.name for s in model_system().states]
    ['y', 'ydot', 'theta', 'thetadot']
    """
    from rocket_sym.codegen.models import model_system as registered

    return registered("planar")


def rhs_function(system=None) -> casadi.Function:
    """Build ``rhs(tau, z, p) -> dz/dtau`` as a CasADi SX function.

    Parameters
    ----------
    system : FirstOrderSystem, optional
        Any model's system (:class:`rocket_sym.symbolic.system.FirstOrderSystem`); the planar
        model's when omitted.

    Returns
    -------
    casadi.Function
        Inputs ``tau`` (1), ``z`` (the states, in ``system.states`` order; planar: y, ẏ, θ, θ̇) and
        ``p`` (the parameters in ``system.parameters`` order; planar: K, J, B); output ``dz`` (d/dτ of
        each state).

    Examples
    --------
    >>> rhs_function().name_out()
    ['dz']
    """
    if system is None:
        system = model_system()
    tau = casadi.SX.sym(system.independent.name)
    z = casadi.SX.sym("z", len(system.states))
    p = casadi.SX.sym("p", len(system.parameters))
    names = {system.independent.name: tau}
    names.update({s.name: z[i] for i, s in enumerate(system.states)})
    names.update({s.name: p[i] for i, s in enumerate(system.parameters)})
    late = [s.name for s in system.states]
    dz = casadi.vertcat(*[to_casadi(e, names, late) for e in system.rhs])
    return casadi.Function("rhs", [tau, z, p], [dz], ["tau", "z", "p"], ["dz"], {"cse": True})


@dataclass(frozen=True)
class Kinematics:
    """CasADi functions of one scalar each, generated from the model's ``x(tau)`` (equation (20)).

    Attributes
    ----------
    x_of_tau : casadi.Function
        ``x(tau)``, the dimensionless range (20).
    tau_of_x : casadi.Function
        The positive inverse of ``x(tau)``.
    xi_of_tau : casadi.Function
        The integration variable ``xi = x(tau) + BLEND * tau``.
    tau_of_xi : casadi.Function
        Its inverse, explicit (solved by SymPy at generation time).
    dtau_dxi : casadi.Function
        ``1 / (dxi/dtau)`` as a function of ``tau``.
    """

    x_of_tau: casadi.Function
    tau_of_x: casadi.Function
    xi_of_tau: casadi.Function
    tau_of_xi: casadi.Function
    dtau_dxi: casadi.Function


def kinematics_functions(system=None) -> Kinematics:
    """Generate the change of independent variable tau -> xi from the model's ``x(tau)``.

    In ``x`` the yaw phase grows evenly (the frequency of (21) is about ``tau``, so the phase is
    about ``tau**2 / 2 = x``) but ``d/dx = (1/tau) d/dtau`` is singular as ``tau -> 0``; in ``tau`` the
    phase per unit grows without bound.  ``xi = x + 2 tau`` behaves like ``2 tau`` for small ``tau`` and
    like ``x`` for large ``tau``: the phase advances by at most about one radian per unit of ``xi``, so a
    step count proportional to the span of ``xi`` gives a uniform accuracy for every ``tau1``.

    Parameters
    ----------
    system : FirstOrderSystem, optional
        The model's first-order system (its ``independent`` symbol and ``x`` expression).

    Returns
    -------
    Kinematics
        The five scalar functions, all SX.

    Examples
    --------
    >>> k = kinematics_functions()
    >>> round(float(k.tau_of_xi(k.xi_of_tau(1.5))), 12)
    1.5
    """
    import sympy as sp

    from rocket_sym.codegen.step_grid import change_of_variable

    grid = change_of_variable(model_system() if system is None else system, BLEND)
    tau, value, xi_expr = grid.tau, grid.value, grid.xi_of_tau
    dtau_dxi = 1 / sp.diff(xi_expr, tau)

    def scalar(name, arg_name, expr, arg_symbol):
        a = casadi.SX.sym(arg_name)
        return casadi.Function(name, [a], [to_casadi(expr, {arg_symbol.name: a})], [arg_name], [name])

    return Kinematics(
        x_of_tau=scalar("x", "tau", grid.x_of_tau, tau),
        tau_of_x=scalar("tau", "x", grid.tau_of_x, value),
        xi_of_tau=scalar("xi", "tau", xi_expr, tau),
        tau_of_xi=scalar("tau", "xi", grid.tau_of_xi, value),
        dtau_dxi=scalar("dtau_dxi", "tau", dtau_dxi, tau),
    )
