"""Input checking and conversion: shapes are checked in Python (ValueError),
values (NaN, Inf, zero-length segments, out-of-range coordinates) by the
library. Empty inputs become (0, cols) arrays, which are passed to the
library as NULL with a count of 0 (a no-op there): no dummy buffers."""

from __future__ import annotations

from ctypes import addressof, c_char
from typing import Any, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

#: the arrays the binding returns: float64, C order
FloatArray = npt.NDArray[np.float64]
#: the boolean masks it returns
BoolArray = npt.NDArray[np.bool_]
#: what array parameters take: a float64 array, or anything numpy converts
#: to one (lists, other real dtypes, any memory layout)
ArrayInput = Union[npt.NDArray[np.float64], npt.ArrayLike]

F64 = np.dtype(np.float64)
_NUMERIC = frozenset("iuf")

_from_buffer = c_char.from_buffer


def address(a: np.ndarray[Any, Any]) -> int:
    """The data address of a non-empty C-contiguous array (through the
    buffer protocol: cheaper than ``a.ctypes.data``, which builds a Python
    object per call; read-only arrays take that slower path)."""
    try:
        return addressof(_from_buffer(a))  # type: ignore[arg-type]
    except TypeError:
        return int(a.ctypes.data)


def address_or_null(a: np.ndarray[Any, Any]) -> Optional[int]:
    """address(a), or None (NULL) for an empty array: the library accepts
    NULL for every array of zero length."""
    return address(a) if a.size else None


def _numeric(x: Any, name: str) -> np.ndarray[Any, Any]:
    a = np.asarray(x)
    if a.dtype.kind not in _NUMERIC:
        raise TypeError("%s must be a real numeric array, got dtype %s"
                        % (name, a.dtype))
    return a


def rows(x: Any, cols: int, name: str, count: str = "n") -> FloatArray:
    """An (n, cols) C-contiguous float64 array; None and empty arrays give
    n = 0. Raises ValueError for any other shape, TypeError for a
    non-numeric dtype."""
    if x is None:
        return np.empty((0, cols))
    a = _numeric(x, name)
    if a.size == 0 and a.ndim <= 2:
        return np.empty((0, cols))
    if a.ndim != 2 or a.shape[1] != cols:
        raise ValueError("%s must be an %s x %d array, got shape %s"
                         % (name, count, cols, a.shape))
    return np.ascontiguousarray(a, dtype=F64)


def rows_exact(x: Any, n: int, cols: int, name: str) -> FloatArray:
    """An (n, cols) C-contiguous float64 array (n fixed, possibly 0)."""
    a = _numeric(x, name)
    if a.shape != (n, cols) and not (n == 0 and a.size == 0):
        raise ValueError("%s must be a %d x %d array, got shape %s"
                         % (name, n, cols, a.shape))
    return np.ascontiguousarray(a.reshape(n, cols), dtype=F64)


def fixed(x: Any, shapes: Tuple[Tuple[int, ...], ...],
          name: str) -> FloatArray:
    """A C-contiguous float64 array of one of the allowed shapes."""
    a = _numeric(x, name)
    if a.shape not in shapes:
        raise ValueError("%s must have shape %s, got %s" % (
            name, " or ".join(str(s) for s in shapes), a.shape))
    return np.ascontiguousarray(a, dtype=F64)


TENSOR_SHAPES = ((3, 3, 3), (27,))
CAMERA_SHAPES = ((3, 4), (12,))
CAMERAS_SHAPES = ((3, 3, 4), (3, 12), (36,))
MATRIX3_SHAPES = ((3, 3), (9,))
