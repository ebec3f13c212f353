"""The study's Markdown report and per-case CSV from the records of study.py.

The headline figure is ratio = library cost / min(TRF cost, Ceres cost) per
(case, start); the goal the LM work is judged by is ratio <= 1.001 in at
least 99 % of the cases and never above 1.01.  Percentiles are numpy's
(linear interpolation), so a 99th percentile of fewer than 100 cases lies
between the two largest ratios.
"""

from __future__ import annotations

import csv
import math
from collections import OrderedDict
from typing import Dict, Iterable, List, Sequence

import numpy as np

from .cost import SINGULAR

Record = Dict[str, object]

CSV_FIELDS = [
    "family", "case", "start", "n", "m", "solved", "lin_points_rms",
    "lin_lines_rms", "lib_initial", "lib_final", "lib_iterations",
    "lib_termination", "lib_seconds", "np_start", "np_final", "start_rel",
    "final_rel", "trf_cost", "trf_seconds", "trf_nfev", "trf_status",
    "trf_solver", "trf_rounds", "ceres_cost", "ceres_seconds",
    "ceres_iterations", "ceres_termination", "ceres_start_rel",
    "cross_initial", "cross_final", "cross_iterations", "cross_start_rel",
    "cross_change", "lib_singular", "trf_singular", "best_other", "ratio",
    "own_cost", "error"]


def _num(rec: Record, key: str) -> float:
    v = rec.get(key)
    return float(v) if isinstance(v, (int, float)) else math.nan


def _vals(recs: Iterable[Record], key: str) -> np.ndarray:
    a = np.array([_num(r, key) for r in recs])
    return a[np.isfinite(a)]


def _g(x: float, fmt: str = "%.4g") -> str:
    return "" if not math.isfinite(x) else fmt % x


def _ratio_fmt(x: float) -> str:
    """Ratios near 1 need the digits after the third decimal."""
    if not math.isfinite(x):
        return ""
    return "%.6f" % x if x < 10 else "%.4g" % x


def _median(a: np.ndarray) -> float:
    return float(np.median(a)) if a.size else math.nan


def groups(recs: Sequence[Record], by=("family", "start")) -> "OrderedDict":
    out: "OrderedDict" = OrderedDict()
    for r in recs:
        out.setdefault(tuple(r[k] for k in by), []).append(r)
    return out


# ----------------------------------------------------------------- tables --

def ratio_row(label: str, recs: List[Record]) -> str:
    ratios = _vals(recs, "ratio")
    solved = sum(1 for r in recs if r.get("solved"))
    cells = [label, "%d / %d / %d" % (ratios.size, solved, len(recs))]
    if ratios.size:
        p = np.percentile(ratios, [0, 50, 90, 99, 100])
        cells += [_ratio_fmt(x) for x in p]
        cells += ["%.1f" % (100.0 * np.mean(ratios <= 1.001)),
                  "%.1f" % (100.0 * np.mean(ratios <= 1.01))]
    else:
        cells += [""] * 7
    for key in ("lib_seconds", "trf_seconds", "ceres_seconds"):
        cells.append(_g(1e3 * _median(_vals(recs, key)), "%.3g"))
    cells.append("%.3g / %.3g / %.3g" % tuple(
        np.sum(_vals(recs, k)) for k in ("lib_seconds", "trf_seconds",
                                           "ceres_seconds")))
    return "| " + " | ".join(cells) + " |"


RATIO_HEAD = (
    "| family, start | compared / solved / cases | min | median | 90th | 99th"
    " | max | % <= 1.001 | % <= 1.01 | library ms | TRF ms | Ceres ms "
    "| total s (lib / TRF / Ceres) |\n"
    "|---|---|---|---|---|---|---|---|---|---|---|---|---|")


def ratio_table(recs: Sequence[Record]) -> List[str]:
    lines = [RATIO_HEAD]
    for (fam, start), rs in groups(recs).items():
        lines.append(ratio_row("%s, %s" % (fam, start), rs))
    for start, rs in groups(recs, ("start",)).items():
        lines.append(ratio_row("**all, %s**" % start[0], rs))
    lines.append(ratio_row("**all**", list(recs)))
    return lines


def rms_table(recs: Sequence[Record]) -> List[str]:
    lines = ["| family | cases | points RMS px: default | paper | lines RMS px:"
             " default | paper | linear solve failed: default / paper |",
             "|---|---|---|---|---|---|---|"]
    for (fam,), rs in groups(recs, ("family",)).items():
        d = [r for r in rs if r["start"] == "default"]
        p = [r for r in rs if r["start"] == "paper"]
        cells = [fam, str(len(d))]
        for key in ("lin_points_rms", "lin_lines_rms"):
            cells += [_g(_median(_vals(d, key)), "%.3f"),
                      _g(_median(_vals(p, key)), "%.3f")]
        cells.append("%d / %d" % (sum(not r["solved"] for r in d),
                                  sum(not r["solved"] for r in p)))
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def is_singular(rec: Record, who: str) -> bool:
    """Did who ('lib' or 'trf') end within SINGULAR of the singular set?"""
    return _num(rec, who + "_singular") < SINGULAR


def verification(recs: Sequence[Record]) -> List[str]:
    regular = [r for r in recs if not is_singular(r, "trf")]
    singular = [r for r in recs if is_singular(r, "trf")]

    def mx(key: str, rs: Sequence[Record] = recs) -> str:
        a = _vals(rs, key)
        return "%.2e (%d cases)" % (a.max(), a.size) if a.size else "n/a"
    ch = _vals(regular, "cross_change")
    lines = [
        "| check | max relative difference |", "|---|---|",
        "| numpy cost of the linear start vs TFT_INFO_INITIAL_COST | %s |"
        % mx("start_rel"),
        "| numpy cost of the library's optimum vs TFT_INFO_FINAL_COST | %s |"
        % mx("final_rel"),
        "| Ceres's cost of the start (bench_ceres) vs numpy | %s |"
        % mx("ceres_start_rel"),
        "| library's initial cost when started at TRF's optimum vs TRF's "
        "cost | %s |" % mx("cross_start_rel", regular),
        "| the same where TRF ended at a singular state (a point at a camera "
        "centre or a line through one, singularity < %g) | %s |"
        % (SINGULAR, mx("cross_start_rel", singular))]
    if ch.size:
        lines += [
            "",
            "Cross-check, tft_refine started at TRF's optimum (non-singular "
            "ones): relative cost "
            "change (final - TRF) / TRF over %d cases: min %.2e, median "
            "%.2e, max %.2e; |change| <= 1e-9 in %d, the library went lower "
            "by more than 1e-9 in %d (TRF had stopped short of the minimum)."
            % (ch.size, ch.min(), np.median(ch), ch.max(),
               np.sum(np.abs(ch) <= 1e-9), np.sum(ch < -1e-9))]
    return lines


def worst_table(recs: Sequence[Record], k: int = 15) -> List[str]:
    rs = [r for r in recs if math.isfinite(_num(r, "ratio"))]
    rs.sort(key=lambda r: -_num(r, "ratio"))
    lines = ["| ratio | family | case | start | library cost | TRF | Ceres | "
             "library iterations, termination |",
             "|---|---|---|---|---|---|---|---|"]
    for r in rs[:k]:
        lines.append("| %s | %s | %s | %s | %s | %s | %s | %s, %s |" % (
            _ratio_fmt(_num(r, "ratio")), r["family"], r["case"], r["start"],
            _g(_num(r, "lib_final"), "%.6g"), _g(_num(r, "trf_cost"), "%.6g"),
            _g(_num(r, "ceres_cost"), "%.6g"), r.get("lib_iterations", ""),
            r.get("lib_termination", "")))
    return lines


def others_table(recs: Sequence[Record]) -> List[str]:
    """Where the references themselves miss: each one's cost against the
    best of the other two (> 1.001), and their non-converged stops."""
    lines = ["| family, start | TRF > 1.001 x best | TRF > 1.01 x best | TRF "
             "stopped by max_nfev | Ceres > 1.001 x best | Ceres > 1.01 x best "
             "| Ceres not CONVERGENCE | library > 1.01 x best | TRF singular "
             "| library singular |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for (fam, start), rs in list(groups(recs).items()) + [
            (("**all**", ""), list(recs))]:
        c = [0] * 9
        for r in rs:
            costs = {k: _num(r, k) for k in ("lib_final", "trf_cost",
                                             "ceres_cost")}
            best = {k: min([v for kk, v in costs.items()
                            if kk != k and math.isfinite(v)] or [math.nan])
                    for k in costs}
            def over(k, f):
                return math.isfinite(costs[k]) and costs[k] > f * best[k]
            c[0] += over("trf_cost", 1.001)
            c[1] += over("trf_cost", 1.01)
            c[2] += r.get("trf_status") == 0
            c[3] += over("ceres_cost", 1.001)
            c[4] += over("ceres_cost", 1.01)
            c[5] += ("ceres_termination" in r and
                     r["ceres_termination"] != "CONVERGENCE")
            c[6] += over("lib_final", 1.01)
            c[7] += is_singular(r, "trf")
            c[8] += is_singular(r, "lib")
        label = "%s, %s" % (fam, start) if start else fam
        lines.append("| %s | %s |" % (label, " | ".join(map(str, c))))
    return lines


#: the tolerance of "reaches the scene's own minimum"
OWN_TOL = 1.001


def _own_row(label: str, recs: List[Record]) -> str:
    recs = [r for r in recs if math.isfinite(_num(r, "own_cost"))]
    cells = [label, str(len(recs))]
    for who in ("lib_final", "trf_cost", "ceres_cost"):
        q = np.array([_num(r, who) / _num(r, "own_cost") for r in recs])
        q = q[np.isfinite(q)]
        cells.append("%d / %d" % (np.sum(q <= OWN_TOL), q.size))
    q = _vals(recs, "lib_final") / _vals(recs, "own_cost")
    cells.append(_ratio_fmt(float(np.max(q))) if q.size else "")
    return "| " + " | ".join(cells) + " |"


def own_table(recs: Sequence[Record]) -> List[str]:
    recs = [r for r in recs if math.isfinite(_num(r, "own_cost"))]
    if not recs:
        return ["No synthetic scenes in this run."]
    lines = ["| family, start | cases | library <= %g x own | TRF | Ceres | "
             "max library / own |" % OWN_TOL, "|---|---|---|---|---|---|"]
    for (fam, start), rs in groups(recs).items():
        lines.append(_own_row("%s, %s" % (fam, start), rs))
    lines.append(_own_row("**all**", list(recs)))
    return lines


def failures(recs: Sequence[Record]) -> List[str]:
    bad = [r for r in recs if r.get("error")]
    if not bad:
        return ["None."]
    return ["- %s / %s / %s: %s" % (r["family"], r["case"], r["start"],
                                    r["error"].strip()) for r in bad]


def markdown(recs: Sequence[Record], header: Sequence[str]) -> str:
    out = list(header)
    out += ["", "## Library cost / min(TRF, Ceres)", "",
            "Per family and start; *compared* = cases where the library refined "
            "and at least one reference ran; times are medians per case (wall, "
            "one thread): tft_refine alone, TRF (all rounds), Ceres Solve().",
            ""]
    out += ratio_table(recs)
    out += ["", "## Cost equality (the three minimise the same function)", ""]
    out += verification(recs)
    out += ["", "## Worst cases", ""] + worst_table(recs)
    out += ["", "## Where the references miss", "",
            "Counts of cases where one optimiser's final cost exceeds the best "
            "of the other two by the factor shown; *singular*: the optimum "
            "lies within %g of the cost's singular set (a point at a camera "
            "centre or a line through one, where the residual is 0/0)."
            % SINGULAR, ""] + others_table(recs)
    out += ["", "## The scene's own minimum (synthetic scenes)", "",
            "*own*: tft_refine started at the scene's true cameras (`tft demo` "
            "knows them), the minimum of the scene's own basin; a yardstick "
            "that does not depend on a reference's path. Counted: cases whose "
            "final cost is at most %g x own." % OWN_TOL, ""] + own_table(recs)
    out += ["", "## Linear estimate (the starts): median RMS residuals", ""]
    out += rms_table(recs)
    out += ["", "## Errors", ""] + failures(recs)
    return "\n".join(out) + "\n"


def read_csv(path: str) -> List[Record]:
    """Records back from write_csv: numbers as numbers, 'solved' as bool."""
    out = []
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            rec: Record = {}
            for k, v in row.items():
                if k in ("family", "case", "start", "error"):
                    rec[k] = v
                elif k in ("trf_solver", "lib_termination",
                           "ceres_termination"):
                    if v:
                        rec[k] = v
                elif k == "solved":
                    rec[k] = v == "True"
                elif v != "":
                    num = float(v)
                    rec[k] = int(num) if k in _INT_FIELDS else num
            out.append(rec)
    return out


_INT_FIELDS = {"n", "m", "lib_iterations", "trf_nfev", "trf_status",
               "trf_rounds", "ceres_iterations", "cross_iterations"}


def write_csv(path: str, recs: Sequence[Record]) -> None:
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=CSV_FIELDS, extrasaction="ignore")
        w.writeheader()
        for r in recs:
            w.writerow({k: ("%.17g" % v if isinstance(v, float) else v)
                        for k, v in r.items()})
