"""scipy.optimize.least_squares (method='trf', x_scale='jac') on the same cost.

TRF runs on the chart of cost.Chart (minimal, gauge-free: a full-rank
Jacobian), with the analytic Jacobian.  Small problems use the exact trust
region solver (dense SVD of J); larger ones the sparse LSMR one, because a
dense SVD per iteration of a 3000 x 2000 Jacobian takes seconds.

TRF's budget is capped (residual evaluations, deterministic): from a poor
start on the line-heavy Merton subsets it needs hundreds of iterations
(measured: 244 evaluations and 5 minutes with the exact solver, still 2 %
above the library's cost), so an uncapped TRF would take hours there.  A
capped run is reported as such (least_squares status 0); the ratio's
reference is the better of TRF and Ceres, so a stalled TRF only matters
where Ceres fails too.

When TRF stops, the charts are re-centred at its solution and TRF is run
again, as long as that lowers the cost by more than 1e-12 relative (at most
MAX_ROUNDS rounds, within the budget): a chart fixed at the start can make
a far-moving point or line look converged at its edge, and LSMR's inexact
steps can stop early; a re-centred run from the solution settles both.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from scipy.optimize import least_squares

from .cost import (Chart, Problem, State, cost, line_basis, to_normalised,
                   to_pixels)

#: columns up to which the exact (dense SVD) trust-region solver is used
EXACT_MAX_COLUMNS = 600
MAX_ROUNDS = 8
TOL = 1e-15  # ftol, xtol, gtol: run TRF to its numerical end
#: LSMR to near-exact Gauss-Newton steps: with its defaults (1e-6) the
#: inexact steps made TRF crawl to max_nfev on a 260-point VGG triple; at
#: most 100 LSMR iterations per step bound the cost of a step
LSMR_OPTIONS = {"atol": 1e-12, "btol": 1e-12, "maxiter": 100}
#: residual evaluations per TRF round and over all rounds
MAX_NFEV = {"exact": 1000, "lsmr": 500}
TOTAL_NFEV = {"exact": 2000, "lsmr": 1000}


@dataclass
class TrfRun:
    state: State        # TRF's solution, pixels
    cost: float
    seconds: float
    nfev: int           # residual evaluations over all rounds
    rounds: int
    status: int         # least_squares status of the last round
    solver: str         # 'exact' or 'lsmr'


def run_trf(pb: Problem, start_px: State) -> TrfRun:
    """TRF from a pixel-frame start; the result in pixels."""
    s = to_normalised(pb, start_px)
    best = cost(pb, s)
    exact = 18 + 3 * pb.n + 4 * pb.m <= EXACT_MAX_COLUMNS
    solver = "exact" if exact else "lsmr"
    nfev = rounds = status = 0
    t0 = time.perf_counter()
    for rounds in range(1, MAX_ROUNDS + 1):
        ch = Chart(pb, s)
        jac = (lambda th: ch.jacobian(th).toarray()) if exact else ch.jacobian
        res = least_squares(ch.residuals, np.zeros(ch.size), jac=jac,
                            method="trf", x_scale="jac", tr_solver=solver,
                            tr_options={} if exact else LSMR_OPTIONS,
                            ftol=TOL, xtol=TOL, gtol=TOL,
                            max_nfev=min(MAX_NFEV[solver],
                                         TOTAL_NFEV[solver] - nfev))
        nfev += res.nfev
        status = res.status
        trial = ch.state(res.x)
        # far from the chart's centre a line's pair (A0 + N a, B0 + N b)
        # turns nearly parallel and its cost loses digits to cancellation
        # (seen: 3e-5 relative); the cost reported, and the state handed on,
        # are those of an orthonormal pair spanning the same line
        if pb.m:
            trial.L = line_basis(trial.L)
        c = cost(pb, trial)
        improved = c < best * (1.0 - 1e-12)
        if c < best:
            s, best = trial, c
        if not improved or nfev >= TOTAL_NFEV[solver]:
            break
    seconds = time.perf_counter() - t0
    return TrfRun(to_pixels(pb, s), best, seconds, nfev, rounds, status, solver)
