"""The Result of a solve, read from a live handle in one pass."""

from __future__ import annotations

from functools import cached_property
from typing import Optional, TypedDict

import numpy as np

from . import _capi as cap
from ._arrays import BoolArray, FloatArray, address
from ._covariance import Covariance, covariances
from ._figures import (Inliers, Refinement, RobustInfo, inliers,
                       refine_info, robust_info)


class RMS(TypedDict):
    """RMS residuals in pixels (Section 7 of the paper); None for a kind of
    feature the problem does not have (as the CLI's JSON gives null)."""

    points_rms: Optional[float]  #: over (point, view), 2D distance
    lines_rms: Optional[float]   #: over (line, view, endpoint), perpendicular


class Residuals(TypedDict):
    linear: RMS               #: after the linear pipeline
    refined: Optional[RMS]    #: after the refinement, None without one


class Epipoles(TypedDict):
    e21: FloatArray  #: (3,) image of camera 1's centre in view 2
    e31: FloatArray  #: (3,) ... in view 3


class Fundamental(TypedDict):
    F21: FloatArray  #: (3, 3), x2^T F21 x1 = 0
    F31: FloatArray  #: (3, 3), x3^T F31 x1 = 0


#: residual kind name -> TFT_RESIDUALS_* value ("linear", "refined")
RESIDUAL_KINDS = dict(cap.constants("RESIDUALS"))
_LINEAR = cap.TFT_RESIDUALS_LINEAR
_REFINED = cap.TFT_RESIDUALS_REFINED

_FIXED = 145  # doubles before the per-feature part of a result buffer


def rms(points_rms: float, lines_rms: float, n: int, m: int) -> RMS:
    """The RMS pair, None for the kind of feature that is absent."""
    return {"points_rms": float(points_rms) if n else None,
            "lines_rms": float(lines_rms) if m else None}


class Result:
    """Everything a solve computes, as numpy arrays (pixel frame, P1 = [I|0]).

    The library's results are copied into one buffer when the result is
    made; the arrays below are views of it, each made on first access (and
    then kept), so a caller pays only for what it reads.

    Attributes:
        tensor: (3, 3, 3), ``tensor[i, j, k] = T_i^{jk}`` (DESIGN.md order),
            unit Frobenius norm, largest-magnitude entry positive; the
            geometrically valid tensor (refined one after refinement).
        tensor_linear: (3, 3, 3), the raw least-squares solution of A t = 0.
        singular_values: (27,), of the normalised equation matrix, descending.
        cameras: (3, 3, 4), P1 = [I | 0], P2, P3.
        epipoles: ``{"e21": (3,), "e31": (3,)}``.
        fundamental: ``{"F21": (3, 3), "F31": (3, 3)}``.
        points3d: (n, 3) Euclidean points; rows where ``points_finite`` is
            False hold the unit direction of a point at infinity.
        points_finite: (n,) bool.
        lines3d: (m, 6), two points (X1 Y1 Z1 X2 Y2 Z2) on each 3D line.
        point_residuals: (n,) per-point RMS reprojection distance, pixels.
        line_residuals: (m,) per-line RMS endpoint distance, pixels.
        residuals: ``{"linear": RMS, "refined": RMS or None}``; in each RMS,
            ``points_rms`` is None without points, ``lines_rms`` None
            without lines.
        refinement: the refinement summary, or None without refinement.
        inliers: after a robust solve, ``{"points": (n,) bool, "lines":
            (m,) bool}`` (True = inlier), else None.
        robust: after a robust solve, its figures (:class:`RobustInfo`:
            samples, inlier counts, score, ...), else None.
        covariance: with ``covariance=True``, the first-order covariances
            of the refined solution (:class:`Covariance`: sigma,
            sigma_estimated, tensor (27, 27), epipoles ``{"e21": (2, 2) or
            None, "e31": ...}``, cameras (24, 24), points: a (3, 3) or None
            per point), else None.
    """

    def __init__(self, buf: FloatArray, n: int, m: int, residuals: Residuals,
                 refinement: Optional[Refinement],
                 inliers: Optional[Inliers] = None,
                 robust: Optional[RobustInfo] = None,
                 covariance: Optional[Covariance] = None) -> None:
        self._buf = buf
        self._n = n
        self._m = m
        self.residuals = residuals
        self.refinement = refinement
        self.inliers = inliers
        self.robust = robust
        self.covariance = covariance

    @cached_property
    def tensor(self) -> FloatArray:
        return self._buf[0:27].reshape(3, 3, 3)

    @cached_property
    def tensor_linear(self) -> FloatArray:
        return self._buf[27:54].reshape(3, 3, 3)

    @cached_property
    def singular_values(self) -> FloatArray:
        return self._buf[54:81]

    @cached_property
    def cameras(self) -> FloatArray:
        return self._buf[81:117].reshape(3, 3, 4)

    @cached_property
    def epipoles(self) -> Epipoles:
        b = self._buf
        return {"e21": b[117:120], "e31": b[120:123]}

    @cached_property
    def fundamental(self) -> Fundamental:
        b = self._buf
        return {"F21": b[123:132].reshape(3, 3),
                "F31": b[132:141].reshape(3, 3)}

    @cached_property
    def points3d(self) -> FloatArray:
        return self._buf[_FIXED:_FIXED + 3 * self._n].reshape(self._n, 3)

    @cached_property
    def lines3d(self) -> FloatArray:
        o = _FIXED + 3 * self._n
        return self._buf[o:o + 6 * self._m].reshape(self._m, 6)

    @cached_property
    def point_residuals(self) -> FloatArray:
        o = _FIXED + 3 * self._n + 6 * self._m
        return self._buf[o:o + self._n]

    @cached_property
    def line_residuals(self) -> FloatArray:
        o = _FIXED + 4 * self._n + 6 * self._m
        return self._buf[o:o + self._m]

    @cached_property
    def points_finite(self) -> BoolArray:
        o = 8 * (_FIXED + 4 * self._n + 7 * self._m)
        flags = np.frombuffer(self._buf, np.uint8, self._n, o)
        finite: BoolArray = np.not_equal(flags, 0)
        return finite

    def __repr__(self) -> str:
        s = "Result(points=%d, lines=%d, linear rms: %s" % (
            self._n, self._m, _rms_text(self.residuals["linear"]))
        ref = self.residuals["refined"]
        if ref is not None:
            s += "; refined rms: " + _rms_text(ref)
        if self.robust is not None:
            s += "; inliers: %d points, %d lines" % (
                self.robust["inlier_points"], self.robust["inlier_lines"])
        if self.covariance is not None:
            s += "; sigma %.4g px" % self.covariance["sigma"]
        return s + ")"


def _rms_text(r: RMS) -> str:
    parts = []
    if r["points_rms"] is not None:
        parts.append("points %.4g px" % r["points_rms"])
    if r["lines_rms"] is not None:
        parts.append("lines %.4g px" % r["lines_rms"])
    return ", ".join(parts)


def collect(h: int, n: int, m: int, refined: bool,
            robust: bool = False, covariance: bool = False) -> Result:
    """Every result of a solved handle with n points and m lines, read into
    one preallocated buffer (no per-result allocation, no Python loops).
    refined: whether tft_refine succeeded on it; robust: whether the
    solution comes from tft_solve_robust (then the inliers and the robust
    figures are read too); covariance: read the covariances too (a loop
    over the points, one call each).

    Buffer layout (doubles): tensor 0, tensor_linear 27, singular values 54,
    cameras 81, e21 117, e31 120, F21 123, F31 132, linear RMS 141-142,
    refined RMS 143-144, then points 3n, lines 6m, point RMS n, line RMS m,
    and the n bytes of the finite flags. Arrays of zero length are passed
    as NULL."""
    o_lin = _FIXED + 3 * n
    o_pres = o_lin + 6 * m
    o_lres = o_pres + n
    o_fin = o_lres + m
    buf = np.empty(o_fin + (n + 7) // 8)
    a = address(buf)
    pts = a + 8 * _FIXED if n else None
    fin = a + 8 * o_fin if n else None
    u = cap.unchecked                       # status checked inline: lean
    rc = (u.tft_get_tensor(h, a) or u.tft_get_tensor_linear(h, a + 216)
          or u.tft_get_singular_values(h, a + 432)
          or u.tft_get_cameras(h, a + 648)
          or u.tft_get_epipoles(h, a + 936, a + 960)
          or u.tft_get_fundamental(h, a + 984, a + 1056)
          or u.tft_get_residuals(h, _LINEAR, a + 1128, a + 1136)
          or (refined and u.tft_get_residuals(h, _REFINED, a + 1144,
                                              a + 1152))
          or u.tft_get_points(h, pts, fin)
          or u.tft_get_lines(h, a + 8 * o_lin if m else None)
          or u.tft_get_feature_residuals(h, a + 8 * o_pres if n else None,
                                         a + 8 * o_lres if m else None))
    if rc:
        cap.raise_for_status(rc, h)
    ref = rms(buf[143], buf[144], n, m) if refined else None
    return Result(buf, n, m,
                  {"linear": rms(buf[141], buf[142], n, m), "refined": ref},
                  refine_info(h) if refined else None,
                  inliers(h, n, m) if robust else None,
                  robust_info(h) if robust else None,
                  covariances(h, n) if covariance else None)
