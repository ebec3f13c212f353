"""The summaries a handle reports besides its arrays: the refinement's
figures, the robust solve's, the inlier masks and the degeneracy
diagnostics, each read into a typed dict.

Each dict's keys are the lower-case suffixes of the header's key constants
(TFT_INFO_*, TFT_RINFO_*, TFT_DIAG_*; the tests check that every constant
has its key), and each value's type, declared once in the TypedDict,
picks the getter: ``int`` fields come from the integer getters
(tft_get_refine_count, tft_get_robust_count), ``float`` fields from the
real ones. No key number or name is written here.
"""

from __future__ import annotations

from ctypes import byref, c_double, c_int, c_size_t
from typing import (Any, Callable, Dict, List, Tuple, TypedDict,
                    get_type_hints)

import numpy as np

from . import _capi as cap
from ._arrays import BoolArray, address_or_null


class Refinement(TypedDict):
    """Summary of a Levenberg-Marquardt refinement (tft_get_refine_count,
    tft_get_refine_info)."""

    iterations: int
    successful_steps: int
    unsuccessful_steps: int
    initial_cost: float    #: sum of squared residuals, pixels^2
    final_cost: float
    termination: str       #: "convergence", "no_convergence" or "failure"
    cost_evaluations: int
    jacobian_evaluations: int


class RobustInfo(TypedDict):
    """Figures of a robust solve (tft_get_robust_count,
    tft_get_robust_info)."""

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


class Inliers(TypedDict):
    """Inlier masks of a robust solve (tft_get_inliers), True = inlier."""

    points: BoolArray  #: (n,) bool
    lines: BoolArray   #: (m,) bool


#: TFT_TERM_* value -> its name ("convergence", ...), as the CLI prints it
TERMINATIONS = {v: k for k, v in cap.constants("TERM")}
#: diagnostic name -> TFT_DIAG_* key, header order
DIAGNOSTICS = dict(cap.constants("DIAG"))

_Getter = Tuple[str, int, Any]


def _fields(td: Any, prefix: str) -> List[_Getter]:
    """[(name, key, declared type)] of a TypedDict whose names are the
    TFT_<prefix>_* constants, in header order."""
    hints = get_type_hints(td)
    return [(name, key, hints[name]) for name, key in cap.constants(prefix)
            if name in hints]


_REFINE = _fields(Refinement, "INFO")
_ROBUST = _fields(RobustInfo, "RINFO")


def _read(h: int, fields: List[_Getter],
          counts: Callable[..., int], count_type: Any,
          reals: Callable[..., int]) -> Dict[str, Any]:
    """Every field of a summary: integer-typed ones through counts (into a
    count_type), the others through reals (into a double)."""
    out: Dict[str, Any] = {}
    i, x = count_type(), c_double()
    for name, key, typ in fields:
        if typ is float:
            reals(h, key, byref(x))
            out[name] = float(x.value)
        else:
            counts(h, key, byref(i))
            out[name] = int(i.value)
    return out


def refine_info(h: int) -> Refinement:
    """The refinement summary of a live, refined handle."""
    out = _read(h, _REFINE, cap.tft_get_refine_count, c_int,
                cap.tft_get_refine_info)
    t = out["termination"]
    out["termination"] = TERMINATIONS.get(t, str(t))
    return out  # type: ignore[return-value]


def robust_info(h: int) -> RobustInfo:
    """The figures of the last robust solve of a live handle."""
    return _read(h, _ROBUST, cap.tft_get_robust_count,  # type: ignore
                 c_size_t, cap.tft_get_robust_info)


def inliers(h: int, n: int, m: int) -> Inliers:
    """The inlier masks of the last robust solve (n points, m lines)."""
    mask = np.empty(n + m, dtype=np.uint8)
    cap.tft_get_inliers(h, address_or_null(mask))
    return {"points": mask[:n] != 0, "lines": mask[n:] != 0}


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


def is_refined(h: int) -> bool:
    """Whether the handle's current solution comes from tft_refine."""
    return not cap.unchecked.tft_get_refine_count(
        h, cap.TFT_INFO_ITERATIONS, byref(c_int()))


def is_robust(h: int) -> bool:
    """Whether the handle's current solution comes from tft_solve_robust."""
    return not cap.unchecked.tft_get_robust_count(
        h, cap.TFT_RINFO_SAMPLES, byref(c_size_t()))
