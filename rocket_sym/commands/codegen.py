"""``rocket-sym codegen --out DIR``: write the standalone C project (sources, header, Makefile, README).

The C generator lives in :mod:`rocket_sym.codegen.c_project`; the trajectory solver's C comes from the
integrator's own CasADi functions (:func:`rocket_sym.numeric.integrator.generated`), which this module
hands to it (``codegen`` may not import ``numeric``: the layering of ``docs/architecture.md``).

Examples
--------
>>> import tempfile
>>> project = generate(tempfile.mkdtemp(), targets=["parameters"], prefix="demo_")
>>> sorted(project.files)[:2]
['Makefile', 'README.md']
"""

from __future__ import annotations

from pathlib import Path

from rocket_sym.codegen.c_project import DEFAULT_PREFIX, check_targets, generate_c
from rocket_sym.codegen.c_solver import SolverSpec

__all__ = ["run", "generate", "solver_spec"]


def solver_spec() -> SolverSpec:
    """The integrator the Python API runs, as the C generator's :class:`SolverSpec`.

    Returns
    -------
    SolverSpec
        ``start`` (the report's case, :func:`rocket_sym.codegen.planar.case_start`), ``chunk`` and
        ``span`` of the planar model's generated functions and its registration's step rule.

    Examples
    --------
    >>> solver_spec().rule.chunk
    4
    """
    from rocket_sym.codegen import flight, kernels, planar, scheme
    from rocket_sym.codegen.models import MODELS
    from rocket_sym.numeric import integrator

    functions = integrator.generated()
    return SolverSpec(
        functions={"start": planar.case_start(functions), "chunk": functions["chunk"], "span": functions["span"]},
        rule=MODELS[integrator.MODEL].steps,
        inputs=integrator.CASE_INPUTS,
        source_files=tuple(Path(m.__file__) for m in (flight, kernels, planar, scheme)),
    )


def generate(out, targets=None, prefix: str = DEFAULT_PREFIX, *, force: bool = False):
    """Generate the C project for ``targets`` into ``out``, supplying the integrator when needed.

    Parameters
    ----------
    out : path-like
        Directory (created; a non-empty one only with ``force``).
    targets : iterable of str, optional
        From :data:`rocket_sym.codegen.c_project.TARGETS`; all when omitted.
    prefix : str
        Prefix of the exported C symbols.
    force : bool
        Overwrite generated files in a non-empty directory.

    Returns
    -------
    rocket_sym.codegen.c_project.CProject
        What was written.
    """
    chosen = check_targets(targets)
    spec = solver_spec() if "solver" in chosen else None
    return generate_c(out, chosen, prefix, force=force, solver=spec)


def run(args) -> int:
    """Run ``rocket-sym codegen``.

    Parameters
    ----------
    args : argparse.Namespace
        ``out``, ``force``, and optionally ``targets`` (comma-separated) and ``prefix``.

    Returns
    -------
    int
        0 on success (bad input raises :class:`~rocket_sym.errors.InputError`: exit 2).
    """
    targets = getattr(args, "targets", None)
    if isinstance(targets, str):
        targets = [t.strip() for t in targets.split(",") if t.strip()]
    prefix = getattr(args, "prefix", None)
    prefix = DEFAULT_PREFIX if prefix is None else prefix
    project = generate(args.out, targets, prefix, force=args.force)
    programs = ", ".join(p.name for p in project.programs)
    print(f"wrote {len(project.files)} files to {project.directory} "
          f"(targets: {', '.join(t.name for t in project.targets)}); build with `make -C {project.directory}`"
          + (f" (library {project.context.library_name}, programs: {programs})" if programs else ""))
    return 0

