"""First-order covariances of a refined solution (tft_get_covariance,
tft_transfer_point_cov) as numpy arrays.

The kinds, their names and their sizes are the library's (TFT_COV_*,
tft_covariance_size): a kind of k * k doubles is a (k, k) array, one of a
single double a float. Nothing here recomputes a covariance; see
docs/covariance_section.md of the repository for what they are.
"""

from __future__ import annotations

import math
import operator
from ctypes import byref, c_size_t
from typing import (Any, Dict, FrozenSet, List, Optional, Tuple, TypedDict,
                    Union)

import numpy as np

from . import _capi as cap
from ._arrays import FloatArray, address, fixed
from ._errors import InvalidArgument


class EpipoleCovariances(TypedDict):
    """The 2 x 2 covariances of the epipoles' pixel coordinates (x, y),
    pixels^2; None for an epipole at infinity."""

    e21: Optional[FloatArray]  #: (2, 2) of e21
    e31: Optional[FloatArray]  #: (2, 2) of e31


class Covariance(TypedDict):
    """Every covariance of a refined solution (as ``tft solve --covariance``
    writes them into its JSON), for noise of standard deviation ``sigma``
    on every image coordinate. Covariances scale with sigma^2."""

    sigma: float                     #: the sigma used, pixels
    #: sqrt(cost / (N - d)); None without redundancy (N <= d)
    sigma_estimated: Optional[float]
    tensor: FloatArray               #: (27, 27) of the unit tensor, rank 18
    epipoles: EpipoleCovariances
    cameras: FloatArray              #: (24, 24) of P2 then P3, rank 18
    #: (3, 3) per point of its (X, Y, Z); None for a point at infinity or
    #: an outlier of the robust solve
    points: List[Optional[FloatArray]]


#: covariance kind name -> TFT_COV_* value, header order ("tensor", "e21",
#: "e31", "cameras", "point", "sigma", "sigma_estimated")
KINDS: Dict[str, int] = dict(cap.constants("COV"))


def _size(kind: int) -> int:
    n = c_size_t()
    cap.tft_covariance_size(kind, byref(n))
    return n.value


#: TFT_COV_* value -> the number of doubles it writes
SIZES: Dict[int, int] = {k: _size(k) for k in KINDS.values()}

#: the statuses that mean "this block is undefined" (None), per block of
#: :func:`covariances`; any other failure raises
_AT_INFINITY = frozenset({cap.TFT_ERR_AT_INFINITY})
_POINT_UNDEFINED = frozenset({cap.TFT_ERR_AT_INFINITY,
                              cap.TFT_ERR_NOT_SOLVED})
_NO_REDUNDANCY = frozenset({cap.TFT_ERR_TOO_FEW})


def kind_key(kind: Union[str, int]) -> int:
    """The TFT_COV_* value of a kind name ("tensor", ...) or raw value; an
    unknown name raises InvalidArgument listing the kinds (the library
    judges raw values)."""
    if isinstance(kind, str):
        k = KINDS.get(kind.replace("-", "_").lower())
        if k is None:
            raise InvalidArgument(
                "%s: covariance kind must be one of %s, got %r" % (
                    cap.message(cap.TFT_ERR_INVALID_ARGUMENT),
                    ", ".join(KINDS), kind),
                cap.TFT_ERR_INVALID_ARGUMENT)
        return k
    if isinstance(kind, bool):
        raise TypeError("a covariance kind is a str or a TFT_COV_* int, got "
                        "%r" % kind)
    return operator.index(kind)


def _shaped(v: FloatArray) -> Union[float, FloatArray]:
    """A block of k * k doubles as (k, k), a single double as a float."""
    if v.size == 1:
        return float(v[0])
    k = math.isqrt(v.size)
    return v.reshape(k, k)


def covariance(h: int, kind: Union[str, int],
               index: int = 0) -> Union[float, FloatArray]:
    """tft_get_covariance(h, kind, index) as a float or a (k, k) array."""
    key = kind_key(kind)
    i = operator.index(index)
    if i < 0:
        raise ValueError("index must be >= 0, got %d" % i)
    out = np.empty(max(SIZES.get(key, 1), 1))
    cap.tft_get_covariance(h, key, i, address(out))
    return _shaped(out)


def covariances(h: int, n: int) -> Covariance:
    """Every covariance of a refined handle with n points, in one buffer
    (the arrays are views of it). None where the library says the block is
    undefined: an epipole or a point at infinity (TFT_ERR_AT_INFINITY), an
    outlier point of the robust solve (TFT_ERR_NOT_SOLVED), the estimate
    of sigma without redundancy (TFT_ERR_TOO_FEW); as the CLI's JSON gives
    null. Any other failure raises (NotSolved without a refinement,
    TooFew when sigma must be estimated and cannot be)."""
    order = [KINDS[k] for k in ("sigma", "sigma_estimated", "tensor",
                                "e21", "e31", "cameras")]
    undefined: Dict[int, FrozenSet[int]] = {
        cap.TFT_COV_SIGMA_ESTIMATED: _NO_REDUNDANCY,
        cap.TFT_COV_E21: _AT_INFINITY, cap.TFT_COV_E31: _AT_INFINITY}
    offsets = {}
    total = 0
    for k in order:
        offsets[k] = total
        total += SIZES[k]
    step = SIZES[cap.TFT_COV_POINT]
    buf = np.empty(total + step * n)
    a = address(buf)
    get = cap.unchecked.tft_get_covariance

    def block(kind: int, index: int, off: int,
              none: FrozenSet[int]) -> Optional[FloatArray]:
        rc = get(h, kind, index, a + 8 * off)
        if rc:
            if rc in none:
                return None
            cap.raise_for_status(rc, h)
        v: FloatArray = buf[off:off + SIZES[kind]]
        return v

    got: Dict[int, Any] = {}
    for k in order:
        v = block(k, 0, offsets[k], undefined.get(k, frozenset()))
        got[k] = None if v is None else _shaped(v)
    pkind = cap.TFT_COV_POINT
    points: List[Optional[FloatArray]] = []
    for i in range(n):
        v = block(pkind, i, total + step * i, _POINT_UNDEFINED)
        points.append(None if v is None else v.reshape(3, 3))
    return {"sigma": got[cap.TFT_COV_SIGMA],
            "sigma_estimated": got[cap.TFT_COV_SIGMA_ESTIMATED],
            "tensor": got[cap.TFT_COV_TENSOR],
            "epipoles": {"e21": got[cap.TFT_COV_E21],
                         "e31": got[cap.TFT_COV_E31]},
            "cameras": got[cap.TFT_COV_CAMERAS],
            "points": points}


def transfer_point_cov(h: int, x1: Any, x2: Any,
                       cov12: Any = None) -> Tuple[FloatArray, FloatArray]:
    """tft_transfer_point_cov: (x3 (2,), its (2, 2) covariance)."""
    a = fixed(x1, ((2,),), "x1")
    b = fixed(x2, ((2,),), "x2")
    c = None if cov12 is None else fixed(cov12, ((4, 4), (16,)), "cov12")
    x3 = np.empty(2)
    cov3 = np.empty((2, 2))
    cap.tft_transfer_point_cov(h, address(a), address(b),
                               None if c is None else address(c),
                               address(x3), address(cov3))
    return x3, cov3
