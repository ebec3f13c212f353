"""trifocal.solve: the one-call entry point."""

from __future__ import annotations

from typing import Any

from . import _capi as cap
from . import _options
from ._arrays import address, rows
from ._errors import TrifocalError, make_error
from ._problem import robust_args
from ._result import Result, collect, diagnostic_values, is_refined


def solve(points: Any, lines: Any = None, *, refine: bool = True,
          ransac: bool = False, threshold: float = 2.0,
          confidence: float = 0.999, seed: int = 1,
          **options: Any) -> Result:
    """Solve three-view geometry from point and line correspondences.

    Args:
        points: n x 6 array, one row (x1 y1 x2 y2 x3 y3) per point seen in
            views 1, 2, 3 (pixels); None or empty for lines only.
        lines: m x 12 array, one row (x1a y1a x1b y1b x2a ... x3b y3b) per
            line: a segment in each view (endpoints need not correspond).
        refine: run the Levenberg-Marquardt refinement after the linear
            pipeline (default True).
        ransac: robust estimation (tft_solve_robust) instead of the plain
            linear pipeline: RANSAC/MSAC over minimal samples, then the
            pipeline (and the refinement unless ``refine=False``) on the
            inliers, as ``tft solve --ransac`` does.
        threshold: with ransac, the inlier bound in pixels on a
            correspondence's RMS reprojection error (default 2).
        confidence: with ransac, the stopping confidence in (0, 1).
        seed: with ransac, the sampler's seed (0 <= seed < 2**64); the
            result is deterministic for a given seed.
        **options: library options by name (see Problem.set_option), e.g.
            ``equations_per_point=4``, ``camera_method="closed_form"``,
            ``max_iterations=50``, ``loss="huber"``,
            ``ransac_sampler="six_point"``.

    Returns:
        A :class:`Result` (tensor (3, 3, 3) with ``tensor[i, j, k] =
        T_i^{jk}``, cameras (3, 3, 4), epipoles, fundamental, points3d,
        lines3d, residuals, refinement; with ransac also ``inliers``
        (``{"points": (n,) bool, "lines": (m,) bool}``) and ``robust``).

    Raises:
        ValueError: an array of the wrong shape (before calling the library).
        TypeError: a non-numeric array, an unknown option name.
        NonFinite: NaN or Inf in the input (a ValueError, from the library).
        ZeroLength: a segment with coinciding endpoints (a ValueError).
        InvalidArgument: an option value out of range (a ValueError).
        BadThreshold, BadConfidence: robust settings out of range
            (ValueErrors).
        TooFew, Coincident, Collinear, Degenerate (and its subclasses
        Planar, Concurrent, CoincidentCentres, NoGoodSample), LapackError,
        OutOfMemory: as the library reports them, with its message; a
        failed solve's error carries the library's degeneracy indicators in
        ``.diagnostics`` (None if none were measured).
    """
    pts = rows(points, 6, "points")
    seg = rows(lines, 12, "lines", "m")
    pairs = _options.encode_all(options, "solve(): ") if options else []
    if ransac:
        args = robust_args(threshold, confidence, seed)
        if not refine:  # as `tft solve --ransac --no-refine`
            pairs.append((cap.TFT_OPT_MAX_ITERATIONS, 0.0))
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
        if rc:
            cap.raise_for_status(rc, h)
        if ransac:
            rc = u.tft_solve_robust(h, *args)
        else:
            rc = u.tft_solve(h) or (refine and u.tft_refine(h))
        if rc:
            raise _solve_error(rc, h)
        refined = is_refined(h) if ransac else bool(refine)
        return collect(h, n, m, refined, ransac)
    finally:
        cap.tft_problem_destroy(h)


def _solve_error(rc: int, h: int) -> TrifocalError:
    """The exception of a failed solve, with the diagnostics it measured."""
    err = make_error(rc, cap.message(rc, h))
    try:
        err.diagnostics = diagnostic_values(h)
    except TrifocalError:
        pass
    return err
