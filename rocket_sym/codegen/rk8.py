"""A fixed-step explicit Runge-Kutta method of order 8, as a CasADi graph.

The tableau is the 12-stage, 8th-order solution of Dormand and Prince's DOP853 (Hairer, Nørsett and
Wanner, *Solving Ordinary Differential Equations I*, 2nd ed., section II.10), read from the class
attributes of SciPy's public :class:`scipy.integrate.DOP853` at generation time, so no coefficient is
typed here.
The embedded error estimators of DOP853 are not used: the step is fixed, and the error is known from
the convergence study in ``docs/numerics.md`` and the tests against SciPy's adaptive ``solve_ivp``.

Examples
--------
>>> import casadi
>>> t, z = casadi.SX.sym("t"), casadi.SX.sym("z")
>>> f = casadi.Function("f", [t, z], [z])  # dz/dt = z
>>> step = rk8_step(f, 1)
>>> abs(float(step(0.0, 1.0, 0.1)) - 1.1051709180756477) < 1e-15
True
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import casadi

__all__ = ["Tableau", "dop853_tableau", "rk8_step"]


@dataclass(frozen=True)
class Tableau:
    """A Butcher tableau: nodes ``c``, matrix ``a`` (lower triangular), weights ``b``, and the order."""

    c: tuple[float, ...]
    a: tuple[tuple[float, ...], ...]
    b: tuple[float, ...]
    order: int


@cache
def dop853_tableau() -> Tableau:
    """The 8th-order, 12-stage solution of DOP853.

    Returns
    -------
    Tableau
        ``c`` (12), ``a`` (12 x 12, strictly lower triangular) and ``b`` (12), order 8.

    Examples
    --------
    >>> tab = dop853_tableau()
    >>> len(tab.b), tab.order, round(sum(tab.b), 14)
    (12, 8, 1.0)
    """
    from scipy.integrate import DOP853

    n = DOP853.n_stages
    return Tableau(
        c=tuple(float(v) for v in DOP853.C[:n]),
        a=tuple(tuple(float(v) for v in row[:n]) for row in DOP853.A[:n]),
        b=tuple(float(v) for v in DOP853.B[:n]),
        order=8,
    )


def rk8_step(f: casadi.Function, n_states: int, tableau: Tableau | None = None,
             scale: casadi.Function | None = None) -> casadi.Function:
    """Build one explicit Runge-Kutta step ``step(t, z, h, *params) -> z(t + h)``.

    Parameters
    ----------
    f : casadi.Function
        The right-hand side ``f(t, z, *params) -> dz/dt``.
    n_states : int
        Length of ``z``.
    tableau : Tableau, optional
        The method; :func:`dop853_tableau` when omitted.
    scale : casadi.Function, optional
        A scalar function ``s(t)``: the right-hand side is then ``s(t) f(t, z, ...)``.  The factor is
        folded into each stage's coefficients ``h a_ij s(t_j)``, which depend on ``t`` only, so it costs
        nothing on the chain of dependent operations through ``z`` (a change of independent variable).

    Returns
    -------
    casadi.Function
        SX function of ``t`` (1), ``z`` (``n_states``), ``h`` (1) and the further inputs of ``f``,
        returning ``z`` after one step of size ``h``.

    Examples
    --------
    >>> import casadi
    >>> t, z = casadi.SX.sym("t"), casadi.SX.sym("z")
    >>> step = rk8_step(casadi.Function("f", [t, z], [t**7]), 1)  # exact for degree 7
    >>> round(float(step(0.0, 0.0, 1.0)), 14)
    0.125
    """
    tab = tableau or dop853_tableau()
    t = casadi.SX.sym("t")
    z = casadi.SX.sym("z", n_states)
    h = casadi.SX.sym("h")
    extra = [casadi.SX.sym(f.name_in(i), f.size_in(i)) for i in range(2, f.n_in())]
    k, weight = [], []
    for i, c_i in enumerate(tab.c):
        z_i = z
        # Oldest stage first: the newest k_j, on the critical path, is added last.
        for j in range(i):
            if tab.a[i][j] != 0.0:
                z_i = z_i + (h * tab.a[i][j] * weight[j]) * k[j]
        t_i = t + c_i * h
        k.append(f(t_i, z_i, *extra))
        weight.append(1.0 if scale is None else scale(t_i))
    z_next = z
    for b_i, k_i, w_i in zip(tab.b, k, weight):
        if b_i != 0.0:
            z_next = z_next + (h * b_i * w_i) * k_i
    names = ["t", "z", "h"] + [f.name_in(i) for i in range(2, f.n_in())]
    return casadi.Function("rk8_step", [t, z, h, *extra], [z_next], names, ["z_next"])
