"""Assemble a standalone C99 project from the per-target emitters: sources, header, Makefile, README.

:data:`TARGETS` registers one emitter per target (each in its own module); :func:`render_c` calls the
chosen ones and lays out the project as text, :func:`generate_c` writes it to a directory.  The
project needs only a C99 compiler, ``ar`` and libm: ``make -C DIR`` builds ``lib<prefix>rocket.a``
and, with the ``solver`` target, the program ``drift_ratio``.

Examples
--------
>>> files = render_c(["parameters"], prefix="rs_").files
>>> sorted(files)
['Makefile', 'README.md', 'rs_parameters.c', 'rs_rocket.h']
>>> "Model hash:" in files["rs_rocket.h"]
True
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from rocket_sym.codegen import c_dispersion, c_parameters, c_solver
from rocket_sym.codegen.cache import atomic_write_bytes
from rocket_sym.codegen.c_printer import check_prefix, emit_comment
from rocket_sym.codegen.c_target import CContext
from rocket_sym.errors import InputError
from rocket_sym.outdir import check_output_directory, record_output

__all__ = ["TARGETS", "DEFAULT_PREFIX", "CProject", "render_c", "generate_c", "check_targets"]

TARGETS = {
    c_parameters.NAME: c_parameters.emit,
    c_dispersion.NAME: c_dispersion.emit,
    c_solver.NAME: c_solver.emit,
}
"""Target name -> emitter ``emit(context) -> TargetCode``, in the order they appear in the project."""

DEFAULT_PREFIX = "rs_"
"""Prefix of every exported C symbol unless another is chosen."""


@dataclass(frozen=True)
class CProject:
    """A rendered C project.

    Attributes
    ----------
    context : CContext
        Prefix, model hash, version.
    targets : tuple of TargetCode
        What each chosen emitter produced, in :data:`TARGETS` order.
    files : dict of str to str
        File name -> text, everything the directory holds.
    directory : pathlib.Path or None
        Where :func:`generate_c` wrote it.
    """

    context: CContext
    targets: tuple
    files: dict
    directory: Path | None = None

    @property
    def routines(self) -> dict:
        """Scalar formula functions by name (without prefix), from every target."""
        return {r.name: r for t in self.targets for r in t.routines}

    @property
    def programs(self) -> tuple:
        """The programs the Makefile builds."""
        return tuple(p for t in self.targets for p in t.programs)


def check_targets(targets) -> tuple[str, ...]:
    """Validate a selection of targets; ``None`` means all.

    Parameters
    ----------
    targets : iterable of str or None
        Names from :data:`TARGETS`.

    Returns
    -------
    tuple of str
        The chosen names, in :data:`TARGETS` order, without repeats.

    Raises
    ------
    InputError
        For an unknown name or an empty selection.

    Examples
    --------
    >>> check_targets(["solver", "parameters"])
    ('parameters', 'solver')
    >>> check_targets(["fortran"])
    Traceback (most recent call last):
    ...
    rocket_sym.errors.InputError: targets (--targets): unknown target 'fortran'; expected some of parameters, dispersion, solver
    """
    if targets is None:
        return tuple(TARGETS)
    if isinstance(targets, str):
        targets = [targets]
    chosen = list(targets)
    for name in chosen:
        if name not in TARGETS:
            raise InputError(f"targets (--targets): unknown target {name!r}; expected some of {', '.join(TARGETS)}")
    if not chosen:
        raise InputError(f"targets (--targets): no target chosen; expected some of {', '.join(TARGETS)}")
    return tuple(n for n in TARGETS if n in chosen)


def render_c(targets=None, prefix: str = DEFAULT_PREFIX) -> CProject:
    """Generate the C project as text, without writing it.

    Parameters
    ----------
    targets : iterable of str, optional
        Names from :data:`TARGETS` (all when omitted).
    prefix : str
        Prefix of every exported C symbol and of the header and library names.

    Returns
    -------
    CProject
        The files and what each target produced.

    Raises
    ------
    InputError
        Unknown target or bad prefix.
    """
    from rocket_sym import __version__
    from rocket_sym.codegen.cache import model_key

    chosen = check_targets(targets)
    check_prefix(prefix)
    context = CContext(prefix, model_key(), __version__)
    codes = tuple(TARGETS[name](context) for name in chosen)
    files = {}
    for code in codes:
        files.update(code.sources)
        files.update(code.private_headers)
        files.update(code.program_sources)
    files[context.header_name] = _header(context, codes)
    files["Makefile"] = _makefile(context, codes)
    files["README.md"] = _readme(context, codes)
    return CProject(context, codes, dict(sorted(files.items())))


def generate_c(out, targets=None, prefix: str = DEFAULT_PREFIX, *, force: bool = False) -> CProject:
    """Generate the C project into directory ``out``.

    Parameters
    ----------
    out : path-like
        Directory to write (created if missing).
    targets : iterable of str, optional
        Names from :data:`TARGETS` (all when omitted).
    prefix : str
        Symbol prefix (default ``"rs_"``).
    force : bool
        Write into an existing non-empty directory (files of the same name are overwritten, others
        are left alone).

    Returns
    -------
    CProject
        With ``directory`` set.

    Raises
    ------
    InputError
        ``out`` is a file, a non-empty directory that is not an unchanged previous output of ``codegen``
        (:mod:`rocket_sym.outdir`) without ``force``, or cannot be written; or as
        :func:`render_c`.
    """
    out = Path(out)
    check_output_directory(out, "codegen", force)
    project = render_c(targets, prefix)
    try:
        out.mkdir(parents=True, exist_ok=True)
        for name, text in project.files.items():
            atomic_write_bytes(out / name, text.encode())  # replaces a symbolic link, never follows it
        record_output(out, "codegen", list(project.files))
    except OSError as err:
        raise InputError(f"--out: cannot write to {str(out)!r}: {err.strerror or err}") from None
    return CProject(project.context, project.targets, project.files, out)


def _header(context: CContext, codes) -> str:
    guard = f"{context.stem.upper()}_H"
    parts = [
        context.banner(),
        f"#ifndef {guard}\n#define {guard}",
        "#ifdef __cplusplus\nextern \"C\" {\n#endif",
        *(emit_comment([f"Target '{c.name}'."]) + "\n\n" + c.header for c in codes),
        "#ifdef __cplusplus\n}\n#endif",
        f"#endif /* {guard} */",
    ]
    return "\n\n".join(parts) + "\n"


def _makefile(context: CContext, codes) -> str:
    sources = [name for c in codes for name in c.sources]
    objects = [name[:-2] + ".o" for name in sources]
    headers = [context.header_name, *(h for c in codes for h in c.private_headers)]
    programs = [p for c in codes for p in c.programs]
    comment = "\n".join(f"# {line}" for line in context.banner_lines())
    lines = [
        comment,
        "#",
        "# Needs only a C99 compiler, ar and libm.  make CC=clang CFLAGS='-O3' to change them.",
        "# The default -O2 -std=c99 is portable (no instruction-set flags); the Taylor kernel's lane loop",
        "# vectorises with e.g. CFLAGS='-O3 -march=native -fno-trapping-math'.  -std=c99 keeps gcc from",
        "# fusing a*b+c; fused multiply-adds (as in rocket-sym's own per-CPU builds) change the last bits.",
        "",
        "CC = cc",
        "AR = ar",
        "CFLAGS = -O2 -std=c99",
        "LDLIBS = -lm",
        "",
        f"LIB = {context.library_name}",
        f"OBJS = {' '.join(objects)}",
        f"HEADERS = {' '.join(headers)}",
        f"PROGRAMS = {' '.join(p.name for p in programs)}",
        "",
        "all: $(LIB) $(PROGRAMS)",
        "",
        "$(LIB): $(OBJS)",
        "\trm -f $@",
        "\t$(AR) rcs $@ $(OBJS)",
        "",
    ]
    for source, obj in zip(sources, objects):
        lines += [f"{obj}: {source} $(HEADERS)", f"\t$(CC) $(CFLAGS) -I. -c {source} -o {obj}", ""]
    for p in programs:
        lines += [f"{p.name}: {p.source} $(LIB) {context.header_name}",
                  f"\t$(CC) $(CFLAGS) -I. {p.source} $(LIB) $(LDFLAGS) $(LDLIBS) -o {p.name}", ""]
    lines += ["clean:", "\trm -f $(OBJS) $(LIB) $(PROGRAMS)", "", ".PHONY: all clean", ""]
    return "\n".join(lines)


def _readme(context: CContext, codes) -> str:
    files = sorted(name for c in codes for name in [*c.sources, *c.private_headers, *c.program_sources])
    programs = [p for c in codes for p in c.programs]
    lines = [
        f"# Generated C: {', '.join(c.name for c in codes)}",
        "",
        *context.banner_lines(),
        "",
        "## Build and use",
        "",
        "```sh",
        "make            # needs only a C99 compiler, ar and libm",
        "```",
        "",
        f"builds the static library `{context.library_name}`"
        + (f" and the program{'s' if len(programs) > 1 else ''} "
           + ", ".join(f"`{p.name}`" for p in programs) if programs else "") + ". "
        f"Include `{context.header_name}` and link with `{context.library_name} -lm`:",
        "",
        "```sh",
        f"cc -std=c99 -O2 -I DIR myprog.c DIR/{context.library_name} -lm",
        "```",
        "",
        f"Every exported symbol starts with `{context.prefix}`. All functions are pure (no global state) "
        "and reentrant. Floating point: the formulas agree with the NumPy evaluation of the same SymPy "
        "expressions to about 1e-15 relative, the solver with `rocket_sym.drift_ratio` to 1e-14 "
        "(rocket-sym's tests, the Makefile's flags). Flags that allow fused multiply-add contraction "
        "(gcc's GNU mode with `-march=native` on a CPU with FMA, clang's default `-ffp-contract=on` "
        "there) change the last digits; `-std=c99` keeps gcc from contracting.",
        "",
        "Files: " + ", ".join(f"`{f}`" for f in [context.header_name, *files, "Makefile"]) + ".",
        "",
    ]
    for c in codes:
        lines += [c.readme, ""]
    return "\n".join(lines).rstrip() + "\n"
