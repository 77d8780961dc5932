"""C target ``solver``: y/(x − x₁) of equations (20)-(22) on the Taylor kernel, with a status per argument.

The integrator is the Python API's own: the C text of :func:`rocket_sym.codegen.taylor_c.kernel_source`
(the Taylor-series recurrence SymPy derives from the model, order and step rule of
:mod:`rocket_sym.codegen.taylor`, structure of arrays) is written into the project as
``<prefix>taylor.c``, the very text the Python side compiles into its per-ISA libraries (with the
kernel prefix ``<prefix>taylor_``).  Around it ``<prefix>solver.c`` holds the one-case entry points
``<prefix>drift_ratio`` and ``<prefix>sensitivities``, which validate every argument against the bounds
of :mod:`rocket_sym.notation` (the table ``rocket_sym.drift_ratio`` validates with, printed here as a
C table) and return a status naming the argument refused and how (not a number, below or above the
accepted range); the program's ``main()`` only maps that status to its message and exit status.

Examples
--------
>>> low, open_, high, words = interval(CASE["tau1"])
>>> low, open_, high, words
(0.1, False, 10.0, '0.1 to 10')
>>> interval(CASE["length"])[1:]
(True, 1.7976931348623157e+308, 'finite and > 0')
>>> c_string("J of (18) is proportional to μ r_e²")
'"J of (18) is proportional to mu r_e^2"'
"""

from __future__ import annotations

import json
import re
import sys

from rocket_sym.codegen.c_printer import emit_comment
from rocket_sym.codegen.c_target import CContext, CProgram, TargetCode
from rocket_sym.notation import CASE, CASE_INPUTS

__all__ = ["emit", "NAME", "PROGRAM", "REASONS", "interval", "c_string", "kernel_prefix"]

NAME = "solver"
PROGRAM = "drift_ratio"

REASONS = {"NAN": 1, "BELOW": 2, "ABOVE": 3}
"""How an argument is refused (its status is ``BAD_ARGUMENT + 4 * index + reason``)."""

_BAD_ARGUMENT = 16
_LARGEST = sys.float_info.max

_ASCII = {"α": "alpha", "μ": "mu", "²": "^2", "₁": "1", "θ": "theta", "τ": "tau", "≥": ">=", "≤": "<="}
"""The notation's few non-ASCII characters, spelt out for C strings and comments."""


def c_string(text: str) -> str:
    """A C string literal of ``text`` in plain ASCII (the notation's Greek letters spelt out).

    Parameters
    ----------
    text : str
        The text (from :mod:`rocket_sym.notation`).

    Returns
    -------
    str
        The quoted literal, with ``"`` and ``\\`` escaped.

    Raises
    ------
    ValueError
        For a character that has no spelling in ASCII here.
    """
    spelt = "".join(_ASCII.get(ch, ch) for ch in text)
    if not spelt.isascii():
        raise ValueError(f"no ASCII spelling for {sorted(set(ch for ch in spelt if not ch.isascii()))} in {text!r}")
    return json.dumps(spelt)


def interval(case_input) -> tuple[float, bool, float, str]:
    """The accepted values of one case input: ``(low, low_open, high, words)``.

    Every argument must be finite; ``positive`` makes 0 an open lower bound; an unbounded side is
    the largest finite double, so ±infinity falls below or above.

    Parameters
    ----------
    case_input : rocket_sym.notation.CaseInput
        The table's entry.

    Returns
    -------
    tuple
        Lower bound, whether it is excluded, upper bound (all closed but ``low_open``), and the range in
        words.
    """
    c = case_input
    low_open = c.positive and (c.low is None or c.low <= 0)
    low = 0.0 if low_open else (float(c.low) if c.low is not None else -_LARGEST)
    high = float(c.high) if c.high is not None else _LARGEST
    if c.low is not None and c.high is not None:
        words = f"{c.low:g} to {c.high:g}"
    else:
        words = "finite and > 0" if low_open else "finite"
    return low, low_open, high, words


def _messages(c) -> dict:
    """The status message of each way of refusing ``c`` (the value is added by the caller)."""
    *_, words = interval(c)
    why_low = c.why_positive if c.positive and (c.low is None or c.low <= 0) else c.why_low

    def text(how, why):
        return f"{c.name} {how} the accepted range ({words})" + (f": {why}" if why else "")

    return {"NAN": text("is not a number, outside", ""), "BELOW": text("is below", why_low),
            "ABOVE": text("is above", c.why_high)}


def kernel_prefix(prefix: str) -> str:
    """Prefix of the Taylor kernel's symbols in a project of symbol prefix ``prefix``.

    Parameters
    ----------
    prefix : str
        The project's prefix (``rs_``).

    Returns
    -------
    str
        ``<prefix>taylor_``: for ``rs_`` the prefix of the Python side's library, so the kernel's text is
        the same.
    """
    return f"{prefix}taylor_"


def _table(p: str, P: str) -> str:
    """The bounds table and the status functions, C (file-local table, exported accessors)."""
    rows = []
    for c in CASE_INPUTS:
        low, low_open, high, words = interval(c)
        m = _messages(c)
        rows.append(f"    {{{c_string(c.name)}, {c_string(words)}, {low!r}, {int(low_open)}, {high!r},\n"
                    f"     {{{c_string(m['NAN'])},\n      {c_string(m['BELOW'])},\n      {c_string(m['ABOVE'])}}}}}")
    args = ", ".join(f"double {c.name}" for c in CASE_INPUTS)
    return f"""/* The accepted range of each argument (rocket_sym.notation, which rocket_sym.drift_ratio reads):
   low < v (low_open) or low <= v, v <= high; an unbounded side is the largest finite double, so
   +-infinity is above or below. */
static const struct {{
    const char *name, *range;
    double low;
    int low_open;
    double high;
    const char *message[3]; /* {P}NAN, {P}BELOW, {P}ABOVE */
}} ARGUMENTS[{P}N_ARGUMENTS] = {{
{("," + chr(10)).join(rows)}
}};

static int check_one(int i, double v)
{{
    if (v != v) return {P}ARGUMENT_STATUS(i, {P}NAN);
    if (ARGUMENTS[i].low_open ? !(v > ARGUMENTS[i].low) : !(v >= ARGUMENTS[i].low))
        return {P}ARGUMENT_STATUS(i, {P}BELOW);
    if (!(v <= ARGUMENTS[i].high)) return {P}ARGUMENT_STATUS(i, {P}ABOVE);
    return {P}OK;
}}

static int check_all(const double *v)
{{
    int i, status;
    for (i = 0; i < {P}N_ARGUMENTS; ++i)
        if ((status = check_one(i, v[i])) != {P}OK) return status;
    return {P}OK;
}}

int {p}check_arguments({args})
{{
    const double v[{P}N_ARGUMENTS] = {{{", ".join(c.name for c in CASE_INPUTS)}}};
    return check_all(v);
}}

int {p}status_argument(int status)
{{
    return status >= {_BAD_ARGUMENT} && status < {P}ARGUMENT_STATUS({P}N_ARGUMENTS, 0) ? (status - {_BAD_ARGUMENT}) / 4 : -1;
}}

int {p}status_reason(int status)
{{
    return {p}status_argument(status) >= 0 ? (status - {_BAD_ARGUMENT}) % 4 : 0;
}}

const char *{p}argument_name(int index)
{{
    return index >= 0 && index < {P}N_ARGUMENTS ? ARGUMENTS[index].name : 0;
}}

const char *{p}argument_range(int index)
{{
    return index >= 0 && index < {P}N_ARGUMENTS ? ARGUMENTS[index].range : 0;
}}

const char *{p}status_message(int status)
{{
    const int i = {p}status_argument(status), reason = {p}status_reason(status);
    if (i >= 0 && reason >= {P}NAN) return ARGUMENTS[i].message[reason - {P}NAN];
    switch (status) {{
    case {P}OK: return "success";
    case {P}NULL_OUTPUT: return "the output pointer is null";
    case {P}TOO_LONG: return "the flight is too long: it needs more than the kernel's limit of integration steps";
    case {P}NOT_FINITE: return "the result is not finite: it overflowed floating point (scale B, theta1 and thetadot1 down: the motion is linear in them)";
    default: return "unknown status";
    }}
}}"""


def _entry_points(p: str, P: str, k: str) -> str:
    """``<prefix>drift_ratio`` and ``<prefix>sensitivities``: check, one case through the kernel."""
    args = ", ".join(f"double {c.name}" for c in CASE_INPUTS)
    values = ", ".join(c.name for c in CASE_INPUTS)

    def body(kernel, n_out, out):
        return f"""{{
    const double v[{P}N_ARGUMENTS] = {{{values}}};
    const double *in[{P}N_ARGUMENTS];
    long long stride[{P}N_ARGUMENTS];
    double result[{n_out}], *columns[{n_out}];
    int i, status = check_all(v);
    if (status != {P}OK) return status;
    if ({out} == 0) return {P}NULL_OUTPUT;
    for (i = 0; i < {P}N_ARGUMENTS; ++i) {{
        in[i] = &v[i];
        stride[i] = 0;
    }}
    for (i = 0; i < {n_out}; ++i) columns[i] = &result[i];
    if ({k}{kernel}(0, 1, in, stride, columns) != 0) return {P}TOO_LONG;
    status = {P}OK;
    for (i = 0; i < {n_out}; ++i) {{
        {out}[i] = result[i];
        if (!isfinite(result[i])) status = {P}NOT_FINITE;
    }}
    return status;
}}"""

    return (f"int {p}drift_ratio({args}, double *y_over_x)\n{body('drift_ratio', 1, 'y_over_x')}\n\n"
            f"int {p}sensitivities({args}, double *values)\n{body('sensitivities', 5, 'values')}\n")


def _header(p: str, P: str, k: str) -> str:
    units = [f"  {i}. {c.name} [{c.unit}]: {c.meaning}; accepted: {interval(c)[3]}"
             for i, c in enumerate(CASE_INPUTS, 1)]
    names = ", ".join(c.name for c in CASE_INPUTS)
    args = ", ".join(f"double {c.name}" for c in CASE_INPUTS)
    indices = [f"#define {P}ARG_{c.name.upper()} {i}" for i, c in enumerate(CASE_INPUTS)]
    return "\n".join([
        f"/* Status codes of {p}drift_ratio, {p}sensitivities and {p}check_arguments. */",
        f"#define {P}OK 0           /* success */",
        f"#define {P}NULL_OUTPUT 1  /* the output pointer is null */",
        f"#define {P}TOO_LONG 2     /* the flight needs more steps than {k}max_steps() */",
        f"#define {P}NOT_FINITE 4   /* the result overflowed (written all the same) */",
        f"/* An argument out of range: {P}ARGUMENT_STATUS(index, reason), index {P}ARG_K .. {P}ARG_LENGTH, */",
        f"/* reason {P}NAN (not a number), {P}BELOW or {P}ABOVE its accepted range (+-inf: below, above). */",
        f"#define {P}ARGUMENT_STATUS(index, reason) ({_BAD_ARGUMENT} + 4 * (index) + (reason))",
        *(f"#define {P}{reason} {value}" for reason, value in REASONS.items()),
        f"#define {P}N_ARGUMENTS {len(CASE_INPUTS)}",
        *indices,
        "",
        emit_comment([
            f"{p}drift_ratio: y/(x - x1) at x - x1 = length, equations (20)-(22) integrated from tau = tau1",
            "with y = ydot = 0, theta = theta1, thetadot = thetadot1 by the Taylor kernel of rocket_sym.drift_ratio",
            f"({p}taylor.c: the same generated C; see the README for its order and step rule).",
            "",
            *units,
            f"  8. y_over_x [1]: output, written on {P}OK (and on {P}NOT_FINITE: the inf or nan).",
            f"Returns {P}OK, {P}ARGUMENT_STATUS(index, reason) for the first argument out of range (in the",
            f"order {names}), {P}NULL_OUTPUT or {P}TOO_LONG (output untouched), or {P}NOT_FINITE.",
            "Reentrant: all work space is on the stack.",
        ]),
        f"int {p}drift_ratio({args}, double *y_over_x);",
        "",
        emit_comment([f"{p}sensitivities: values[0] = y/(x - x1) as {p}drift_ratio gives it, values[1..4] its",
                      "derivatives with respect to tau1, K, J and B (the variational equations integrated by",
                      f"the same Taylor series); the same arguments and statuses as {p}drift_ratio."]),
        f"int {p}sensitivities({args}, double *values);",
        "",
        emit_comment([f"{p}check_arguments: the status {p}drift_ratio would return for these arguments' ranges",
                      f"({P}OK or {P}ARGUMENT_STATUS(index, reason)), without integrating."]),
        f"int {p}check_arguments({args});",
        "",
        emit_comment([f"{p}status_argument: the index of the argument a status refuses ({P}ARG_K ..), else -1;",
                      f"{p}status_reason: its reason ({P}NAN, {P}BELOW, {P}ABOVE), else 0;",
                      f"{p}argument_name, {p}argument_range: an argument's name and accepted range in words",
                      "(null for an index out of range);",
                      f"{p}status_message: a static English description of a status (an argument's names it,",
                      "its accepted range and why)."]),
        f"int {p}status_argument(int status);",
        f"int {p}status_reason(int status);",
        f"const char *{p}argument_name(int index);",
        f"const char *{p}argument_range(int index);",
        f"const char *{p}status_message(int status);",
        "",
        emit_comment([f"The Taylor kernel itself ({p}taylor.c), for batches: case c of input k read at",
                      f"in[k][c * stride[k]] ({names}; stride 0: one value for all cases), output j",
                      f"written to out[j][c]; no argument check (use {p}check_arguments). Returns 0, or 1 + the",
                      f"index of a case whose flight is invalid or longer than {k}max_steps() steps.",
                      f"{k}steps: the steps of one flight (-1: tau1 or length not finite and > 0)."]),
        f"long long {k}drift_ratio(long long first, long long n, const double *const *in, const long long *stride,",
        "                         double *const *out);",
        f"long long {k}sensitivities(long long first, long long n, const double *const *in,",
        "                         const long long *stride, double *const *out);",
        f"long long {k}steps(double tau1, double length);",
        f"int {k}lanes(void);",
        f"int {k}order(void);",
        f"long long {k}max_steps(void);",
    ])


def _main(context: CContext) -> str:
    p, P = context.prefix, context.prefix.upper()
    names = " ".join(c.name for c in CASE_INPUTS)
    n = len(CASE_INPUTS)
    return f"""{context.banner()}

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "{context.header_name}"

static void usage(FILE *out)
{{
    fputs("usage: {PROGRAM} {names}\\n"
          "  prints y/(x - x1) at x - x1 = length (units of lambda/2pi), equations (20)-(22)\\n"
          "  from tau = tau1 with y = ydot = 0, theta = theta1 [rad], thetadot = thetadot1.\\n",
          out);
}}

int main(int argc, char **argv)
{{
    double v[{n}], y_over_x;
    int i, status;
    if (argc == 2 && (strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "--help") == 0)) {{
        usage(stdout);
        return 0;
    }}
    if (argc != {n + 1}) {{
        fprintf(stderr, "{PROGRAM}: error: expected {n} arguments, got %d\\n", argc - 1);
        usage(stderr);
        return 2;
    }}
    for (i = 0; i < {n}; ++i) {{
        char *end;
        v[i] = strtod(argv[i + 1], &end);
        if (end == argv[i + 1] || *end != '\\0') {{
            fprintf(stderr, "{PROGRAM}: error: %s must be a number (%s), got '%s'\\n", {p}argument_name(i),
                    {p}argument_range(i), argv[i + 1]);
            usage(stderr);
            return 2;
        }}
    }}
    /* The library checks every argument against the one bounds table; here its status becomes words. */
    status = {p}drift_ratio(v[0], v[1], v[2], v[3], v[4], v[5], v[6], &y_over_x);
    if ({p}status_argument(status) >= 0) {{
        fprintf(stderr, "{PROGRAM}: error: %s, got '%s'\\n", {p}status_message(status),
                argv[1 + {p}status_argument(status)]);
        usage(stderr);
        return 2;
    }}
    if (status == {P}TOO_LONG) {{
        const long long steps = {p}taylor_steps(v[3], v[{n - 1}]); /* -1: beyond 2^53 */
        fprintf(stderr, "{PROGRAM}: error: length = '%s' is too long a flight from tau1 = '%s': it needs ", argv[{n}],
                argv[4]);
        if (steps < 0) fprintf(stderr, "more than 2^53 integration steps");
        else fprintf(stderr, "%lld integration steps", steps);
        fprintf(stderr, ", more than the limit of %lld\\n", {p}taylor_max_steps());
        return 2;
    }}
    if (status != {P}OK) {{
        /* Not finite: the inputs overflowed (bad input, as in Python's InputError); anything else is a failure. */
        fprintf(stderr, "{PROGRAM}: error: %s\\n", {p}status_message(status));
        return status == {P}NOT_FINITE ? 2 : 1;
    }}
    printf("%.17g\\n", y_over_x);
    return 0;
}}
"""


def _readme(p: str, P: str, k: str) -> str:
    from rocket_sym.codegen.taylor import MAX_STEPS, MIN_STEPS, ORDER, XI_PER_STEP

    args = ", ".join(f"double {c.name}" for c in CASE_INPUTS)
    names = " ".join(c.name for c in CASE_INPUTS)
    return "\n".join([
        "## Trajectory solver (eqs. (20)-(22))",
        "",
        f"Integrator: the Taylor-series kernel of `rocket_sym.drift_ratio` (`{p}taylor.c`, the same C text "
        "rocket-sym generates from the SymPy model and compiles for the Python API: the recurrence of the "
        "Taylor coefficients derived from the right-hand side, the case index innermost). Each flight is cut "
        f"into n = max({MIN_STEPS}, ceil((xi_end - xi1) / {XI_PER_STEP!r})) steps equal in the blended "
        "variable xi = x + 2 tau (the yaw phase advances by about one radian per unit of xi at most), each "
        f"step one Taylor series of order {ORDER} in tau; flights needing more than {MAX_STEPS} steps are "
        "refused. Relative error within 3.3e-11 over the accepted range (tau1 0.1 to 10, K and J 0 to 2, "
        "up to 100 yaw cycles; rocket-sym's docs/numerics.md). Agreement with Python (rocket-sym's tests, "
        "built with this Makefile's flags): bit for bit with the Python side's library of the same arithmetic "
        "(`ROCKET_SYM_ISA=generic`, no fused multiply-adds) on the report's 288 cases and random cases across "
        "the accepted range (gcc, x86-64); with `rocket_sym.drift_ratio` on a CPU whose library fuses "
        "multiply-adds, within 1e-14 relative on the 288 cases and 1e-13 of the size of the separate effects "
        "of B, theta1 and thetadot1 on random flights up to 100 yaw cycles (the last bits, accumulated over "
        "the steps).",
        "",
        f"### `int {p}drift_ratio({args}, double *y_over_x)`",
        "",
        "| # | argument | unit | meaning | accepted |",
        "|---|---|---|---|---|",
        *(f"| {i} | `{c.name}` | {c.unit} | {c.meaning} | {interval(c)[3]} |" for i, c in enumerate(CASE_INPUTS, 1)),
        "| 8 | `y_over_x` | 1 | output: y/(x - x1) at x - x1 = length | |",
        "",
        f"Every argument is checked against its accepted range (the bounds table of `rocket_sym.notation`, "
        f"which the Python API reads too). Returns `{P}OK` (0); for the first argument out of range "
        f"`{P}ARGUMENT_STATUS(index, reason)`, index `{P}ARG_K` (0) to `{P}ARG_LENGTH` (6) and reason "
        f"`{P}NAN`, `{P}BELOW` or `{P}ABOVE` (infinities are below or above), which "
        f"`{p}status_argument(status)` and `{p}status_reason(status)` take apart; `{P}NULL_OUTPUT` (1), "
        f"`{P}TOO_LONG` (2: more than `{k}max_steps()` steps) or `{P}NOT_FINITE` (4: the result "
        "overflowed, e.g. for theta1 = 1e308; it is written all the same). "
        f"`{p}status_message(status)` describes each (for an argument: its name, accepted range and why); "
        f"`{p}argument_name(i)` and `{p}argument_range(i)` give the table's words. Reentrant.",
        "",
        f"### `int {p}sensitivities({args}, double *values)`",
        "",
        "values[0] = y/(x - x1), values[1..4] = its derivatives with respect to tau1, K, J and B (the "
        "variational equations, integrated by the same Taylor series); arguments and statuses as "
        f"`{p}drift_ratio`.",
        "",
        f"### `int {p}check_arguments({args})`",
        "",
        f"The status `{p}drift_ratio` would return for the arguments' ranges, without integrating.",
        "",
        f"### Batches: `{k}drift_ratio`, `{k}sensitivities`, `{k}steps`",
        "",
        f"The kernel's own entry points (declared in the header): `{k}drift_ratio(first, n, in, stride, out)` "
        "runs cases `first` to `first + n - 1`, input k of case c read at `in[k][c * stride[k]]` (stride 0 "
        "for a value shared by all cases), output j written to `out[j][c]`; cases go in blocks of "
        "`RS_LANES` (8 unless defined when compiling), vectorised by the compiler when the build allows "
        f"it (e.g. `make CFLAGS='-O3 -march=native -fno-trapping-math'`). No argument check: use "
        f"`{p}check_arguments` first. (The one-case entry points run the same kernel compiled for one lane, "
        f"`{p}taylor1_*` in `{p}solver.c`.)",
        "",
        f"### Program `{PROGRAM} {names}`",
        "",
        "Prints y/(x - x1) with 17 significant digits. Exit status 0 on success; 2 with a message and the "
        "usage for a wrong argument count, a non-number, an argument outside its accepted range (the "
        "message, from the library's status, names the argument, its value and the accepted range) or a "
        "flight too long to integrate, or a result that is not finite (the inputs overflowed floating point, "
        "as Python refuses them); 1 for any other failure.",
        "",
    ])


def emit(context: CContext) -> TargetCode:
    """Generate the solver's C: the Taylor kernel, the checked entry points, the program, their docs.

    Parameters
    ----------
    context : CContext
        The symbol prefix (the kernel's symbols get ``<prefix>taylor_``) and the provenance of the files.

    Returns
    -------
    TargetCode
        Sources ``<prefix>taylor.c`` (the kernel, for batches) and ``<prefix>solver.c`` (bounds table,
        checks, and the one-case entry points on the same kernel text compiled for one lane) and the
        program ``drift_ratio``.
    """
    from rocket_sym.codegen.taylor_c import kernel_source

    p, P = context.prefix, context.prefix.upper()
    k, one = kernel_prefix(p), f"{p}taylor1_"
    source = kernel_source(k)
    exported = re.findall(rf"^(?:long long|int) {k}(\w+)\(", source, re.M)
    kernel = f"{context.banner()}\n\n{source}"
    driver = f"""{context.banner()}

#include <math.h>
#include "{context.header_name}"

/* The one-case entry points run the kernel of {p}taylor.c compiled here for blocks of one case
   (RS_LANES 1: a block of more lanes would integrate the one case once per lane); its exported
   names become {one}* so that they do not clash with those of {p}taylor.o (the batch kernel). */
#undef RS_LANES
#define RS_LANES 1
{chr(10).join(f"#define {k}{name} {one}{name}" for name in exported)}
#include "{p}taylor.c"
{chr(10).join(f"#undef {k}{name}" for name in exported)}

{_table(p, P)}

{_entry_points(p, P, one)}"""
    return TargetCode(
        name=NAME,
        sources={f"{p}solver.c": driver, f"{p}taylor.c": kernel},
        header=_header(p, P, k),
        readme=_readme(p, P, k),
        program_sources={f"{PROGRAM}_main.c": _main(context)},
        programs=(CProgram(PROGRAM, f"{PROGRAM}_main.c", f"{PROGRAM} {' '.join(c.name for c in CASE_INPUTS)}"),),
    )
