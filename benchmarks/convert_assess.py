"""Time ``rocket-sym convert`` and ``assess`` with a cold and a warm cache; print JSON.

Cold: a fresh ``ROCKET_SYM_CACHE_DIR`` (SymPy derivation, NumPy source generation, integrator JIT).
Warm: the same directory again (generated NumPy loaded from disk, no SymPy import).

Run from the repository root: ``python benchmarks/convert_assess.py``.
"""

import json
import os
import subprocess
import sys
import tempfile
import time
from importlib.resources import files


def _time(args, env) -> float:
    start = time.perf_counter()
    subprocess.run([sys.executable, "-m", "rocket_sym.cli", *args], env=env, check=True,
                   capture_output=True)
    return time.perf_counter() - start


def main() -> None:
    rocket = str(files("rocket_sym.data") / "generic.toml")
    results = {}
    with tempfile.TemporaryDirectory() as cache:
        env = {**os.environ, "ROCKET_SYM_CACHE_DIR": cache}
        for command in ("convert", "assess"):
            results[f"{command}_cold_s"] = _time([command, rocket, "--format", "json"], env)
            results[f"{command}_warm_s"] = min(_time([command, rocket, "--format", "json"], env)
                                               for _ in range(3))
    print(json.dumps(results, indent=2))


if __name__ == "__main__":
    main()
