"""The fuller planar equations (rocket_sym.symbolic.full): units, the linear limit, the generated systems."""

import sympy as sp

from rocket_sym.symbolic import full
from rocket_sym.symbolic.motion import derive_motion
from rocket_sym.symbolic.quantities import S


def test_every_fuller_equation_is_dimensionally_homogeneous():
    checks = full.check_units()
    assert set(checks) == set(full.derive_full())
    bad = {k: c.message for k, c in checks.items() if not c.consistent}
    assert not bad


def test_the_linear_limit_is_equations_1_to_3():
    derived, motion = full.derive_full(), derive_motion()
    assert sp.simplify(derived["full_limit_1"].equation.rhs - motion["1"].equation.rhs) == 0
    assert sp.expand(derived["full_limit_2"].equation.rhs - motion["2"].equation.rhs) == 0
    e3, m3 = derived["full_limit_3"].equation, motion["3"].equation
    assert sp.expand((e3.lhs - e3.rhs) - (m3.lhs - m3.rhs)) == 0


def test_the_limit_is_not_reached_with_drag_left_in():
    """The check can fail: keeping C_D in the limit of the x-equation leaves a drag term."""
    force_x = full.derive_full()["full_x"].equation.rhs
    kept = force_x.replace(lambda n: isinstance(n, sp.Function) and n.func is full.C_D_of, lambda n: S.C_D)
    assert full.linear_limit(kept).has(S.C_D)


def test_range_form_is_time_form_over_xdot():
    time_form, range_form = full.full_system("time"), full.full_system("range")
    vx = S.vx
    t_range = range_form.states[0]
    for i in range(1, 7):
        converted = (time_form.rhs[i] / vx).subs(full.t, t_range)
        assert sp.simplify(converted - range_form.rhs[i]) == 0
    assert range_form.rhs[0] == 1 / vx


def test_specialise_leaves_no_undefined_function_and_interpolates_the_table():
    system = full.specialise(full.full_system("time"), thrust=((0.0, 0.5, 1.0), (100.0, 300.0, 0.0)))
    assert not any(isinstance(f, sp.core.function.AppliedUndef) for e in system.rhs for f in e.atoms(sp.Function))
    piece = [a for a in system.rhs[3].atoms(sp.Piecewise)][0]
    values = [float(piece.subs(full.t, v)) for v in (0.25, 0.75, 1.5)]
    assert values == [200.0, 150.0, 0.0]
