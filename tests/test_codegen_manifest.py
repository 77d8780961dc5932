"""The manifest of generated functions (rocket_sym.codegen.manifest) is what every backend generates.

NumPy: each generated module defines exactly the manifest's functions of that module, each with the
manifest's argument order.  C: the ``parameters`` and ``dispersion`` targets emit exactly the manifest's
C functions, with the NumPy order restricted to the symbols the formula contains.  CasADi: every model's
kernels are the manifest's, with inputs and outputs in its order.  And the symbolic recipes derive exactly
the records the manifest names: a record missing from it, or one it names that is not derived, is refused.
"""

import inspect

import pytest

from rocket_sym.codegen import formula_modules, manifest
from rocket_sym.codegen.c_dispersion import emit as emit_dispersion
from rocket_sym.codegen.c_parameters import emit as emit_parameters
from rocket_sym.codegen.c_target import CContext
from rocket_sym.codegen.kernels import generated
from rocket_sym.codegen.models import MODELS, model_system

MODULES = {"parameters": formula_modules.parameters_module, "dispersion": formula_modules.dispersion_module,
           "burnout": formula_modules.burnout_module, "rocket_options": formula_modules.rocket_options_module,
           "empirical": formula_modules.empirical_module, "fuller": formula_modules.fuller_module}


def _functions(module):
    return {n: f for n, f in vars(module).items() if inspect.isfunction(f)}


def test_every_recipe_has_its_module():
    assert set(MODULES) == set(manifest.RECIPES)
    assert {f.module for f in manifest.FUNCTIONS} == set(manifest.RECIPES)
    assert len({(f.module, f.name) for f in manifest.FUNCTIONS}) == len(manifest.FUNCTIONS)


@pytest.mark.parametrize("name", sorted(MODULES))
def test_numpy_modules_define_exactly_the_manifest_functions_in_its_order(name):
    module = MODULES[name]()
    functions = _functions(module)
    assert tuple(functions) == tuple(f.name for f in manifest.entries(name))
    for formula in formula_modules.formulas_of(name):
        assert tuple(inspect.signature(functions[formula.name]).parameters) == tuple(str(a) for a in formula.args)
        assert {s.name for s in formula.expr.free_symbols} <= {str(a) for a in formula.args}


def test_argument_orders_are_the_declared_ones():
    assert {f.arguments for f in manifest.FUNCTIONS} <= set(manifest.ARGUMENT_ORDERS)
    from rocket_sym.notation import PRIMARY_INPUTS

    signature = inspect.signature(formula_modules.parameters_module().K)
    assert tuple(signature.parameters) == PRIMARY_INPUTS
    assert tuple(inspect.signature(formula_modules.dispersion_module().eq31).parameters) == ("y_over_x", "Delta_alpha_A")


@pytest.mark.parametrize("target, emit", [("parameters", emit_parameters), ("dispersion", emit_dispersion)])
def test_c_targets_emit_exactly_the_manifest_functions_in_the_numpy_order(target, emit):
    code = emit(CContext("mf_", "0" * 64, "0"))
    entries = manifest.entries(c_target=target)
    assert [r.name for r in code.routines] == [f.c.name for f in entries]
    numpy = {f.name: f for f in [*formula_modules.formulas_of("parameters"), *formula_modules.formulas_of("dispersion")]}
    for routine, entry in zip(code.routines, entries):
        order = [str(a) for a in numpy[entry.name].args]
        c_arguments = [a.name for a in routine.arguments]
        assert c_arguments == [n for n in order if n in c_arguments], entry.name


def test_parameter_names_are_the_symbolic_definitions():
    from rocket_sym.symbolic.parameters import parameter_definitions

    assert manifest.PARAMETER_NAMES == tuple(parameter_definitions())


@pytest.mark.parametrize("model", sorted(MODELS))
def test_every_model_has_the_manifest_kernels_in_its_order(model):
    functions = generated(model)
    system = model_system(model)
    parameters, states = [s.name for s in system.parameters], [s.name for s in system.states]
    assert tuple(functions) == manifest.KERNEL_NAMES
    for kernel in manifest.KERNELS:
        f = functions[kernel.name]
        assert tuple(f.name_in()) == manifest.expand(kernel.inputs, parameters, states)
        assert tuple(f.name_out()) == manifest.expand(kernel.outputs, parameters, states)


def test_a_derived_record_the_manifest_lacks_is_refused(monkeypatch):
    monkeypatch.setattr(manifest, "FUNCTIONS", tuple(f for f in manifest.FUNCTIONS if f.name != "gust_w_hat"))
    with pytest.raises(RuntimeError, match=r"out of step: derived \['gust_w_hat'\] not in the manifest"):
        formula_modules.formulas_of("dispersion")


def test_a_manifest_function_not_derived_is_refused(monkeypatch):
    extra = manifest.Generated("eq99", "dispersion", "99", "declared")
    monkeypatch.setattr(manifest, "FUNCTIONS", (*manifest.FUNCTIONS, extra))
    with pytest.raises(RuntimeError, match=r"manifest \['99'\] not derived"):
        formula_modules.formulas_of("dispersion")


def test_an_argument_outside_a_stated_order_is_refused():
    entry = manifest.Generated("f", "dispersion", "f", "stated")
    with pytest.raises(ValueError, match=r"\['z'\] are not among its arguments"):
        manifest.argument_order(entry, ("x", "y"), {"x", "z"}, ())
    with pytest.raises(ValueError, match="is not one of"):
        manifest.argument_order(manifest.Generated("f", "dispersion", "f", "sorted"), (), {"x"}, ())
