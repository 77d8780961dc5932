"""The source files a cached object depends on: a module and every rocket_sym module it imports, transitively.

:func:`import_closure` reads the import statements of each file as text (anywhere in it, including the
imports inside functions; a name taken from a package whose ``__init__`` maps names to modules lazily
counts as that module, and so does a reference ``"rocket_sym.module:attribute"`` that is imported by name,
as the model registry :data:`rocket_sym.codegen.models.MODELS` does, so every user of the registry depends
on every registered model) and follows them within the package; nothing is imported, so computing a cache key
(:func:`rocket_sym.codegen.cache.model_key`) imports neither SymPy nor the model.  Reading is conservative:
an import written in a docstring's plain text counts too, which can only add a file to a key, never drop
one.  Files are re-read only when their size or modification time changed.

Examples
--------
>>> names = {p.name for p in import_closure([module_file("rocket_sym.symbolic.dimensionless")])}
>>> "quantities.py" in names, "taylor_c.py" in names
(True, False)
"""

from __future__ import annotations

import functools
import importlib.util
import re
from pathlib import Path

__all__ = ["package_root", "module_file", "import_closure", "source_bytes"]

_FROM = re.compile(r"^[ \t]*from[ \t]+(rocket_sym[\w.]*)[ \t]+import[ \t]+(\([^)]*\)|[^\n]*)", re.M)
_IMPORT = re.compile(r"^[ \t]*import[ \t]+(rocket_sym[\w.]*(?:[ \t]*,[ \t]*rocket_sym[\w.]*)*)", re.M)
_REFERENCE = re.compile(r"[\"'](rocket_sym(?:\.\w+)+):\w+[\"']")
_LAZY_ENTRY = re.compile(r"[\"'](\w+)[\"'][ \t]*:[ \t]*[\"'](rocket_sym[\w.]*)[\"']")


@functools.cache
def _installed_root() -> Path:
    return Path(importlib.util.find_spec("rocket_sym").origin).parent


def _package_root() -> Path:
    return _installed_root()


def package_root() -> Path:
    """``rocket_sym/`` on disk, found without importing anything.

    Returns
    -------
    pathlib.Path

    Examples
    --------
    >>> package_root().name
    'rocket_sym'
    """
    return _package_root()


def source_bytes(path) -> bytes:
    """The bytes of a source file, as read for its imports (re-read only when its size or time changed).

    Parameters
    ----------
    path : path-like
        A source file (of the package, or one a caller names).

    Returns
    -------
    bytes
        Its content, hashed into the cache key as read.

    Examples
    --------
    >>> b"def source_bytes" in source_bytes(module_file("rocket_sym.codegen.imports"))
    True
    """
    return _scanned(Path(path))[0]


def module_file(module: str) -> Path | None:
    """The file of module ``rocket_sym.a.b`` (a module or a package's ``__init__.py``), found without importing.

    Parameters
    ----------
    module : str
        A dotted module name inside rocket_sym.

    Returns
    -------
    pathlib.Path or None
        None when it is no file of the package.

    Examples
    --------
    >>> module_file("rocket_sym.codegen.cache").name, module_file("rocket_sym.codegen").name
    ('cache.py', '__init__.py')
    """
    base = _package_root().joinpath(*module.split(".")[1:])
    for candidate in (base.with_suffix(".py"), base / "__init__.py"):
        if candidate.is_file():
            return candidate
    return None


def _imported_modules(text: str) -> set[str]:
    """The ``rocket_sym`` modules a source imports, anywhere in it (also inside functions), and the parents
    each import runs; a name taken from a package's lazy map (``__init__``'s ``"name": "module"``) counts as
    the module it loads."""
    found = set(_REFERENCE.findall(text))  # "rocket_sym.module:attribute", imported by name (the model registry)
    for match in _IMPORT.finditer(text):
        found.update(m.strip() for m in match.group(1).split(","))
    for match in _FROM.finditer(text):
        package = match.group(1)
        found.add(package)
        names = re.findall(r"\w+", match.group(2).split("#")[0] if "(" not in match.group(2) else match.group(2))
        init = module_file(package)
        lazy = _lazy_map(init) if init is not None and init.name == "__init__.py" else {}
        for name in names:
            if name == "as":
                continue
            if module_file(f"{package}.{name}") is not None:
                found.add(f"{package}.{name}")
            elif name in lazy:
                found.add(lazy[name])
    with_parents = set()
    for module in found:
        parts = module.split(".")
        with_parents.update(".".join(parts[:i]) for i in range(1, len(parts) + 1))
    return with_parents


def _lazy_map(init: Path) -> dict:
    """``{"name": "rocket_sym.module"}`` of a package ``__init__`` that loads names lazily."""
    st = init.stat()
    return dict(_lazy_entries(init, st.st_mtime_ns, st.st_size))


@functools.lru_cache(maxsize=64)
def _lazy_entries(init: Path, mtime_ns: int, size: int) -> tuple:
    return tuple(_LAZY_ENTRY.findall(init.read_text(encoding="utf-8")))


def _scanned(path: Path) -> tuple[bytes, frozenset]:
    """A source file's bytes and the modules it imports, re-read only when its size or time changed."""
    st = path.stat()
    return _scan(path, st.st_mtime_ns, st.st_size)


@functools.lru_cache(maxsize=1024)
def _scan(path: Path, mtime_ns: int, size: int) -> tuple[bytes, frozenset]:
    data = path.read_bytes()
    return data, frozenset(_imported_modules(data.decode("utf-8")))


def import_closure(roots) -> list[Path]:
    """The source files ``roots`` depend on within rocket_sym: themselves and every module they import,
    transitively (read as text, nothing imported).

    Parameters
    ----------
    roots : iterable of path-like
        Source files (a model's module, the generator's module).

    Returns
    -------
    list of pathlib.Path
        Sorted, the roots included.

    Examples
    --------
    >>> names = {p.name for p in import_closure([module_file("rocket_sym.symbolic.dimensionless")])}
    >>> "quantities.py" in names, "taylor_c.py" in names
    (True, False)
    """
    seen, todo = set(), [Path(r) for r in roots]
    while todo:
        path = todo.pop()
        if path in seen:
            continue
        seen.add(path)
        for module in _scanned(path)[1]:
            found = module_file(module)
            if found is not None and found not in seen:
                todo.append(found)
    return sorted(seen)
