"""The Result of a solve, read from a live handle in one pass."""

from __future__ import annotations

import sys
from ctypes import byref, c_double, c_int
from functools import cached_property
from typing import Dict, Optional

import numpy as np

from . import _capi as cap
from ._arrays import address
from ._errors import NotSolved

if sys.version_info >= (3, 8):
    from typing import TypedDict
else:  # pragma: no cover
    TypedDict = dict


class RMS(TypedDict):
    """RMS residuals in pixels (Section 7 of the paper)."""

    points_rms: float  #: over (point, view) of the 2D reprojection distance
    lines_rms: float   #: over (line, view, endpoint) of the perpendicular one


class Residuals(TypedDict):
    linear: RMS               #: after the linear pipeline
    refined: Optional[RMS]    #: after the refinement, None without one


class Refinement(TypedDict):
    """Summary of a Levenberg-Marquardt refinement (tft_get_refine_info)."""

    iterations: int
    successful_steps: int
    unsuccessful_steps: int
    initial_cost: float    #: sum of squared residuals, pixels^2
    final_cost: float
    termination: str       #: "convergence", "no_convergence" or "failure"
    cost_evaluations: int
    jacobian_evaluations: int


class Inliers(TypedDict):
    """Inlier masks of a robust solve (tft_get_inliers), True = inlier."""

    points: np.ndarray  #: (n,) bool
    lines: np.ndarray   #: (m,) bool


class RobustInfo(TypedDict):
    """Figures of a robust solve (tft_get_robust_info)."""

    samples: int             #: samples drawn
    degenerate_samples: int  #: samples that gave no model
    models: int              #: models scored
    inlier_points: int
    inlier_lines: int
    score: float             #: MSAC score of the best model
    required_samples: int    #: adaptive bound at the end


class Diagnostics(TypedDict):
    """Degeneracy indicators of the last solve (tft_get_diagnostic)."""

    null_gap: float            #: s26 / s1 (0: tensor not determined)
    sv_ratio: float            #: s27 / s26
    homography_12: float       #: RMS px of the best homography, views 1-2
    homography_13: float
    homography_23: float
    line_concurrency: float    #: RMS px of the lines to a common point
    image_collinearity: float  #: RMS px of an image to a common line


class Epipoles(TypedDict):
    e21: np.ndarray  #: (3,) image of camera 1's centre in view 2
    e31: np.ndarray  #: (3,) ... in view 3


class Fundamental(TypedDict):
    F21: np.ndarray  #: (3, 3), x2^T F21 x1 = 0
    F31: np.ndarray  #: (3, 3), x3^T F31 x1 = 0


TERMINATIONS = {cap.TFT_TERM_CONVERGENCE: "convergence",
                cap.TFT_TERM_NO_CONVERGENCE: "no_convergence",
                cap.TFT_TERM_FAILURE: "failure"}

_INFO = (("iterations", cap.TFT_INFO_ITERATIONS, int),
         ("successful_steps", cap.TFT_INFO_SUCCESSFUL_STEPS, int),
         ("unsuccessful_steps", cap.TFT_INFO_UNSUCCESSFUL_STEPS, int),
         ("initial_cost", cap.TFT_INFO_INITIAL_COST, float),
         ("final_cost", cap.TFT_INFO_FINAL_COST, float),
         ("termination", cap.TFT_INFO_TERMINATION, None),
         ("cost_evaluations", cap.TFT_INFO_COST_EVALUATIONS, int),
         ("jacobian_evaluations", cap.TFT_INFO_JACOBIAN_EVALUATIONS, int))


_RINFO = (("samples", cap.TFT_RINFO_SAMPLES, int),
          ("degenerate_samples", cap.TFT_RINFO_DEGENERATE_SAMPLES, int),
          ("models", cap.TFT_RINFO_MODELS, int),
          ("inlier_points", cap.TFT_RINFO_INLIER_POINTS, int),
          ("inlier_lines", cap.TFT_RINFO_INLIER_LINES, int),
          ("score", cap.TFT_RINFO_SCORE, float),
          ("required_samples", cap.TFT_RINFO_REQUIRED_SAMPLES, int))

#: diagnostic name -> TFT_DIAG_* key
DIAGNOSTICS = {"null_gap": cap.TFT_DIAG_NULL_GAP,
               "sv_ratio": cap.TFT_DIAG_SV_RATIO,
               "homography_12": cap.TFT_DIAG_HOMOGRAPHY_12,
               "homography_13": cap.TFT_DIAG_HOMOGRAPHY_13,
               "homography_23": cap.TFT_DIAG_HOMOGRAPHY_23,
               "line_concurrency": cap.TFT_DIAG_LINE_CONCURRENCY,
               "image_collinearity": cap.TFT_DIAG_IMAGE_COLLINEARITY}

_INT_SLOTS = np.dtype(np.intc).itemsize
_FIXED = 145  # doubles before the per-feature part of a result buffer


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
        residuals: ``{"linear": RMS, "refined": RMS or None}``.
        refinement: the refinement summary, or None without refinement.
        inliers: after a robust solve, ``{"points": (n,) bool, "lines":
            (m,) bool}`` (True = inlier), else None.
        robust: after a robust solve, its figures (:class:`RobustInfo`:
            samples, inlier counts, score, ...), else None.
    """

    def __init__(self, buf: np.ndarray, n: int, m: int, residuals: Residuals,
                 refinement: Optional[Refinement],
                 inliers: Optional[Inliers] = None,
                 robust: Optional[RobustInfo] = None) -> None:
        self._buf = buf
        self._n = n
        self._m = m
        self.residuals = residuals
        self.refinement = refinement
        self.inliers = inliers
        self.robust = robust

    @cached_property
    def tensor(self) -> np.ndarray:
        return self._buf[0:27].reshape(3, 3, 3)

    @cached_property
    def tensor_linear(self) -> np.ndarray:
        return self._buf[27:54].reshape(3, 3, 3)

    @cached_property
    def singular_values(self) -> np.ndarray:
        return self._buf[54:81]

    @cached_property
    def cameras(self) -> np.ndarray:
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
    def points3d(self) -> np.ndarray:
        return self._buf[_FIXED:_FIXED + 3 * self._n].reshape(self._n, 3)

    @cached_property
    def lines3d(self) -> np.ndarray:
        o = _FIXED + 3 * self._n
        return self._buf[o:o + 6 * self._m].reshape(self._m, 6)

    @cached_property
    def point_residuals(self) -> np.ndarray:
        o = _FIXED + 3 * self._n + 6 * self._m
        return self._buf[o:o + self._n]

    @cached_property
    def line_residuals(self) -> np.ndarray:
        o = _FIXED + 4 * self._n + 6 * self._m
        return self._buf[o:o + self._m]

    @cached_property
    def points_finite(self) -> np.ndarray:
        o = 8 * (_FIXED + 4 * self._n + 7 * self._m)
        return np.frombuffer(self._buf, np.intc, self._n, o).astype(bool)

    def __repr__(self) -> str:
        lin = self.residuals["linear"]
        ref = self.residuals["refined"]
        s = "Result(points=%d, lines=%d, linear rms: points %.4g px, lines " \
            "%.4g px" % (self._n, self._m, lin["points_rms"], lin["lines_rms"])
        if ref is not None:
            s += "; refined rms: points %.4g px, lines %.4g px" % (
                ref["points_rms"], ref["lines_rms"])
        if self.robust is not None:
            s += "; inliers: %d points, %d lines" % (
                self.robust["inlier_points"], self.robust["inlier_lines"])
        return s + ")"


def refine_info(h: int) -> Refinement:
    """The refinement summary of a live, refined handle."""
    v, k = c_double(), c_int()
    out: Dict[str, object] = {}
    for name, key, conv in _INFO:
        if conv is float:
            cap.tft_get_refine_info(h, key, byref(v))
            out[name] = v.value
            continue
        cap.tft_get_refine_count(h, key, byref(k))
        out[name] = k.value if conv else TERMINATIONS.get(k.value,
                                                          str(k.value))
    return out  # type: ignore[return-value]


def robust_info(h: int) -> RobustInfo:
    """The figures of the last robust solve of a live handle."""
    v, k = c_double(), c_int()
    out: Dict[str, object] = {}
    for name, key, conv in _RINFO:
        if conv is float:
            cap.tft_get_robust_info(h, key, byref(v))
            out[name] = v.value
        else:
            cap.tft_get_robust_count(h, key, byref(k))
            out[name] = k.value
    return out  # type: ignore[return-value]


def inliers(h: int, n: int, m: int) -> Inliers:
    """The inlier masks of the last robust solve (n points, m lines)."""
    mask = np.empty(n + m + 1, dtype=np.uint8)
    cap.tft_get_inliers(h, address(mask))
    return {"points": mask[:n] != 0, "lines": mask[n:n + m] != 0}


def diagnostic_values(h: int) -> Dict[str, float]:
    """Every degeneracy indicator of the last solve of a live handle."""
    v = c_double()
    out: Dict[str, float] = {}
    for name, key in DIAGNOSTICS.items():
        cap.tft_get_diagnostic(h, key, byref(v))
        out[name] = float(v.value)
    return out


def diagnostics(h: int) -> Diagnostics:
    """diagnostic_values(h) as the Diagnostics TypedDict."""
    return diagnostic_values(h)  # type: ignore[return-value]


def collect(h: int, n: int, m: int, refined: bool,
            robust: bool = False) -> Result:
    """Every result of a solved handle with n points and m lines, read into
    one preallocated buffer (no per-result allocation, no Python loops).
    refined: whether tft_refine succeeded on it; robust: whether the
    solution comes from tft_solve_robust (then the inliers and the robust
    figures are read too).

    Buffer layout (doubles): tensor 0, tensor_linear 27, singular values 54,
    cameras 81, e21 117, e31 120, F21 123, F31 132, linear RMS 141-142,
    refined RMS 143-144, then points 3n, lines 6m, point RMS n, line RMS m,
    and the n C ints of the finite flags."""
    o_pts = _FIXED
    o_lin = o_pts + 3 * n
    o_pres = o_lin + 6 * m
    o_lres = o_pres + n
    o_fin = o_lres + m
    buf = np.empty(o_fin + (n * _INT_SLOTS + 7) // 8)
    a = address(buf)
    u = cap.unchecked                       # status checked inline: lean
    rc = (u.tft_get_tensor(h, a) or u.tft_get_tensor_linear(h, a + 216)
          or u.tft_get_singular_values(h, a + 432)
          or u.tft_get_cameras(h, a + 648)
          or u.tft_get_epipoles(h, a + 936, a + 960)
          or u.tft_get_fundamental(h, a + 984, a + 1056)
          or u.tft_get_residuals(h, 0, a + 1128, a + 1136)
          or (refined and u.tft_get_residuals(h, 1, a + 1144, a + 1152))
          or (n and u.tft_get_points(h, a + 8 * o_pts, a + 8 * o_fin))
          or (m and u.tft_get_lines(h, a + 8 * o_lin))
          or u.tft_get_feature_residuals(h, a + 8 * o_pres, a + 8 * o_lres))
    if rc:
        cap.raise_for_status(rc, h)
    lin: RMS = {"points_rms": float(buf[141]), "lines_rms": float(buf[142])}
    ref: Optional[RMS] = None
    if refined:
        ref = {"points_rms": float(buf[143]), "lines_rms": float(buf[144])}
    return Result(buf, n, m, {"linear": lin, "refined": ref},
                  refine_info(h) if refined else None,
                  inliers(h, n, m) if robust else None,
                  robust_info(h) if robust else None)


def is_robust(h: int) -> bool:
    """Whether the handle's current solution comes from tft_solve_robust."""
    try:
        cap.tft_get_robust_count(h, cap.TFT_RINFO_SAMPLES, byref(c_int()))
    except NotSolved:
        return False
    return True


def is_refined(h: int) -> bool:
    """Whether the handle's current solution comes from tft_refine."""
    try:
        cap.tft_get_refine_count(h, cap.TFT_INFO_ITERATIONS, byref(c_int()))
    except NotSolved:
        return False
    return True
