"""The notation table: every rocket field's pint dimension is its SymPy quantity's; the case inputs are
the quantities they name, in the order of every generated function."""

import pytest
import sympy as sp

from rocket_sym.codegen.planar import CASE_INPUTS as GENERATED_ORDER
from rocket_sym.notation import CASE, CASE_INPUTS, FIELD_TABLES
from rocket_sym.numeric.rocket import unit_registry
from rocket_sym.symbolic.dimensions import dimension_name
from rocket_sym.symbolic.quantities import QUANTITIES
from sympy.physics.units.systems.si import dimsys_SI

FIELDS = [(table, f) for table, fields in FIELD_TABLES.items() for f in fields]
PINT_BASE = {"[mass]": "mass", "[length]": "length", "[time]": "time", "[temperature]": "temperature"}


def _pint(dimension: str) -> dict:
    return dict(unit_registry().get_dimensionality(dimension)) if dimension else {}


def _sympy_dimension(name):
    deps = dimsys_SI.get_dimensional_dependencies(QUANTITIES[name].dimension)
    return {str(k.name): sp.nsimplify(v) for k, v in deps.items() if v != 0}


@pytest.mark.parametrize("table, field", FIELDS, ids=[f"{t}.{f.key}" for t, f in FIELDS])
def test_rocket_field_pint_dimension_is_its_sympy_quantitys(table, field):
    assert field.quantity in QUANTITIES, f"{table}.{field.key}: no quantity {field.quantity}"
    pint_dims = _pint(field.dimension)
    as_sympy = {PINT_BASE[k]: sp.Rational(v) for k, v in pint_dims.items()}
    assert as_sympy == _sympy_dimension(field.quantity), (
        f"{table}.{field.key}: pint {field.dimension!r}, SymPy {dimension_name(QUANTITIES[field.quantity].dimension)}")
    assert field.symbol == QUANTITIES[field.quantity].notation, f"{table}.{field.key}"


def test_si_unit_has_the_field_dimension_up_to_angles():
    registry = unit_registry()
    for table, field in FIELDS:
        unit = registry.Quantity(1, field.si_unit or "dimensionless")
        dims = {k: v for k, v in unit.dimensionality.items() if k != "[angle]"} if "rad" in field.si_unit else dict(unit.dimensionality)
        assert dims == _pint(field.dimension), f"{table}.{field.key}"


def test_case_inputs_are_dimensionless_quantities_in_the_generated_order():
    assert tuple(c.name for c in CASE_INPUTS) == GENERATED_ORDER
    for c in CASE_INPUTS:
        assert QUANTITIES[c.quantity].is_dimensionless, c.name


def test_bounds_read_by_the_api_are_the_table_s():
    from rocket_sym import drift_ratio
    from rocket_sym.errors import InputError

    k = CASE["K"]
    with pytest.raises(InputError, match=f"K must be <= {k.high:g}"):
        drift_ratio(K=k.high * 1.01, J=0.0, B=0.0, tau1=1.0)
    assert drift_ratio(K=k.high, J=0.0, B=0.0, tau1=1.0) == drift_ratio(K=k.high, J=0.0, B=0.0, tau1=1.0)


def test_unit_cases_are_the_derived_initial_condition_sets():
    from rocket_sym.notation import UNIT_CASES
    from rocket_sym.symbolic.initial import initial_condition_sets

    derived = initial_condition_sets()
    assert [c.equation for c in UNIT_CASES.values()] == list(derived)
    for case in UNIT_CASES.values():
        state = derived[case.equation]
        assert state["y"] == state["ydot"] == 0  # the report's axes
        assert (case.inputs["theta1"], case.inputs["thetadot1"]) == (state["theta"], state["thetadot"])
        assert case.inputs["B"] == (1.0 if case.equation == "off_axis_thrust" else 0.0)  # superposition needs B = 0
