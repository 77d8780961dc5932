"""The ``rocket-sym`` command line: parse, call, render, map errors to exit codes.

Exit status: 0 success, 2 bad input (the message names the argument or field), 1 failure.
Each sub-command is implemented by a ``run(args) -> int`` function in the module named in
:data:`COMMANDS`; the module is imported only when its command runs, so ``rocket-sym tables`` never
pays for SymPy or matplotlib.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys

from rocket_sym.codegen.progress import QUIET_ENV
from rocket_sym.errors import InputError
from rocket_sym.notation import CASE_INPUTS

__all__ = ["main", "build_parser", "COMMANDS"]

COMMANDS: dict[str, str] = {
    "reproduce": "rocket_sym.report.reproduce",
    "derive": "derivation.command",
    "tables": "rocket_sym.report.tables",
    "trajectory": "rocket_sym.report.trajectory_command",
    "examples": "rocket_sym.report.examples",
    "fits": "rocket_sym.report.fits",
    "figures": "rocket_sym.report.figures",
    "convert": "rocket_sym.report.convert",
    "assess": "rocket_sym.report.assess",
    "codegen": "rocket_sym.report.codegen_command",
}
"""Sub-command name -> module providing ``run(args) -> int``."""


class _Parser(argparse.ArgumentParser):
    """argparse with the program's name in every error and exit status 2 (argparse's own)."""

    def error(self, message):  # noqa: D102 - argparse hook
        self.print_usage(sys.stderr)
        self.exit(2, f"{self.prog}: error: {message}\n")


def _number(name):
    def convert(text):
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be a number, got {text!r}") from None
        return value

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

    p = command("trajectory", "one trajectory of equations (20)-(22)",
                "One trajectory of the dimensionless equations (20)-(22), from launch at tau1 to "
                "x - x1 = LENGTH (units of lambda/2pi), sampled at POINTS points. The output echoes the "
                "parameters (JSON key 'parameters', CSV '#' header lines) and says when every disturbance "
                "(theta1, thetadot1, B) is zero.")
    defaults = {"theta1": 0.0, "thetadot1": 0.0, "length": 36.0}  # those of rocket_sym.trajectory
    for c in CASE_INPUTS:
        text = f"{c.meaning}, unit {c.unit}" + (f", {c.range_text()}" if c.range_text() else "")
        text += f" (report: {c.report_range}" + (f"; default {defaults[c.name]:g})" if c.name in defaults else ")")
        p.add_argument(f"--{c.name}", type=_number(f"--{c.name}"), required=c.name not in defaults,
                       default=defaults.get(c.name), help=text)
    p.add_argument("--points", type=int, default=361, help="number of output points, >= 2 (default 361)")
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
             "(deviations: sight corrections; dispersions: round to round), warning where an assumption of "
             "the report fails for this rocket.")):
        p = command(name, text, description)
        p.add_argument("rocket", metavar="ROCKET.toml", help="the rocket description file (see docs/physical.md)")
        _formats(p, ["markdown", "json"], "markdown", "markdown for reading, json for programs (stable keys)")
        if name == "convert":
            p.add_argument("--tau1", type=_number("--tau1"), action="append", metavar="T1",
                           help="a tau1 to find the launch speed for (repeatable; default .5 1 2 3)")
            p.add_argument("--B", type=_number("--B"), action="append", metavar="B",
                           help="a B to find the thrust offset for (repeatable; default 1)")

    p = command("codegen", "standalone C99 sources with a Makefile",
                "Generate standalone C99 (the parameters, the dispersion formulas and the integrator) with "
                "a header and a Makefile into DIR: 'make -C DIR' builds, with only a C compiler and libm, a "
                "library and the program drift_ratio. " + _OUT_RULE)
    p.add_argument("--out", required=True, metavar="DIR", help="output directory (required)")
    _force(p)
    p.add_argument("--targets", metavar="LIST", default=None,
                   help="comma-separated subset of parameters,dispersion,solver (default: all)")
    p.add_argument("--prefix", default="rs_", help="prefix of every exported C symbol (default rs_)")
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
    module = importlib.import_module(COMMANDS[args.command])
    extra = {}
    if args.command == "reproduce":
        # rocket_sym may not import derivation/ (docs/architecture.md): the command line hands it over.
        from derivation.command import render

        extra["render_derivation"] = render
    try:
        return int(module.run(args, **extra) or 0)
    except InputError as err:
        print(f"rocket-sym {args.command}: error: {err}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        return 0


if __name__ == "__main__":
    sys.exit(main())
