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
    "validate": "rocket_sym.report.validate",
    "codegen": "rocket_sym.report.codegen_command",
    "montecarlo": "rocket_sym.report.montecarlo",
    "cache": "rocket_sym.report.cache_command",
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


def _integer(name):
    def convert(text):
        try:
            return int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be an integer, got {text!r}") from None

    convert.__name__ = name
    return convert


def build_parser() -> argparse.ArgumentParser:
    """Build the argument parser of the contract in ``docs/contracts.md``."""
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

    p = sub.add_parser("derive", help="the derivation of equations (1)-(43), unit checks and errata")
    p.add_argument("--format", choices=["markdown", "json", "latex"], default="markdown")

    p = sub.add_parser("tables", help="the report's Tables 1-24 (288 trajectories)")
    p.add_argument("--format", choices=["markdown", "csv", "json", "latex"], default="markdown")
    p.add_argument("--length", type=_number("--length"), default=36.0,
                   help="distance flown x - x1, in units of lambda/2pi (default 36)")

    p = sub.add_parser("trajectory", help="one trajectory of equations (20)-(22), or of the fuller model",
                       description="One trajectory of the dimensionless equations (20)-(22), from launch "
                                   "at tau1 to x - x1 = LENGTH (units of lambda/2pi); with --model full "
                                   "ROCKET.toml, the rocket's own flight in the fuller model (SI units) to "
                                   "--range metres or --time seconds.")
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
        p.add_argument(f"--{c.name}", type=_number(f"--{c.name}"), default=defaults.get(c.name), help=text)
    p.add_argument("--roll-rate", dest="roll_rate", type=_number("--roll-rate"), default=None,
                   help="roll rate at launch per unit tau, omega_hat = Omega k^(-1/4): integrate the rolling "
                        "two-plane model (adds z, z_over_x, theta_z, phi; docs/rolling.md)")
    p.add_argument("--roll-acceleration", dest="roll_acceleration", type=_number("--roll-acceleration"),
                   default=0.0, help="roll acceleration per unit tau^2 (with --roll-rate; default 0)")
    p.add_argument("--roll-phase", dest="roll_phase", type=_number("--roll-phase"), default=0.0,
                   help="direction of the thrust offset at launch, rad from +y toward +z (with --roll-rate)")
    p.add_argument("--inertia-ratio", dest="inertia_ratio", type=_number("--inertia-ratio"), default=0.0,
                   help="I_x/I, the gyroscopic term (with --roll-rate; default 0)")
    p.add_argument("--trim", type=_number("--trim"), default=0.0,
                   help="body-fixed trim angle, rad, in the thrust offset's direction (with --roll-rate)")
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
                       ("assess", "physical rocket data -> predicted deviations and dispersions"),
                       ("validate", "each error source: linear theory, fuller model, each assumption's effect")):
        p = sub.add_parser(name, help=text)
        p.add_argument("rocket", metavar="ROCKET.toml")
        p.add_argument("--format", choices=["markdown", "json"], default="markdown")
        if name == "convert":
            p.add_argument("--tau1", type=_number("--tau1"), action="append", metavar="T1",
                           help="a tau1 to find the launch speed for (repeatable; default .5 1 2 3)")
            p.add_argument("--B", type=_number("--B"), action="append", metavar="B",
                           help="a B to find the thrust offset for (repeatable; default 1)")

    p = sub.add_parser("montecarlo", help="Monte Carlo dispersion beside the linear error budget",
                       description="Monte Carlo over the [uncertainty] and [disturbances] of a rocket file: "
                                   "mean deviation, dispersion, CEP and ellipses in mils, each source's share "
                                   "of the variance, beside the linear budget from assess's sources. The same "
                                   "seed gives the same numbers to the last bit, serially or on any number of "
                                   "Dask workers.")
    p.add_argument("rocket", metavar="ROCKET.toml")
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
                   help="base samples of the Sobol indices (default min(samples, 8192); 0 for none)")
    p.add_argument("--format", choices=["markdown", "json"], default="markdown")
    p.add_argument("--out", default=None, metavar="DIR",
                   help="also write montecarlo.json, montecarlo.md and the figures into DIR")

    p = sub.add_parser("codegen", help="standalone C99 sources with a Makefile")
    p.add_argument("--out", required=True, metavar="DIR")
    p.add_argument("--force", action="store_true", help="overwrite a non-empty DIR")
    p.add_argument("--targets", metavar="LIST", default=None,
                   help="comma-separated subset of parameters,dispersion,solver (default: all)")
    p.add_argument("--prefix", default="rs_", help="prefix of every exported C symbol (default rs_)")

    p = sub.add_parser("cache", help="the on-disk cache of generated code: info, or clear it")
    p.add_argument("action", choices=["info", "clear"])
    p.add_argument("--format", choices=["markdown", "json"], default="markdown")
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
