"""Problem: the tft_problem handle, step by step."""

from __future__ import annotations

import operator
import os
import threading
import weakref
from ctypes import addressof, byref, c_char, c_double, c_size_t
from typing import (Any, Callable, Dict, List, Literal, Optional, Tuple,
                    Union, overload)

import numpy as np

from . import _capi as cap
from . import _covariance, _options
from ._arrays import (CAMERAS_SHAPES, ArrayInput, BoolArray, FloatArray,
                      address_or_null, fixed, rows, rows_exact)
from ._covariance import Covariance
from ._errors import InvalidArgument, Misuse
from ._figures import (DIAGNOSTICS, Diagnostics, Inliers, Refinement,
                       RobustInfo, diagnostics, inliers, is_refined,
                       is_robust, refine_info, robust_info)
from ._result import (RESIDUAL_KINDS, RMS, Epipoles, Fundamental, Result,
                      collect, rms)

#: allocator(ptr, old_size, new_size) -> address or None (lua_Alloc contract)
Allocator = Callable[[Optional[int], int, int], Optional[int]]

_CLOSED = cap.message(cap.TFT_ERR_MISUSE) + ": the trifocal.Problem is closed"


#: alignment of the buffer given to tft_problem_create_in (the library
#: needs 16 bytes; a cache line leaves room)
_BUFFER_ALIGN = 64


def _destroy(handle: int, keepalive: Any) -> None:
    # keepalive: the allocator callback, which the library calls to free,
    # or the buffer of a handle made by tft_problem_create_in
    cap.tft_problem_destroy(handle)


def _count(x: Any, name: str) -> int:
    v = operator.index(x)
    if v < 0:
        raise ValueError("%s must be >= 0, got %d" % (name, v))
    return v


def _real(x: Any, name: str) -> float:
    if isinstance(x, (str, bytes)) or x is None:
        raise TypeError("%s: %r is not a number" % (name, x))
    return float(x)


def _seed(x: Any) -> int:
    v = operator.index(x)
    if not 0 <= v < 1 << 64:
        raise ValueError("seed must be an integer in [0, 2**64), got %d" % v)
    return v


#: the defaults of the robust solve's own arguments (as `tft solve --ransac`)
DEFAULT_THRESHOLD = 2.0
DEFAULT_CONFIDENCE = 0.999
DEFAULT_SEED = 1


def robust_args(threshold: Any, confidence: Any,
                seed: Any) -> Tuple[float, float, int]:
    """The arguments of tft_solve_robust, converted (TypeError for a
    non-number, ValueError for a seed outside an unsigned 64-bit integer);
    the library judges the threshold and the confidence."""
    return (_real(threshold, "threshold"), _real(confidence, "confidence"),
            _seed(seed))


def _work_flags(refine: bool, robust: bool) -> int:
    return ((cap.TFT_WORK_REFINE if refine else 0) |
            (cap.TFT_WORK_ROBUST if robust else 0))


def workspace_size(n_points: int, n_lines: int, *, refine: bool = False,
                   robust: bool = False) -> int:
    """Bytes of a buffer that serves a problem of n_points points and
    n_lines lines (tft_workspace_size) for solve(), plus refine() with
    ``refine=True`` and solve_robust() with ``robust=True``; see
    :meth:`Problem.in_buffer`."""
    return cap.workspace_size(_count(n_points, "n_points"),
                              _count(n_lines, "n_lines"),
                              _work_flags(refine, robust))


def _wrap_allocator(fn: Allocator) -> Any:
    def hook(ud: Optional[int], ptr: Optional[int], old: int,
             new: int) -> Optional[int]:
        try:
            return fn(ptr, old, new) or None
        except BaseException:  # a raising allocator is a failing one
            return None
    return cap.tft_alloc_fn(hook)


class Problem:
    """A libtrifocal problem handle (``tft_problem``): add correspondences,
    set options, solve, refine, read results.

    The handle is freed by :meth:`close`, by leaving a ``with`` block, or by
    the garbage collector.  Any method on a closed Problem raises
    :class:`~trifocal.Misuse` (a ValueError); the freed handle is never
    passed to the library.  Methods hold a per-object lock, so a Problem
    shared between threads is used by one at a time.

    :meth:`in_buffer` makes a Problem whose every allocation is served from
    one buffer sized in advance (tft_problem_create_in).

    Args:
        allocator: optional ``f(ptr, old_size, new_size) -> address or None``
            through which every allocation of the handle goes
            (``tft_problem_create_with``; realloc-style: ``new_size == 0``
            frees).  An allocator that raises counts as returning NULL.
        **options: options by name, as for :meth:`set_option`.

    Example::

        with trifocal.Problem(equations_per_point=9) as p:
            p.add_points(xy)          # n x 6
            p.solve()
            p.refine()
            print(p.residuals("refined"))
    """

    def __init__(self, *, allocator: Optional[Allocator] = None,
                 **options: Any) -> None:
        self._handle: Optional[int] = None
        pairs = _options.encode_all(options, "Problem(): ")
        if allocator is None:
            keep = None
            handle = cap.problem_create()
        else:
            keep = _wrap_allocator(allocator)
            handle = cap.problem_create_with(keep)
        self._adopt(handle, keep, pairs)

    def _adopt(self, handle: int, keep: Any,
               pairs: List[Tuple[int, float]]) -> None:
        self._lock = threading.RLock()
        self._finalizer = weakref.finalize(self, _destroy, handle, keep)
        self._handle = handle
        try:
            _options.apply(handle, pairs)
        except BaseException:
            self.close()
            raise

    @classmethod
    def in_buffer(cls, n_points: int, n_lines: int, *, refine: bool = True,
                  robust: bool = False, **options: Any) -> "Problem":
        """A Problem living in one buffer of tft_workspace_size() bytes
        (tft_problem_create_in): no allocation after this one, so its
        memory use is fixed in advance. The buffer serves n_points points
        and n_lines lines given before the first solve, for solve() and,
        with ``refine=True`` (default), refine(), and with ``robust=True``,
        solve_robust(). More input than that raises OutOfMemory. The
        buffer (a ctypes array) is kept alive by the Problem until the
        handle is freed."""
        pairs = _options.encode_all(options, "Problem.in_buffer(): ")
        size = workspace_size(n_points, n_lines, refine=refine,
                              robust=robust)
        buf = (c_char * (size + _BUFFER_ALIGN - 1))()
        start = -addressof(buf) % _BUFFER_ALIGN
        handle = cap.problem_create_in(addressof(buf) + start, size)
        self = cls.__new__(cls)
        self._handle = None
        self._adopt(handle, buf, pairs)
        return self

    # ---- life cycle -----------------------------------------------------

    def _live(self) -> int:
        h = self._handle
        if h is None:
            raise Misuse(_CLOSED, cap.TFT_ERR_MISUSE)
        return h

    def close(self) -> None:
        """Free the handle now (tft_problem_destroy). Idempotent."""
        with self._lock:
            if self._handle is not None:
                self._handle = None
                self._finalizer()

    @property
    def closed(self) -> bool:
        """True once the handle has been freed."""
        return self._handle is None

    def __enter__(self) -> "Problem":
        self._live()
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def __reduce_ex__(self, protocol: Any) -> Any:
        raise TypeError("a trifocal.Problem owns a C handle and cannot be "
                        "pickled or copied")

    def __repr__(self) -> str:
        if self._handle is None:
            return "<trifocal.Problem closed>"
        n, m = self.counts()
        return "<trifocal.Problem points=%d lines=%d>" % (n, m)

    def clear(self) -> None:
        """Remove all correspondences and results; options are kept."""
        with self._lock:
            cap.tft_problem_clear(self._live())

    # ---- input --------------------------------------------------------------

    def add_point(self, xy: ArrayInput) -> None:
        """Add one point correspondence (x1, y1, x2, y2, x3, y3), pixels."""
        a = fixed(xy, ((6,), (1, 6), (3, 2)), "point")
        with self._lock:
            cap.tft_add_point(self._live(), a.ctypes.data)

    def add_points(self, xy: ArrayInput) -> None:
        """Add n point correspondences, an n x 6 array (x1 y1 x2 y2 x3 y3).
        All or nothing: NaN/Inf raise NonFinite, coordinates beyond
        +-1e100 OutOfRange, and none is added. An empty array (or None)
        adds nothing."""
        a = rows(xy, 6, "points")
        with self._lock:
            cap.tft_add_points(self._live(), address_or_null(a), a.shape[0])

    def add_line(self, seg: ArrayInput) -> None:
        """Add one line correspondence: a segment (xa ya xb yb) per view."""
        a = fixed(seg, ((12,), (1, 12), (3, 4), (3, 2, 2)), "segment")
        with self._lock:
            cap.tft_add_line(self._live(), a.ctypes.data)

    def add_lines(self, seg: ArrayInput) -> None:
        """Add m line correspondences, an m x 12 array (two endpoints per
        view). All or nothing: zero-length segments raise ZeroLength, NaN
        NonFinite. An empty array (or None) adds nothing."""
        a = rows(seg, 12, "lines", "m")
        with self._lock:
            cap.tft_add_lines(self._live(), address_or_null(a), a.shape[0])

    def add_line_points(self, view1: ArrayInput, view2: ArrayInput,
                        view3: ArrayInput) -> None:
        """Add one line given by k_v >= 2 points (a k_v x 2 array) on it in
        each view (Appendix C): the library fits the line to them."""
        views = [rows(v, 2, "view %d points" % (i + 1))
                 for i, v in enumerate((view1, view2, view3))]
        xy = np.concatenate(views)          # the three views end to end
        counts = (c_size_t * 3)(*[v.shape[0] for v in views])
        with self._lock:
            cap.tft_add_line_points(self._live(), address_or_null(xy),
                                    counts)

    def add_text(self, text: Union[str, bytes]) -> None:
        """Add correspondences in the DESIGN.md text format ("p" + 6
        numbers, "l" + 12, '#' comments). All or nothing; a ParseError (or
        a value error) carries the 1-based ``.line``."""
        data = text.encode("utf-8") if isinstance(text, str) else bytes(text)
        with self._lock:
            cap.add_text(self._live(), data)

    def add_file(self, path: "Union[str, os.PathLike[str]]") -> None:
        """Add the correspondences of a text file (see :meth:`add_text`)."""
        with open(path, "rb") as f:
            data = f.read()
        self.add_text(data)

    def counts(self) -> Tuple[int, int]:
        """(points, lines) held (tft_point_count, tft_line_count)."""
        with self._lock:
            return cap.count(self._live())

    @property
    def point_count(self) -> int:
        """Number of point correspondences held."""
        return self.counts()[0]

    @property
    def line_count(self) -> int:
        """Number of line correspondences held."""
        return self.counts()[1]

    # ---- options ------------------------------------------------------------

    def set_option(self, name: Union[str, int], value: Any) -> None:
        """Set one option by name (or raw TFT_OPT_* key): the names, types,
        ranges and defaults are the library's table
        (:func:`trifocal.option_table`); an enum option also takes the
        name of a value (``camera_method="closed-form"``, '-' and '_'
        alike). A bad value raises InvalidArgument naming the option and
        what is wrong (not an integer, out of range [a, b], not one of the
        names; the option keeps its value), TypeError for a value that is
        no number, and for an unknown name."""
        key, v = _options.encode(name, value)
        with self._lock:
            cap.tft_set_option(self._live(), key, v)

    def set_options(self, **options: Any) -> None:
        """Set several options by keyword."""
        pairs = _options.encode_all(options)
        with self._lock:
            _options.apply(self._live(), pairs)

    def get_option(self, name: Union[str, int]) -> _options.OptionValue:
        """An option's value: int, float, or the name of an enum value in
        the library's spelling (``"closed-form"``)."""
        info = _options.lookup(name)
        v = c_double()
        with self._lock:
            cap.tft_get_option(self._live(), info.key, byref(v))
        return info.decode(v.value)

    @property
    def options(self) -> Dict[str, _options.OptionValue]:
        """All options by name."""
        return {name: self.get_option(name) for name in _options.OPTIONS}

    # ---- solving ------------------------------------------------------------

    def solve(self) -> None:
        """The linear pipeline (tft_solve). Raises TooFew, Coincident,
        Collinear, Degenerate, ...; on failure the input is kept."""
        with self._lock:
            cap.tft_solve(self._live())

    def refine(self) -> Refinement:
        """Levenberg-Marquardt refinement of the current solution
        (tft_refine); returns its summary. Reaching the iteration limit is
        not an error: see ``["termination"]``."""
        with self._lock:
            h = self._live()
            cap.tft_refine(h)
            return refine_info(h)

    def refine_info(self) -> Refinement:
        """The summary of the last refinement (NotSolved without one)."""
        with self._lock:
            return refine_info(self._live())

    def solve_robust(self, threshold: float = DEFAULT_THRESHOLD,
                     confidence: float = DEFAULT_CONFIDENCE,
                     seed: int = DEFAULT_SEED) -> RobustInfo:
        """Robust estimation (tft_solve_robust): RANSAC over minimal
        samples scored by MSAC, with threshold the inlier bound in pixels
        on a correspondence's RMS reprojection error, stopping at the given
        confidence, then the linear pipeline and the refinement on the
        inliers (no refinement with ``max_iterations=0``). Deterministic
        for a given seed. Returns the figures of the sampling; the getters
        then report the solution of the inliers (see :meth:`inliers`).
        Raises BadThreshold, BadConfidence (ValueErrors), TooFew,
        NoGoodSample and the errors of solve() and refine()."""
        args = robust_args(threshold, confidence, seed)
        with self._lock:
            h = self._live()
            cap.tft_solve_robust(h, *args)
            return robust_info(h)

    def robust_info(self) -> RobustInfo:
        """The figures of the last robust solve (NotSolved without one)."""
        with self._lock:
            return robust_info(self._live())

    def inliers(self) -> Inliers:
        """{"points": (n,) bool, "lines": (m,) bool}: the inliers of the
        last robust solve (NotSolved without one)."""
        with self._lock:
            h = self._live()
            n, m = cap.count(h)
            return inliers(h, n, m)

    def diagnostic(self, key: Union[str, int]) -> float:
        """One degeneracy indicator of the last solve, by name (see
        :meth:`diagnostics`) or raw TFT_DIAG_* key. They are measured by
        every solve that got past input validation, also by one that failed
        with a degeneracy error. NotSolved before one; InvalidArgument for
        an unknown name or key."""
        if isinstance(key, str):
            k = DIAGNOSTICS.get(key)
            if k is None:
                raise InvalidArgument(
                    "%s: unknown diagnostic %r; diagnostics are: %s" % (
                        cap.message(cap.TFT_ERR_INVALID_ARGUMENT), key,
                        ", ".join(DIAGNOSTICS)),
                    cap.TFT_ERR_INVALID_ARGUMENT)
        else:
            k = operator.index(key)
        v = c_double()
        with self._lock:
            cap.tft_get_diagnostic(self._live(), k, byref(v))
        return float(v.value)

    def diagnostics(self) -> Diagnostics:
        """Every degeneracy indicator of the last solve by name: null_gap
        (s26/s1), sv_ratio (s27/s26), homography_12, homography_13,
        homography_23 (RMS pixels of the best homography between two views;
        0: planar scene or coincident centres), line_concurrency and
        image_collinearity (pixels)."""
        with self._lock:
            return diagnostics(self._live())

    def set_cameras(self, cameras: ArrayInput) -> None:
        """Start from given cameras (3 x 3 x 4, or 3 x 12) instead of
        solve(); they are re-expressed with P1 = [I | 0] and the structure
        is triangulated from them."""
        a = fixed(cameras, CAMERAS_SHAPES, "cameras")
        with self._lock:
            cap.tft_set_cameras(self._live(), a.ctypes.data)

    def set_points_h(self, X: ArrayInput) -> None:
        """Replace the 3D points: n x 4 homogeneous, in the frame of the
        cameras given to set_cameras()."""
        with self._lock:
            h = self._live()
            n, _ = cap.count(h)
            a = rows_exact(X, n, 4, "points_h")
            cap.tft_set_points_h(h, address_or_null(a))

    def set_lines_h(self, L: ArrayInput) -> None:
        """Replace the 3D lines: m x 8, two homogeneous points on each."""
        with self._lock:
            h = self._live()
            _, m = cap.count(h)
            a = rows_exact(L, m, 8, "lines_h")
            cap.tft_set_lines_h(h, address_or_null(a))

    # ---- results ------------------------------------------------------------

    def _get(self, fn: Any, shape: Tuple[int, ...]) -> FloatArray:
        out = np.empty(shape)
        with self._lock:
            fn(self._live(), out.ctypes.data)
        return out

    def tensor(self) -> FloatArray:
        """(3, 3, 3) tensor, ``T[i, j, k] = T_i^{jk}``, pixel frame."""
        return self._get(cap.tft_get_tensor, (3, 3, 3))

    def tensor_linear(self) -> FloatArray:
        """(3, 3, 3) raw least-squares tensor, pixel frame."""
        return self._get(cap.tft_get_tensor_linear, (3, 3, 3))

    def singular_values(self) -> FloatArray:
        """(27,) singular values of the normalised equation matrix."""
        return self._get(cap.tft_get_singular_values, (27,))

    def cameras(self) -> FloatArray:
        """(3, 3, 4) cameras P1 = [I | 0], P2, P3."""
        return self._get(cap.tft_get_cameras, (3, 3, 4))

    def epipoles(self) -> Epipoles:
        """{"e21": (3,), "e31": (3,)}."""
        out = np.empty((2, 3))
        a = out.ctypes.data
        with self._lock:
            cap.tft_get_epipoles(self._live(), a, a + 24)
        return {"e21": out[0], "e31": out[1]}

    def fundamental(self) -> Fundamental:
        """{"F21": (3, 3), "F31": (3, 3)}."""
        out = np.empty((2, 3, 3))
        a = out.ctypes.data
        with self._lock:
            cap.tft_get_fundamental(self._live(), a, a + 72)
        return {"F21": out[0], "F31": out[1]}

    def points(self) -> Tuple[FloatArray, BoolArray]:
        """((n, 3) Euclidean points, (n,) bool finite); a point at infinity
        has its unit direction in its row."""
        with self._lock:
            h = self._live()
            n, _ = cap.count(h)
            xyz = np.empty((n, 3))
            fin = np.empty(n, dtype=np.uint8)
            cap.tft_get_points(h, address_or_null(xyz), address_or_null(fin))
        return xyz, fin != 0

    def _per_feature(self, fn: Any, cols: int, lines: bool) -> FloatArray:
        """fn(h, out) into an (n, cols) or (m, cols) array."""
        with self._lock:
            h = self._live()
            out = np.empty((cap.count(h)[1 if lines else 0], cols))
            fn(h, address_or_null(out))
        return out

    def points_h(self) -> FloatArray:
        """(n, 4) homogeneous points, unit norm, last coordinate >= 0."""
        return self._per_feature(cap.tft_get_points_h, 4, False)

    def lines(self) -> FloatArray:
        """(m, 6): two points (X1 Y1 Z1 X2 Y2 Z2) on each 3D line."""
        return self._per_feature(cap.tft_get_lines, 6, True)

    def lines_h(self) -> FloatArray:
        """(m, 8): the same two points, homogeneous, unit norm."""
        return self._per_feature(cap.tft_get_lines_h, 8, True)

    def residuals(self, kind: str = "linear") -> RMS:
        """RMS residuals in pixels: kind "linear" (after solve) or
        "refined" (after refine; NotSolved before). ``points_rms`` is None
        without points, ``lines_rms`` None without lines."""
        k = RESIDUAL_KINDS.get(kind) if isinstance(kind, str) else None
        if k is None:
            raise InvalidArgument(
                "%s: residual kind must be one of %s, got %r" % (
                    cap.message(cap.TFT_ERR_INVALID_ARGUMENT),
                    ", ".join(RESIDUAL_KINDS), kind),
                cap.TFT_ERR_INVALID_ARGUMENT)
        p, q = c_double(), c_double()
        with self._lock:
            h = self._live()
            cap.tft_get_residuals(h, k, byref(p), byref(q))
            n, m = cap.count(h)
        return rms(p.value, q.value, n, m)

    def feature_residuals(self) -> Tuple[FloatArray, FloatArray]:
        """((n,), (m,)) per-point and per-line RMS residuals (pixels) of the
        current solution."""
        with self._lock:
            h = self._live()
            n, m = cap.count(h)
            pr, lr = np.empty(n), np.empty(m)
            cap.tft_get_feature_residuals(h, address_or_null(pr),
                                          address_or_null(lr))
        return pr, lr

    def result(self, *, covariance: bool = False) -> Result:
        """Every result of the current solution at once (as solve() returns
        them); ``refinement`` is None unless it comes from a refinement,
        ``inliers`` and ``robust`` unless from solve_robust(), and
        ``covariance`` unless ``covariance=True`` (see
        :meth:`covariances`)."""
        with self._lock:
            h = self._live()
            n, m = cap.count(h)
            return collect(h, n, m, is_refined(h), is_robust(h), covariance)

    # ---- covariances (after refine(), or a solve_robust() that refined) --

    @overload
    def covariance(self, kind: Literal["sigma", "sigma_estimated"],
                   index: int = 0) -> float: ...

    @overload
    def covariance(self, kind: Literal["tensor", "e21", "e31", "cameras",
                                       "point"],
                   index: int = 0) -> FloatArray: ...

    @overload
    def covariance(self, kind: Union[str, int],
                   index: int = 0) -> Union[float, FloatArray]: ...

    def covariance(self, kind: Union[str, int],
                   index: int = 0) -> Union[float, FloatArray]:
        """One first-order covariance of the refined solution
        (tft_get_covariance), for noise of standard deviation sigma on
        every image coordinate (the option ``noise_sigma``, or when it is
        0 the estimate from the refined cost):

        - ``"tensor"``: (27, 27) of :meth:`tensor`'s unit tensor (rank 18);
        - ``"e21"``, ``"e31"``: (2, 2) of the epipole's (x, y), pixels^2;
        - ``"cameras"``: (24, 24) of P2 then P3 (rank 18; the gauge is the
          refinement's, see the library's documentation);
        - ``"point"``: (3, 3) of point ``index``'s (X, Y, Z);
        - ``"sigma"``, ``"sigma_estimated"``: the sigma used and the
          estimate sqrt(cost / (N - d)), pixels (floats).

        A raw TFT_COV_* value works too. Raises NotSolved without a
        refinement of the current solution (or for an outlier of the
        robust solve), AtInfinity for an epipole or a point at infinity,
        TooFew when sigma must be estimated without redundancy (set
        ``noise_sigma``), InvalidArgument for an unknown kind or an index
        out of range."""
        with self._lock:
            return _covariance.covariance(self._live(), kind, index)

    def covariances(self) -> Covariance:
        """Every covariance of the refined solution at once (as
        ``solve(..., covariance=True)`` gives them in
        ``Result.covariance``), None where the library says a block is
        undefined: an epipole or a point at infinity, an outlier of the
        robust solve, ``sigma_estimated`` without redundancy."""
        with self._lock:
            h = self._live()
            return _covariance.covariances(h, cap.count(h)[0])

    def transfer_point_cov(self, x1: ArrayInput, x2: ArrayInput,
                           cov12: Optional[ArrayInput] = None
                           ) -> Tuple[FloatArray, FloatArray]:
        """Guided matching (tft_transfer_point_cov): the point x3 (2,) that
        x1, x2 (pixels; a new correspondence, not one of the estimate's)
        transfer to in view 3 by the refined tensor (eq. 7), and its
        (2, 2) covariance: the tensor's, plus that of the measured x1, x2
        when cov12 ((4, 4) or (16,), of (x1, y1, x2, y2), pixels^2) is
        given. The region to search for x3's own feature adds that
        feature's noise (sigma^2 I). Raises NotSolved without a refinement,
        Degenerate when the transfer is undefined or at infinity,
        InvalidArgument for a cov12 that is not symmetric or has a negative
        variance, NonFinite for NaN/Inf."""
        with self._lock:
            return _covariance.transfer_point_cov(self._live(), x1, x2,
                                                  cov12)
