"""One case of the study: the library, TRF and Ceres from the same starts.

For each start (library.STARTS: the library's linear solution with its
default options, and with the paper's options) the record holds

* the library: linear RMS of the start, tft_refine's initial and final cost,
  iterations, termination and time;
* our numpy cost (cost.py) of the start and of the library's optimum, which
  must equal the library's TFT_INFO_INITIAL_COST / FINAL_COST: the proof
  that all three optimisers minimise the same function;
* TRF and Ceres from the same start: final cost, time, status;
* the cross-check: tft_refine started at TRF's optimum (set_cameras,
  set_points_h, set_lines_h) - its initial cost must be TRF's (the state
  went in unchanged) and its final cost shows whether the library stays;
* ratio = library final cost / min(TRF, Ceres);
* how near the library's and TRF's optima are to the cost's singular set
  (cost.singularity): an optimum there is ill-conditioned, so the
  cross-check's cost equality can only hold to far above rounding;
* for the synthetic scenes (true cameras known), own_cost: tft_refine
  started at the true cameras, the minimum of the scene's own basin - a
  yardstick that does not depend on a reference's path.
"""

from __future__ import annotations

import math
from typing import Dict, List, Optional

from . import ceres_runner, library, scipy_runner
from .cost import Problem, pixel_cost, singularity, to_normalised
from .scenes import Case

NAN = float("nan")


def _rel(a: float, b: float) -> float:
    """|a - b| / |b| (NaN when either is missing)."""
    if a is None or b is None or not (math.isfinite(a) and math.isfinite(b)):
        return NAN
    return abs(a - b) / abs(b) if b else abs(a - b)


def _base(case: Case, start: str) -> Dict[str, object]:
    return {"family": case.family, "case": case.name, "start": start,
            "n": len(case.pts), "m": len(case.segs), "solved": False,
            "error": ""}


def _library_part(rec: Dict[str, object], pb: Problem,
                  run: library.LibraryRun) -> None:
    rec["solved"] = True
    rec["lin_points_rms"] = run.linear_rms["points_rms"] if pb.n else NAN
    rec["lin_lines_rms"] = run.linear_rms["lines_rms"] if pb.m else NAN
    rec["np_start"] = pixel_cost(pb, run.start)
    if run.refined is None:
        rec["error"] = "library refine: " + run.error
        return
    info = run.info
    rec.update(lib_initial=info["initial_cost"], lib_final=info["final_cost"],
               lib_iterations=info["iterations"],
               lib_termination=info["termination"], lib_seconds=run.seconds,
               np_final=pixel_cost(pb, run.refined),
               lib_singular=singularity(pb, to_normalised(pb, run.refined)))
    rec["start_rel"] = _rel(rec["np_start"], info["initial_cost"])
    rec["final_rel"] = _rel(rec["np_final"], info["final_cost"])


def _trf_part(rec: Dict[str, object], case: Case, pb: Problem,
              run: library.LibraryRun) -> None:
    try:
        t = scipy_runner.run_trf(pb, run.start)
    except (ValueError, FloatingPointError, RuntimeError) as exc:
        rec["error"] += " TRF: %s" % exc
        return
    rec.update(trf_cost=t.cost, trf_seconds=t.seconds, trf_nfev=t.nfev,
               trf_status=t.status, trf_solver=t.solver, trf_rounds=t.rounds,
               trf_singular=singularity(pb, to_normalised(pb, t.state)))
    x = library.refine_from(case.pts, case.segs, t.state)
    if "error" in x:
        rec["error"] += " cross-check: %s" % x["error"]
        return
    rec.update(cross_initial=x["initial_cost"], cross_final=x["final_cost"],
               cross_iterations=x["iterations"])
    rec["cross_start_rel"] = _rel(x["initial_cost"], t.cost)
    rec["cross_change"] = (x["final_cost"] - t.cost) / t.cost


def _ratio(rec: Dict[str, object]) -> None:
    refs = [rec.get(k) for k in ("trf_cost", "ceres_cost")]
    refs = [r for r in refs if r is not None and math.isfinite(r)]
    lib = rec.get("lib_final")
    rec["best_other"] = min(refs) if refs else NAN
    rec["ratio"] = (lib / min(refs) if refs and lib is not None and min(refs) > 0
                    else NAN)


def _library_runs(case: Case, pb: Problem):
    """(record, run) per start: the linear solve and tft_refine from it;
    run is None where the linear solve failed (the record says why)."""
    out = []
    for start in library.STARTS:
        rec = _base(case, start)
        run = library.solve_and_refine(case.pts, case.segs, start)
        if isinstance(run, str):
            rec["error"] = "linear solve failed: " + run
            run = None
        else:
            _library_part(rec, pb, run)
        out.append((rec, run))
    return out


def _finish(case: Case, recs: List[Dict[str, object]]) -> None:
    """The ratios, and the scene's own minimum where the truth is known."""
    own = (library.refine_from_cameras(case.pts, case.segs, case.truth)
           if case.truth is not None else {})
    for rec in recs:
        _ratio(rec)
        if "final_cost" in own:
            rec["own_cost"] = own["final_cost"]
        elif "error" in own:
            rec["error"] += " own minimum: %s" % own["error"]


def run_case(case: Case, ceres: Optional[str]) -> List[Dict[str, object]]:
    """The records of one case, one per start."""
    pb = Problem(case.pts, case.segs)
    runs = _library_runs(case, pb)
    ceres_jobs = []
    for rec, run in runs:
        if run is None:
            continue
        _trf_part(rec, case, pb, run)
        ceres_jobs.append((rec, (pb, run.start, rec.get("lib_initial", 0.0),
                                 rec.get("lib_final", 0.0))))
    if ceres and ceres_jobs:
        results = ceres_runner.run_ceres(ceres, [j for _, j in ceres_jobs])
        for (rec, _), c in zip(ceres_jobs, results):
            if c is None:
                rec["error"] += " Ceres: failed"
                continue
            rec.update(ceres_cost=c.cost, ceres_seconds=c.seconds,
                       ceres_iterations=c.iterations,
                       ceres_termination=c.termination)
            rec["ceres_start_rel"] = _rel(c.initial, rec["np_start"])
    recs = [rec for rec, _ in runs]
    _finish(case, recs)
    return recs


#: the fields a library-only run takes from its reference record
REFERENCE_FIELDS = (
    "trf_cost", "trf_seconds", "trf_nfev", "trf_status", "trf_solver",
    "trf_rounds", "trf_singular", "ceres_cost", "ceres_seconds",
    "ceres_iterations", "ceres_termination", "ceres_start_rel",
    "cross_initial", "cross_final", "cross_iterations", "cross_start_rel",
    "cross_change")


def run_case_against(case: Case, refs: Dict[tuple, Dict[str, object]],
                     tol: float) -> List[Dict[str, object]]:
    """The records of one case with the library re-run only: TRF's and
    Ceres's figures come from refs (records of a full run keyed by family,
    case and start), valid only if the start is the reference's (its
    numpy cost within tol), else the record says why it has no ratio."""
    runs = _library_runs(case, Problem(case.pts, case.segs))
    for rec, run in runs:
        if run is None:
            continue
        ref = refs.get((case.family, case.name, rec["start"]))
        if ref is None:
            rec["error"] += " no reference record"
            continue
        rel = _rel(rec["np_start"], ref.get("np_start"))
        if rel > tol:
            rec["error"] += " start differs from the reference's (%.3g)" % rel
            continue
        rec.update({k: ref[k] for k in REFERENCE_FIELDS if k in ref})
        if "trf_cost" not in ref and "ceres_cost" not in ref:
            rec["error"] += " the reference record has no TRF or Ceres cost"
    recs = [rec for rec, _ in runs]
    _finish(case, recs)
    return recs
