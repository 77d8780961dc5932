"""C of the RK8 integrator of a registered model, structure of arrays: the case index innermost.

:func:`kernel_source` prints, from a model's :class:`~rocket_sym.symbolic.system.FirstOrderSystem` (its
SymPy right-hand side, nothing typed here), a C99 file with no dependency but ``<math.h>`` exporting

* ``<prefix>advance(first, n, in, stride, out)``: the generator's ``advance`` of the cases ``first`` to
  ``first + n - 1``; ``in`` holds one array per input -- the parameters, ``tau_start``, the states,
  ``distance`` and ``n_steps``, in the order of the model's generated ``start``
  (:func:`rocket_sym.codegen.flight.library_functions`) -- read with a stride (0: one value for all
  cases); ``out`` one array per output, ``tau_end`` and the states at the end;
* ``<prefix>lanes()``: the cases per block it was compiled with.

The scheme is the CasADi integrator's (:mod:`rocket_sym.codegen.flight`), so the two agree to rounding:
``n_steps`` equal steps ``h = (ξ_end − ξ_start) / n_steps`` of the blended variable ξ = x(τ) + BLEND τ
(:mod:`rocket_sym.codegen.scheme`), ξ carried by adding ``h`` after each step, each step the 12 stages of
DOP853's 8th-order solution (:func:`rocket_sym.codegen.rk8.dop853_tableau`) on ``dz/dξ = f(τ(ξ), z)
dτ/dξ``, the stage sums oldest first with the coefficients ``(h a_ij) w_j`` (``w_j`` = dτ/dξ at the
stage).  Subexpressions of the right-hand side that depend on the parameters only (``sin δ``,
``A ρ_a / 2``) are computed once per case, not once per stage.

The cases are taken in blocks of ``RS_LANES`` (a macro set per instruction-set level when the file is
compiled, as for the Taylor kernel, :mod:`rocket_sym.numeric.taylor`).  Inside a block the step loop is
outside and the loop over the lanes inside it: its body is one whole RK8 step of one case, straight-line
code on ``const double`` locals, which the compiler vectorises across the lanes.  A lane that has taken
its ``n_steps`` takes steps of length zero, which leave its state exactly as it is (a case's result does
not depend on the other cases of its block).  With ``RS_VECTOR_MATH`` defined, the elementary functions
the right-hand side calls are declared with GCC's ``simd`` attribute, so that the vectorised loop calls
glibc's vector versions (libmvec, linked through libm; accurate to a few units in the last place).

Examples
--------
>>> from rocket_sym.codegen.models import model_system
>>> source = kernel_source(model_system("full"), "rs_full_")
>>> "void rs_full_advance(" in source and "#pragma" not in source
True
"""

from __future__ import annotations

import sympy as sp

from rocket_sym.codegen.rk8 import Tableau, dop853_tableau
from rocket_sym.codegen.scheme import BLEND
from rocket_sym.codegen.step_grid import change_of_variable
from rocket_sym.codegen.taylor_c import DEFAULT_LANES, TaylorC99Printer

__all__ = ["kernel_source", "kernel_signature"]


def kernel_signature(system) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """The kernel's inputs and outputs in order: those of the generator's ``advance``, and ``n_steps``.

    Parameters
    ----------
    system : rocket_sym.symbolic.system.FirstOrderSystem
        The model (its parameter and state names).

    Returns
    -------
    tuple
        ``(inputs, outputs)``: the parameters, ``tau_start``, the states, ``distance`` and ``n_steps``;
        ``tau_end`` and ``<state>_end``.

    Examples
    --------
    >>> from rocket_sym.codegen.models import model_system
    >>> inputs, outputs = kernel_signature(model_system("planar"))
    >>> inputs[3:], outputs[:2]
    (('tau_start', 'y', 'ydot', 'theta', 'thetadot', 'distance', 'n_steps'), ('tau_end', 'y_end'))
    """
    return ((*system.parameter_names, "tau_start", *system.state_names, "distance", "n_steps"),
            ("tau_end", *(f"{s}_end" for s in system.state_names)))


def _kinematics(system):
    """x(τ), ξ(τ), their inverses and dτ/dξ as SymPy expressions (the change of variable of rhs.py)."""
    g = change_of_variable(system, BLEND)
    return {"x_of_tau": (g.tau, g.x_of_tau), "xi_of_tau": (g.tau, g.xi_of_tau), "tau_of_x": (g.value, g.tau_of_x),
            "tau_of_xi": (g.value, g.tau_of_xi), "dtau_dxi": (g.tau, 1 / sp.diff(g.xi_of_tau, g.tau))}


def _hoist(expr, invariant, table):
    """``expr`` with its subexpressions of the parameters alone replaced by symbols (``table``: expr -> symbol).

    A sum or product keeps its other terms and has those of the parameters alone grouped into one symbol
    (``A ρ_a q √(…)/4`` -> ``p_k q √(…)``), so that they are computed once per case.
    """
    def named(sub):
        if sub not in table:
            table[sub] = sp.Symbol(f"p_{len(table)}")
        return table[sub]

    if expr.is_Atom:
        return expr
    if expr.free_symbols <= invariant:
        return named(expr)
    args = [_hoist(a, invariant, table) for a in expr.args]
    if isinstance(expr, (sp.Add, sp.Mul)):
        fixed = [a for a, old in zip(args, expr.args) if old.free_symbols <= invariant]
        if len(fixed) >= 2:
            rest = [a for a, old in zip(args, expr.args) if not old.free_symbols <= invariant]
            return expr.func(named(expr.func(*(o for o in expr.args if o.free_symbols <= invariant))), *rest)
    return expr.func(*args)


def _split(system):
    """The right-hand side's subexpressions, split into those of the parameters alone and the rest.

    Returns ``(hoisted, per_stage, outputs)``: ``(symbol, expr)`` lists in order of evaluation (the
    common subexpressions of :func:`sympy.cse`), and the reduced right-hand sides.
    """
    invariant = set(system.parameters)
    table = {}
    rhs = [_hoist(sp.sympify(e, strict=True), invariant, table) for e in system.rhs]
    hoisted = [(symbol, expr) for expr, symbol in table.items()]
    invariant |= set(table.values())
    replacements, reduced = sp.cse(rhs, symbols=sp.numbered_symbols("t_"), optimizations="basic")
    per_stage = []
    for symbol, expr in replacements:
        if expr.free_symbols <= invariant:
            hoisted.append((symbol, expr))
            invariant.add(symbol)
        else:
            per_stage.append((symbol, expr))
    return hoisted, per_stage, reduced


def _stage(system, per_stage, reduced, j, printer, indent):
    """C lines of stage ``j``: its temporaries and ``k<j>_<state>`` at ``tau<j>`` and ``z<j>_<state>``."""
    rename = {system.independent: sp.Symbol(f"tau{j}")}
    rename.update({s: sp.Symbol(f"z{j}_{s.name}") for s in system.states})
    rename.update({t: sp.Symbol(f"s{j}_{t.name}") for t, _ in per_stage})
    lines = [f"{indent}const double {rename[t]} = {printer.doprint(e.xreplace(rename))};" for t, e in per_stage]
    lines += [f"{indent}const double k{j}_{s.name} = {printer.doprint(e.xreplace(rename))};"
              for s, e in zip(system.states, reduced)]
    return lines


def _step(system, per_stage, reduced, tableau: Tableau, printer, indent) -> list[str]:
    """C lines of one RK8 step from ``xi``, ``h`` and ``z0_<state>`` to ``z_new_<state>``."""
    states = system.state_names
    lines = []
    for i, c_i in enumerate(tableau.c):
        lines.append(f"{indent}/* stage {i + 1} */")
        if i:
            for s in states:
                terms = "".join(f" + (h * {tableau.a[i][j]!r}) * w{j} * k{j}_{s}" for j in range(i)
                                if tableau.a[i][j] != 0.0)
                lines.append(f"{indent}const double z{i}_{s} = z0_{s}{terms};")
        lines.append(f"{indent}const double tau{i} = tau_of_xi(xi + {c_i!r} * h);")
        lines.append(f"{indent}const double w{i} = dtau_dxi(tau{i});")
        lines += _stage(system, per_stage, reduced, i, printer, indent)
    for s in states:
        terms = "".join(f" + (h * {b!r}) * w{j} * k{j}_{s}" for j, b in enumerate(tableau.b) if b != 0.0)
        lines.append(f"{indent}const double z_new_{s} = z0_{s}{terms};")
    return lines


def _vector_declarations(system, vector_functions) -> str:
    """``<math.h>`` functions of one argument that the right-hand side calls, declared ``const`` and ``simd``."""
    calls = set().union(*(sp.sympify(e, strict=True).atoms(sp.Function) for e in system.rhs))
    called = {f.func.__name__ for f in calls if len(f.args) == 1}
    return "\n".join(f"double {n}(double) __attribute__((const, simd(\"notinbranch\")));"
                     for n in vector_functions if n in called)


def kernel_source(system, prefix: str, tableau: Tableau | None = None, vector_functions=()) -> str:
    """The C source of the structure-of-arrays RK8 kernel of ``system``.

    Parameters
    ----------
    system : rocket_sym.symbolic.system.FirstOrderSystem
        The model (its ``rhs`` and ``x``).
    prefix : str
        Prefix of the exported symbols.
    tableau : Tableau, optional
        The method; :func:`~rocket_sym.codegen.rk8.dop853_tableau` when omitted.
    vector_functions : sequence of str
        Names of ``<math.h>`` functions of one argument with vector versions in the C library (glibc's
        libmvec); those the right-hand side calls are declared ``simd`` under ``RS_VECTOR_MATH`` (compile
        with ``-fno-builtin-<name>`` for each, or GCC fuses ``sin`` and ``cos`` into a scalar ``sincos``).

    Returns
    -------
    str
        C99 source; ``RS_LANES`` (cases per block) and ``RS_VECTOR_MATH`` may be defined on the compiler's
        command line.
    """
    tableau = tableau or dop853_tableau()
    printer = TaylorC99Printer({"order": "none"})
    hoisted, per_stage, reduced = _split(system)
    inputs, outputs = kernel_signature(system)
    params, states = system.parameter_names, system.state_names
    kinematics = "\n\n".join(
        f"static double {name}(double {arg})\n{{\n    return {printer.doprint(expr)};\n}}"
        for name, (arg, expr) in _kinematics(system).items())
    ind = " " * 12
    slots = ([f"P_{p}[RS_LANES]" for p in params] + [f"Q_{t}[RS_LANES]" for t, _ in hoisted]
             + [f"Z_{s}[RS_LANES]" for s in states])
    # The C's own locals end in "_" (no model symbol does: FirstOrderSystem's rule 2 and C_IDENTIFIER).
    loads = [f"        {'Z_' + n + '[i_] =' if n in states else 'const double ' + n + ' ='} "
             f"in_[{k}][c_ * stride_[{k}]];" for k, n in enumerate(inputs)]
    keep = [f"        P_{p}[i_] = {p};" for p in params]
    keep += [f"        const double {t} = {printer.doprint(e)};\n        Q_{t}[i_] = {t};" for t, e in hoisted]
    lane_in = [f"{ind}const double {p} = P_{p}[i_];" for p in params]
    lane_in += [f"{ind}const double {t} = Q_{t}[i_];" for t, _ in hoisted]
    lane_in += [f"{ind}const double z0_{s} = Z_{s}[i_];" for s in states]
    commit = [f"{ind}Z_{s}[i_] = z_new_{s};" for s in states]
    final = [f"        out_[{j + 1}][first_ + i_] = Z_{s}[i_];" for j, s in enumerate(states)]
    step = _step(system, per_stage, reduced, tableau, printer, ind)
    header = "\n".join([
        f"/* RK8 integrator of the model '{system.name}', structure of arrays.",
        " * Generated by rocket_sym.codegen.rk8_c from the SymPy model (its FirstOrderSystem); the tableau",
        f" * is DOP853's {tableau.order}th-order solution ({len(tableau.b)} stages), fixed steps in xi = x + "
        f"{BLEND} tau.",
        f" * Inputs: {', '.join(inputs)}.",
        f" * Outputs: {', '.join(outputs)}. */",
    ])
    return f"""{header}

#include <math.h>

#ifndef RS_LANES
#define RS_LANES {DEFAULT_LANES}
#endif

#if defined(RS_VECTOR_MATH) && defined(__GNUC__) && !defined(__clang__)
{_vector_declarations(system, vector_functions)}
#endif

{kinematics}

/* One block of m_ <= RS_LANES cases starting at index first_ (see {prefix}advance). */
static void block_advance(long long first_, int m_, const double *const *in_, const long long *stride_,
                          double *const *out_)
{{
    double {", ".join(slots)};
    double Xi_[RS_LANES], H_[RS_LANES], Steps_[RS_LANES];
    double n_max_ = 0.0, step_;
    int i_;
    for (i_ = 0; i_ < RS_LANES; ++i_) {{
        const long long c_ = first_ + (i_ < m_ ? i_ : m_ - 1);  /* spare lanes repeat the last case */
{chr(10).join(loads)}
        const double xi_start = xi_of_tau(tau_start);
        const double xi_end = xi_of_tau(tau_of_x(x_of_tau(tau_start) + distance));
{chr(10).join(keep)}
        Xi_[i_] = xi_start;
        Steps_[i_] = n_steps;
        H_[i_] = (xi_end - xi_start) / n_steps;
        if (n_steps > n_max_) n_max_ = n_steps;
    }}
    for (step_ = 0.0; step_ < n_max_; step_ += 1.0) {{
        for (i_ = 0; i_ < RS_LANES; ++i_) {{
            /* No branch in the vectorised loop: a lane past its last step takes h = 0, which leaves its
               state and xi exactly as they are. */
            const double h = step_ < Steps_[i_] ? H_[i_] : 0.0;
            const double xi = Xi_[i_];
{chr(10).join(lane_in)}
{chr(10).join(step)}
{chr(10).join(commit)}
            Xi_[i_] = xi + h;
        }}
    }}
    for (i_ = 0; i_ < m_; ++i_) {{
        out_[0][first_ + i_] = tau_of_xi(Xi_[i_]);
{chr(10).join(final)}
    }}
}}

/* advance of the cases first .. first + n - 1: in[k] holds input k ({", ".join(inputs)}),
   case c at in[k][c * stride[k]] (stride 0: one value for all cases; n_steps a positive whole number);
   output j of case c goes to out[j][c] ({", ".join(outputs)}). */
void {prefix}advance(long long first, long long n, const double *const *in, const long long *stride,
                     double *const *out)
{{
    long long start;
    for (start = first; start < first + n; start += RS_LANES) {{
        const int m = first + n - start < RS_LANES ? (int)(first + n - start) : RS_LANES;
        block_advance(start, m, in, stride, out);
    }}
}}

/* Cases per block this library was compiled with. */
int {prefix}lanes(void) {{ return RS_LANES; }}
"""
