"""libtrifocal through its Python binding: the linear start, tft_refine from
it, and tft_refine from a given state (the cross-check).

The library is the object under study, so only its public API is used
(trifocal.Problem): solve, refine, the refine info (TFT_INFO_INITIAL_COST /
FINAL_COST) and the getters / setters of cameras and homogeneous structure.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Dict, Optional, Union

import numpy as np
import trifocal

from .cost import State

#: the two starts compared: the library's defaults, and the paper's linear
#: method (9 equations per point, Proposition 2's epipoles)
STARTS: Dict[str, Dict[str, object]] = {
    "default": {},
    "paper": {"equations_per_point": 9, "epipoles": "paper"},
}


@dataclass
class LibraryRun:
    """One solve + refine of a case from one start."""

    start: State                 # the linear solution (pixels)
    linear_rms: Dict[str, float]  # points_rms, lines_rms of the start
    refined: Optional[State] = None
    info: Dict[str, object] = field(default_factory=dict)
    seconds: float = float("nan")  # tft_refine alone (wall)
    error: str = ""


def _problem(pts: np.ndarray, segs: np.ndarray, options) -> trifocal.Problem:
    p = trifocal.Problem(**options)
    if len(pts):
        p.add_points(pts)
    if len(segs):
        p.add_lines(segs)
    return p


def _state(p: trifocal.Problem) -> State:
    return State(p.cameras(), p.points_h(), p.lines_h())


def solve_and_refine(pts: np.ndarray, segs: np.ndarray,
                     start: str) -> Union[LibraryRun, str]:
    """The linear solution with the options of STARTS[start], then
    tft_refine from it; the library's message if the linear solve fails
    (too few or degenerate data: such cases have no start to compare
    from)."""
    with _problem(pts, segs, STARTS[start]) as p:
        try:
            p.solve()
        except trifocal.TrifocalError as exc:
            return "%s: %s" % (type(exc).__name__, exc)
        run = LibraryRun(_state(p), p.residuals("linear"))
        t0 = time.perf_counter()
        try:
            run.info = dict(p.refine())
        except trifocal.TrifocalError as exc:
            run.error = "%s: %s" % (type(exc).__name__, exc)
            return run
        run.seconds = time.perf_counter() - t0
        run.refined = _state(p)
    return run


def refine_from_cameras(pts: np.ndarray, segs: np.ndarray,
                        P: np.ndarray) -> Dict[str, object]:
    """tft_refine from the given cameras (tft_set_cameras; the structure
    triangulated from them): from a synthetic scene's true cameras, the
    minimum of the scene's own basin.  Its refine info (plus 'error')."""
    with _problem(pts, segs, {}) as p:
        try:
            p.set_cameras(P)
            return dict(p.refine())
        except trifocal.TrifocalError as exc:
            return {"error": "%s: %s" % (type(exc).__name__, exc)}


def refine_from(pts: np.ndarray, segs: np.ndarray, s: State) -> Dict[str, object]:
    """tft_refine started at the given pixel-frame state (tft_set_cameras,
    tft_set_points_h, tft_set_lines_h); returns its refine info (plus
    'error' on failure)."""
    with _problem(pts, segs, {}) as p:
        try:
            p.set_cameras(s.P)
            if len(pts):
                p.set_points_h(s.X)
            if len(segs):
                p.set_lines_h(s.L)
            return dict(p.refine())
        except trifocal.TrifocalError as exc:
            return {"error": "%s: %s" % (type(exc).__name__, exc)}
