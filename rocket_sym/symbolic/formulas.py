"""Formulas derived in SymPy for the numeric side to evaluate, as records the code generator prints.

The numeric layer evaluates generated code only (no SymPy): what it needs beyond the report's numbered
equations is derived here, once, as :class:`FormulaRecord` s, and printed to NumPy by
:mod:`rocket_sym.codegen.formula_modules` under the names and argument orders of the manifest of
generated functions (:data:`rocket_sym.codegen.manifest.FUNCTIONS`, which checks that it and these
records are the same set): the parameters (5), (8), (17)-(19), (24)-(25) and their
inverses V₁(τ₁), ε(B) (:func:`parameter_formulas`), and the dispersion formulas with e_V, the angle of
attack in the τ variables and (9) solved for t (:func:`dispersion_formulas`).
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from rocket_sym.errors import DerivationError
from rocket_sym.notation import PRIMARY_INPUTS
from rocket_sym.symbolic.quantities import Q, S, latex, t, tau
from rocket_sym.symbolic.scaling import derive_scaling

__all__ = ["FormulaRecord", "parameter_formulas", "dispersion_formulas", "window_formulas_records",
           "burnout_formulas", "rocket_option_formulas", "empirical_formulas"]


@dataclass(frozen=True)
class FormulaRecord:
    """One derived formula to generate code for.

    Parameters
    ----------
    name : str
        Its id (a dispersion formula's equation id, or a Python name).
    arguments : tuple of sympy.Symbol
        Arguments in call order.
    expression : sympy.Expr
        The formula.
    doc : str
        What it is, with the report's equation number.
    text : str
        The formula as a reader should see it (LaTeX), or "".
    """

    name: str
    arguments: tuple
    expression: sp.Expr
    doc: str
    text: str = ""


def parameter_formulas() -> list[FormulaRecord]:
    """λ, k, K, J, B, τ₁ and the θ̇₁ factor of the primary inputs, and the two inverses a designer asks for:
    V₁(τ₁) from (24) and ε(B) from (19), solved here (one root each, else a :class:`DerivationError`).

    Returns
    -------
    list of FormulaRecord
        One per :func:`~rocket_sym.symbolic.parameters.parameter_definitions` key, then ``V_1_for_tau1`` (``tau1`` in place of ``V_1``) and
        ``epsilon_for_B`` (``B`` in place of ``epsilon``), each of the arguments
        :data:`rocket_sym.notation.PRIMARY_INPUTS` in order.

    Examples
    --------
    >>> [f.name for f in parameter_formulas()][-2:]
    ['V_1_for_tau1', 'epsilon_for_B']
    """
    from rocket_sym.symbolic import parameters as symbolic

    definitions = symbolic.parameter_definitions()
    args = tuple(getattr(S, n) for n in PRIMARY_INPUTS)
    formulas = [FormulaRecord(name, args, expression,
                              f"{getattr(Q, name).notation if hasattr(Q, name) else name} from the rocket's data "
                              "(rocket_sym.symbolic.parameters).")
                for name, expression in definitions.items()]

    def inverse(target, unknown, name, doc):
        roots = sp.solve(sp.Eq(definitions[target], getattr(S, target)), getattr(S, unknown))
        if len(roots) != 1:
            raise DerivationError(f"{name}: expected one root, got {roots}")
        inverse_args = tuple(getattr(S, target) if n == unknown else getattr(S, n) for n in PRIMARY_INPUTS)
        return FormulaRecord(name, inverse_args, roots[0], doc)

    formulas.append(inverse("tau1", "V_1", "V_1_for_tau1",
                            "Launching speed V₁ (m/s) giving the dimensionless launch time τ₁ (24)."))
    formulas.append(inverse("B", "epsilon", "epsilon_for_B",
                            "Thrust offset ε (moment arm / L) giving the thrust bias parameter B (19)."))
    return formulas


def dispersion_formulas() -> list[FormulaRecord]:
    """The dispersion formulas (31)-(43) and the roll formulas, solved for what they give, and three
    derived records the numeric side evaluates: e_V from y/x and its slope (the derivation's own step),
    the angle of attack α = θ − ẏ/τ in the τ variables, and (9) solved for t.

    Returns
    -------
    list of FormulaRecord
        One per id of :data:`rocket_sym.symbolic.dispersion.DISPERSION_ORDER` (named by
        :func:`rocket_sym.codegen.names.function_name` when generated), then ``e_V``,
        ``angle_of_attack``, ``time_of_tau``, then the windowed flows' (:func:`window_formulas_records`).

    Examples
    --------
    >>> names = [f.name for f in dispersion_formulas()]
    >>> names[-11:-8], names[-1]
    (['e_V', 'angle_of_attack', 'time_of_tau'], 'e_V_window')
    """
    from rocket_sym.symbolic.derived import solve_unique
    from rocket_sym.symbolic.dispersion import derive_dispersion

    out = []
    for eq_id, d in derive_dispersion().items():
        eq = d.equation
        rhs = eq.rhs if eq.lhs == d.solve_for else solve_unique(eq, d.solve_for)
        args = tuple(sorted(rhs.free_symbols, key=str))
        out.append(FormulaRecord(eq_id, args, rhs, f"{d.title} ({eq_id}): {d.solve_for}.", latex(eq)))
    # e_V = d ln(τ₁² Y)/d ln τ₁ as a function of y/x and its slope, from the derivation's own step.
    general = derive_dispersion()["cross_flow_dispersion_general"]
    (step,) = [s for s in general.steps if isinstance(s.expr, sp.Eq) and s.expr.lhs == S.e_V]
    Y = next(iter(step.expr.rhs.atoms(sp.core.function.AppliedUndef)))
    slope = sp.Symbol("dy_over_x_dtau1", real=True)
    e_V = step.expr.rhs.subs(sp.Derivative(Y, S.tau1), slope).subs(Y, S.y_over_x)
    out.append(FormulaRecord("e_V", (S.tau1, S.y_over_x, slope), e_V,
                             "Elasticity of the cross-flow deviation with the launching speed (slope of fig. 13).",
                             latex(sp.Eq(S.e_V, e_V.subs(slope, sp.Symbol(r"\frac{d(y/x)}{d\tau_1}"))))))
    # The angle of attack α = θ − (1/V) dy/dt of "The forces acting", in the dimensionless variables.
    from rocket_sym.symbolic.dimensionless import first_order_system
    from rocket_sym.symbolic.forces import forces
    from rocket_sym.symbolic.motion import speed
    from rocket_sym.symbolic.quantities import theta_tau, y_tau
    from rocket_sym.symbolic.scaling import to_dimensionless

    states = {str(s): s for s in first_order_system().states}
    alpha = to_dimensionless(forces().alpha.subs(S.V, speed())).subs(S.k, derive_scaling()["8"].equation.rhs)
    alpha = sp.simplify(alpha.subs({sp.Derivative(y_tau, tau): states["ydot"], theta_tau: states["theta"]}))
    out.append(FormulaRecord("angle_of_attack", (states["theta"], states["ydot"], tau), alpha,
                             "Angle of attack α = θ − ẏ/τ in the dimensionless variables (forces, (9)-(13)).",
                             latex(sp.Eq(S.alpha, alpha))))
    nine = derive_scaling()["9"].equation
    out.append(FormulaRecord("time_of_tau", (tau, S.k), solve_unique(nine, t), "Physical time t from τ (9)."))
    return out + window_formulas_records()


def _record(name, rhs, doc, text) -> FormulaRecord:
    """A record whose arguments are its free symbols by name (the manifest orders them)."""
    return FormulaRecord(name, tuple(sorted(rhs.free_symbols, key=str)), rhs, doc, text)


def window_formulas_records() -> list[FormulaRecord]:
    """The cross flow and the gust as they act (:mod:`rocket_sym.symbolic.forcing`): ŵ and ℓ_w of each flow,
    the deviations in mils and e_V,w (from :func:`rocket_sym.symbolic.forcing.window_formulas`).

    Returns
    -------
    list of FormulaRecord
        ``cross_flow_w_hat``, ``cross_flow_window_length``, ``gust_w_hat``, ``gust_window_length``,
        ``cross_flow_deviation_window``, ``cross_flow_dispersion_window``, ``gust_dispersion_window``,
        ``e_V_window``.
    """
    from rocket_sym.symbolic.forcing import derive_forcing, window_formulas

    pieces = dict(window_formulas())
    pieces["e_V_window"] = derive_forcing()["e_V_window"].equation.rhs
    return [_record(name, rhs, f"{name} (rocket_sym.symbolic.forcing): the flow as it acts.", latex(rhs))
            for name, rhs in pieces.items()]


def _derived_records(derived) -> list[FormulaRecord]:
    return [_record(eq_id, d.equation.rhs, f"{d.title} ({eq_id}).", latex(d.equation)) for eq_id, d in derived.items()]


def burnout_formulas() -> list[FormulaRecord]:
    """τ_b, ℓ_b, V_b, the burnt mass fraction and the flight-path angle (:mod:`rocket_sym.symbolic.burnout`).

    Returns
    -------
    list of FormulaRecord
        One per id of :func:`rocket_sym.symbolic.burnout.derive_burnout`, then of its
        :func:`~rocket_sym.symbolic.burnout.derive_burnout_inverses` (τ at a distance flown).
    """
    from rocket_sym.symbolic.burnout import derive_burnout, derive_burnout_inverses

    return _derived_records({**derive_burnout(), **derive_burnout_inverses()})


def rocket_option_formulas() -> list[FormulaRecord]:
    """ε from a thrust misalignment angle and C_Mα from a static margin (:mod:`rocket_sym.symbolic.inputs`).

    Returns
    -------
    list of FormulaRecord
        ``thrust_misalignment`` (ε) and ``static_margin`` (C_Mα), the ids of
        :func:`rocket_sym.symbolic.inputs.derive_inputs`.
    """
    from rocket_sym.symbolic.inputs import derive_inputs

    return _derived_records(derive_inputs())


def empirical_formulas() -> list[FormulaRecord]:
    """The form P(K) exp(R(K) τ₁) of (28)-(30) with its coefficients as arguments
    (:func:`rocket_sym.symbolic.empirical.empirical_form`).

    Returns
    -------
    list of FormulaRecord
        ``empirical_form(K, tau1, p0, p1, p2, r0, r1, r2)``; its text is the plain-text template of
        :func:`rocket_sym.symbolic.empirical.text_template`.
    """
    from rocket_sym.symbolic.empirical import coefficient_symbols, empirical_form, text_template

    p, r = coefficient_symbols()
    return [FormulaRecord("empirical_form", (S.K, S.tau1, *p, *r), empirical_form(horner=True),
                          "y/x = P(K) exp(R(K) tau1), the form of the empirical formulas (28)-(30).", text_template())]


def fuller_formulas() -> list[FormulaRecord]:
    """The fuller model's generated inputs: the standard atmosphere and a Mach table's segment.

    Returns
    -------
    list of FormulaRecord
        :func:`rocket_sym.symbolic.atmosphere.atmosphere_formulas` then
        :func:`rocket_sym.symbolic.full.mach_table_formulas`.
    """
    from rocket_sym.symbolic.atmosphere import atmosphere_formulas
    from rocket_sym.symbolic.full import mach_table_formulas

    return [*atmosphere_formulas(), *mach_table_formulas()]
