"""The generated standalone C solver against rocket_sym.drift_ratio on the report's 288 cases; prints JSON.

Generates the ``solver`` target into a temporary directory, builds it with ``make`` at the Makefile's
flags (``-O2 -std=c99``), with ``-march=native`` added, and with ``-O2 -march=native`` in the
compiler's default GNU mode (where gcc contracts ``a*b + c`` into fused multiply-adds), and with ``-O3
-march=native -fno-trapping-math`` (the Taylor kernel's lane loop vectorised), and measures for each build: time per
case of ``rs_drift_ratio`` (a C loop over the 288 cases, repeated), how many values are bit-identical to
the single-case ``rocket_sym.drift_ratio`` and the largest relative difference.  Also the time to
generate and to build.

Run: ``python benchmarks/bench_codegen_c.py``.
"""

from __future__ import annotations

import json
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import rocket_sym
from rocket_sym.numeric.integrator import CASE_INPUTS
from rocket_sym.commands.codegen import generate
from rocket_sym.report.grid import LENGTH, case_arrays, report_cases

_LOOP = r"""#include <stdio.h>
#include <time.h>
#include "rs_rocket.h"
/* Reads the cases, prints each y/x, then the seconds per case of REPEAT passes over all of them. */
#define REPEAT 20
int main(void)
{
    static double c[1000][7], y[1000];
    int n = 0, i, r;
    clock_t t0;
    while (n < 1000 && scanf("%lf %lf %lf %lf %lf %lf %lf", &c[n][0], &c[n][1], &c[n][2], &c[n][3],
                             &c[n][4], &c[n][5], &c[n][6]) == 7) ++n;
    t0 = clock();
    for (r = 0; r < REPEAT; ++r)
        for (i = 0; i < n; ++i)
            if (rs_drift_ratio(c[i][0], c[i][1], c[i][2], c[i][3], c[i][4], c[i][5], c[i][6], &y[i])) return 1;
    for (i = 0; i < n; ++i) printf("%.17g\n", y[i]);
    printf("%.6e\n", (double)(clock() - t0) / CLOCKS_PER_SEC / REPEAT / n);
    return 0;
}
"""


def _build(directory: Path, cflags: str) -> tuple[Path, float]:
    subprocess.run(["make", "-s", "-C", str(directory), "clean"], check=True, capture_output=True)
    start = time.perf_counter()
    subprocess.run(["make", "-s", "-C", str(directory), f"CFLAGS={cflags}"], check=True, capture_output=True)
    (directory / "loop.c").write_text(_LOOP)
    program = directory / "loop"
    subprocess.run(["cc", *cflags.split(), "-I", str(directory), str(directory / "loop.c"),
                    str(directory / "librs_rocket.a"), "-lm", "-o", str(program)], check=True)
    return program, time.perf_counter() - start


def main() -> int:
    arrays = case_arrays(report_cases())
    cases = [[float(arrays[n][i]) for n in CASE_INPUTS[:-1]] + [LENGTH] for i in range(len(arrays["K"]))]
    python = np.array([rocket_sym.drift_ratio(*c) for c in cases])
    start = time.perf_counter()
    batch = rocket_sym.drift_ratio(**arrays, length=LENGTH)
    python_batch_time = time.perf_counter() - start
    result = {"machine": platform.machine(), "python": sys.version.split()[0], "cases": len(cases),
              "python_batch_seconds_288": python_batch_time,
              "python_batch_max_rel_vs_single": float(np.max(np.abs(batch - python) / np.abs(python)))}
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp)
        start = time.perf_counter()
        generate(out, targets=["solver"])
        result["generate_seconds"] = time.perf_counter() - start
        builds = (("O2_std_c99", "-O2 -std=c99"), ("O2_std_c99_march_native", "-O2 -std=c99 -march=native"),
                  ("O2_gnu_march_native", "-O2 -march=native"),
                  ("O3_gnu_march_native_vectorised", "-O3 -march=native -fno-trapping-math"))
        for label, cflags in builds:
            program, build_seconds = _build(out, cflags)
            done = subprocess.run([str(program)], input="\n".join(" ".join(map(repr, c)) for c in cases),
                                  capture_output=True, text=True, check=True)
            values = np.array(done.stdout.split()[:-1], float)
            relative = np.abs(values - python) / np.abs(python)
            result[label] = {"build_seconds": build_seconds,
                             "seconds_per_case": float(done.stdout.split()[-1]),
                             "bit_identical": int(np.sum(values == python)),
                             "max_rel_difference": float(relative.max())}
    print(json.dumps(result, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
