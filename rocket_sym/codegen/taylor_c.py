"""C of the Taylor integrator, structure of arrays: the case index innermost, so that it vectorises.

:func:`kernel_source` prints, from the SymPy recurrence of :mod:`rocket_sym.codegen.taylor` and its
step grid, a C99 file with no dependency but ``<math.h>``:

* ``<prefix>steps(tau1, length)``: the step count of a flight (the rule of :mod:`~rocket_sym.codegen.taylor`);
* ``<prefix>drift_ratio(first, n, in, stride, out)``: y/(x − x₁) of the cases ``first`` to
  ``first + n - 1``; ``in`` holds one array per input (``K, J, B, tau1, theta1, thetadot1, length``),
  read with a stride (0 for a value shared by all cases), so nothing is broadcast in memory;
* ``<prefix>sensitivities(first, n, in, stride, out)``: the same with the derivatives of y/(x − x₁)
  with respect to τ₁, K, J and B, from the variational equations integrated alongside
  (:func:`~rocket_sym.codegen.taylor.sensitivity_spec`);
* ``<prefix>first_invalid(first, n, in, stride, low, high)``: the first case with an input outside its
  accepted range or not finite (the Python API's validation of a batch in one pass, no copy).

The cases are taken in blocks of ``RS_LANES`` (a macro, set per instruction-set level when the file is
compiled; 1 or even).  Inside a block, the step loop is outside and the loop over the lanes inside
it: its body is one whole Taylor step of two cases, lanes ``i`` and ``i + RS_LANES / 2`` (one case
when ``RS_LANES`` is 1), straight-line code on ``const double`` locals with the two cases' statements
alternating, which the compiler vectorises across the lanes (one vector register per value, the
lanes of a block side by side).  The two cases give the core two independent chains of dependent
operations to overlap, and the sums of the series are running sums placed right after each term
(:func:`running_sums`: the same additions in the same order, with far fewer values live at once).
Each lane takes its own number of steps: a lane that is done takes steps of length zero, which leave
its state exactly as it is, so a case's result does not depend on the other cases of its block.

Examples
--------
>>> source = kernel_source("rs_taylor_")
>>> "rs_taylor_drift_ratio" in source and "#pragma" not in source
True
"""

from __future__ import annotations

import re

from rocket_sym.codegen.c_printer import RocketC99Printer, emit_comment
from rocket_sym.codegen.taylor import (MAX_STEPS, MIN_STEPS, ORDER, XI_PER_STEP, ProductPowers, blended_family,
                                       Recurrence, blended_grid, drift_ratio_spec, print_recurrence,
                                       sensitivity_spec, step_grid, step_program)

__all__ = ["TaylorC99Printer", "kernel_source", "running_sums", "DEFAULT_LANES"]

DEFAULT_LANES = 8
"""Cases per block when ``RS_LANES`` is not defined at compile time."""

LAYOUT = {"running_sums": True, "two_cases": True}
"""How a step is printed: the series summed as it goes (:func:`running_sums`) and two cases per
iteration of the lane loop.  ``benchmarks/taylor_kernel_layout.py`` times the kernel with either or
neither (neither, the printing before 2026-12-15, took 1.24 times as long at AVX-512 and 1.65 times
at AVX2 in one run, docs/performance.md; the planar kernel's results are the same to the last bit,
the rolling kernel's move in the last bit, where the compiler now fuses the other product of a sum
of two)."""


class TaylorC99Printer(ProductPowers, RocketC99Printer):
    """:class:`RocketC99Printer` writing small integer powers as products (no call to ``pow``).

    The printer of the C kernels of :func:`kernel_source` and :mod:`rocket_sym.codegen.rk8_c` (both with
    ``order="none"``); :class:`~rocket_sym.codegen.taylor_numpy.TaylorNumPyPrinter` writes the powers alike
    in the NumPy kernel.

    Examples
    --------
    >>> import sympy as sp
    >>> TaylorC99Printer().doprint(sp.Symbol("h") ** 3)
    '(h*h*h)'
    """


def _kinematics(printer, prefix, blended=False):
    grid = blended_grid() if blended else step_grid()
    v = grid.value
    b = f", double {grid.blend.name}" if blended else ""

    def function(name, arg, expr, extra=""):
        return f"static double {name}(double {arg}{extra})\n{{\n    return {printer.doprint(expr)};\n}}"

    return "\n\n".join([
        function("x_of_tau", grid.tau.name, grid.x_of_tau),
        function("xi_of_tau", grid.tau.name, grid.xi_of_tau, b),
        function("tau_of_x", v.name, grid.tau_of_x),
        function("tau_of_xi", v.name, grid.tau_of_xi, b),
    ])


def running_sums(steps) -> tuple:
    """The step's assignments with each sum without a factor split into running partial sums, each placed
    as soon as its operands are computed.

    ``a + b + c`` (C adds left to right) becomes ``p1 = a + b; p2 = p1 + c`` with the same operations
    in the same order, so the same result to the last bit; the assignments with a factor ``1/k`` stay
    whole and keep their order.  Summing a state's series as its terms appear, rather than at the end,
    keeps about a dozen values live instead of every Taylor coefficient of the step (which the
    compiler would otherwise keep in memory).

    Parameters
    ----------
    steps : sequence of Recurrence
        :attr:`~rocket_sym.codegen.taylor.StepProgram.recurrence`, in order of evaluation.

    Returns
    -------
    tuple of Recurrence
        The same values in an order of evaluation that respects every dependency; a split sum's last
        partial keeps its target's name (``<target>_p<j>`` before it).

    Examples
    --------
    >>> steps = (Recurrence("u_1", None, (("a", "z"),)), Recurrence("u_2", 0.5, (("a", "u_1"),)),
    ...          Recurrence("u_new", None, (("z", None), ("u_1", None), ("u_2", None))))
    >>> [(r.target, print_recurrence(r)) for r in running_sums(steps)]
    [('u_1', 'a*z'), ('u_new_p1', 'z + u_1'), ('u_2', '0.5*(a*u_1)'), ('u_new', 'u_new_p1 + u_2')]
    """
    chains = []
    for r in steps:
        if r.scale is not None or len(r.terms) <= 2:
            chains.append([r])
            continue
        names = [f"{r.target}_p{j}" for j in range(1, len(r.terms) - 1)] + [r.target]
        chain = [Recurrence(names[0], None, r.terms[:2])]
        chain += [Recurrence(names[j], None, ((names[j - 1], None), r.terms[j + 1])) for j in range(1, len(names))]
        chains.append(chain)
    targets = {q.target for chain in chains for q in chain}
    done, order = set(), []
    position = [0] * len(chains)

    def ready(q):
        return all(x in done or x not in targets for term in q.terms for x in term if x is not None)

    def emit(j):
        q = chains[j][position[j]]
        order.append(q)
        done.add(q.target)
        position[j] += 1

    def flush():
        progress = True
        while progress:
            progress = False
            for j, chain in enumerate(chains):
                while len(chain) > 1 and position[j] < len(chain) and ready(chain[position[j]]):
                    emit(j)
                    progress = True

    flush()
    for j, chain in enumerate(chains):
        if len(chain) == 1:  # in the given order, which computes every operand first
            if not ready(chain[0]):
                raise ValueError(f"running_sums: {chain[0].target} reads a value not computed before it")
            emit(j)
            flush()
    if len(order) != len(targets):
        raise ValueError("running_sums: a sum reads a value that is never computed")
    return tuple(order)


def _two_cases(statements) -> list:
    """Each statement of one lane's step followed by its copy for lane ``i + RS_LANES / 2`` (locals renamed)."""
    local = {m.group(1) for m in (re.match(r"const double (\w+) =", s) for s in statements) if m}

    def other(statement):
        statement = statement.replace("[i]", "[i + RS_LANES / 2]")
        return re.sub(r"\b\w+\b", lambda m: m.group(0) + "_b" if m.group(0) in local else m.group(0), statement)

    return [line for s in statements for line in (s, other(s))]


def _kernel_c(spec, prefix, order, max_steps, printer, layout=LAYOUT) -> str:
    """The block function and the exported batch function of one :class:`KernelSpec`."""
    recurrence = spec.recurrence
    program = step_program(recurrence, order)
    states, params = recurrence.states, recurrence.parameters
    name = spec.name
    body = [f"const double {s} = {printer.doprint(e)};" for s, e in program.coefficients]
    steps = running_sums(program.recurrence) if layout["running_sums"] else program.recurrence
    body += [f"const double {r.target} = {print_recurrence(r)};" for r in steps]
    lane_in = [f"const double {p} = {p}_[i];" for p in params]
    lane_in += [f"const double z_{s} = Z_{s}[i];" for s in states]
    commit = [f"Z_{s}[i] = {program.outputs[s]};" for s in states]
    names = [str(v) for v in spec.inputs]
    used = {str(v) for _, e in spec.outputs for v in e.free_symbols}  # what the outputs read
    kept = [n for n in names if n in used]
    arrays = ", ".join([f"{p}_[RS_LANES]" for p in params] + [f"Z_{s}[RS_LANES]" for s in states]
                       + [f"In_{n}[RS_LANES]" for n in kept])
    loads = [f"        const double {n} = in[{k}][c * stride[{k}]];" for k, n in enumerate(names)]
    # A per-case blend of the step grid (xi = x + blend tau) is kept per lane and passed to the grid.
    blended = spec.blend is not None
    if blended:
        loads.append(f"        const double blend = {printer.doprint(spec.blend)};")
        arrays += ", Blend[RS_LANES]"
    b, b_lane = (", blend", ", Blend[i]") if blended else ("", "")
    store_blend = "\n        Blend[i] = blend;" if blended else ""
    keep = [f"        In_{n}[i] = {n};" for n in kept] + [f"        {p}_[i] = {p};" for p in params]
    start = [f"        Z_{s}[i] = {printer.doprint(e)};" for s, e in zip(states, spec.initial)]
    final = [f"        const double {n} = In_{n}[i];" for n in kept]
    final += [f"        const double z_{s} = Z_{s}[i];" for s in states if f"z_{s}" in used]
    final += [f"        out[{j}][first + i] = {printer.doprint(e)};" for j, (_, e) in enumerate(spec.outputs)]
    lane = ["const double tau0 = Tau0[i];",
            "const double xi_next = step + 1.0 < Steps[i] ? Xi1[i] + (step + 1.0) * Hxi[i] : Xi_end[i];",
            f"const double tau_next = tau_of_xi(xi_next{b_lane});", "const double h = tau_next - tau0;",
            *lane_in, *body, *commit, "Tau0[i] = tau_next;"]
    outputs = ", ".join(n for n, _ in spec.outputs)
    return f"""/* {name}: one block of m <= RS_LANES cases starting at index first (see {prefix}{name}). */
static long long block_{name}(long long first, int m, const double *const *in, const long long *stride,
                            double *const *out)
{{
    double {arrays};
    double Xi1[RS_LANES], Hxi[RS_LANES], Tau0[RS_LANES], Xi_end[RS_LANES], Steps[RS_LANES];
    double n_max = 0.0, step;
    int i;
    for (i = 0; i < RS_LANES; ++i) {{
        const long long c = first + (i < m ? i : m - 1);  /* spare lanes repeat the last case */
{chr(10).join(loads)}
        const long long n = {prefix}steps(tau1, length{b});
        if (n < 0 || n > {max_steps}) return c + 1;
{chr(10).join(keep)}
{chr(10).join(start)}{store_blend}
        Xi1[i] = xi_of_tau(tau1{b});
        Tau0[i] = tau1;
        Xi_end[i] = xi_of_tau(tau_of_x(x_of_tau(tau1) + length){b});
        Steps[i] = (double)n;
        Hxi[i] = (Xi_end[i] - Xi1[i]) / Steps[i];
        if (Steps[i] > n_max) n_max = Steps[i];
    }}
    for (step = 0.0; step < n_max; step += 1.0) {{
        /* No branch in the vectorised loop: a lane past its last step has xi_next = xi_end, so
           tau0 = tau_next, h = 0 and the step leaves its state exactly as it is. */
#if RS_LANES == 1
        for (i = 0; i < 1; ++i) {{
{chr(10).join("            " + line for line in lane)}
        }}
#else
        /* Two cases per iteration, i and i + RS_LANES / 2, their statements alternating. */
        for (i = 0; i < RS_LANES / {2 if layout["two_cases"] else 1}; ++i) {{
{chr(10).join("            " + line for line in (_two_cases(lane) if layout["two_cases"] else lane))}
        }}
#endif
    }}
    for (i = 0; i < m; ++i) {{
{chr(10).join(final)}
    }}
    return 0;
}}

/* {name} ({outputs}) of the cases first .. first + n - 1.  in[k] holds input k
   ({", ".join(names)}), case c at in[k][c * stride[k]] (stride 0: one value for all
   cases); output j of case c goes to out[j][c].  Returns 0, or 1 + the index of a case whose flight
   is invalid or needs more than {max_steps} steps (the blocks before it are written). */
long long {prefix}{name}(long long first, long long n, const double *const *in, const long long *stride,
                         double *const *out)
{{
    long long start;
    for (start = first; start < first + n; start += RS_LANES) {{
        const int m = first + n - start < RS_LANES ? (int)(first + n - start) : RS_LANES;
        const long long bad = block_{name}(start, m, in, stride, out);
        if (bad) return bad;
    }}
    return 0;
}}
"""


_BLEND_CHECK = """
    if (!(blend > 0.0) || !isfinite(blend)) return -1;"""


def kernel_source(prefix: str = "rs_taylor_", order: int = ORDER, xi_per_step: float = XI_PER_STEP,
                  min_steps: int = MIN_STEPS, max_steps: int = MAX_STEPS, specs=None, layout=None) -> str:
    """The C source of the structure-of-arrays Taylor kernels.

    Parameters
    ----------
    prefix : str
        Prefix of the exported symbols.
    order : int
        Order of the series of each step.
    xi_per_step : float
        Span of ξ per step (the step rule).
    min_steps, max_steps : int
        Fewest steps of a flight; most steps (beyond, the case is refused).
    specs : sequence of KernelSpec, optional
        The kernels to print; :func:`~rocket_sym.codegen.taylor.drift_ratio_spec` and
        :func:`~rocket_sym.codegen.taylor.sensitivity_spec` by default.
    layout : dict, optional
        Overrides of :data:`LAYOUT` (for the benchmark that measures them).

    Returns
    -------
    str
        C99 source; ``RS_LANES`` (cases per block) may be defined by the compiler's command line.
    """
    specs = (drift_ratio_spec(), sensitivity_spec()) if specs is None else tuple(specs)
    blended = blended_family(specs)
    n_inputs = len(specs[0].inputs)
    printer = TaylorC99Printer({"order": "none"})
    header = emit_comment([
        f"Taylor-series integrator of {specs[0].title}, order {order}, structure of arrays.",
        "Generated by rocket_sym.codegen.taylor_c from the SymPy model (first_order_system());",
        "the recurrence of the Taylor coefficients is derived by rocket_sym.codegen.taylor.",
        f"Step rule: n = max({min_steps}, ceil((xi_end - xi1) / {xi_per_step!r})) steps equal in",
        ("xi = x + blend tau (blend per case)" if blended else "xi = x + 2 tau")
        + ", each one series in tau.  Kernels: " + ", ".join(s.name for s in specs) + ".",
    ])
    b_arg, b = (", double blend", ", blend") if blended else ("", "")
    layout = {**LAYOUT, **(layout or {})}
    kernels = "\n".join(_kernel_c(spec, prefix, order, max_steps, printer, layout) for spec in specs)
    return f"""{header}

#include <math.h>

#ifndef RS_LANES
#define RS_LANES {DEFAULT_LANES}
#endif
#if RS_LANES % 2 && RS_LANES != 1
#error "RS_LANES must be 1 or even (a step's loop takes two cases at a time)"
#endif

{_kinematics(printer, prefix, blended)}

/* Steps of a flight from tau1 over x - x1 = length (the kernels refuse more than {max_steps});
   -1 for bad input or a count beyond 2^53. */
long long {prefix}steps(double tau1, double length{b_arg})
{{
    double xi1, span, n;
    if (!(tau1 > 0.0) || !(length > 0.0) || !isfinite(tau1) || !isfinite(length)) return -1;{_BLEND_CHECK if blended else ""}
    xi1 = xi_of_tau(tau1{b});
    span = xi_of_tau(tau_of_x(x_of_tau(tau1) + length){b}) - xi1;
    n = ceil(span / {xi_per_step!r});
    if (n < {min_steps}.0) n = {min_steps}.0;
    return n < 9007199254740992.0 ? (long long)n : -1;
}}

{kernels}
/* 0, or 1 + the index of the first case of first .. first + n - 1 with an input that is not finite or
   lies outside [low[k], high[k]] (the accepted ranges, from the caller), read as the kernels read them.
   Cases are checked in chunks without a branch per value, so that the loop vectorises. */
long long {prefix}first_invalid(long long first, long long n, const double *const *in, const long long *stride,
                                const double *low, const double *high)
{{
    long long start, c;
    int k;
    for (start = first; start < first + n; start += 512) {{
        const long long stop = first + n - start < 512 ? first + n : start + 512;
        int bad = 0;
        for (k = 0; k < {n_inputs}; ++k) {{
            const double *p = in[k], lo = low[k], hi = high[k];
            const long long s = stride[k];
            if (s == 0) {{
                bad |= !(p[0] >= lo && p[0] <= hi && p[0] - p[0] == 0.0);
            }} else if (s == 1) {{
                for (c = start; c < stop; ++c) bad |= !(p[c] >= lo && p[c] <= hi && p[c] - p[c] == 0.0);
            }} else {{
                for (c = start; c < stop; ++c)
                    bad |= !(p[c * s] >= lo && p[c * s] <= hi && p[c * s] - p[c * s] == 0.0);
            }}
        }}
        if (!bad) continue;
        for (c = start; c < stop; ++c)
            for (k = 0; k < {n_inputs}; ++k) {{
                const double v = in[k][c * stride[k]];
                if (!(v >= low[k] && v <= high[k] && v - v == 0.0)) return c + 1;
            }}
    }}
    return 0;
}}

/* Cases per block this library was compiled with. */
int {prefix}lanes(void) {{ return RS_LANES; }}

/* Order of the series of each step. */
int {prefix}order(void) {{ return {order}; }}

/* Most steps of a flight the kernels take. */
long long {prefix}max_steps(void) {{ return {max_steps}; }}
"""
