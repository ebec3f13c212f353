"""bench_numpy.py - time numpy_pipeline.solve on correspondence files.

    python bench_numpy.py [--svd svd|qr|both] FILE...

For every file prints one line
    FILE svd=<method> time_s=<best> cpu_s=<best> points=<n> lines=<m> points_rms=... lines_rms=...
with the best wall time (and the best process CPU time) per solve over
several rounds, each round repeating the solve until it lasts >= 0.2 s. OpenBLAS is limited to one thread (set before
numpy is imported, then checked with threadpoolctl); the BLAS kernel in use
is printed first. Parsing the file is not timed (neither is it in C).
"""

import os
import sys
import time

os.environ["OPENBLAS_NUM_THREADS"] = "1"
os.environ["OMP_NUM_THREADS"] = "1"
os.environ["MKL_NUM_THREADS"] = "1"

import numpy as np  # noqa: E402
from threadpoolctl import threadpool_info  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy_pipeline as npp  # noqa: E402

MIN_ROUND_S = 0.2
ROUNDS = 5


def blas_report():
    """One line per BLAS pool; exits if one runs more than one thread."""
    info = threadpool_info()
    ok = True
    for pool in info:
        print("# numpy %s: %s %s, %d thread(s), kernel %s, %s" % (
            np.__version__, pool.get("internal_api"), pool.get("version"),
            pool.get("num_threads"), pool.get("architecture"),
            os.path.basename(pool.get("filepath", ""))))
        ok &= pool.get("num_threads") == 1
    coretype = os.environ.get("OPENBLAS_CORETYPE")
    print("# OPENBLAS_CORETYPE=%s OPENBLAS_L2_SIZE=%s" % (
        coretype, os.environ.get("OPENBLAS_L2_SIZE")))
    if not info:
        print("# no BLAS pool found by threadpoolctl")
    if not ok:
        sys.exit("bench_numpy: BLAS is not limited to one thread")


def best_time(fn):
    """(best wall seconds, best process CPU seconds) per call of fn."""
    t0, c0 = time.perf_counter(), time.process_time()
    fn()
    once = time.perf_counter() - t0
    best, best_cpu = once, time.process_time() - c0
    reps = max(1, int(np.ceil(MIN_ROUND_S / once))) if once > 0 else 1000
    for _ in range(ROUNDS if once < 1.0 else 3):
        t0, c0 = time.perf_counter(), time.process_time()
        for _ in range(reps):
            fn()
        best = min(best, (time.perf_counter() - t0) / reps)
        best_cpu = min(best_cpu, (time.process_time() - c0) / reps)
    return best, best_cpu


def main(argv):
    methods = ["svd"]
    files = []
    i = 1
    while i < len(argv):
        if argv[i] == "--svd" and i + 1 < len(argv):
            methods = ["svd", "qr"] if argv[i + 1] == "both" else [argv[i + 1]]
            i += 2
        else:
            files.append(argv[i])
            i += 1
    if not files:
        print(__doc__)
        return 2
    blas_report()
    for path in files:
        pts, segs = npp.load(path)
        for m in methods:
            res = npp.solve(pts, segs, svd=m)
            t, c = best_time(lambda: npp.solve(pts, segs, svd=m))
            print("%s svd=%s time_s=%.9g cpu_s=%.9g points=%d lines=%d "
                  "points_rms=%.12g lines_rms=%.12g" % (
                      path, m, t, c, len(pts), len(segs),
                      res["residuals"]["points_rms"],
                      res["residuals"]["lines_rms"]))
            sys.stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
