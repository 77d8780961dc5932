"""Every quantity declared once, with its symbol, notation, LaTeX, dimension, description and source."""

import sympy as sp
from sympy.physics.units import Dimension, length, mass, time
from sympy.physics.units.systems.si import dimsys_SI

from rocket_sym.symbolic.quantities import DIMENSIONLESS, QUANTITIES, Q, S, latex, symbol_dimensions

LIST_OF_SYMBOLS = ["T", "epsilon", "L", "C_M_alpha", "rho_a", "V", "A", "D", "alpha", "C_N_alpha", "R_e",
                   "R_B", "r_e", "mu", "M", "I", "lambda_", "k", "K", "J", "B", "Omega", "m_mils",
                   "alpha_A", "Delta_alpha_A", "W", "delta", "V_A", "S", "a", "g", "v", "G"]


def test_the_report_list_of_symbols_is_declared():
    missing = [name for name in LIST_OF_SYMBOLS if name not in QUANTITIES]
    assert not missing


def test_each_quantity_is_complete_and_its_symbol_unique():
    symbols = [q.symbol for q in QUANTITIES.values()]
    assert len(set(symbols)) == len(symbols)
    for name, q in QUANTITIES.items():
        assert q.name == name == str(q.symbol)
        assert q.notation and q.latex and q.description and q.introduced
        assert isinstance(q.dimension, Dimension)
        assert getattr(S, name) is q.symbol


def test_angles_and_coefficients_are_dimensionless_not_SI_angle():
    for name in ("theta1", "alpha", "epsilon", "theta_F", "C_N_alpha", "C_M_alpha", "K", "J", "B", "tau1"):
        assert Q.__dict__[name].dimension == DIMENSIONLESS, name


def test_selected_dimensions():
    def deps(dim):
        return dimsys_SI.get_dimensional_dependencies(dim)

    assert deps(Q.k.dimension) == deps(time**-4)
    assert deps(Q.lambda_.dimension) == deps(length)
    assert deps(Q.I.dimension) == deps(mass * length**2)
    assert deps(Q.T.dimension) == deps(mass * length / time**2)


def test_physical_magnitudes_are_positive_signed_ones_real():
    assert S.M.is_positive and S.lambda_.is_positive and S.C_M_alpha.is_positive
    assert S.B.is_real and S.B.is_positive is None
    assert S.theta1.is_positive is None


def test_latex_uses_the_report_notation():
    assert latex(S.lambda_) == r"\lambda"
    assert latex(S.C_N_alpha * S.rho_a) == r"C_{N_\alpha} \rho_a"
    assert set(symbol_dimensions()) >= {q.symbol for q in QUANTITIES.values()}
    assert sp.Symbol("t", positive=True) in symbol_dimensions()

