#!/usr/bin/env python3
"""minima: does tft_refine reach the minimum?  (issue 13, item 1)

Compares the cost at which the library's Levenberg-Marquardt refinement
stops with the cost reached by scipy.optimize.least_squares (TRF,
x_scale='jac') and by Ceres Solver, all three started from the same start
(the library's linear solution; default options, and the paper's:
equations_per_point 9, epipoles "paper") and minimising the same cost
(verified: minima/cost.py is an independent numpy statement of it, checked
against the library's reported costs).  It is the yardstick for changes to
src/lm/: the goal is library cost <= 1.001 x min(TRF, Ceres) in >= 99 % of
the cases and never above 1.01 x.

    python run.py [--quick] [--check] [--data DIR] [--build DIR]
                  [--out FILE] [--csv FILE] [--only TEXT[,TEXT...]]
                  [--no-ceres] [--merge CSV...] [--against CSV]

Needs numpy, scipy and the Python binding (pip install bindings/python);
the library is build/src/libtrifocal.so unless TRIFOCAL_LIBRARY says
otherwise; Ceres is tests/bench/ceres/bench_ceres, built when CMake found
Ceres (Debian: libceres-dev) - without it the comparison is with TRF alone.
The full run writes results.md and cases.csv (one row per case and start)
beside this file; --quick (a few cases of every family, well under a
minute) prints the report only.  --check exits 1 if the cost checks fail
(numpy vs library, Ceres's start, the cross-check's start) - harness
integrity, not the LM goal.  --merge builds the report (and one CSV) from
the CSVs of several runs, e.g. of families run in parallel with --only.
--against CSV re-runs the library alone and takes TRF's and Ceres's
figures from the records of CSV (a full run), where the start is the same
(numpy cost within 1e-9): a candidate LM against the references in seconds.
"""

from __future__ import annotations

import argparse
import os
import platform
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(HERE)))
TOL = 1e-9  # relative: the cost checks


def parse_args(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true",
                    help="a few cases per family (CI)")
    ap.add_argument("--check", action="store_true",
                    help="exit 1 if a cost check fails")
    ap.add_argument("--data", default=os.environ.get(
        "TFT_DATA_DIR", os.path.join(ROOT, "..", "shared", "data")),
        help="VGG data folder (default $TFT_DATA_DIR or ../shared/data)")
    ap.add_argument("--build", default=os.path.join(ROOT, "build"),
                    help="build folder (tft, bench_ceres, libtrifocal.so)")
    ap.add_argument("--out", help="Markdown report (full run: results.md)")
    ap.add_argument("--csv", help="per-case CSV (full run: cases.csv)")
    ap.add_argument("--only", help="only families whose name contains one "
                    "of the comma-separated TEXTs")
    ap.add_argument("--no-ceres", action="store_true", help="TRF only")
    ap.add_argument("--merge", nargs="+", metavar="CSV",
                    help="report the cases of these CSVs instead of running")
    ap.add_argument("--against", metavar="CSV",
                    help="re-run the library only; references from CSV")
    a = ap.parse_args(argv)
    if not a.quick:
        a.out = a.out or os.path.join(HERE, "results.md")
        a.csv = a.csv or os.path.join(HERE, "cases.csv")
    return a


def build_cases(a, tft):
    from minima import data, scenes
    cases = []
    have_data = os.path.isdir(a.data)
    if have_data:
        triples = data.load_all(a.data)
        if a.quick:
            pick = [t for t in triples if t.name == "corridor 008-009-010"]
            cases += scenes.vgg_cases(pick, seeds=[1], sizes=[20])
        else:
            cases += scenes.vgg_cases(triples, seeds=[1, 2, 3])
    if a.quick:
        cases += scenes.synthetic_cases(tft, [3], [20], [2.0], [1])
        cases += scenes.synthetic_cases(tft, [7], [40], [5.0], [1])
        cases += scenes.minimal_cases(tft, [1.0], [1])
    else:
        cases += scenes.synthetic_cases(tft, [3, 5, 7], [20, 30, 40],
                                        [1.0, 2.0, 3.0, 5.0], [1, 2, 3])
        cases += scenes.minimal_cases(tft, [0.5, 1.0, 2.0], range(1, 11))
    if a.only:
        keys = [k.strip().lower() for k in a.only.split(",")]
        cases = [c for c in cases if any(k in c.family.lower() for k in keys)]
    return cases, have_data


def header(a, n_cases, have_data, ceres, seconds):
    import numpy
    import scipy
    import trifocal
    from minima import ceres_runner
    try:
        commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short",
                                 "HEAD"], capture_output=True, text=True
                                ).stdout.strip()
    except OSError:
        commit = "?"
    mode = "quick" if a.quick else "full"
    lines = [
        "# minima: tft_refine against TRF and Ceres (issue 13, item 1)", "",
        "Generated by `examples/experiments/minima/run.py%s` (%s mode, %d cases"
        " x 2 starts, %.0f s) on libtrifocal %s (commit %s), numpy %s, scipy %s,"
        " %s, Python %s." % (" --quick" if a.quick else "", mode, n_cases,
                             seconds, trifocal.library_version(), commit,
                             numpy.__version__, scipy.__version__,
                             ceres_runner.banner or
                             ("Ceres not run" if not ceres else "Ceres ?"),
                             platform.python_version()),
        "",
        "Every case is started from the library's linear solution, with the "
        "default options (*default*) and with the paper's (*paper*: "
        "equations_per_point 9, epipoles paper); tft_refine (default "
        "options), TRF and Ceres minimise the same cost from that start. "
        "ratio = library cost / min(TRF, Ceres); goal: <= 1.001 in >= 99 % "
        "of cases, never > 1.01. README.md beside run.py gives the method.",
    ]
    if a.against:
        lines += ["", "Library-only run (`--against %s`): tft_refine re-run "
                  "from the same starts; TRF's, Ceres's and the cross-check's "
                  "figures are those of that reference run's records, used "
                  "where the start agrees with the reference's to %g (the "
                  "others are listed under Errors); the total time above "
                  "is the references' plus this run's library time."
                  % (os.path.relpath(a.against, ROOT), TOL)]
    if not have_data:
        lines += ["", "VGG data folder %s absent: the real-data families are "
                  "skipped." % a.data]
    return lines


def failed_checks(recs):
    """Harness-integrity failures: the same cost everywhere."""
    from minima.report import is_singular
    bad = []
    for r in recs:
        keys = ["start_rel", "final_rel", "ceres_start_rel"]
        if not is_singular(r, "trf"):  # ill-conditioned there: see report
            keys.append("cross_start_rel")
        for key in keys:
            v = r.get(key)
            if isinstance(v, float) and v > TOL:
                bad.append("%s / %s / %s: %s = %.3g" % (
                    r["family"], r["case"], r["start"], key, v))
    return bad


def merge(a, ceres, t0):
    """The report of the cases in a.merge's CSVs (seconds: their sum)."""
    from minima import ceres_runner, report
    ceres_runner.banner = "Ceres as in the merged runs"
    recs = []
    for path in a.merge:
        recs += report.read_csv(path)
    n_cases = len({(r["family"], r["case"]) for r in recs})
    seconds = sum(r.get(k, 0.0) for r in recs
                  for k in ("lib_seconds", "trf_seconds", "ceres_seconds")
                  if isinstance(r.get(k), float) and r[k] == r[k])
    text = report.markdown(recs, header(a, n_cases, True, ceres, seconds))
    if a.out:
        with open(a.out, "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)
    if a.csv:
        report.write_csv(a.csv, recs)
    bad = failed_checks(recs)
    for b in bad:
        print("minima: check failed: " + b, file=sys.stderr)
    return 1 if a.check and bad else 0


def main(argv=None):
    a = parse_args(argv if argv is not None else sys.argv[1:])
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    os.environ.setdefault("TRIFOCAL_LIBRARY",
                          os.path.join(a.build, "src", "libtrifocal.so"))
    sys.path.insert(0, HERE)
    from minima import report, study
    tft = os.path.join(a.build, "src", "cli", "tft")
    ceres = os.path.join(a.build, "tests", "bench", "bench_ceres")
    ceres = None if a.no_ceres or not os.access(ceres, os.X_OK) else ceres
    t0 = time.perf_counter()
    if a.merge:
        return merge(a, ceres, t0)
    cases, have_data = build_cases(a, tft)
    refs = ({(r["family"], r["case"], r["start"]): r
             for r in report.read_csv(a.against)} if a.against else None)
    recs = []
    for k, case in enumerate(cases):
        rs = (study.run_case_against(case, refs, TOL) if refs is not None
              else study.run_case(case, ceres))
        recs += rs
        print("[%d/%d] %s / %s: ratio %s" % (
            k + 1, len(cases), case.family, case.name,
            ", ".join("%.6g" % r["ratio"] for r in rs)), file=sys.stderr)
    text = report.markdown(recs, header(a, len(cases), have_data, ceres,
                                        time.perf_counter() - t0))
    if a.out:
        with open(a.out, "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)
    if a.csv:
        report.write_csv(a.csv, recs)
    bad = failed_checks(recs)
    for b in bad:
        print("minima: check failed: " + b, file=sys.stderr)
    return 1 if a.check and bad else 0


if __name__ == "__main__":
    sys.exit(main())
