"""Thin 1:1 ctypes layer over include/trifocal.h.

Every public C function appears here under its C name with ``argtypes`` and
``restype`` set.  Functions that return a status raise the matching
:mod:`trifocal._errors` exception for any non-OK code, carrying
``tft_errmsg(p)`` (or ``tft_strerror(code)`` for the functions without a
handle); on success they return ``0``.

Conventions of this layer (the classes above it take care of them):

- a handle (``tft_problem *``) is a plain ``int`` address, obtained from
  :func:`tft_problem_create` and valid until :func:`tft_problem_destroy`;
  passing a destroyed handle here is undefined behaviour, exactly as in C;
- every array argument is an address: an ``int`` (``ndarray.ctypes.data``),
  a ctypes array, pointer or ``byref``; the caller guarantees its size
  (the counts come from :func:`tft_point_count` / :func:`tft_line_count`);
- ``text`` arguments are ``bytes``.

Nothing here allocates arrays or loops over data.
"""

from __future__ import annotations

from ctypes import (CFUNCTYPE, POINTER, byref, c_char_p, c_double, c_int,
                    c_size_t, c_uint, c_ulonglong, c_void_p)
from typing import Any, Callable, List, Optional, Tuple

from ._errors import make_error
from ._loader import load

lib, library_path = load()

# ---- constants (values fixed by the header, never renumbered) -----------

TFT_ABI_VERSION = 1

TFT_OK = 0
TFT_ERR_INVALID_ARGUMENT = 1
TFT_ERR_NONFINITE = 2
TFT_ERR_ZERO_LENGTH = 3
TFT_ERR_TOO_FEW = 4
TFT_ERR_COINCIDENT = 5
TFT_ERR_COLLINEAR = 6
TFT_ERR_DEGENERATE = 7
TFT_ERR_NO_CONVERGENCE = 8
TFT_ERR_NOMEM = 9
TFT_ERR_LAPACK = 10
TFT_ERR_MISUSE = 11
TFT_ERR_NOT_SOLVED = 12
TFT_ERR_PARSE = 13
TFT_ERR_PLANAR = 14
TFT_ERR_CONCURRENT = 15
TFT_ERR_COINCIDENT_CENTRES = 16
TFT_ERR_BAD_THRESHOLD = 17
TFT_ERR_BAD_CONFIDENCE = 18
TFT_ERR_NO_GOOD_SAMPLE = 19

TFT_OPT_EQUATIONS_PER_POINT = 1
TFT_OPT_CAMERA_METHOD = 2
TFT_OPT_LINE_REWEIGHT = 3
TFT_OPT_TRIANGULATION_ITERATIONS = 4
TFT_OPT_MAX_ITERATIONS = 5
TFT_OPT_FUNCTION_TOLERANCE = 6
TFT_OPT_PARAMETER_TOLERANCE = 7
TFT_OPT_GRADIENT_TOLERANCE = 8
TFT_OPT_INITIAL_DAMPING = 9
TFT_OPT_LOSS = 10
TFT_OPT_LOSS_SCALE = 11
TFT_OPT_RANSAC_MAX_SAMPLES = 12
TFT_OPT_RANSAC_SAMPLER = 13
TFT_OPT_RANSAC_LOCAL_ROUNDS = 14
TFT_OPT_EPIPOLES = 15
TFT_OPT_POINT_REWEIGHT = 16

TFT_SAMPLER_LINEAR = 0
TFT_SAMPLER_SIX_POINT = 1
TFT_SAMPLER_AUTO = 2

TFT_EPIPOLES_PAPER = 0
TFT_EPIPOLES_ALGEBRAIC = 1

TFT_LOSS_NONE = 0
TFT_LOSS_HUBER = 1
TFT_LOSS_CAUCHY = 2

TFT_CAMERAS_RECOMPUTE = 0
TFT_CAMERAS_CLOSED_FORM = 1
TFT_CAMERAS_DIRECT = 2

TFT_TERM_CONVERGENCE = 0
TFT_TERM_NO_CONVERGENCE = 1
TFT_TERM_FAILURE = 2

TFT_INFO_ITERATIONS = 1
TFT_INFO_SUCCESSFUL_STEPS = 2
TFT_INFO_UNSUCCESSFUL_STEPS = 3
TFT_INFO_INITIAL_COST = 4
TFT_INFO_FINAL_COST = 5
TFT_INFO_TERMINATION = 6
TFT_INFO_COST_EVALUATIONS = 7
TFT_INFO_JACOBIAN_EVALUATIONS = 8

TFT_RESIDUALS_LINEAR = 0
TFT_RESIDUALS_REFINED = 1

TFT_DIAG_NULL_GAP = 1
TFT_DIAG_SV_RATIO = 2
TFT_DIAG_HOMOGRAPHY_12 = 3
TFT_DIAG_HOMOGRAPHY_13 = 4
TFT_DIAG_HOMOGRAPHY_23 = 5
TFT_DIAG_LINE_CONCURRENCY = 6
TFT_DIAG_IMAGE_COLLINEARITY = 7

TFT_RINFO_SAMPLES = 1
TFT_RINFO_DEGENERATE_SAMPLES = 2
TFT_RINFO_MODELS = 3
TFT_RINFO_INLIER_POINTS = 4
TFT_RINFO_INLIER_LINES = 5
TFT_RINFO_SCORE = 6
TFT_RINFO_REQUIRED_SAMPLES = 7

TFT_WORK_SOLVE = 0
TFT_WORK_REFINE = 1
TFT_WORK_ROBUST = 2

#: void *(*tft_alloc_fn)(void *ud, void *ptr, size_t old_size, size_t new_size)
tft_alloc_fn = CFUNCTYPE(c_void_p, c_void_p, c_void_p, c_size_t, c_size_t)

_P = c_void_p  # tft_problem * and every other pointer


def _fn(name: str, restype: Any, argtypes: List[Any],
        errcheck: Optional[Callable[..., Any]] = None) -> Any:
    f = getattr(lib, name)
    f.restype = restype
    f.argtypes = argtypes
    if errcheck is not None:
        f.errcheck = errcheck
    return f


# ---- strings (declared first: the error checks use them) ----------------

tft_version = _fn("tft_version", c_char_p, [])
tft_version_number = _fn("tft_version_number", c_int, [])
tft_abi_version = _fn("tft_abi_version", c_int, [])
tft_strerror = _fn("tft_strerror", c_char_p, [c_int])
tft_errmsg = _fn("tft_errmsg", c_char_p, [_P])


def message(code: int, handle: Any = None) -> str:
    """The library's explanation of a failure: tft_errmsg(handle) when it
    describes this code (it starts with tft_strerror(code)), else
    tft_strerror(code)."""
    generic: str = tft_strerror(code).decode("utf-8", "replace")
    if handle:
        specific: str = tft_errmsg(handle).decode("utf-8", "replace")
        if specific.startswith(generic):
            return specific
    return generic


def raise_for_status(code: int, handle: Any = None) -> None:
    """Raise the exception for a status code (no-op for TFT_OK)."""
    if code:
        raise make_error(code, message(code, handle))


def _check_handle(rc: int, func: Any, args: Tuple[Any, ...]) -> int:
    if rc:
        raise make_error(rc, message(rc, args[0]))
    return rc


def _check_plain(rc: int, func: Any, args: Tuple[Any, ...]) -> int:
    if rc:
        raise make_error(rc, message(rc))
    return rc


_H = _check_handle
_F = _check_plain

# ---- the problem handle --------------------------------------------------

tft_problem_create = _fn("tft_problem_create", c_int, [_P], _F)
tft_problem_create_with = _fn("tft_problem_create_with", c_int,
                              [tft_alloc_fn, _P, _P], _F)
tft_problem_destroy = _fn("tft_problem_destroy", None, [_P])
tft_problem_clear = _fn("tft_problem_clear", c_int, [_P], _H)

# ---- input ---------------------------------------------------------------

tft_add_point = _fn("tft_add_point", c_int, [_P, _P], _H)
tft_add_points = _fn("tft_add_points", c_int, [_P, _P, c_size_t], _H)
tft_add_line = _fn("tft_add_line", c_int, [_P, _P], _H)
tft_add_lines = _fn("tft_add_lines", c_int, [_P, _P, c_size_t], _H)
tft_add_line_points = _fn("tft_add_line_points", c_int, [_P, _P, _P], _H)
_tft_add_text = _fn("tft_add_text", c_int,
                    [_P, c_char_p, c_size_t, POINTER(c_size_t)])


def tft_add_text(p: int, text: bytes, length: int,
                 err_line: Any = None) -> int:
    """tft_add_text(p, text, len, err_line). err_line: None or a
    ``c_size_t`` that receives the 1-based line of a failure. A failure
    raises as everywhere; ParseError and the value errors carry ``.line``
    (None when the library named no line)."""
    line = c_size_t(0) if err_line is None else err_line
    rc = _tft_add_text(p, text, length, byref(line))
    if rc:
        err = make_error(rc, message(rc, p))
        if line.value:
            err.line = int(line.value)
        raise err
    return 0


tft_point_count = _fn("tft_point_count", c_int, [_P, POINTER(c_size_t)], _H)
tft_line_count = _fn("tft_line_count", c_int, [_P, POINTER(c_size_t)], _H)

# ---- options ---------------------------------------------------------------

tft_set_option = _fn("tft_set_option", c_int, [_P, c_int, c_double], _H)
tft_get_option = _fn("tft_get_option", c_int, [_P, c_int, POINTER(c_double)],
                     _H)

# ---- solving ---------------------------------------------------------------

tft_solve = _fn("tft_solve", c_int, [_P], _H)
tft_refine = _fn("tft_refine", c_int, [_P], _H)
tft_get_refine_info = _fn("tft_get_refine_info", c_int,
                          [_P, c_int, POINTER(c_double)], _H)
tft_get_refine_count = _fn("tft_get_refine_count", c_int,
                           [_P, c_int, POINTER(c_int)], _H)
tft_set_cameras = _fn("tft_set_cameras", c_int, [_P, _P], _H)
tft_set_points_h = _fn("tft_set_points_h", c_int, [_P, _P], _H)
tft_set_lines_h = _fn("tft_set_lines_h", c_int, [_P, _P], _H)

# ---- results ---------------------------------------------------------------

tft_get_tensor = _fn("tft_get_tensor", c_int, [_P, _P], _H)
tft_get_tensor_linear = _fn("tft_get_tensor_linear", c_int, [_P, _P], _H)
tft_get_singular_values = _fn("tft_get_singular_values", c_int, [_P, _P], _H)
tft_get_cameras = _fn("tft_get_cameras", c_int, [_P, _P], _H)
tft_get_epipoles = _fn("tft_get_epipoles", c_int, [_P, _P, _P], _H)
tft_get_fundamental = _fn("tft_get_fundamental", c_int, [_P, _P, _P], _H)
tft_get_points = _fn("tft_get_points", c_int, [_P, _P, _P], _H)
tft_get_points_h = _fn("tft_get_points_h", c_int, [_P, _P], _H)
tft_get_lines = _fn("tft_get_lines", c_int, [_P, _P], _H)
tft_get_lines_h = _fn("tft_get_lines_h", c_int, [_P, _P], _H)
tft_get_residuals = _fn("tft_get_residuals", c_int, [_P, c_int, _P, _P], _H)
tft_get_feature_residuals = _fn("tft_get_feature_residuals", c_int,
                                [_P, _P, _P], _H)

# ---- degeneracy diagnostics ------------------------------------------------

tft_get_diagnostic = _fn("tft_get_diagnostic", c_int,
                         [_P, c_int, POINTER(c_double)], _H)

# ---- robust estimation -----------------------------------------------------

tft_solve_robust = _fn("tft_solve_robust", c_int,
                       [_P, c_double, c_double, c_ulonglong], _H)
tft_get_inliers = _fn("tft_get_inliers", c_int, [_P, _P], _H)
tft_get_robust_info = _fn("tft_get_robust_info", c_int,
                          [_P, c_int, POINTER(c_double)], _H)
tft_get_robust_count = _fn("tft_get_robust_count", c_int,
                           [_P, c_int, POINTER(c_int)], _H)

# ---- caller-owned memory -----------------------------------------------------

tft_workspace_size = _fn("tft_workspace_size", c_int,
                         [c_size_t, c_size_t, c_uint, POINTER(c_size_t)], _F)
tft_problem_create_in = _fn("tft_problem_create_in", c_int,
                            [_P, c_size_t, _P], _F)

# ---- free functions ----------------------------------------------------------

tft_tensor_from_cameras = _fn("tft_tensor_from_cameras", c_int,
                              [_P, _P, _P, _P], _F)
tft_transfer_point = _fn("tft_transfer_point", c_int, [_P, _P, _P, _P], _F)
tft_transfer_line = _fn("tft_transfer_line", c_int, [_P, _P, _P, _P], _F)
tft_tensor_transform = _fn("tft_tensor_transform", c_int,
                           [_P, _P, _P, _P, _P], _F)
tft_epipoles_from_tensor = _fn("tft_epipoles_from_tensor", c_int,
                               [_P, _P, _P], _F)
tft_fundamental_from_tensor = _fn("tft_fundamental_from_tensor", c_int,
                                  [_P, _P, _P], _F)

#: every C function of the header, by name (tests check it is complete).
FUNCTIONS = (
    "tft_version", "tft_version_number", "tft_abi_version", "tft_strerror",
    "tft_problem_create", "tft_problem_create_with", "tft_problem_destroy",
    "tft_problem_clear", "tft_errmsg", "tft_add_point", "tft_add_points",
    "tft_add_line", "tft_add_lines", "tft_add_line_points", "tft_add_text",
    "tft_point_count", "tft_line_count", "tft_set_option", "tft_get_option",
    "tft_solve", "tft_refine", "tft_get_refine_info", "tft_get_refine_count",
    "tft_set_cameras",
    "tft_set_points_h", "tft_set_lines_h", "tft_get_tensor",
    "tft_get_tensor_linear", "tft_get_singular_values", "tft_get_cameras",
    "tft_get_epipoles", "tft_get_fundamental", "tft_get_points",
    "tft_get_points_h", "tft_get_lines", "tft_get_lines_h",
    "tft_get_residuals", "tft_get_feature_residuals", "tft_get_diagnostic",
    "tft_solve_robust", "tft_get_inliers", "tft_get_robust_info",
    "tft_get_robust_count",
    "tft_workspace_size", "tft_problem_create_in",
    "tft_tensor_from_cameras", "tft_transfer_point", "tft_transfer_line",
    "tft_tensor_transform", "tft_epipoles_from_tensor",
    "tft_fundamental_from_tensor",
)


class _Unchecked:
    """The status-returning functions again, without the status check: they
    return the int status (for hot paths that check it inline with
    :func:`raise_for_status`)."""

    def __init__(self) -> None:
        for name in FUNCTIONS:
            checked = getattr(lib, name)
            if checked.errcheck is None or name == "tft_add_text":
                continue
            f = lib[name]               # a distinct function object
            f.restype = checked.restype
            f.argtypes = checked.argtypes
            setattr(self, name, f)

    def __getattr__(self, name: str) -> Any:  # for type checkers
        raise AttributeError(name)


#: ``unchecked.tft_get_tensor(p, T)`` returns the status instead of raising
unchecked = _Unchecked()


def problem_create() -> int:
    """tft_problem_create(&p) returning p as an int address."""
    h = c_void_p()
    tft_problem_create(byref(h))
    return h.value  # type: ignore[return-value]


def problem_create_with(fn: Any, ud: Any = None) -> int:
    """tft_problem_create_with(fn, ud, &p) returning p; fn is a
    :data:`tft_alloc_fn` instance that the caller keeps alive until the
    handle is destroyed."""
    h = c_void_p()
    tft_problem_create_with(fn, ud, byref(h))
    return h.value  # type: ignore[return-value]


def problem_create_in(buf: Any, size: int) -> int:
    """tft_problem_create_in(buf, size, &p) returning p; buf is an address
    (aligned to 16 bytes) of size bytes that the caller keeps alive until
    the handle is destroyed."""
    h = c_void_p()
    tft_problem_create_in(buf, size, byref(h))
    return h.value  # type: ignore[return-value]


def workspace_size(n_points: int, n_lines: int, flags: int) -> int:
    """tft_workspace_size(n_points, n_lines, flags, &bytes) returning bytes."""
    b = c_size_t()
    tft_workspace_size(n_points, n_lines, flags, byref(b))
    return b.value


def count(p: int) -> Tuple[int, int]:
    """(tft_point_count, tft_line_count) of a live handle."""
    n = c_size_t()
    m = c_size_t()
    tft_point_count(p, byref(n))
    tft_line_count(p, byref(m))
    return n.value, m.value
