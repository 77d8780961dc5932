"""The registered models: one explicit entry per model, its system imported only when generating.

Each entry of :data:`MODELS` names a zero-argument factory returning the model's
:class:`~rocket_sym.symbolic.system.FirstOrderSystem`, as ``"module:function"`` (or as a function that
imports its model when called): it is imported (with SymPy) only when the cache misses, so a run that
finds its generated functions on disk imports neither SymPy nor the symbolic model.  The factory's
source file enters the model's cache key (:func:`source_files`) when it lies outside ``symbolic/``
and ``codegen/``, whose files enter every key.  The generator (:mod:`rocket_sym.codegen.flight`,
:mod:`rocket_sym.codegen.kernels`) serves every entry the same way; ``docs/architecture.md`` says how
to add one.

Examples
--------
>>> sorted(MODELS)
['full', 'planar', 'rolling', 'window']
>>> model_system("planar").state_names
('y', 'ydot', 'theta', 'thetadot')
"""

from __future__ import annotations

import importlib
import importlib.util
import inspect
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import NamedTuple

from rocket_sym.codegen.scheme import CHUNK, STEP_RULE, StepRule
from rocket_sym.errors import InputError
from rocket_sym.notation import CASE_INPUTS

__all__ = ["Bound", "Model", "MODELS", "model", "model_system", "resolve", "source_files"]


@dataclass(frozen=True)
class Model:
    """One registered model.

    Parameters
    ----------
    system : str or callable
        ``"module:function"``, or the function itself: the zero-argument factory of the model's
        ``FirstOrderSystem`` (a function should import SymPy and its model only when called).
    steps : rocket_sym.codegen.scheme.StepRule
        The step-count rule its flights are integrated with.
    bounds : mapping of str to Bound
        Accepted ranges of parameters (names of the system's parameters); others: any finite value.
    readouts : mapping of str to str
        Model-specific compiled kinds besides the generic ``advance`` and ``span``: kind ->
        ``"module:builder"``, ``builder(functions, n_steps, name) -> casadi.Function``.
    extra_span : str or None
        For a model with a motion faster than the yaw that the step rule cannot see (a roll rate held in a
        state): ``"module:function"``, ``function(values) -> numpy.ndarray``, where ``values`` maps every
        parameter and state name and ``tau_start``, ``distance`` to 1-D float arrays (NumPy only, no
        SymPy); the result, >= 0 per flight, is added to the span ξ_e − ξ_s the rule is applied to.
        ``None``: the span alone.
    """

    system: str | Callable
    steps: StepRule
    bounds: Mapping[str, Bound]
    readouts: Mapping[str, str]
    extra_span: str | None = None


class Bound(NamedTuple):
    """The accepted closed range of one parameter and why (shown in the message refusing a value).

    Parameters
    ----------
    low, high : float
        Smallest and largest value accepted.
    why_low, why_high : str
        Why values below ``low`` and above ``high`` are refused.
    """

    low: float
    high: float
    why_low: str
    why_high: str


MODELS: dict[str, Model] = {
    "planar": Model(
        system="rocket_sym.symbolic.dimensionless:first_order_system",
        steps=STEP_RULE,
        # K and J (rocket_sym.notation): above 2 the fixed step count's 1e-9 is not established (measured
        # against solve_ivp, tau1 0.1 to 10, the three disturbance cases): at K = 5 errors reach 5e-9, near
        # K = 12 the explicit scheme goes unstable; J = 5 gives 1.3e-8 at tau1 = 0.3.  Below 0 the motion
        # grows without bound: outside the model.
        bounds={c.name: Bound(c.low, c.high, c.why_low, c.why_high) for c in CASE_INPUTS
                if c.name in ("K", "J", "B") and c.low is not None},
        readouts={
            "drift_ratio": "rocket_sym.codegen.planar:drift_ratio_function",
            "sensitivities": "rocket_sym.codegen.planar:sensitivity_function",
        },
    ),
    "rolling": Model(
        system="rocket_sym.symbolic.rolling:rolling_system",
        steps=STEP_RULE,
        bounds={
            "K": Bound(0.0, 2.0, "K of (17) is proportional to the lift slope C_Nα > 0",
                       "beyond it the integrator's accuracy is not established"),
            "J": Bound(0.0, 2.0, "J of (18) is proportional to μ r_e² >= 0",
                       "beyond it the integrator's accuracy is not established"),
            "sigma": Bound(0.0, 2.0, "σ = I_x/I of an inertia ellipsoid is >= 0",
                           "σ = I_x/I <= 2 for any rigid body of revolution (a thin disk)"),
        },
        readouts={},
        extra_span="rocket_sym.codegen.rolling:roll_span",
    ),
    # The fuller planar model, one piece between thrust breakpoints at a time, its time scaled by a yaw
    # frequency bound (x = τ): 4 steps per radian of phase at most one radian per unit of τ, for any τ;
    # bucket 1: step counts are powers of two (few compiled libraries, at most twice the steps needed).
    "full": Model(
        system="rocket_sym.symbolic.full:generator_system",
        steps=StepRule(steps_per_xi=4 / 3, core_steps_per_xi=4 / 3, core_tau1=(0.0, 0.0), min_steps=16,
                       max_steps=2**20, bucket=1, chunk=CHUNK),
        bounds={},
        readouts={},
    ),
    # The planar model with a lateral air velocity ŵ (cross flow, gust) as a fourth parameter
    # (rocket_sym/symbolic/forcing.py); flown through the window only, the planar model after it.  Its
    # right-hand side is the planar one plus Kτŵ and −τŵ, so the planar step rule and bounds hold.
    "window": Model(
        system="rocket_sym.symbolic.forcing:window_system",
        steps=STEP_RULE,
        bounds={c.name: Bound(c.low, c.high, c.why_low, c.why_high) for c in CASE_INPUTS
                if c.name in ("K", "J", "B") and c.low is not None},
        readouts={},
    ),
}
"""Model name -> registration.  A new model is one entry here and one module in ``symbolic/``."""


def resolve(reference: str):
    """Import ``"module:attribute"`` and return the attribute.

    Parameters
    ----------
    reference : str
        Module path and attribute name, separated by a colon.

    Returns
    -------
    object
        The attribute.

    Examples
    --------
    >>> resolve("rocket_sym.codegen.scheme:CHUNK")
    4
    """
    module, _, attribute = reference.partition(":")
    return getattr(importlib.import_module(module), attribute)


def model(name: str) -> Model:
    """The registration of model ``name``, refused with an :class:`InputError` when there is none.

    Parameters
    ----------
    name : str
        A key of :data:`MODELS`, e.g. ``"planar"`` (the report's model (20)-(22)) or ``"full"`` (the fuller
        planar model).

    Returns
    -------
    Model
        The entry of :data:`MODELS` itself (the same frozen record on every call).

    Raises
    ------
    InputError
        For a name that is not registered (the message lists the registered ones).

    Examples
    --------
    >>> model("planar").steps.chunk
    4
    """
    try:
        return MODELS[name]
    except (KeyError, TypeError):
        raise InputError(f"model must be one of {', '.join(sorted(MODELS))}, got {name!r}") from None


def model_system(name: str):
    """Build model ``name``'s first-order system (imports SymPy and the symbolic model).

    Parameters
    ----------
    name : str
        The registration whose factory is imported and called.

    Returns
    -------
    rocket_sym.symbolic.system.FirstOrderSystem
        Its ``name`` equals the registration's.

    Examples
    --------
    >>> model_system("planar").parameter_names
    ('K', 'J', 'B')
    """
    factory = model(name).system
    system = (resolve(factory) if isinstance(factory, str) else factory)()
    if system.name != name:
        raise ValueError(f"the factory registered as {name!r} returned the system {system.name!r}")
    unknown = set(model(name).bounds) - set(system.parameter_names)
    if unknown:
        raise ValueError(f"model {name}: bounds for {sorted(unknown)}, which are not parameters")
    return system




def source_files(name: str) -> list[Path]:
    """Source files of model ``name``'s factory and read-outs (the roots of its cache key's import closure).

    Parameters
    ----------
    name : str
        The registration (its ``system`` and ``readouts`` references are read, not imported, when they
        lie in a module: a module's location is found without importing it).

    Returns
    -------
    list of pathlib.Path
        One per reference (a module referenced twice appears twice).

    Examples
    --------
    >>> [p.name for p in source_files("planar")]
    ['dimensionless.py', 'planar.py', 'planar.py']
    """
    entry = model(name)
    files = []
    for reference in (entry.system, *entry.readouts.values(), *filter(None, [entry.extra_span])):
        if isinstance(reference, str):
            module = reference.partition(":")[0]
            if module.startswith("rocket_sym."):
                from rocket_sym.codegen.imports import module_file

                origin = module_file(module)
            else:
                spec = importlib.util.find_spec(module)
                origin = spec.origin if spec is not None else None
        else:
            origin = inspect.getsourcefile(reference)
        if origin is None or not Path(origin).is_file():
            raise ValueError(f"model {name}: the source of {reference!r} is not a file, so a change to it "
                             "could not renew the cache; register a function defined in a module")
        files.append(Path(origin))
    return files
