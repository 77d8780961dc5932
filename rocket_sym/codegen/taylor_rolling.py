"""The rolling model's Taylor kernel: its linear form, the launch state, the outputs and the step grid's blend.

The two-plane model (:func:`rocket_sym.symbolic.rolling.rolling_system`) is rewritten by
:func:`rocket_sym.codegen.taylor_linear.linear_form` (the prescribed roll rate and angle substituted,
sin φ and cos φ as two states), which is linear in its states with coefficients polynomial in τ, so
:func:`rocket_sym.codegen.taylor.derive_recurrence` gives its Taylor recurrence as it gives the planar
model's, and :mod:`rocket_sym.codegen.taylor_c` / :mod:`rocket_sym.codegen.taylor_numpy` print it.

**Step rule.** The planar rule takes steps equal in ξ = x + 2τ, which bounds the yaw phase a step advances
(the yaw frequency is τ).  Two faster rotations come with roll: sin φ and cos φ turn at ω̂ per unit τ,
and the gyroscopic term turns the nutation at about σω̂ (the fast root of s² + (J − iσω̂)s + τ² = 0).
So the steps are equal in ξ = x + blend τ with, per case,

    blend = 2 + ROLL_BLEND · max(1, σ) · max(|ω̂₁|, |ω̂_end|)      (ω̂ is linear in τ: its largest |ω̂|),

so that a step of Δξ advances the yaw phase by at most Δξ and the roll and nutation phases by at most
Δξ / ROLL_BLEND: at zero roll the grid is the planar one.  :data:`ORDER`, :data:`XI_PER_STEP` and
:data:`ROLL_BLEND` are chosen by ``benchmarks/taylor_rolling_convergence.py`` (``docs/rolling.md``).

Examples
--------
>>> spec = rolling_drift_spec()
>>> [str(s) for s in spec.inputs][:5]
['K', 'J', 'B', 'tau1', 'roll_rate']
>>> spec.recurrence.states[-2:], spec.recurrence.degree
(('sin_phi', 'cos_phi'), 2)
>>> [name for name, _ in spec.outputs]
['y_over_x', 'z_over_x']
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from rocket_sym.codegen.scheme import BLEND
from rocket_sym.codegen.taylor import MAX_STEPS, MIN_STEPS, KernelSpec, blended_grid, derive_recurrence
from rocket_sym.codegen.taylor_linear import linear_form

__all__ = ["ORDER", "XI_PER_STEP", "ROLL_BLEND", "MIN_STEPS", "MAX_STEPS", "ROLLING_INPUTS", "rolling_drift_spec",
           "kernel_options"]

ORDER = 32
"""Order of the Taylor series of each step of the rolling kernel."""

XI_PER_STEP = 5.0
"""Span of the blended ξ = x + blend τ covered by one step."""

ROLL_BLEND = 1.0
"""Weight of the fastest rotation (roll or nutation, per unit τ) in the blend of the step grid."""

ROLLING_INPUTS = ("K", "J", "B", "tau1", "roll_rate", "theta1", "theta1_im", "thetadot1", "thetadot1_im",
                  "length", "roll_phase", "a_Omega", "sigma", "delta_t", "delta_q")
"""The inputs of one case of the rolling kernel, in order: the model's parameters by their own names
(â = ``a_Omega``, σ = ``sigma``, the trim δ_t + i δ_q), ω̂₁ = ``roll_rate``, φ₁ = ``roll_phase``, the
real and imaginary parts of θ̃₁ and θ̃′₁, the launch time and the distance flown."""


def kernel_options() -> dict:
    """The order and step rule of the rolling kernel, as :func:`rocket_sym.codegen.taylor_c.kernel_source` takes them.

    Returns
    -------
    dict
        ``order``, ``xi_per_step``: :data:`ORDER`, :data:`XI_PER_STEP` of this module; ``min_steps``,
        ``max_steps``: those of the planar kernel (:mod:`rocket_sym.codegen.taylor`).

    Examples
    --------
    >>> kernel_options()["xi_per_step"]
    5.0
    """
    return {"order": ORDER, "xi_per_step": XI_PER_STEP, "min_steps": MIN_STEPS, "max_steps": MAX_STEPS}


@lru_cache(maxsize=None)
def rolling_drift_spec(roll_blend: float = ROLL_BLEND) -> KernelSpec:
    """The kernel of (y + i z)/(x − x₁) of the rolling model at ``x − x₁ = length``, as two real outputs.

    Parameters
    ----------
    roll_blend : float
        :data:`ROLL_BLEND` (another value for the convergence study).

    Returns
    -------
    KernelSpec
        Inputs :data:`ROLLING_INPUTS`; outputs ``y_over_x``, ``z_over_x``; the blend of the step grid as an
        expression of the inputs.

    Examples
    --------
    >>> spec = rolling_drift_spec()
    >>> spec.initial[-2:]
    (sin(roll_phase), cos(roll_phase))
    >>> spec.blend
    Max(1, sigma)*Max(Abs(roll_rate), Abs(-a_Omega*tau1 + sqrt(2)*a_Omega*sqrt(length + tau1**2/2) + roll_rate)) + 2
    """
    from rocket_sym.symbolic.rolling import rolling_system

    system = rolling_system()
    own = {p.name: p for p in system.parameters}
    inputs = tuple(own.get(n, sp.Symbol(n, real=True)) for n in ROLLING_INPUTS)
    named = dict(zip(ROLLING_INPUTS, inputs))
    # The launch of rolling_drift: y = ẏ = 0 in both planes, the complex θ̃₁ and θ̃′₁, φ₁ and ω̂₁.
    launch = dict.fromkeys(system.state_names, sp.Integer(0))
    launch.update(theta=named["theta1"], theta_im=named["theta1_im"], thetadot=named["thetadot1"],
                  thetadot_im=named["thetadot1_im"], phi=named["roll_phase"], omega_hat=named["roll_rate"])
    form = linear_form(system, launch, named["tau1"])
    unknown = set(form.system.parameters) - set(inputs)
    if unknown:
        raise ValueError(f"the linear form reads {sorted(map(str, unknown))}, which are not kernel inputs")
    grid = blended_grid()
    tau1, length = named["tau1"], named["length"]
    tau_end = grid.tau_of_x.subs(grid.value, grid.x_of_tau.subs(grid.tau, tau1) + length)
    omega = form.prescribed["omega_hat"]
    fastest = sp.Max(sp.Abs(omega.subs(grid.tau, tau1)), sp.Abs(omega.subs(grid.tau, tau_end)))
    blend = BLEND + sp.nsimplify(roll_blend, rational=True) * sp.Max(1, named["sigma"]) * fastest
    outputs = (("y_over_x", sp.Symbol("z_y") / length), ("z_over_x", sp.Symbol("z_y_im") / length))
    return KernelSpec("rolling_drift", derive_recurrence(form.system), inputs, form.initial, outputs, blend,
                      "the rolling rocket's two-plane equations (rolling_16, rolling_22) in linear form")
