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

from dataclasses import dataclass

from rocket_sym.codegen.formula_modules import parameters_module
from rocket_sym.errors import InputError

__all__ = ["Parameters", "rocket_parameters", "launch_speed_for_tau1", "thrust_offset_for_B",
           "generated", "PARAMETER_NAMES"]

PARAMETER_NAMES = ("lambda_", "k", "K", "J", "B", "tau1", "thetadot_factor")
"""The parameters, one generated function each (:data:`rocket_sym.symbolic.formulas.PARAMETER_NAMES`)."""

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
    values = rocket.symbol_values()
    got = {name: float(getattr(module, name)(**values)) for name in PARAMETER_NAMES}
    return Parameters(got["lambda_"], got["k"], got["K"], got["J"], got["B"], got["tau1"],
                      got["thetadot_factor"])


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
