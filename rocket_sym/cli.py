"""The ``rocket-sym`` command line: parse, call, render, map errors to exit codes.

Exit status: 0 success, 2 bad input (the message names the argument or field), 1 failure.
Each sub-command is implemented by a ``run(args) -> int`` function in the module named in
:data:`COMMANDS`; the module is imported only when its command runs, so ``rocket-sym tables`` never
pays for SymPy or matplotlib.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from rocket_sym.errors import InputError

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


def build_parser() -> argparse.ArgumentParser:
    """Build the argument parser of the contract in ``design.md`` section 2."""
    parser = _Parser(prog="rocket-sym",
                     description="NOL Ballistics Research Report 103 (1965) as checked, executable "
                                 "mathematics: derivation with unit checks and errata, the 288 "
                                 "trajectories, figures, worked examples, physical rockets to errors "
                                 "in mils, and standalone C.",
                     epilog="Exit status: 0 success, 2 bad input, 1 failure.")
    parser.add_argument("--version", action="version", version=_version())
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True

    p = sub.add_parser("reproduce", help="reproduce the whole report into DIR")
    p.add_argument("--out", default="rocket-sym-report", metavar="DIR",
                   help="output directory (default ./rocket-sym-report)")
    p.add_argument("--pdf", action="store_true",
                   help="also compile tables.tex and derivation.tex to PDF with the first TeX engine found "
                        "(pdflatex, lualatex, xelatex, tectonic); skipped with a notice when there is none")

    p = sub.add_parser("derive", help="the derivation of equations (1)-(43), unit checks and errata")
    p.add_argument("--format", choices=["markdown", "json", "latex"], default="markdown")

    p = sub.add_parser("tables", help="the report's Tables 1-24 (288 trajectories)")
    p.add_argument("--format", choices=["markdown", "csv", "json", "latex"], default="markdown")
    p.add_argument("--length", type=_number("--length"), default=36.0,
                   help="distance flown x - x1, in units of lambda/2pi (default 36)")

    p = sub.add_parser("trajectory", help="one trajectory of equations (20)-(22)",
                       description="One trajectory of the dimensionless equations (20)-(22), from launch "
                                   "at tau1 to x - x1 = LENGTH (units of lambda/2pi).")
    meanings = {
        "K": "coupling parameter K, eq. (17), 0 to 2 (report: 0 to .20)",
        "J": "jet damping parameter J, eq. (18), 0 to 2 (report: 0 to .50)",
        "B": "thrust moment bias parameter B, eq. (19) (report: 0 or 1)",
        "tau1": "dimensionless launch time tau1, eq. (24), > 0 (report: .5 to 3)",
    }
    for name, meaning in meanings.items():
        p.add_argument(f"--{name}", type=_number(f"--{name}"), required=True, help=meaning)
    p.add_argument("--theta1", type=_number("--theta1"), default=0.0,
                   help="initial yaw angle, radians (default 0; the weathercocking case is 1)")
    p.add_argument("--thetadot1", type=_number("--thetadot1"), default=0.0,
                   help="initial dimensionless yaw rate d theta/d tau, eq. (25) (default 0)")
    p.add_argument("--length", type=_number("--length"), default=36.0,
                   help="distance flown x - x1, units of lambda/2pi (default 36 = 5.73 yaw cycles)")
    p.add_argument("--points", type=int, default=361, help="number of output points (default 361)")
    p.add_argument("--format", choices=["csv", "json"], default="csv")

    p = sub.add_parser("examples", help="the report's worked numerical examples")
    p.add_argument("--format", choices=["markdown", "json"], default="markdown")

    p = sub.add_parser("fits", help="the empirical formulas (28)-(30), checked and refitted")
    p.add_argument("--format", choices=["markdown", "json"], default="markdown")

    p = sub.add_parser("figures", help="draw figures 1-13")
    p.add_argument("--out", default="rocket-sym-figures", metavar="DIR")
    p.add_argument("--format", choices=["png", "pdf", "svg"], default="png")

    for name, text in (("convert", "physical rocket data -> dimensionless parameters"),
                       ("assess", "physical rocket data -> predicted deviations and dispersions")):
        p = sub.add_parser(name, help=text)
        p.add_argument("rocket", metavar="ROCKET.toml")
        p.add_argument("--format", choices=["markdown", "json"], default="markdown")
        if name == "convert":
            p.add_argument("--tau1", type=_number("--tau1"), action="append", metavar="T1",
                           help="a tau1 to find the launch speed for (repeatable; default .5 1 2 3)")
            p.add_argument("--B", type=_number("--B"), action="append", metavar="B",
                           help="a B to find the thrust offset for (repeatable; default 1)")

    p = sub.add_parser("codegen", help="standalone C99 sources with a Makefile")
    p.add_argument("--out", required=True, metavar="DIR")
    p.add_argument("--force", action="store_true", help="overwrite a non-empty DIR")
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
    module = importlib.import_module(COMMANDS[args.command])
    extra = {}
    if args.command == "reproduce":
        # rocket_sym may not import derivation/ (design.md section 1): the command line hands it over.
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
