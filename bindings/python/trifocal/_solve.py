"""trifocal.solve: the one-call entry point."""

from __future__ import annotations

from typing import Any, List, Optional, Tuple

from . import _capi as cap
from . import _options
from ._arrays import ArrayInput, address_or_null, rows
from ._errors import TrifocalError, make_error
from ._figures import diagnostic_values, is_refined
from ._problem import (DEFAULT_CONFIDENCE, DEFAULT_SEED, DEFAULT_THRESHOLD,
                       robust_args)
from ._result import Result, collect

#: the defaults of the robust solve's own arguments (Problem.solve_robust's)
ROBUST_DEFAULTS = {"threshold": DEFAULT_THRESHOLD,
                   "confidence": DEFAULT_CONFIDENCE, "seed": DEFAULT_SEED}
#: the options that only a robust solve reads
_ROBUST_OPTIONS = tuple(_options.names_with_prefix("ransac_"))
#: the options that only the covariances read (noise_sigma)
_COVARIANCE_OPTIONS = (_options.lookup(cap.TFT_OPT_NOISE_SIGMA).name,)


def _robust_only(given: List[str]) -> TypeError:
    one = len(given) == 1
    return TypeError(
        "solve(): %s need%s ransac=True (%s only the robust solve's); pass "
        "ransac=True or leave %s out" % (
            ", ".join(given), "s" if one else "", "it is" if one else
            "they are", "it" if one else "them"))


def _covariance_check(covariance: bool, refine: bool,
                      options: Any) -> None:
    """covariance=True needs the refinement; the options only the
    covariances read need covariance=True (else they would be silently
    ignored)."""
    if covariance and not refine:
        raise TypeError(
            "solve(): covariance=True is the covariance of the refined "
            "solution: drop refine=False")
    if not covariance:
        given = [k for k in options
                 if k.replace("-", "_") in _COVARIANCE_OPTIONS]
        if given:
            raise TypeError(
                "solve(): %s needs covariance=True (it is read only for the "
                "covariances); pass covariance=True or leave it out"
                % ", ".join(given))


def _robust_setup(ransac: bool, threshold: Optional[float],
                  confidence: Optional[float], seed: Optional[int],
                  options: Any) -> Optional[Tuple[float, float, int]]:
    """The tft_solve_robust arguments with ransac, None without it; an
    argument or option of the robust solve given without ransac=True is an
    error rather than silently ignored."""
    args = {"threshold": threshold, "confidence": confidence, "seed": seed}
    if not ransac:
        given = [k for k, v in args.items() if v is not None]
        given += [k for k in options
                  if k.replace("-", "_") in _ROBUST_OPTIONS]
        if given:
            raise _robust_only(given)
        return None
    full = {k: ROBUST_DEFAULTS[k] if v is None else v
            for k, v in args.items()}
    return robust_args(full["threshold"], full["confidence"], full["seed"])


def solve(points: Optional[ArrayInput], lines: Optional[ArrayInput] = None,
          *, refine: bool = True, ransac: bool = False,
          threshold: Optional[float] = None,
          confidence: Optional[float] = None, seed: Optional[int] = None,
          covariance: bool = False, **options: Any) -> Result:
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
        confidence: with ransac, the stopping confidence in (0, 1)
            (default 0.999).
        seed: with ransac, the sampler's seed (0 <= seed < 2**64, default
            1); the result is deterministic for a given seed.
        covariance: also compute the first-order covariances of the
            refined solution into ``Result.covariance`` (tensor, epipoles,
            cameras, points; with ransac of the inliers' refinement), as
            ``tft solve --covariance`` does; needs the refinement. sigma is
            the option ``noise_sigma`` (pixels) when given, else estimated
            from the refined cost.
        **options: library options by name, from the library's table
            (:func:`trifocal.option_table`), e.g. ``equations_per_point=9``,
            ``camera_method="closed-form"``, ``max_iterations=50``,
            ``loss="huber"``, with ransac ``ransac_sampler="six-point"``,
            and with covariance ``noise_sigma=0.5``.

    Returns:
        A :class:`Result` (tensor (3, 3, 3) with ``tensor[i, j, k] =
        T_i^{jk}``, cameras (3, 3, 4), epipoles, fundamental, points3d,
        lines3d, residuals, refinement; with ransac also ``inliers``
        (``{"points": (n,) bool, "lines": (m,) bool}``) and ``robust``;
        with covariance also ``covariance``, a :class:`Covariance`).

    Raises:
        ValueError: an array of the wrong shape (before calling the library).
        TypeError: a non-numeric array, an unknown option name, an option
            value that is no number, threshold, confidence, seed or a
            ``ransac_*`` option without ``ransac=True``, ``noise_sigma``
            without ``covariance=True``, or ``covariance=True`` with
            ``refine=False``.
        NonFinite: NaN or Inf in the input (a ValueError, from the library).
        OutOfRange: a coordinate beyond +-1e100 (an InvalidArgument).
        ZeroLength: a segment with coinciding endpoints (a ValueError).
        InvalidArgument: an option value the library refuses; the message
            names the option and what is wrong.
        BadThreshold, BadConfidence: robust settings out of range
            (InvalidArguments).
        TooFew, Coincident, Collinear, Degenerate (and its subclasses
            Planar, Concurrent, CoincidentCentres, NoGoodSample),
            LapackError, OutOfMemory: as the library reports them, with its
            message; a failed solve's error carries the library's
            degeneracy indicators in ``.diagnostics`` (None if none were
            measured).
    """
    pts = rows(points, 6, "points")
    seg = rows(lines, 12, "lines", "m")
    robust = _robust_setup(ransac, threshold, confidence, seed, options)
    _covariance_check(covariance, refine, options)
    pairs = _options.encode_all(options, "solve(): ") if options else []
    if robust is not None and not refine:  # `tft solve --ransac --no-refine`
        pairs.append((cap.TFT_OPT_MAX_ITERATIONS, 0.0))
    n, m = pts.shape[0], seg.shape[0]
    u = cap.unchecked                   # statuses checked inline: lean
    h = cap.problem_create()
    try:
        if pairs:
            _options.apply(h, pairs)
        rc = (u.tft_add_points(h, address_or_null(pts), n)
              or u.tft_add_lines(h, address_or_null(seg), m))
        if rc:
            cap.raise_for_status(rc, h)
        if robust is not None:
            rc = u.tft_solve_robust(h, *robust)
        else:
            rc = u.tft_solve(h) or (refine and u.tft_refine(h))
        if rc:
            raise _solve_error(rc, h)
        refined = is_refined(h) if robust is not None else bool(refine)
        return collect(h, n, m, refined, robust is not None, covariance)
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
