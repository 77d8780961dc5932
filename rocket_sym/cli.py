"""The ``rocket-sym`` command line: parse, call, render, map errors to exit codes.

Exit status: 0 success, 2 bad input (the message names the argument or field), 1 failure.
Each sub-command is implemented by a ``run(args) -> int`` function in the module named in
:data:`COMMANDS`; the module is imported only when its command runs, so ``rocket-sym tables`` never
pays for SymPy or matplotlib.
"""

from __future__ import annotations

import argparse
import importlib
import math
import os
import sys

from rocket_sym.codegen.progress import QUIET_ENV
from rocket_sym.errors import InputError
from rocket_sym.notation import CASE_INPUTS

__all__ = ["main", "build_parser", "join_negative_numbers", "COMMANDS"]

COMMANDS: dict[str, str] = {
    "reproduce": "rocket_sym.commands.reproduce",
    "derive": "derivation.command",
    "tables": "rocket_sym.commands.tables",
    "trajectory": "rocket_sym.commands.trajectory",
    "examples": "rocket_sym.commands.examples",
    "fits": "rocket_sym.commands.fits",
    "figures": "rocket_sym.commands.figures",
    "convert": "rocket_sym.commands.convert",
    "assess": "rocket_sym.commands.assess",
    "validate": "rocket_sym.commands.validate",
    "codegen": "rocket_sym.commands.codegen",
    "montecarlo": "rocket_sym.commands.montecarlo",
    "cache": "rocket_sym.commands.cache",
}
"""Sub-command name -> module providing ``run(args) -> int``."""


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def join_negative_numbers(argv: list[str]) -> list[str]:
    """``--opt -1e308`` as ``--opt=-1e308``, so that argparse takes a negative number for a value.

    argparse reads a token that starts with ``-`` as an option unless it looks like ``-1`` or ``-.5``
    (no exponent, no ``-inf``, no ``-nan``): ``--roll-rate -1e308`` would fail with "expected one
    argument".  Every command's values that start with ``-`` are numbers (no positional argument is
    one), so a long option followed by anything ``float`` reads is joined to it; ``--opt=value`` is
    argparse's own form and works for every option.  Tokens after ``--`` are left alone.

    Parameters
    ----------
    argv : list of str
        The arguments.

    Returns
    -------
    list of str

    Examples
    --------
    >>> join_negative_numbers(["trajectory", "--roll-rate", "-1e308", "--K", "-.5", "--B", "1"])
    ['trajectory', '--roll-rate=-1e308', '--K=-.5', '--B', '1']
    >>> join_negative_numbers(["--", "--x", "-1"])
    ['--', '--x', '-1']
    """
    out, i = [], 0
    while i < len(argv):
        token = argv[i]
        if token == "--":
            return out + argv[i:]
        following = argv[i + 1] if i + 1 < len(argv) else None
        if (token.startswith("--") and "=" not in token and following is not None
                and following.startswith("-") and _is_number(following)):
            out.append(f"{token}={following}")
            i += 2
        else:
            out.append(token)
            i += 1
    return out


class _Parser(argparse.ArgumentParser):
    """argparse with the program's name in every error, exit status 2 (argparse's own), and negative
    numbers in any form as option values (:func:`join_negative_numbers`)."""

    def error(self, message):  # noqa: D102 - argparse hook
        self.print_usage(sys.stderr)
        self.exit(2, f"{self.prog}: error: {message}\n")

    def parse_known_args(self, args=None, namespace=None):  # noqa: D102 - argparse hook
        args = sys.argv[1:] if args is None else list(args)
        return super().parse_known_args(join_negative_numbers(args), namespace)


class _Given(argparse.Action):
    """Store an option's value and remember that it was given on the command line (``args.given``), so a
    command can refuse an option that does not apply even when its value equals the default."""

    def __call__(self, parser, namespace, values, option_string=None):  # noqa: D102 - argparse hook
        setattr(namespace, self.dest, values)
        namespace.given = (*getattr(namespace, "given", ()), self.dest)


def _number(name):
    def convert(text):
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be a number, got {text!r}") from None
        if not math.isfinite(value):
            raise argparse.ArgumentTypeError(f"{name} must be a finite number, got {text!r}")
        return value

    convert.__name__ = name
    return convert


def _integer(name):
    def convert(text):
        try:
            return int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be an integer, got {text!r}") from None

    convert.__name__ = name
    return convert


_OUT_RULE = ("DIR is created if missing; an existing DIR must be empty or hold this command's own previous "
             "output, unchanged, unless --force.")

_QUIET_HELP = ("no notices or progress on standard error (generating and compiling on first use, the parts "
               "of reproduce, each figure); errors are still reported (also ROCKET_SYM_QUIET=1)")


def _formats(p, choices, default, what):
    p.add_argument("--format", choices=choices, default=default,
                   help=f"output format: {what} (default {default})")


def _force(p):
    p.add_argument("--force", action="store_true",
                   help="write into a non-empty DIR that is not this command's unchanged previous output "
                        "(files of the same names are replaced, others left alone)")


def build_parser() -> argparse.ArgumentParser:
    """Build the argument parser of the contract in ``docs/contracts.md``."""
    parser = _Parser(prog="rocket-sym",
                     description="NOL Ballistics Research Report 103 (1965) as checked, executable "
                                 "mathematics: derivation with unit checks and errata, the 288 "
                                 "trajectories, figures, worked examples, physical rockets to errors "
                                 "in mils, and standalone C.",
                     epilog="Exit status: 0 success, 2 bad input, 1 failure. 'rocket-sym COMMAND --help' "
                            "describes each command.")
    parser.add_argument("--version", action="version", version=_version())
    parser.add_argument("--quiet", "-q", action="store_true", help=_QUIET_HELP)
    # --quiet also after the command (rocket-sym assess --quiet ...); SUPPRESS keeps the global value.
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--quiet", "-q", action="store_true", default=argparse.SUPPRESS, help=_QUIET_HELP)
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True

    def command(name, help, description):
        return sub.add_parser(name, help=help, description=description, parents=[common])

    p = command("reproduce", "reproduce the whole report into DIR",
                "Reproduce the whole report into DIR: the derivation with its errata (derivation.md, .json, "
                ".tex), Tables 1-24 (tables.md, .csv, .json, .tex), figures 1-13 and the error plots of "
                "(28)-(30) (figures/), the worked examples and the empirical fits, with an index.md that "
                "links it all, says what matched the report and what did not. " + _OUT_RULE)
    p.add_argument("--out", default="rocket-sym-report", metavar="DIR",
                   help="output directory (default ./rocket-sym-report)")
    p.add_argument("--pdf", action="store_true",
                   help="also compile tables.tex and derivation.tex to PDF with the first TeX engine found "
                        "(pdflatex, lualatex, xelatex, tectonic); skipped with a notice when there is none")
    _force(p)

    p = command("derive", "the derivation of equations (1)-(43), unit checks and errata",
                "Rebuild every equation of the report with SymPy from the physical quantities, check the "
                "units of the printed and derived forms term by term, and compare them: ok, or an erratum "
                "with its kind and reason.")
    _formats(p, ["markdown", "json", "latex"], "markdown",
             "markdown for reading, json for programs (stable keys), latex a standalone document")

    p = command("tables", "the report's Tables 1-24 (288 trajectories)",
                "Integrate the 288 trajectories of Tables 1-24 and print y/(x - x1) at x - x1 = LENGTH "
                "beside the values printed in Tables 1-12, compared at their printed precision.")
    _formats(p, ["markdown", "csv", "json", "latex"], "markdown",
             "markdown for reading, csv one row per trajectory, json, latex a standalone document")
    p.add_argument("--length", type=_number("--length"), default=36.0,
                   help="distance flown x - x1, in units of lambda/2pi (default 36, the report's; printed "
                        "values are compared only at 36)")

    p = command("trajectory", "one trajectory of equations (20)-(22), or of the fuller model",
                "One trajectory of the dimensionless equations (20)-(22), from launch at tau1 to "
                "x - x1 = LENGTH (units of lambda/2pi), sampled at POINTS points; with --roll-rate, of the "
                "rolling two-plane model; with --model full ROCKET.toml, the rocket's own flight in the fuller "
                "model (SI units) to --range metres or --time seconds. The output echoes the parameters (JSON "
                "key 'parameters', CSV '#' header lines) and says when every disturbance (theta1, thetadot1, "
                "B) is zero.")
    p.add_argument("rocket", nargs="?", metavar="ROCKET.toml", help="the rocket file (--model full only)")
    p.add_argument("--model", choices=["linear", "full"], default="linear",
                   help="linear: the report's equations (default); full: the fuller planar model")
    p.add_argument("--range", type=_number("--range"), default=None, dest="range_m", metavar="R",
                   help="--model full: fly to x = R metres from the launch point")
    p.add_argument("--time", type=_number("--time"), default=None, dest="time_s", metavar="T",
                   help="--model full: fly for T seconds from launch")
    defaults = {"theta1": 0.0, "thetadot1": 0.0, "length": 36.0}  # those of rocket_sym.trajectory
    # Required with --model linear (checked in main: argparse cannot make them depend on --model).
    p.set_defaults(linear_required=tuple(c.name for c in CASE_INPUTS if c.name not in defaults), subparser=p)
    for c in CASE_INPUTS:
        text = f"{c.meaning}, unit {c.unit}" + (f", {c.range_text()}" if c.range_text() else "")
        text += f" (report: {c.report_range}" + (f"; default {defaults[c.name]:g})" if c.name in defaults else ")")
        if c.name not in defaults:
            text += " (required with --model linear)"
        p.add_argument(f"--{c.name}", type=_number(f"--{c.name}"), default=defaults.get(c.name), help=text,
                       action=_Given)
    p.add_argument("--roll-rate", dest="roll_rate", type=_number("--roll-rate"), default=None, action=_Given,
                   help="roll rate at launch per unit tau, omega_hat = Omega k^(-1/4): integrate the rolling "
                        "two-plane model (adds z, z_over_x, theta_z, phi; docs/rolling.md)")
    p.add_argument("--roll-acceleration", dest="roll_acceleration", type=_number("--roll-acceleration"), action=_Given,
                   default=0.0, help="roll acceleration per unit tau^2 (with --roll-rate; default 0)")
    p.add_argument("--roll-phase", dest="roll_phase", type=_number("--roll-phase"), action=_Given, default=0.0,
                   help="direction of the thrust offset at launch, rad from +y toward +z (with --roll-rate)")
    p.add_argument("--inertia-ratio", dest="inertia_ratio", type=_number("--inertia-ratio"), action=_Given, default=0.0,
                   help="I_x/I, the gyroscopic term (with --roll-rate; default 0)")
    p.add_argument("--trim", type=_number("--trim"), action=_Given, default=0.0,
                   help="body-fixed trim angle, rad, in the thrust offset's direction (with --roll-rate)")
    p.add_argument("--points", type=_integer("--points"), action=_Given, default=361, help="number of output points, >= 2 (default 361)")
    _formats(p, ["csv", "json"], "csv", "csv one row per sample, json the arrays (stable keys)")

    p = command("examples", "the report's worked numerical examples",
                "The report's worked numerical examples (weathercocking, cross flow, off-axis thrust, roll), "
                "computed from the derived formulas and the integrator, with the report's values beside.")
    _formats(p, ["markdown", "json"], "markdown", "markdown for reading, json for programs (stable keys)")

    p = command("fits", "the empirical formulas (28)-(30), checked and refitted",
                "Check the empirical formulas (28)-(30) against the computed y/x at the 16 table points and "
                "on a fine grid, find which case each really fits, and refit each in the same form.")
    _formats(p, ["markdown", "json"], "markdown", "markdown for reading, json for programs (stable keys)")

    p = command("figures", "draw figures 1-13",
                "Draw the report's figures 1-13 from computed trajectories into DIR as fig01 ... fig13. "
                + _OUT_RULE)
    p.add_argument("--out", default="rocket-sym-figures", metavar="DIR",
                   help="output directory (default ./rocket-sym-figures)")
    _formats(p, ["png", "pdf", "svg"], "png", "the image file format")
    _force(p)

    for name, text, description in (
            ("convert", "physical rocket data -> dimensionless parameters",
             "Read a rocket description file (TOML; every dimensional value with its unit) and compute the "
             "report's parameters lambda, k, K, J, B, tau1, echoing every input in SI, with the launch speed "
             "and thrust offset that would give chosen tau1 and B."),
            ("assess", "physical rocket data -> predicted deviations and dispersions",
             "Read a rocket description file and predict each error source of its [disturbances] in mils "
             "(deviations: sight corrections; dispersions: round to round), at x - x1 = 36 and at burnout, "
             "with a total, warning where an assumption of the report fails for this rocket."),
            ("validate", "each error source: linear theory, fuller model, each assumption's effect",
             "Compute every error source of assess with the linear theory, with the fuller planar model, "
             "and with the fuller model with one of the report's assumptions at a time restored; say how "
             "much each assumption moves each source.")):
        p = command(name, text, description)
        p.add_argument("rocket", metavar="ROCKET.toml", help="the rocket description file (docs/rocket-file.md)")
        _formats(p, ["markdown", "json"], "markdown", "markdown for reading, json for programs (stable keys)")
        if name == "convert":
            p.add_argument("--tau1", type=_number("--tau1"), action="append", metavar="T1",
                           help="a tau1 to find the launch speed for (repeatable; default .5 1 2 3)")
            p.add_argument("--B", type=_number("--B"), action="append", metavar="B",
                           help="a B to find the thrust offset for (repeatable; default 1)")

    p = command("montecarlo", "Monte Carlo dispersion beside the linear error budget",
                "Monte Carlo over the [uncertainty] and [disturbances] of a rocket file: "
                "mean deviation, dispersion, CEP and ellipses in mils, each source's share "
                "of the variance, beside the linear budget from assess's sources. The same "
                "seed gives the same numbers to the last bit, serially or on any number of "
                "Dask workers.")
    p.add_argument("rocket", metavar="ROCKET.toml", help="the rocket description file with its [uncertainty]")
    p.add_argument("--samples", type=_integer("--samples"), default=100000,
                   help="number of samples (default 100000)")
    p.add_argument("--seed", type=_integer("--seed"), default=0, help="seed of the random streams (default 0)")
    p.add_argument("--model", default="linear", metavar="linear|rolling|full",
                   help="model integrated per sample (default linear: the report's planar model)")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--workers", type=_integer("--workers"), default=None, metavar="N",
                       help="start a local Dask cluster of N worker processes")
    where.add_argument("--scheduler", default=None, metavar="ADDRESS",
                       help="use an existing Dask scheduler (tcp://host:8786)")
    p.add_argument("--sobol-samples", type=_integer("--sobol-samples"), default=None, metavar="M",
                   help="base samples of the Sobol indices, at most --samples (default min(samples, 8192); 0 for none)")
    _formats(p, ["markdown", "json"], "markdown", "markdown for reading, json for programs (stable keys)")
    p.add_argument("--out", default=None, metavar="DIR",
                   help="also write montecarlo.json, montecarlo.md and the figures into DIR")

    p = command("codegen", "standalone C99 sources with a Makefile",
                "Generate standalone C99 (the parameters, the dispersion formulas and the integrator) with "
                "a header and a Makefile into DIR: 'make -C DIR' builds, with only a C compiler and libm, a "
                "library and the program drift_ratio. " + _OUT_RULE)
    p.add_argument("--out", required=True, metavar="DIR", help="output directory (required)")
    _force(p)
    p.add_argument("--targets", metavar="LIST", default=None,
                   help="comma-separated subset of parameters,dispersion,solver (default: all)")
    p.add_argument("--prefix", default="rs_", help="prefix of every exported C symbol (default rs_)")

    p = command("cache", "the on-disk cache of generated code: info, or clear it",
                "Show the on-disk cache of generated and compiled code (key directories, sizes, quarantined "
                "entries), or clear it (the next run regenerates what it needs).")
    p.add_argument("action", choices=["info", "clear"], help="info: list the cache; clear: remove it")
    _formats(p, ["markdown", "json"], "markdown", "markdown for reading, json for programs")
    return parser


def _version() -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return f"rocket-sym {version('rocket-sym')}"
    except PackageNotFoundError:
        return "rocket-sym (not installed)"


def main(argv: list[str] | None = None) -> int:
    """Run the command line; return the exit status.

    Parameters
    ----------
    argv : list of str, optional
        Arguments without the program name; ``sys.argv[1:]`` when omitted.

    Returns
    -------
    int
        0 on success, 2 on bad input, 1 on failure.
    """
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.quiet:
        # The notices of rocket_sym.codegen.progress read it (and so do processes started from here).
        os.environ[QUIET_ENV] = "1"
    if args.command == "trajectory" and args.model == "linear":
        missing = [f"--{n}" for n in args.linear_required if getattr(args, n) is None]
        if missing:
            args.subparser.error(f"the following arguments are required: {', '.join(missing)}")
    module = importlib.import_module(COMMANDS[args.command])
    extra = {}
    if args.command == "reproduce":
        # rocket_sym may not import derivation/ (docs/architecture.md): the command line hands it over.
        from derivation.command import render

        extra["render_derivation"] = render
    try:
        if os.environ.get("ROCKET_SYM_ISA"):
            # Checked for every command, not only where a compiled kernel happens to be loaded.
            from rocket_sym.numeric.taylor import requested_level

            requested_level()
        return int(module.run(args, **extra) or 0)
    except InputError as err:
        print(f"rocket-sym {args.command}: error: {err}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        return 0
    except OSError as err:
        # A file or directory the command had to read or write (a full disk, a read-only folder).
        where = f"{err.filename}: " if err.filename else ""
        print(f"rocket-sym {args.command}: error: {where}{err.strerror or err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
