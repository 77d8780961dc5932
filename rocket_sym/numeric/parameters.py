"""λ, k, K, J, B, τ₁ and the θ̇₁ factor of a rocket, evaluated through generated NumPy code.

The formulas are :func:`rocket_sym.symbolic.formulas.parameter_formulas` ((5), (8), (17)-(19), τ₁
from (24), the factor of (25)), printed once to NumPy source by
:func:`rocket_sym.codegen.formula_modules.parameters_module` and cached on disk: a warm cache evaluates
them without importing SymPy.  The two inverse questions a designer asks are solved there in SymPy
and generated the same way: the launching speed V₁ that gives a chosen τ₁, and the thrust offset ε that gives
a chosen B.

All values are SI: λ in m, k in s⁻⁴, the θ̇₁ factor in s (θ̇₁ = factor × (dθ/dt)₁ in rad/s).

Examples
--------
>>> from importlib.resources import files
>>> from rocket_sym.numeric.rocket import load_rocket
>>> p = rocket_parameters(load_rocket(files("rocket_sym.data") / "generic.toml"))
>>> round(p.K, 3), round(p.J, 3), round(p.tau1, 2)
(0.066, 0.173, 1.49)
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

import numpy as np

from rocket_sym.codegen import manifest
from rocket_sym.codegen.formula_modules import parameters_module
from rocket_sym.errors import InputError
from rocket_sym.notation import PRIMARY_INPUTS

__all__ = ["Parameters", "rocket_parameters", "launch_speed_for_tau1", "thrust_offset_for_B",
           "generated", "PARAMETER_NAMES"]

PARAMETER_NAMES = manifest.PARAMETER_NAMES
"""The parameters, one generated function each (:data:`rocket_sym.codegen.manifest.PARAMETER_NAMES`)."""

generated = parameters_module
"""``generated()``: the generated NumPy module of the parameter formulas
(:func:`rocket_sym.codegen.formula_modules.parameters_module`)."""


@dataclass(frozen=True)
class Parameters:
    """The dimensionless parameters of one rocket and launch.

    Attributes
    ----------
    lambda_m : float
        Yaw wavelength λ (5), m.
    k_per_s4 : float
        k (8), s⁻⁴.
    K, J, B : float
        (17), (18), (19).
    tau1 : float
        Dimensionless launch time, from (24).
    thetadot_factor_s : float
        (λM/(2πT))^(1/2) of (25), s: θ̇₁ = factor × (dθ/dt)₁.
    """

    lambda_m: float
    k_per_s4: float
    K: float
    J: float
    B: float
    tau1: float
    thetadot_factor_s: float

    UNITS = {"lambda_m": "m", "k_per_s4": "s⁻⁴", "K": "", "J": "", "B": "", "tau1": "",
             "thetadot_factor_s": "s"}
    """Unit of each attribute (empty: dimensionless)."""

    LABELS = {"lambda_m": "λ (5)", "k_per_s4": "k (8)", "K": "K (17)", "J": "J (18)", "B": "B (19)",
              "tau1": "τ₁ (24)", "thetadot_factor_s": "θ̇₁ per (dθ/dt)₁ (25)"}
    """The report's notation and equation of each attribute."""

    def __repr__(self) -> str:
        return ("Parameters(" + ", ".join(f"{self.LABELS[n].split()[0]} = {getattr(self, n):.6g}"
                                          + (f" {u}" if u else "") for n, u in self.UNITS.items()) + ")")

    def _repr_markdown_(self) -> str:
        from rocket_sym.markdown import table

        return table(["parameter", "value", "unit"],
                     [[self.LABELS[n], f"{getattr(self, n):.6g}", u or "1"] for n, u in self.UNITS.items()])

    def to_dict(self) -> dict[str, float]:
        """The contract's keys: ``lambda_m, k_per_s4, K, J, B, tau1, thetadot_factor``."""
        return {"lambda_m": self.lambda_m, "k_per_s4": self.k_per_s4, "K": self.K, "J": self.J,
                "B": self.B, "tau1": self.tau1, "thetadot_factor": self.thetadot_factor_s}


def rocket_parameters(rocket) -> Parameters:
    """λ, k, K, J, B, τ₁ and the θ̇₁ factor of a :class:`~rocket_sym.numeric.rocket.Rocket`.

    Parameters
    ----------
    rocket : Rocket
        SI data, as :func:`~rocket_sym.numeric.rocket.load_rocket` returns it.

    Returns
    -------
    Parameters
    """
    module = generated()
    values = {name: np.float64(v) for name, v in rocket.symbol_values().items()}
    with np.errstate(all="ignore"):  # overflow gives inf (refused below, naming the fields), not an error
        got = {name: float(getattr(module, name)(**values)) for name in PARAMETER_NAMES}
    for name in PARAMETER_NAMES:
        _check(name, got[name], rocket, module)
    return Parameters(got["lambda_"], got["k"], got["K"], got["J"], got["B"], got["tau1"],
                      got["thetadot_factor"])


_SHOWN = {"lambda_": "λ", "k": "k", "thetadot_factor": "the θ̇₁ factor"}
_POSITIVE = {"lambda_", "k", "tau1", "thetadot_factor"}


def _origin(name: str, value: float, rocket, module) -> str:
    """``"from rocket.mass = '18.5 lb', ..."``: the fields in the formula, the most influential first.

    The fields are the symbols the generated formula's text names; the influence of each is the size of
    its contribution to log|value| (its power times log10 of its SI value, the power measured on the
    formula itself), so the field that made a value absurd comes first.
    """
    symbols = set(re.findall(r"[A-Za-z_][A-Za-z_0-9]*", module.FORMULA_TEXT[name])) & set(PRIMARY_INPUTS)
    values = rocket.symbol_values()
    weight = {}
    with np.errstate(all="ignore"):
        base = abs(float(getattr(module, name)(**{k: np.float64(v) for k, v in values.items()})))
        for symbol in symbols:
            x = values[symbol]
            bumped = {k: np.float64(v * (2.0 if k == symbol else 1.0)) for k, v in values.items()}
            ratio = abs(float(getattr(module, name)(**bumped))) / base if base and math.isfinite(base) else 1.0
            power = math.log2(ratio) if ratio > 0 and math.isfinite(ratio) else 1.0
            weight[symbol] = abs(power * math.log10(abs(x))) if x else 0.0
    fields = rocket.symbol_fields()
    shown = []
    for symbol in sorted(symbols, key=lambda s: -weight[s]):
        for field in fields[symbol]:
            shown.append(f"{field} = {rocket.given.get(field, f'{values[symbol]:.6g}')!r}")
    return "from " + ", ".join(shown)


def _check(name: str, value: float, rocket, module) -> None:
    """Refuse a parameter the rest of rocket-sym cannot use, naming the rocket fields behind it."""
    from rocket_sym.numeric import api

    label = _SHOWN.get(name, name)
    if not math.isfinite(value) or (name in _POSITIVE and not value > 0):
        raise InputError(f"{label} = {value:.6g} {_origin(name, value, rocket, module)}: the rocket's data "
                         f"give no finite positive {label}; check the fields' values and units")
    if name in ("K", "J", "B", "tau1"):
        case = dict(K=0.0, J=0.0, B=0.0, tau1=1.0)
        case[name] = value
        try:
            api.validate(**case)
        except InputError as err:
            raise InputError(f"{name} = {value:.6g} {_origin(name, value, rocket, module)}: {err}") from None


def launch_speed_for_tau1(rocket, tau1: float) -> float:
    """The launching speed V₁ (m/s) that gives ``tau1``, the rest of the rocket unchanged.

    Parameters
    ----------
    rocket : Rocket
    tau1 : float
        Wanted τ₁ (> 0).

    Returns
    -------
    float
        V₁ in m/s.
    """
    if not tau1 > 0:
        raise InputError(f"tau1 must be > 0, got {tau1!r}")
    values = rocket.symbol_values()
    values.pop("V_1")
    return float(generated().V_1_for_tau1(tau1=tau1, **values))


def thrust_offset_for_B(rocket, B: float) -> float:
    """The thrust offset ε (moment arm / L) that gives ``B``, the rest of the rocket unchanged.

    Parameters
    ----------
    rocket : Rocket
    B : float
        Wanted thrust bias parameter.

    Returns
    -------
    float
        ε.
    """
    values = rocket.symbol_values()
    values.pop("epsilon")
    return float(generated().epsilon_for_B(B=B, **values))
