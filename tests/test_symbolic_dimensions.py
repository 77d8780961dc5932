"""The dimension checker (rocket_sym.symbolic.dimensions): it proves the derivation homogeneous and
refuses wrong equations with messages that name the offending terms."""

from __future__ import annotations

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st
from sympy.physics.units import length, mass, time

from rocket_sym.symbolic.dimensions import (
    DimensionError,
    check_equation,
    defined_dimensions,
    dimension_name,
    dimension_of,
    same_dimension,
)
from rocket_sym.symbolic.model import derive_all
from rocket_sym.symbolic.parameters import parameter_definitions
from rocket_sym.symbolic.quantities import DIMENSIONLESS, QUANTITIES, S, t, tau, theta_t, theta_tau, y_t


def test_every_derived_equation_is_homogeneous():
    derived = derive_all()
    assert len(derived) >= 36
    for key, d in derived.items():
        result = check_equation(d.equation)
        assert result.consistent, f"({key}) {d.title}: {result.message}"


@pytest.mark.parametrize("name, expected", [
    ("K", "1"), ("J", "1"), ("B", "1"), ("tau", "1"), ("tau1", "1"), ("x'", "1"), ("y'", "1"),
    ("k", "time**-4"), ("lambda", "length"),
])
def test_parameter_dimensions_computed_from_definitions(name, expected):
    entry = defined_dimensions()[name]
    assert dimension_name(entry.computed) == expected
    assert entry.agrees, f"{name}: computed {entry.computed} but declared {entry.declared}"


def test_defined_dimensions_are_computed_not_declared():
    # The entry is the dimension of the defining expression: recomputing it from the expression
    # with K's declaration deliberately wrong does not change the answer.
    definitions = parameter_definitions()
    assert definitions["K"].free_symbols.isdisjoint({S.K})
    wrong = {S.K: length}
    assert same_dimension(dimension_of(definitions["K"], symbols=wrong), DIMENSIONLESS)
    assert dimension_name(dimension_of(derive_all()["8"].equation.rhs)) == "time**-4"


def test_refuses_V_where_V_squared_belongs_in_2():
    eq2 = derive_all()["2"].equation
    wrong = sp.Eq(eq2.lhs, eq2.rhs.xreplace({S.V**2: S.V}))  # only the V² node, not 1/V
    assert wrong != eq2
    result = check_equation(wrong)
    assert not result.consistent
    # The message names the two incompatible terms and their dimensions.
    assert "T*theta(t)" in result.message
    assert "mass*length*time**-2" in result.message
    assert "mass*time**-1" in result.message
    with pytest.raises(DimensionError) as err:
        dimension_of(wrong.rhs)
    assert len(err.value.terms) >= 2


def test_cancelling_terms_are_still_checked():
    # length - length would substitute to 0; the checker must look at each term.
    assert same_dimension(dimension_of(S.L - S.D), length)
    with pytest.raises(DimensionError, match="L has length"):
        dimension_of(S.L - S.L * S.V / S.V_1 + S.T)


def test_derivatives_use_the_variable_dimension():
    assert dimension_name(dimension_of(sp.Derivative(y_t, (t, 2)))) == "length*time**-2"
    assert dimension_name(dimension_of(sp.Derivative(theta_tau, tau))) == "1"
    assert dimension_name(dimension_of(sp.Derivative(S.M * y_t, t))) == "mass*length*time**-1"


@pytest.mark.parametrize("function", [sp.exp, sp.log, sp.sin, sp.cos, sp.atan])
def test_function_arguments_must_be_dimensionless(function):
    assert same_dimension(dimension_of(function(S.V_1 * S.t_1 / S.L)), DIMENSIONLESS)
    with pytest.raises(DimensionError, match="must be dimensionless"):
        dimension_of(function(S.L))


def test_exponents_and_matrices():
    with pytest.raises(DimensionError, match="exponent"):
        dimension_of(S.K ** S.L)
    with pytest.raises(DimensionError, match="symbolic exponent"):
        dimension_of(S.L ** S.K)
    good = sp.Eq(sp.Matrix([S.L, S.V]), sp.Matrix([S.D, S.V_1]))
    bad = sp.Eq(sp.Matrix([S.L, S.V]), sp.Matrix([S.D, S.T]))
    assert check_equation(good).consistent
    result = check_equation(bad)
    assert not result.consistent and "right side T" in result.message


def test_zero_fits_any_dimension_and_unknown_symbols_are_refused():
    assert check_equation(sp.Eq(S.I * sp.Derivative(theta_t, (t, 2)), 0)).consistent
    with pytest.raises(DimensionError, match="no dimension declared"):
        dimension_of(sp.Symbol("undeclared") * S.L)


def test_sum_of_matching_dimensions_reports_dimension_text():
    assert dimension_name(mass * length**2 / time**2) == "mass*length**2*time**-2"
    assert dimension_name(length ** sp.Rational(1, 2)) == "length**(1/2)"
    assert dimension_name(DIMENSIONLESS) == "1"


# --- independent check: randomised base units --------------------------------------------------

def _scale(dimension, scales):
    from sympy.physics.units.systems.si import dimsys_SI

    factor = sp.Integer(1)
    for base, exponent in dimsys_SI.get_dimensional_dependencies(dimension).items():
        factor *= scales[str(base.name)] ** exponent
    return factor


_VALUES = st.floats(min_value=0.2, max_value=5.0, allow_nan=False)


@settings(max_examples=25, deadline=None)
@given(m=_VALUES, l=_VALUES, s=_VALUES)
def test_parameters_invariant_under_change_of_base_units(m, l, s):
    """K, J, B, τ₁ do not change when mass, length and time units change; λ scales as a length, k as
    time**-4.  This checks the dimension checker's verdicts by evaluation, independently of it."""
    scales = {"mass": sp.Float(m), "length": sp.Float(l), "time": sp.Float(s)}
    definitions = parameter_definitions()
    symbols = set().union(*(e.free_symbols for e in definitions.values()))
    base_values = {sym: sp.Float(1.0 + 0.37 * i) for i, sym in enumerate(sorted(symbols, key=str))}
    scaled_values = {sym: v * _scale(QUANTITIES[str(sym)].dimension, scales) for sym, v in base_values.items()}
    expected_scaling = {"K": 1, "J": 1, "B": 1, "tau1": 1, "lambda_": scales["length"], "k": scales["time"] ** -4}
    for name, factor in expected_scaling.items():
        before = definitions[name].subs(base_values)
        after = definitions[name].subs(scaled_values)
        assert float(after) == pytest.approx(float(before * factor), rel=1e-10), name
        computed = defined_dimensions()["lambda" if name == "lambda_" else name].computed
        assert float(_scale(computed, scales)) == pytest.approx(float(factor), rel=1e-12), name
