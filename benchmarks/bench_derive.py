"""Time of ``rocket-sym derive`` by stage, and of the whole command in a fresh process; prints JSON.

Stages, each in the same process and in order (later stages reuse the earlier results, as the command
does): the SymPy derivation (``derive_all``), the dimensions of the parameters, the check of each section
module, and the three renderings.  The fresh-process time is what a user waits for.

Run: ``python benchmarks/bench_derive.py``.
"""

from __future__ import annotations

import json
import subprocess
import sys
import time


def _timed(function):
    start = time.perf_counter()
    value = function()
    return value, time.perf_counter() - start


def main() -> None:
    results: dict[str, float] = {}
    start = time.perf_counter()
    import sympy  # noqa: F401 - import time is part of what a user pays

    results["import_sympy_s"] = time.perf_counter() - start
    from rocket_sym.symbolic.dimensions import defined_dimensions
    from rocket_sym.symbolic.model import derive_all

    _, results["derive_all_s"] = _timed(derive_all)
    _, results["defined_dimensions_s"] = _timed(defined_dimensions)

    from derivation.check import check_section
    from derivation.sections import SECTIONS

    for section in SECTIONS:
        _, results[f"check_{section.name.split('.')[-1]}_s"] = _timed(lambda s=section: check_section(s))

    from derivation.command import render

    for fmt in ("json", "markdown", "latex"):
        _, results[f"render_{fmt}_s"] = _timed(lambda f=fmt: render(f))
    command = [sys.executable, "-m", "rocket_sym.cli", "derive", "--format", "json"]
    _, results["fresh_process_derive_json_s"] = _timed(
        lambda: subprocess.run(command, check=True, capture_output=True))
    print(json.dumps({name: round(value, 3) for name, value in results.items()}, indent=2))


if __name__ == "__main__":
    main()
