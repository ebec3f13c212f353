"""trifocal.solve: the one-call entry point."""

from __future__ import annotations

from typing import Any

from . import _capi as cap
from . import _options
from ._arrays import address, rows
from ._result import Result, collect


def solve(points: Any, lines: Any = None, *, refine: bool = True,
          **options: Any) -> Result:
    """Solve three-view geometry from point and line correspondences.

    Args:
        points: n x 6 array, one row (x1 y1 x2 y2 x3 y3) per point seen in
            views 1, 2, 3 (pixels); None or empty for lines only.
        lines: m x 12 array, one row (x1a y1a x1b y1b x2a ... x3b y3b) per
            line: a segment in each view (endpoints need not correspond).
        refine: run the Levenberg-Marquardt refinement after the linear
            pipeline (default True).
        **options: library options by name (see Problem.set_option), e.g.
            ``equations_per_point=4``, ``camera_method="closed_form"``,
            ``max_iterations=50``, ``loss="huber"``.

    Returns:
        A :class:`Result` (tensor (3, 3, 3) with ``tensor[i, j, k] =
        T_i^{jk}``, cameras (3, 3, 4), epipoles, fundamental, points3d,
        lines3d, residuals, refinement).

    Raises:
        ValueError: an array of the wrong shape (before calling the library).
        TypeError: a non-numeric array, an unknown option name.
        NonFinite: NaN or Inf in the input (a ValueError, from the library).
        ZeroLength: a segment with coinciding endpoints (a ValueError).
        InvalidArgument: an option value out of range (a ValueError).
        TooFew, Coincident, Collinear, Degenerate, LapackError, OutOfMemory:
            as the library reports them, with its message.
    """
    pts = rows(points, 6, "points")
    seg = rows(lines, 12, "lines", "m")
    pairs = _options.encode_all(options, "solve(): ") if options else ()
    u = cap.unchecked                   # statuses checked inline: lean
    h = cap.problem_create()
    try:
        if pairs:
            _options.apply(h, pairs)
        n = m = rc = 0
        if pts is not None:
            n = pts.shape[0]
            rc = u.tft_add_points(h, address(pts), n)
        if seg is not None and not rc:
            m = seg.shape[0]
            rc = u.tft_add_lines(h, address(seg), m)
        rc = rc or u.tft_solve(h) or (refine and u.tft_refine(h))
        if rc:
            cap.raise_for_status(rc, h)
        return collect(h, n, m, bool(refine))
    finally:
        cap.tft_problem_destroy(h)
