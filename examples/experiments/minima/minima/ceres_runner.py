"""Ceres Solver on the same cost, through the project's own Ceres program.

tests/bench/ceres/bench_ceres (built when CMake finds Ceres; Debian:
libceres-dev) already minimises exactly this cost: Levenberg-Marquardt,
DENSE_SCHUR, one thread, analytic derivatives, P2 and P3 on spheres (the
projective gauge left to the damping), unit 4-vector points, lines as
orthonormal pairs with the library's Grassmannian retraction.  It reads a
start in the "tftrefine 1" text format that tests/bench/bench_refine.c
--export writes (its comment documents the fields).  This module writes
that format itself, from any start, in the frames of cost.Problem (any
per-image similarity will do, because residuals are divided by the frame's
scale), runs the program with --converge-only (Ceres to its own
convergence; the "target" rule of bench_refine comparisons makes no sense
here) and reads its "RESULT ceres" lines.
"""

from __future__ import annotations

import os
import subprocess
import tempfile
from dataclasses import dataclass
from typing import List, Optional, Sequence

import numpy as np

from .cost import Problem, State, to_normalised

MAX_ITER = 500  # as the library's default iteration limit

#: "Ceres X.Y.Z, ..." from the last run's first line (for the report)
banner = ""


@dataclass
class CeresRun:
    cost: float          # Ceres's final cost, pixels^2
    initial: float       # its cost of the start (checks the file)
    seconds: float       # wall time of Solve() (includes its preprocessing)
    iterations: int
    termination: str


def _fmt(values) -> str:
    return " ".join("%.17g" % v for v in np.ravel(values))


def write_start(path: str, pb: Problem, start_px: State,
                lib_initial: float = 0.0, lib_final: float = 0.0) -> None:
    """The start in bench_ceres's input format; the library's costs go in
    the "ours" line (only printed by bench_ceres, timings left 0)."""
    s = to_normalised(pb, start_px)
    with open(path, "w") as f:
        f.write("tftrefine 1\nsize %d %d\n" % (pb.n, pb.m))
        f.write("scale %s\n" % _fmt(pb.scale))
        f.write("P2 %s\nP3 %s\n" % (_fmt(s.P[1]), _fmt(s.P[2])))
        f.write("ours 0 0 0 %.17g %.17g 0 0 0 0\n" % (lib_initial, lib_final))
        for i in range(pb.n):
            f.write("p %s %s\n" % (_fmt(pb.u[:, i]), _fmt(s.X[i])))
        for j in range(pb.m):
            f.write("l %s %s %s\n" % (_fmt(pb.q[:, j]), _fmt(np.zeros(3)),
                                      _fmt(s.L[j])))


def _parse(stdout: str) -> List[CeresRun]:
    out = []
    for line in stdout.splitlines():
        f = line.split()
        if len(f) >= 17 and f[:2] == ["RESULT", "ceres"]:
            # fields: n m best med cpu solves final tbest tmed tcpu tsolves
            # tfinal initial iterations termination
            out.append(CeresRun(cost=float(f[8]), initial=float(f[14]),
                                seconds=float(f[4]), iterations=int(f[15]),
                                termination=f[16]))
    return out


def run_ceres(program: str, cases: Sequence[tuple]) -> List[Optional[CeresRun]]:
    """Ceres from each (Problem, pixel start, lib initial, lib final) of
    cases, in one run of bench_ceres; None for every case if it fails."""
    if not cases:
        return []
    with tempfile.TemporaryDirectory(prefix="minima_ceres_") as tmp:
        paths = []
        for k, (pb, start, li, lf) in enumerate(cases):
            paths.append(os.path.join(tmp, "start_%d.txt" % k))
            write_start(paths[-1], pb, start, li, lf)
        env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
        proc = subprocess.run([program, "--runs", "1", "--converge-only",
                               "--max-iter", str(MAX_ITER)] + paths,
                              capture_output=True, text=True, env=env)
    global banner
    first = proc.stdout.split("\n", 1)[0]
    if first.startswith("bench_ceres: "):
        banner = first[len("bench_ceres: "):]
    runs = _parse(proc.stdout) if proc.returncode == 0 else []
    if len(runs) != len(cases):
        return [None] * len(cases)
    return list(runs)
