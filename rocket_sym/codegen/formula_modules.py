"""The generated NumPy modules of the derived formulas the numeric side evaluates (cached on disk).

One module per entry of :data:`rocket_sym.codegen.manifest.RECIPES` (``parameters``, ``dispersion``,
``burnout``, ``rocket_options``, ``empirical``, ``fuller``), printed through :func:`rocket_sym.codegen.numpy_module.cached_numpy_module`
from the records its recipe derives: each function of the manifest (:data:`~rocket_sym.codegen.manifest.FUNCTIONS`)
under its name, with its argument order.  A warm cache loads them without importing SymPy or the symbolic
model.

Examples
--------
>>> sorted(n for n in ("K", "V_1_for_tau1") if hasattr(parameters_module(), n))
['K', 'V_1_for_tau1']
"""

from __future__ import annotations

from rocket_sym.codegen import manifest
from rocket_sym.codegen.models import resolve
from rocket_sym.codegen.numpy_module import Formula, cached_numpy_module

__all__ = ["parameters_module", "dispersion_module", "burnout_module", "rocket_options_module", "empirical_module", "fuller_module",
           "formulas_of"]


def formulas_of(module: str) -> list[Formula]:
    """The formulas of one generated module: the manifest's functions, from its recipe's records.

    Parameters
    ----------
    module : str
        A key of :data:`rocket_sym.codegen.manifest.RECIPES`; its recipe is imported (with SymPy) and
        its records derived.

    Returns
    -------
    list of Formula
        In the manifest's order, each with its manifest name and argument order.

    Raises
    ------
    RuntimeError
        When the recipe's records and the manifest's functions are not the same set.
    """
    from rocket_sym.symbolic.quantities import QUANTITIES

    records = {r.name: r for r in resolve(manifest.RECIPES[module])()}
    wanted = manifest.entries(module)
    if set(records) != {e.record for e in wanted}:
        raise RuntimeError(f"the {module} formulas and the manifest are out of step: derived "
                           f"{sorted(set(records) - {e.record for e in wanted})} not in the manifest, manifest "
                           f"{sorted({e.record for e in wanted} - set(records))} not derived")
    out = []
    for entry in wanted:
        r = records[entry.record]
        symbols = {**{s.name: s for s in r.expression.free_symbols}, **{str(a): a for a in r.arguments}}
        order = manifest.argument_order(entry, [str(a) for a in r.arguments], [s.name for s in r.expression.free_symbols],
                                        tuple(QUANTITIES))
        out.append(Formula(entry.name, tuple(symbols[n] for n in order), r.expression, r.doc, r.text))
    return out


_LOADED: dict = {}
"""The modules this process has loaded, by (module, cache directory): each was verified when read, and a lookup
through the disk cache re-hashes the model's sources (0.4 ms to 40 ms), more than most of their calls compute."""


def _module(module: str):
    from rocket_sym.codegen.cache import cache_dir

    key = (module, str(cache_dir()))
    if key not in _LOADED:
        _LOADED[key] = cached_numpy_module(module, lambda: formulas_of(module), extra_files=_sources(module),
                                           expected=[f.name for f in manifest.entries(module)])
    return _LOADED[key]


def _sources(module: str) -> list:
    """This file (and so the manifest) and the recipe's module: an edit to a derivation they import (read as
    text, :func:`~rocket_sym.codegen.imports.import_closure`) regenerates the module."""
    from rocket_sym.codegen.imports import module_file

    return [module_file(__name__), module_file(manifest.RECIPES[module].split(":")[0])]


def parameters_module():
    """The generated NumPy module of the parameter formulas.

    Returns
    -------
    types.ModuleType
        Functions ``lambda_``, ``k``, ``K``, ``J``, ``B``, ``tau1``, ``thetadot_factor`` of the
        arguments :data:`rocket_sym.notation.PRIMARY_INPUTS` (SI), and ``V_1_for_tau1`` (``tau1`` in
        place of ``V_1``), ``epsilon_for_B`` (``B`` in place of ``epsilon``).
    """
    return _module("parameters")


def dispersion_module():
    """The generated NumPy module of the dispersion formulas.

    Returns
    -------
    types.ModuleType
        One function per id of :data:`rocket_sym.symbolic.dispersion.DISPERSION_ORDER` (named by
        :func:`rocket_sym.codegen.names.function_name`), plus ``e_V(tau1, y_over_x, dy_over_x_dtau1)``,
        ``angle_of_attack(theta, ydot, tau)``, ``time_of_tau(tau, k)`` and the windowed flows' functions
        (``cross_flow_w_hat`` ... ``e_V_window``); keyword arguments named after the report's symbols (SI,
        angles in radians, results in mils where the formula gives mils).
    """
    return _module("dispersion")


def burnout_module():
    """The generated NumPy module of :func:`rocket_sym.symbolic.formulas.burnout_formulas` (one function per id).

    Returns
    -------
    types.ModuleType
        ``burnout_tau``, ``burnout_distance``, ``burnout_speed``, ``burnt_mass_fraction``, ``flight_path_angle``,
        and ``tau_of_distance`` (τ at x − x₁ = ℓ, of (20)).
    """
    return _module("burnout")


def rocket_options_module():
    """The generated NumPy module of :func:`rocket_sym.symbolic.formulas.rocket_option_formulas`.

    Returns
    -------
    types.ModuleType
        ``epsilon_from_misalignment(L, delta_T, l_N)``, ``C_M_alpha_from_margin(C_N_alpha, h_s)`` (arguments
        in the order of :data:`rocket_sym.codegen.manifest.FUNCTIONS`).
    """
    return _module("rocket_options")


def empirical_module():
    """The generated NumPy module of :func:`rocket_sym.symbolic.formulas.empirical_formulas`.

    Returns
    -------
    types.ModuleType
        ``empirical_form(K, tau1, p0, p1, p2, r0, r1, r2)``, and its plain-text template in
        ``FORMULA_TEXT["empirical_form"]``.
    """
    return _module("empirical")


def fuller_module():
    """The generated NumPy module of :func:`rocket_sym.symbolic.formulas.fuller_formulas`: the fuller model's inputs.

    Returns
    -------
    types.ModuleType
        :func:`rocket_sym.symbolic.atmosphere.atmosphere_formulas` (``isa_temperature(h_alt)``,
        ``isa_density(h_alt)``, ``isa_altitude(rho_a)``, the stratosphere's two, ``speed_of_sound(T_air)``;
        SI) and :func:`rocket_sym.symbolic.full.mach_table_formulas` (``mach_segment_intercept``,
        ``mach_segment_slope`` of ``C_k, C_k1, Ma_k, Ma_k1``).
    """
    return _module("fuller")
