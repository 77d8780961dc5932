"""The integration scheme every model gets: RK8 in the blended variable ξ and its step-count rule.

**Variable.** A flight from ``τ_s`` to ``τ_e`` (where ``x(τ_e) − x(τ_s)`` = the distance flown) is
integrated in ``ξ = x(τ) + BLEND τ`` (:func:`rocket_sym.codegen.rhs.kinematics_functions`), with
``dz/dξ = (dz/dτ)(dτ/dξ)``, each flight mapped onto ``[0, 1]`` so one grid of ``n_steps`` equal
steps serves a whole batch.

**Method.** Fixed-step explicit Runge-Kutta of order 8 (DOP853's 8th-order solution,
:mod:`rocket_sym.codegen.rk8`), ``CHUNK`` steps per call of the generated ``chunk`` function.

**Step count.** The yaw phase advances by at most about one radian per unit of ξ, so the error of a
flight is governed by the step in ξ: :func:`steps_for_span` takes :func:`steps_per_xi` steps per unit
of ``ξ_e − ξ_s`` (at least ``min_steps``) and rounds up to a bucket (a multiple of ``chunk`` times a
power of two, at most ``1/bucket`` more steps than needed).  The density depends on the launch time:
``core_steps_per_xi`` for ``core_tau1[0] <= τ_s <= core_tau1[1]``, where the error of a uniform grid
is smallest, ``steps_per_xi`` outside (the error at small τ₁ comes from the start of the flight, at
large τ₁ from the faster yaw phase per unit of ξ).  Longer flights get proportionally more steps; for
the planar model the relative error is at most about 5e-10 in the core range and within 1e-9 over the
tested range, τ₁ from 0.1 to 10 and up to 100 yaw cycles (``docs/numerics.md``).  (The generated C
program runs the Taylor kernel and its own step rule, :mod:`rocket_sym.codegen.taylor`.)

Examples
--------
>>> steps_for_span(51.088007, 1.0)
64
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

__all__ = ["StepRule", "STEP_RULE", "BLEND", "CHUNK", "steps_per_xi", "step_counts", "steps_for_span"]


@dataclass(frozen=True)
class StepRule:
    """The constants of the step-count rule (see the module's docstring); every field is required.

    Parameters
    ----------
    steps_per_xi : float
        Steps per unit of ξ outside the core range of τ₁ (and for any τ₁ when it is not given).
    core_steps_per_xi : float
        Steps per unit of ξ for ``core_tau1[0] <= tau1 <= core_tau1[1]``.
    core_tau1 : tuple of float
        The closed range of τ₁ integrated at ``core_steps_per_xi``.
    min_steps : int
        Fewest steps of any flight.
    max_steps : int
        Most steps of any flight; longer flights are refused.
    bucket : int
        Step counts are rounded up to a multiple of ``chunk * 2**k``, ``2**k <= needed / (bucket chunk)``.
    chunk : int
        Steps per call of ``chunk``; step counts are multiples of it.

    Examples
    --------
    >>> STEP_RULE.chunk, STEP_RULE.core_tau1
    (4, (0.3, 4.0))
    """

    steps_per_xi: float
    core_steps_per_xi: float
    core_tau1: tuple[float, float]
    min_steps: int
    max_steps: int
    bucket: int
    chunk: int

    def as_options(self) -> dict:
        """The rule as JSON-serialisable options (part of the cache key).

        Returns
        -------
        dict
            Field name to value.

        Examples
        --------
        >>> STEP_RULE.as_options()["min_steps"]
        16
        """
        out = asdict(self)
        out["core_tau1"] = list(self.core_tau1)
        return out


BLEND = 2
"""The blended integration variable is ξ = x(τ) + BLEND τ."""

CHUNK = 4
"""RK8 steps per call of the generated ``chunk`` function; step counts are multiples of it."""


STEP_RULE = StepRule(
    steps_per_xi=1.6,
    core_steps_per_xi=1.2,
    core_tau1=(0.3, 4.0),
    min_steps=16,
    max_steps=2**22,  # about 2.6e6 units of xi, some 4e5 yaw cycles
    bucket=8,
    chunk=CHUNK,
)
"""The rule of the report's planar model, measured in ``benchmarks/step_density_by_tau1.py`` and
``benchmarks/convergence.py`` (``docs/numerics.md``)."""



def steps_per_xi(tau1=None, rule: StepRule = STEP_RULE):
    """Return the step density (RK8 steps per unit of ξ) for flights launched at ``tau1``.

    Parameters
    ----------
    tau1 : array_like, optional
        Dimensionless launch time (24).  When omitted, the density that serves every ``tau1``.
    rule : StepRule
        The rule's constants.

    Returns
    -------
    float or numpy.ndarray
        ``rule.core_steps_per_xi`` where ``tau1`` is in ``rule.core_tau1``, else ``rule.steps_per_xi``.

    Examples
    --------
    >>> float(steps_per_xi(0.1)), float(steps_per_xi(1.0)), steps_per_xi()
    (1.6, 1.2, 1.6)
    """
    if tau1 is None:
        return rule.steps_per_xi
    tau1 = np.asarray(tau1, float)
    low, high = rule.core_tau1
    return np.where((tau1 >= low) & (tau1 <= high), rule.core_steps_per_xi, rule.steps_per_xi)


def step_counts(span, tau1=None, rule: StepRule = STEP_RULE):
    """The bucketed RK8 step counts of :func:`steps_for_span`, as floats (inf or nan where ``span`` is).

    Computed and compared in floating point, so a flight too long for any integer count is caught
    before a conversion to an integer could wrap around.

    Parameters
    ----------
    span : float or array_like
        ``ξ_e − ξ_s``.
    tau1 : float or array_like, optional
        The flights' launch times (see :func:`steps_for_span`).
    rule : StepRule
        The rule's constants.

    Returns
    -------
    numpy.ndarray of float
        Whole numbers, multiples of ``rule.chunk``.

    Examples
    --------
    >>> float(step_counts(1e300, 1.0)) > STEP_RULE.max_steps
    True
    """
    span = np.asarray(span, float)
    needed = np.maximum(rule.min_steps, np.ceil(steps_per_xi(tau1, rule) * span))
    with np.errstate(invalid="ignore", over="ignore"):
        quantum = rule.chunk * 2.0 ** np.maximum(0, np.floor(np.log2(needed / (rule.bucket * rule.chunk))))
        return np.ceil(needed / quantum) * quantum


def steps_for_span(span, tau1=None, rule: StepRule = STEP_RULE):
    """Return the bucketed number of RK8 steps for flights whose ξ grows by ``span``.

    Parameters
    ----------
    span : float or array_like
        ``ξ_e − ξ_s``.
    tau1 : float or array_like, optional
        The flights' launch times (broadcast with ``span``), which choose the step density
        (:func:`steps_per_xi`); when omitted, ``rule.steps_per_xi``, enough for any ``tau1``.
    rule : StepRule
        The rule's constants.

    Returns
    -------
    int or numpy.ndarray of int
        ``needed = max(min_steps, ceil(steps_per_xi(tau1) * span))`` rounded up to a multiple of
        ``chunk * 2**k``, where ``2**k`` is the largest power of two not above
        ``needed / (bucket chunk)`` (so at most ``1/bucket`` more steps than needed, and few distinct
        counts).

    Raises
    ------
    ValueError
        When a count exceeds ``rule.max_steps`` or is not finite (check with :func:`step_counts` first
        to refuse such a flight with a message of your own).

    Examples
    --------
    >>> steps_for_span(43.0, 0.5), steps_for_span(3840.0, 0.5)
    (52, 4608)
    """
    counts = step_counts(span, tau1, rule)
    if not (counts <= rule.max_steps).all():
        raise ValueError(f"a flight needs {float(np.max(counts))!r} steps, more than the rule's {rule.max_steps}")
    steps = counts.astype(np.int64)
    return int(steps) if steps.ndim == 0 else steps
