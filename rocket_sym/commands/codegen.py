"""``rocket-sym codegen --out DIR``: write the standalone C project (sources, header, Makefile, README).

The C generator lives in :mod:`rocket_sym.codegen.c_project`; the trajectory solver's C is the Taylor
kernel the Python API runs (:func:`rocket_sym.codegen.taylor_c.kernel_source`), generated in ``codegen``
itself, so this module only parses the command's arguments.

Examples
--------
>>> import tempfile
>>> project = generate(tempfile.mkdtemp(), targets=["parameters"], prefix="demo_")
>>> sorted(project.files)[:2]
['Makefile', 'README.md']
"""

from __future__ import annotations

from rocket_sym.codegen.c_project import DEFAULT_PREFIX, check_targets, generate_c

__all__ = ["run", "generate"]


def generate(out, targets=None, prefix: str = DEFAULT_PREFIX, *, force: bool = False):
    """Generate the C project for ``targets`` into ``out`` (:func:`rocket_sym.codegen.c_project.generate_c`).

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
    return generate_c(out, check_targets(targets), prefix, force=force)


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

