"""C target ``solver``: y/(x − x₁) of equations (20)-(22), from CasADi's C generation of the integrator.

The C is CasADi's own code generation (``casadi.CodeGenerator``) of the very functions the Python API
evaluates — ``start``, ``chunk`` (``CHUNK`` fixed RK8 steps in the blended variable) and ``span`` —
handed over in a :class:`SolverSpec`.  Around them a short C driver does what
``rocket_sym.numeric.api.drift_ratio`` does for one case: validate, choose the step count ``N`` from
the span of the flight and its launch time with the same rule, apply ``chunk`` ``N / CHUNK`` times (the
``mapaccum`` of the Python side, unrolled into a loop) and divide ``y`` by ``length``.  Every
exported CasADi function is wrapped under the prefix (``<prefix>solver_chunk``), so two generated
libraries can be linked into one program.

Examples
--------
>>> spec = SolverSpec(functions={}, rule=STEP_RULE, inputs=("K", "J", "B", "tau1", "theta1", "thetadot1",
...                   "length"), source_files=())
>>> print(steps_rule_c(spec).splitlines()[0])
static long long steps_for_span(double span, double tau1)
"""

from __future__ import annotations

import os
import tempfile
from dataclasses import dataclass
from pathlib import Path

from rocket_sym.codegen.c_printer import emit_comment
from rocket_sym.codegen.c_target import CContext, CProgram, TargetCode
from rocket_sym.codegen.scheme import STEP_RULE, StepRule
from rocket_sym.notation import CASE, CASE_INPUTS

__all__ = ["SolverSpec", "emit", "steps_rule_c", "NAME", "PROGRAM"]

NAME = "solver"
PROGRAM = "drift_ratio"

_CASADI_NAMES = ("start", "chunk", "span")

_UNITS = {c.name: (c.unit, c.describe()) for c in CASE_INPUTS}
_K, _J, _TAU1 = CASE["K"], CASE["J"], CASE["tau1"]
"""Unit and meaning of each case input, for the comments and the README (:mod:`rocket_sym.notation`)."""


@dataclass(frozen=True)
class SolverSpec:
    """The integrator to generate C for, as the Python API runs it.

    The accepted ranges of the inputs are read from :mod:`rocket_sym.notation` (the table the Python
    API validates with), the step rule is the model registration's :class:`~rocket_sym.codegen.scheme.StepRule`.

    Parameters
    ----------
    functions : dict of str to casadi.Function
        ``start(K, J, B, tau1, theta1, thetadot1, length, n_steps) -> w``, ``chunk(w) -> w``
        (``rule.chunk`` RK8 steps) and ``span(tau_start, distance) -> xi_end - xi1``, SX functions.
    rule : rocket_sym.codegen.scheme.StepRule
        The step-count rule.
    inputs : tuple of str
        The case inputs in order (``K, J, B, tau1, theta1, thetadot1, length``).
    source_files : tuple of path-like
        Source files that built ``functions`` (they enter the model hash).
    """

    functions: dict
    rule: StepRule
    inputs: tuple
    source_files: tuple


def steps_rule_c(spec: SolverSpec) -> str:
    """C of the step-count rule: ``max(min_steps, ceil(density * span))`` rounded up to a bucket.

    ``density`` is ``core_steps_per_xi`` for ``tau1`` in ``core_tau1`` (closed), else ``steps_per_xi``;
    the operations are those of :func:`rocket_sym.codegen.scheme.steps_for_span`, in the same
    order, so the C count equals the Python one.

    Parameters
    ----------
    spec : SolverSpec
        The constants of the rule.

    Returns
    -------
    str
        A ``static`` C function; -1 when the count exceeds ``spec.rule.max_steps``.
    """
    low, high = spec.rule.core_tau1
    return f"""static long long steps_for_span(double span, double tau1)
{{
    double density = (tau1 >= {float(low)!r} && tau1 <= {float(high)!r}) ? {float(spec.rule.core_steps_per_xi)!r} : {float(spec.rule.steps_per_xi)!r};
    double needed = ceil(density * span), quantum;
    int k;
    if (!(needed < 9007199254740992.0)) return -1; /* 2^53: beyond any feasible flight */
    if (needed < {spec.rule.min_steps}.0) needed = {spec.rule.min_steps}.0;
    k = (int)floor(log2(needed / ({spec.rule.bucket}.0 * {spec.rule.chunk}.0)));
    if (k < 0) k = 0;
    quantum = {spec.rule.chunk}.0 * ldexp(1.0, k);
    needed = ceil(needed / quantum) * quantum;
    return needed > {spec.rule.max_steps}.0 ? -1 : (long long)needed;
}}"""


def _casadi_sources(spec: SolverSpec, context: CContext) -> tuple[str, str]:
    """CasADi's C for the prefixed wrappers of ``start``, ``chunk`` and ``span``: (source, header)."""
    import casadi

    wrapped = []
    for name in _CASADI_NAMES:
        f = spec.functions[name]
        args = f.mx_in()
        # A call node, not an inlined copy: the generated body of f is CasADi's code for f itself.
        wrapped.append(casadi.Function(f"{context.prefix}solver_{name}", args, f.call(args),
                                       f.name_in(), f.name_out()))
    stem = f"{context.prefix}solver_casadi"
    generator = casadi.CodeGenerator(stem, {"with_header": True, "prefix": f"{stem}_"})
    for f in wrapped:
        generator.add(f)
    with tempfile.TemporaryDirectory() as tmp:
        generator.generate(tmp + os.sep)
        source = (Path(tmp) / f"{stem}.c").read_text()
        header = (Path(tmp) / f"{stem}.h").read_text()
    banner = context.banner() + "\n"
    return banner + source, banner + header


def _argument_checks(program: str) -> str:
    """C of ``main()``'s checks of the parsed arguments, one block per rule of :mod:`rocket_sym.notation`."""
    checks = (
        ("!(v[0] >= 0.0)", "K must be >= 0 (K of (17) is proportional to the lift slope), got '%s'", "argv[1]"),
        ("!(v[1] >= 0.0)", "J must be >= 0 (J of (18) is proportional to mu r_e^2), got '%s'", "argv[2]"),
        (f"!(v[0] <= {float(_K.high)!r}) || !(v[1] <= {float(_J.high)!r})",
         f"K must be <= {_K.high:g} and J <= {_J.high:g}: beyond, the integrator's accuracy is not established, "
         "got K = '%s', J = '%s'", "argv[1], argv[2]"),
        ("!(v[3] > 0.0)", "tau1 must be > 0 (the launch time of (24)), got '%s'", "argv[4]"),
        (f"!(v[3] >= {float(_TAU1.low)!r}) || !(v[3] <= {float(_TAU1.high)!r})",
         f"tau1 must be >= {_TAU1.low:g} and <= {_TAU1.high:g}: outside, the integrator's accuracy is not "
         "established, got '%s'", "argv[4]"),
        ("!(v[6] > 0.0)", "length must be > 0 (the distance x - x1 flown), got '%s'", "argv[7]"),
    )
    return "\n".join(f"""    if ({condition}) {{
        fprintf(stderr, "{program}: error: {message}\\n", {args});
        usage(stderr);
        return 2;
    }}""" for condition, message, args in checks)


def emit(context: CContext) -> TargetCode:
    """Generate the solver's C: CasADi's code, the driver, the program and their documentation.

    Parameters
    ----------
    context : CContext
        Prefix and provenance; ``context.solver`` is the :class:`SolverSpec` (the integrator's
        functions and step rule).

    Returns
    -------
    TargetCode
        Sources ``<prefix>solver.c`` and ``<prefix>solver_casadi.c``, the private CasADi header and
        the program ``drift_ratio``.
    """
    spec = context.solver
    if not isinstance(spec, SolverSpec):
        raise ValueError("the solver target needs context.solver, a SolverSpec of the integrator")
    if tuple(spec.inputs) != tuple(_UNITS):
        raise ValueError(f"the solver's inputs {spec.inputs} are not {tuple(_UNITS)}")
    p, P = context.prefix, context.prefix.upper()
    casadi_c, casadi_h = _casadi_sources(spec, context)
    casadi_header = f"{p}solver_casadi.h"
    args = ", ".join(f"double {n}" for n in spec.inputs)
    n_state = spec.functions["chunk"].size1_in(0)

    header = "\n".join([
        f"/* Status codes of {p}drift_ratio. */",
        f"#define {P}OK 0          /* success */",
        f"#define {P}BAD_INPUT 1   /* an argument is not finite, K or J outside [0, {_K.high:g}], "
        f"tau1 outside [{_TAU1.low:g}, {_TAU1.high:g}] or length <= 0 */",
        f"#define {P}TOO_LONG 2    /* the flight needs more than {spec.rule.max_steps} steps */",
        f"#define {P}FAILURE 3     /* a generated function reported an error */",
        f"#define {P}NOT_FINITE 4  /* the result overflowed: parameters far outside the model's range */",
        "",
        emit_comment([
            f"{p}drift_ratio: y/(x - x1) at x - x1 = length, equations (20)-(22) integrated from",
            "tau = tau1 with y = ydot = 0, theta = theta1, thetadot = thetadot1 (fixed-step RK8, the",
            "same step count and arithmetic as rocket_sym.drift_ratio).",
            "",
            *(f"  {i}. {n} [{_UNITS[n][0]}]: {_UNITS[n][1]}" for i, n in enumerate(spec.inputs, 1)),
            f"  8. y_over_x [1]: output, written on {P}OK (and on {P}NOT_FINITE: the inf or nan).",
            f"Returns {P}OK, or {P}BAD_INPUT / {P}TOO_LONG / {P}FAILURE (y_over_x untouched) or",
            f"{P}NOT_FINITE (the fixed-step integration overflowed, e.g. for a huge K).",
            "Reentrant: all work space is on the stack.",
        ]),
        f"int {p}drift_ratio({args}, double *y_over_x);",
        "",
        emit_comment([f"{p}drift_ratio_steps: the RK8 step count {p}drift_ratio uses for this flight",
                      f"(tau1 > 0, length > 0, finite); -1 for invalid input or a count beyond "
                      f"{spec.rule.max_steps}."]),
        f"long long {p}drift_ratio_steps(double tau1, double length);",
        "",
        emit_comment([f"{p}status_message: a static English description of a status code."]),
        f"const char *{p}status_message(int status);",
    ])

    def call(name, inputs, outputs):
        fn = f"{p}solver_{name}"
        lines = [f"    const casadi_real *arg[{fn}_SZ_ARG + 1];",
                 f"    casadi_real *res[{fn}_SZ_RES + 1];",
                 f"    casadi_int iw[{fn}_SZ_IW + 1];",
                 f"    casadi_real w[{fn}_SZ_W + 1];",
                 "    int mem, flag;"]
        lines += [f"    arg[{i}] = {v};" for i, v in enumerate(inputs)]
        lines += [f"    res[{i}] = {v};" for i, v in enumerate(outputs)]
        lines += [f"    mem = {fn}_checkout();",
                  f"    flag = {fn}(arg, res, iw, w, mem);",
                  f"    {fn}_release(mem);",
                  "    return flag;"]
        return "\n".join(lines)

    n_steps_arg = "&n_steps_real"
    start_inputs = [f"&{n}" for n in spec.inputs] + [n_steps_arg]
    driver = f"""{context.banner()}

#include <math.h>
#include "{context.header_name}"
#include "{casadi_header}"

#define STATE_SIZE {n_state}
#define CHUNK {spec.rule.chunk}

/* The step-count rule of rocket_sym.codegen.scheme.steps_for_span, on the span of xi. */
{steps_rule_c(spec)}

static int finite_positive(double v) {{ return isfinite(v) && v > 0.0; }}

static int call_span(double tau1, double length, double *span)
{{
{call("span", ["&tau1", "&length"], ["span"])}
}}

static int call_start({args}, double n_steps_real, double *state)
{{
{call("start", start_inputs, ["state"])}
}}

static int call_chunk(const double *state, double *next)
{{
{call("chunk", ["state"], ["next"])}
}}

long long {p}drift_ratio_steps(double tau1, double length)
{{
    double span;
    if (!finite_positive(tau1) || !finite_positive(length)) return -1;
    if (call_span(tau1, length, &span) != 0 || !isfinite(span)) return -1;
    return steps_for_span(span, tau1);
}}

int {p}drift_ratio({args}, double *y_over_x)
{{
    double state[2][STATE_SIZE];
    long long n_steps, i;
    int cur = 0;
    if (!isfinite(K) || !isfinite(J) || !isfinite(B) || !isfinite(theta1) || !isfinite(thetadot1)
        || !(K >= 0.0 && K <= {float(_K.high)!r}) || !(J >= 0.0 && J <= {float(_J.high)!r})
        || !(tau1 >= {float(_TAU1.low)!r} && tau1 <= {float(_TAU1.high)!r})
        || !finite_positive(tau1) || !finite_positive(length) || y_over_x == 0)
        return {P}BAD_INPUT;
    n_steps = {p}drift_ratio_steps(tau1, length);
    if (n_steps < 0) return {P}TOO_LONG;
    if (call_start(K, J, B, tau1, theta1, thetadot1, length, (double)n_steps, state[0]) != 0)
        return {P}FAILURE;
    for (i = 0; i < n_steps / CHUNK; ++i) {{
        if (call_chunk(state[cur], state[1 - cur]) != 0) return {P}FAILURE;
        cur = 1 - cur;
    }}
    *y_over_x = state[cur][0] / length;
    return isfinite(*y_over_x) ? {P}OK : {P}NOT_FINITE;
}}

const char *{p}status_message(int status)
{{
    switch (status) {{
    case {P}OK: return "success";
    case {P}BAD_INPUT: return "bad input: every argument must be finite, 0 <= K <= {_K.high:g}, 0 <= J <= {_J.high:g}, {_TAU1.low:g} <= tau1 <= {_TAU1.high:g} and length > 0";
    case {P}TOO_LONG: return "the flight is too long: it needs more than {spec.rule.max_steps} integration steps";
    case {P}FAILURE: return "a generated function reported an error";
    case {P}NOT_FINITE: return "the result is not finite: the parameters are far outside the model's range";
    default: return "unknown status";
    }}
}}
"""
    names = " ".join(spec.inputs)
    main = f"""{context.banner()}

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "{context.header_name}"

static const char *const NAMES[7] = {{{", ".join(f'"{n}"' for n in spec.inputs)}}};

static void usage(FILE *out)
{{
    fputs("usage: {PROGRAM} {names}\\n"
          "  prints y/(x - x1) at x - x1 = length (units of lambda/2pi), equations (20)-(22)\\n"
          "  from tau = tau1 > 0 with y = ydot = 0, theta = theta1 [rad], thetadot = thetadot1.\\n",
          out);
}}

int main(int argc, char **argv)
{{
    double v[7], y_over_x;
    int i, status;
    if (argc == 2 && (strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "--help") == 0)) {{
        usage(stdout);
        return 0;
    }}
    if (argc != 8) {{
        fprintf(stderr, "{PROGRAM}: error: expected 7 arguments, got %d\\n", argc - 1);
        usage(stderr);
        return 2;
    }}
    for (i = 0; i < 7; ++i) {{
        char *end;
        v[i] = strtod(argv[i + 1], &end);
        if (end == argv[i + 1] || *end != '\\0' || !isfinite(v[i])) {{
            fprintf(stderr, "{PROGRAM}: error: %s must be a finite number, got '%s'\\n", NAMES[i], argv[i + 1]);
            usage(stderr);
            return 2;
        }}
    }}
{_argument_checks(PROGRAM)}
    status = {p}drift_ratio(v[0], v[1], v[2], v[3], v[4], v[5], v[6], &y_over_x);
    if (status != {P}OK) {{
        fprintf(stderr, "{PROGRAM}: error: %s\\n", {p}status_message(status));
        return (status == {P}BAD_INPUT || status == {P}TOO_LONG) ? 2 : 1;
    }}
    printf("%.17g\\n", y_over_x);
    return 0;
}}
"""
    readme = "\n".join([
        "## Trajectory solver (eqs. (20)-(22))",
        "",
        "CasADi's C generation of the integrator that `rocket_sym.drift_ratio` evaluates (fixed-step "
        f"RK8 in the blended variable xi = tau^2/2 + 2 tau, {spec.rule.chunk} steps per `chunk` call), with "
        f"the step count chosen as in Python: N = max({spec.rule.min_steps}, ceil(d * span)) rounded up to a "
        f"multiple of {spec.rule.chunk}·2^k, 2^k the largest power of two not above N/({spec.rule.bucket}·{spec.rule.chunk}), "
        f"where span is the growth of xi over the flight and the step density d is "
        f"{float(spec.rule.core_steps_per_xi)!r} for {float(spec.rule.core_tau1[0])!r} <= tau1 <= "
        f"{float(spec.rule.core_tau1[1])!r}, {float(spec.rule.steps_per_xi)!r} otherwise.",
        "",
        f"### `int {p}drift_ratio({args}, double *y_over_x)`",
        "",
        "| # | argument | unit | meaning |",
        "|---|---|---|---|",
        *(f"| {i} | `{n}` | {_UNITS[n][0]} | {_UNITS[n][1]} |" for i, n in enumerate(spec.inputs, 1)),
        "| 8 | `y_over_x` | 1 | output: y/(x - x1) at x - x1 = length |",
        "",
        f"Returns `{P}OK` (0), `{P}BAD_INPUT` (1: non-finite argument, K or J outside "
        f"[0, {_K.high:g}], tau1 outside [{_TAU1.low:g}, {_TAU1.high:g}] or length <= 0), "
        f"`{P}TOO_LONG` (2), `{P}FAILURE` (3) or `{P}NOT_FINITE` (4: the integration overflowed, e.g. "
        f"for a huge K; `y_over_x` then holds the inf or nan); "
        f"`{p}status_message(status)` describes each. Reentrant.",
        "",
        f"### `long long {p}drift_ratio_steps(double tau1, double length)`",
        "",
        "The RK8 step count the solver takes for this flight (-1 for invalid input).",
        "",
        f"### Program `{PROGRAM} {names}`",
        "",
        "Prints y/(x - x1) with 17 significant digits (the double exactly). Exit status 0 on success, "
        "2 with a usage message for a wrong argument count, a non-number, a non-finite value, "
        f"K or J outside [0, {_K.high:g}], tau1 outside [{_TAU1.low:g}, {_TAU1.high:g}], length <= 0 or a "
        "flight too long to integrate; "
        "1 with a message when "
        "the result is not finite.",
        "",
    ])
    return TargetCode(
        name=NAME,
        sources={f"{p}solver.c": driver, f"{p}solver_casadi.c": casadi_c},
        header=header,
        readme=readme,
        private_headers={casadi_header: casadi_h},
        program_sources={f"{PROGRAM}_main.c": main},
        programs=(CProgram(PROGRAM, f"{PROGRAM}_main.c", f"{PROGRAM} {names}"),),
    )
