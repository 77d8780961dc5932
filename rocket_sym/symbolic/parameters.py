"""The dimensionless parameters as functions of the rocket's physical data.

:func:`parameter_definitions` gives λ (5), k, K (17), J (18), B (19), τ₁ (from (24)) and the factor of
(25) that turns a physical yaw rate dθ/dt into θ̇₁, each written in the primary physical quantities only
(λ and k eliminated), ready for unit checking, NumPy/C code generation and the pint boundary.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from rocket_sym.errors import DerivationError
from rocket_sym.notation import PRIMARY_INPUTS
from rocket_sym.symbolic.initial import derive_initial
from rocket_sym.symbolic.quantities import S
from rocket_sym.symbolic.scaling import derive_scaling, k_definition
from rocket_sym.symbolic.yaw import yaw_wavelength

__all__ = ["parameter_definitions", "PRIMARY_INPUTS"]



def parameter_definitions() -> dict[str, sp.Expr]:
    """λ, k, K, J, B, τ₁ and the θ̇₁ factor in terms of the primary physical quantities.

    Returns
    -------
    dict
        Keys ``"lambda_"``, ``"k"``, ``"K"``, ``"J"``, ``"B"``, ``"tau1"``, ``"thetadot_factor"``;
        values are SymPy expressions in the symbols named by :data:`PRIMARY_INPUTS`.

    Examples
    --------
    >>> from rocket_sym.symbolic.parameters import parameter_definitions
    >>> parameter_definitions()["B"]
    sqrt(2)*L*M*epsilon/(sqrt(A)*sqrt(C_M_alpha)*sqrt(D)*sqrt(I)*sqrt(rho_a))
    """
    return dict(_definitions())


@lru_cache(maxsize=None)
def _definitions() -> dict[str, sp.Expr]:
    scaling = derive_scaling()
    initial = derive_initial()
    lam = yaw_wavelength()

    def physical(expr):
        return sp.simplify(expr.subs(S.k, k_definition()).subs(S.lambda_, lam))

    thetadot = initial["25"].equation.rhs
    definitions = {
        "lambda_": lam,
        "k": k_definition(),
        "K": physical(scaling["17"].equation.rhs),
        "J": physical(scaling["18"].equation.rhs),
        "B": physical(scaling["19"].equation.rhs),
        "tau1": physical(initial["tau1"].equation.rhs),
        "thetadot_factor": physical(sp.diff(thetadot, S.thetadot_t1)),
    }
    allowed = {getattr(S, name) for name in PRIMARY_INPUTS}
    for name, expr in definitions.items():
        stray = expr.free_symbols - allowed
        if stray:
            raise DerivationError(f"{name} still depends on {stray}")
    return definitions
