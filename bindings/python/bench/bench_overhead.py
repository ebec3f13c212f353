#!/usr/bin/env python3
"""Overhead of the Python binding: trifocal.solve(points, refine=False)
against the same library call sequence made from C and from raw ctypes.

    python bench_overhead.py [--points 100] [--lines 0] [--check 0.10]

Three timings of the same synthetic scene (seeded) in one process:

  C        bench_solve.c (next to this file), compiled here with cc as a
           shared object against the library (include/ from the source
           tree; the library is --lib, else the one trifocal loaded) and
           called once per batch through ctypes: the loop and the clocks
           run in C, with caller-owned arrays;
  ctypes   the same sequence through bare ctypes (no error checks, no
           conversions, preallocated buffers);
  solve    trifocal.solve(points, lines, refine=False): arrays in, a Result
           with numpy arrays out.

Batches (default: single calls) of the three sides are interleaved, the
order rotating. For each batch both the wall-clock time and the CPU time of
the calling thread are taken; CPU time does not count time when other
processes have the core, so it is the figure to trust on a loaded machine.
Reported per side: median and minimum; per pair: the median over batches of
the paired relative difference (solve's batch against the adjacent batch of
the other side). OPENBLAS_NUM_THREADS defaults to 1 here (same for every
side; the 27 x 27 problems are far too small to gain from threads).

--instructions also runs each side under valgrind's callgrind and reports
instructions per call: a deterministic figure for the work the wrapper adds.

With --check X the exit status is 1 if the overhead of solve over C is above
X (a fraction): in instructions with --instructions (deterministic: the
choice for CI), else in CPU time (paired median). The tensors of all sides
must be bit-identical (exit 1 otherwise).
"""

from __future__ import annotations

import argparse
import ctypes
import ctypes.util
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from ctypes import byref, c_double, c_size_t, c_void_p

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

import trifocal  # noqa: E402
from trifocal._capi import ctype  # noqa: E402
from trifocal._generated import PROTOTYPES  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
_wall = time.perf_counter
_cpu = time.thread_time


def make_scene(n, m, seed=1, noise=0.5):
    """n points and m segments seen by three cameras (pixels), seeded."""
    rng = np.random.default_rng(seed)
    K = np.array([[800.0, 0, 256], [0, 800.0, 256], [0, 0, 1]])
    cams = []
    for v in range(3):
        a = rng.normal(scale=0.15, size=3) if v else np.zeros(3)
        ax = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
        R = np.eye(3) + ax + ax @ ax / 2.0
        U, _, Vt = np.linalg.svd(R)
        R = U @ Vt
        t = rng.normal(scale=0.6, size=3) if v else np.zeros(3)
        cams.append(K @ np.hstack([R, t[:, None]]))

    def project(X):
        out = []
        for P in cams:
            x = (P @ np.vstack([X.T, np.ones(len(X))])).T
            out.append(x[:, :2] / x[:, 2:] + rng.normal(scale=noise,
                                                          size=(len(X), 2)))
        return out

    X = rng.uniform([-2, -2, 4], [2, 2, 8], size=(n, 3))
    pts = np.hstack(project(X))
    A = rng.uniform([-2, -2, 4], [2, 2, 8], size=(m, 3))
    B = A + rng.normal(scale=1.5, size=(m, 3))
    pa, pb = project(A), project(B)
    segs = np.hstack([np.hstack([pa[v], pb[v]]) for v in range(3)]) \
        if m else np.empty((0, 12))
    return pts, segs


class RawSequence:
    """The library sequence through bare ctypes (own CDLL, no errcheck)."""

    def __init__(self, path, pts, segs):
        lib = ctypes.CDLL(path)
        for name in ("tft_problem_create", "tft_problem_destroy",
                     "tft_add_points", "tft_add_lines", "tft_solve",
                     "tft_get_tensor", "tft_get_tensor_linear",
                     "tft_get_singular_values", "tft_get_cameras",
                     "tft_get_epipoles", "tft_get_fundamental",
                     "tft_get_residuals", "tft_get_points", "tft_get_lines",
                     "tft_get_feature_residuals"):
            ret, params = PROTOTYPES[name]      # the generated prototypes
            f = getattr(lib, name)
            f.argtypes = [ctype(t) for t in params]
            f.restype = ctype(ret)
        self.lib = lib
        self.n, self.m = len(pts), len(segs)
        self.pts = np.ascontiguousarray(pts, dtype=np.float64)
        self.segs = np.ascontiguousarray(segs, dtype=np.float64)
        self.out = np.empty(145 + 5 * self.n + 7 * self.m + 1)
        self.fin = np.empty(self.n + 1, dtype=np.uint8)

    def run(self, iterations):
        L = self.lib
        n, m = self.n, self.m
        xp = self.pts.ctypes.data if n else None
        sp = self.segs.ctypes.data if m else None
        a = self.out.ctypes.data
        fin = self.fin.ctypes.data if n else None
        o_pts = a + 8 * 145 if n else None
        o_lin = a + 8 * (145 + 3 * n) if m else None
        o_pres = a + 8 * (145 + 3 * n + 6 * m) if n else None
        o_lres = a + 8 * (145 + 4 * n + 6 * m) if m else None
        h = c_void_p()
        c0, t0 = _cpu(), _wall()
        for _ in range(iterations):
            rc = L.tft_problem_create(byref(h))
            p = h.value
            rc |= L.tft_add_points(p, xp, n)
            rc |= L.tft_add_lines(p, sp, m)
            rc |= L.tft_solve(p)
            rc |= L.tft_get_tensor(p, a)
            rc |= L.tft_get_tensor_linear(p, a + 216)
            rc |= L.tft_get_singular_values(p, a + 432)
            rc |= L.tft_get_cameras(p, a + 648)
            rc |= L.tft_get_epipoles(p, a + 936, a + 960)
            rc |= L.tft_get_fundamental(p, a + 984, a + 1056)
            rc |= L.tft_get_residuals(p, 0, a + 1128, a + 1136)
            rc |= L.tft_get_points(p, o_pts, fin)
            rc |= L.tft_get_lines(p, o_lin)
            rc |= L.tft_get_feature_residuals(p, o_pres, o_lres)
            L.tft_problem_destroy(p)
            if rc:
                raise RuntimeError("library call failed")
        t1, c1 = _wall(), _cpu()
        return (t1 - t0) / iterations * 1e6, (c1 - c0) / iterations * 1e6

    def tensor(self):
        return self.out[:27].copy()


class SolveSequence:
    """trifocal.solve(points, lines, refine=False)."""

    def __init__(self, pts, segs):
        self.pts = pts
        self.lines = segs if len(segs) else None
        self.result = None

    def run(self, iterations):
        solve, pts, lines = trifocal.solve, self.pts, self.lines
        c0, t0 = _cpu(), _wall()
        for _ in range(iterations):
            r = solve(pts, lines, refine=False)
        t1, c1 = _wall(), _cpu()
        self.result = r
        return (t1 - t0) / iterations * 1e6, (c1 - c0) / iterations * 1e6


class CSequence:
    """bench_solve.c built as a shared object and called once per
    batch: the loop over calls and the clocks run in C, in this process."""

    def __init__(self, cc, include, libpath, workdir, pts, segs):
        so = os.path.join(workdir, "bench_solve.so")
        libdir = os.path.dirname(os.path.abspath(libpath))
        cmd = [cc, "-std=c99", "-O2", "-Wall", "-Wextra", "-Werror",
               "-shared", "-fPIC", "-DBENCH_NO_MAIN", "-I", include,
               os.path.join(HERE, "bench_solve.c"), "-o", so,
               os.path.abspath(libpath), "-Wl,-rpath," + libdir]
        subprocess.run(cmd, check=True)
        self.cmd = " ".join(cmd)
        self.lib = ctypes.CDLL(so)
        f = self.lib.bench_solve_batch
        f.argtypes = [c_void_p, c_size_t, c_void_p, c_size_t, ctypes.c_long,
                      c_void_p, c_void_p]
        f.restype = c_double
        self.f = f
        self.pts = np.ascontiguousarray(pts, dtype=np.float64)
        self.segs = np.ascontiguousarray(segs, dtype=np.float64)
        self.T = np.empty(27)
        self.cpu = c_double()

    def run(self, iterations):
        wall = self.f(self.pts.ctypes.data, len(self.pts),
                      self.segs.ctypes.data, len(self.segs), iterations,
                      self.T.ctypes.data, byref(self.cpu))
        if wall < 0:
            raise RuntimeError("bench_solve_batch failed")
        return wall, self.cpu.value


def run_only(args, libpath, pts, segs):
    """Internal (--only SIDE): one warm-up call, then --iterations calls."""
    if args.only == "C":
        tmp = tempfile.mkdtemp(prefix="tft_bench_")
        try:
            side = CSequence(args.cc, args.include, libpath, tmp, pts, segs)
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
    elif args.only == "ctypes":
        side = RawSequence(libpath, pts, segs)
    else:
        side = SolveSequence(pts, segs)
    side.run(1)
    if args.iterations > 1:
        side.run(args.iterations - 1)
    return 0


def count_instructions(args, names):
    """Instructions per call of each side: callgrind totals of runs with
    1 and 1 + args.calls calls, differenced (start-up cancels out, so a
    few calls give the same figure as many)."""
    calls = args.calls
    if shutil.which("valgrind") is None:
        print("instruction counts skipped: no valgrind")
        return None
    out = {}
    for name in names:
        tot = []
        for k in (1, 1 + calls):
            cmd = ["valgrind", "--tool=callgrind",
                   "--callgrind-out-file=/dev/null", sys.executable,
                   os.path.abspath(__file__), "--only", name,
                   "--iterations", str(k), "--points", str(args.points),
                   "--lines", str(args.lines), "--cc", args.cc,
                   "--include", args.include]
            if args.lib:
                cmd += ["--lib", args.lib]
            env = dict(os.environ, PYTHONHASHSEED="0")  # deterministic
            r = subprocess.run(cmd, capture_output=True, text=True, env=env)
            found = [ln for ln in r.stderr.split("\n") if "Collected :" in ln]
            if r.returncode or not found:
                print("instruction counts failed for %s:\n%s"
                      % (name, r.stderr[-2000:]))
                return None
            tot.append(int(found[-1].split(":")[-1]))
        out[name] = (tot[1] - tot[0]) // calls
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--points", type=int, default=100)
    ap.add_argument("--lines", type=int, default=0)
    ap.add_argument("--iterations", type=int, default=1,
                    help="calls per batch (default 1: paired single calls)")
    ap.add_argument("--batches", type=int, default=0,
                    help="batches per side (default: about 10 s in all)")
    ap.add_argument("--cc", default=os.environ.get("CC", "cc"))
    ap.add_argument("--include", default=os.path.join(
        HERE, "..", "..", "..", "include"))
    ap.add_argument("--lib", default=None,
                    help="library file (default: the one trifocal loaded)")
    ap.add_argument("--no-c", action="store_true",
                    help="skip the compiled C side")
    ap.add_argument("--instructions", action="store_true",
                    help="also count instructions per call of each side "
                         "under valgrind (callgrind): deterministic, immune "
                         "to load on the machine")
    ap.add_argument("--calls", type=int, default=100,
                    help="calls per side counted under callgrind "
                         "(default 100)")
    ap.add_argument("--only", choices=["C", "ctypes", "solve"],
                    help=argparse.SUPPRESS)
    ap.add_argument("--check", type=float, default=None, metavar="FRACTION",
                    help="exit 1 if solve's overhead over C (ctypes with "
                         "--no-c) is above this: instructions with "
                         "--instructions, else CPU time (paired median)")
    args = ap.parse_args(argv)

    libpath = args.lib or trifocal.library_path
    if os.path.sep not in libpath:
        libpath = ctypes.util.find_library("trifocal") or libpath
    pts, segs = make_scene(args.points, args.lines)
    if args.only:
        return run_only(args, libpath, pts, segs)
    sides = [("ctypes", RawSequence(libpath, pts, segs)),
             ("solve", SolveSequence(pts, segs))]
    it = max(1, args.iterations)
    batches = args.batches
    if batches <= 0:  # about 10 s for the three sides
        t, _ = sides[1][1].run(20)
        batches = max(20, int(10e6 / 3 / max(t, 1.0) / it))

    tmp = tempfile.mkdtemp(prefix="tft_bench_")
    try:
        csq = None
        if not args.no_c:
            if shutil.which(args.cc) is None or not os.path.isfile(
                    os.path.join(args.include, "trifocal.h")):
                print("C side skipped: no %s or no %s/trifocal.h"
                      % (args.cc, args.include))
            else:
                csq = CSequence(args.cc, args.include, libpath, tmp, pts,
                                segs)
                sides.insert(0, ("C", csq))
        wall = {name: [] for name, _ in sides}
        cpu = {name: [] for name, _ in sides}
        for _, side in sides:  # warm-up
            side.run(max(5, it))
        for b in range(batches):
            for k in range(len(sides)):
                name, side = sides[(b + k) % len(sides)]
                w, c = side.run(it)
                wall[name].append(w)
                cpu[name].append(c)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)

    r = sides[-1][1].result
    same = np.array_equal(r.tensor.ravel(), sides[-2][1].tensor())
    if csq:
        same = same and np.array_equal(r.tensor.ravel(), csq.T)
    med = statistics.median
    print("scene: %d points, %d lines; %d batches of %d call(s) per side, "
          "interleaved; OPENBLAS_NUM_THREADS=%s" % (
              len(pts), len(segs), batches, it,
              os.environ.get("OPENBLAS_NUM_THREADS")))
    print("library: %s" % libpath)
    if csq:
        print("C side: %s" % csq.cmd)
    print("tensor bit-identical across sides: %s" % same)
    print("%-7s %14s %14s %14s %14s" % ("", "cpu median", "cpu min",
                                        "wall median", "wall min"))
    for name, _ in sides:
        print("%-7s %11.2f us %11.2f us %11.2f us %11.2f us" % (
            name, med(cpu[name]), min(cpu[name]), med(wall[name]),
            min(wall[name])))
    paired = {}
    for ref in [name for name, _ in sides if name != "solve"]:
        pc = med([(a - b) / b for a, b in zip(cpu["solve"], cpu[ref])])
        pw = med([(a - b) / b for a, b in zip(wall["solve"], wall[ref])])
        dc = med(cpu["solve"]) - med(cpu[ref])
        paired[ref] = pc
        print("overhead of solve vs %-6s cpu %+6.2f%% (%+.1f us), wall "
              "%+6.2f%% (paired medians)" % (ref, 100 * pc, dc, 100 * pw))
    counts = None
    if args.instructions:
        # a check needs its two sides only (each count is two runs of
        # Python under valgrind: the slow part of this program)
        names = [n for n, _ in sides]
        if args.check is not None:
            names = ["C" if csq else "ctypes", "solve"]
        counts = count_instructions(args, names)
        if counts:
            print("instructions per call (callgrind): " + ", ".join(
                "%s %d" % kv for kv in counts.items()))
            for ref in [n for n in counts if n != "solve"]:
                print("overhead of solve vs %-6s instructions %+6.2f%% "
                      "(%+d per call)" % (
                          ref, 100 * (counts["solve"] - counts[ref]) /
                          counts[ref], counts["solve"] - counts[ref]))
    if not same:
        print("FAIL: tensors differ")
        return 1
    if args.check is not None:
        ref = "C" if csq else "ctypes"
        if counts:
            metric = "instructions"
            over = (counts["solve"] - counts[ref]) / counts[ref]
        else:
            metric = "CPU time, paired median"
            over = paired[ref]
        verdict = "FAIL" if over > args.check else "OK"
        print("%s: overhead of solve vs %s (%s) %.2f%%, limit %.0f%%"
              % (verdict, ref, metric, 100 * over, 100 * args.check))
        if over > args.check:
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
