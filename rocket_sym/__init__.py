"""rocket-sym: NOL Ballistics Research Report 103 (1965) as living, checked, executable mathematics.

The public API, loaded lazily (``import rocket_sym`` imports neither SymPy nor CasADi; each name brings in
what it needs when first used):

Trajectories of equations (20)-(22), dimensionless, NumPy broadcasting throughout
    drift_ratio(K, J, B, tau1, theta1=0, thetadot1=0, length=36) -> y/(x - x1)
    trajectory(K, J, B, tau1, ...) -> Trajectory (plot(), records(), to_dict(); θ̇, ẏ, α)
    sensitivities(K, J, B, tau1, ...) -> d(y/x)/d tau1, dK, dJ, dB
A physical rocket (units checked by pint)
    load_rocket(path) -> Rocket, rocket_from_dict(data) -> Rocket
    rocket_parameters(rocket) -> Parameters (λ, k, K, J, B, τ₁)
    assess(rocket) -> Assessment (each error source in mils, with warnings)
The report
    derive(equation=None) -> the equations rebuilt by SymPy, with their steps
    tables(length=36) -> Tables 1-24, computed beside the printed values
Errors
    InputError: bad input, the message names the field and what was expected

Examples
--------
>>> import rocket_sym
>>> round(float(rocket_sym.drift_ratio(K=0.05, J=0.0, B=0.0, tau1=1.0, theta1=1.0)), 3)
0.332
"""

from __future__ import annotations

from rocket_sym.lazy import lazy_attributes

__version__ = "0.1.0"

_LAZY = {
    "drift_ratio": "rocket_sym.numeric.api",
    "trajectory": "rocket_sym.numeric.api",
    "sensitivities": "rocket_sym.numeric.api",
    "Trajectory": "rocket_sym.numeric.api",
    "load_rocket": "rocket_sym.numeric.rocket",
    "rolling_drift": "rocket_sym.numeric.rolling",
    "rolling_trajectory": "rocket_sym.numeric.rolling",
    "full_trajectory": "rocket_sym.numeric.full_rocket",
    "validate": "rocket_sym.numeric.validation",
    "rocket_from_dict": "rocket_sym.numeric.rocket",
    "rocket_parameters": "rocket_sym.numeric.parameters",
    "assess": "rocket_sym.numeric.assessment",
    "derive": "rocket_sym.symbolic.equations",
    "tables": "rocket_sym.report.results",
    "InputError": "rocket_sym.errors",
}
"""Public name -> module defining it, imported on first use."""

__all__ = sorted(_LAZY)

__getattr__, __dir__ = lazy_attributes(__name__, _LAZY, globals())
