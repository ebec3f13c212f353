"""Input checking and conversion: shapes are checked in Python (ValueError),
values (NaN, Inf, zero-length segments) by the library."""

from __future__ import annotations

from ctypes import addressof, c_char
from typing import Any, Optional, Tuple

import numpy as np

F64 = np.dtype(np.float64)
_NUMERIC = frozenset("iuf")


_from_buffer = c_char.from_buffer


def address(a: np.ndarray) -> int:
    """The data address of a non-empty C-contiguous array (through the
    buffer protocol: cheaper than ``a.ctypes.data``, which builds a Python
    object per call; read-only arrays take that slower path)."""
    try:
        return addressof(_from_buffer(a))  # type: ignore[arg-type]
    except TypeError:
        return int(a.ctypes.data)


def _numeric(x: Any, name: str) -> np.ndarray:
    a = np.asarray(x)
    if a.dtype.kind not in _NUMERIC:
        raise TypeError("%s must be a real numeric array, got dtype %s"
                        % (name, a.dtype))
    return a


def rows(x: Any, cols: int, name: str, count: str = "n") -> Optional[np.ndarray]:
    """An (n, cols) C-contiguous float64 array, or None when x is None or
    empty (no rows). Raises ValueError for any other shape, TypeError for a
    non-numeric dtype."""
    if x is None:
        return None
    a = _numeric(x, name)
    if a.ndim != 2 or a.shape[1] != cols:
        if a.size == 0 and a.ndim <= 2:
            return None
        raise ValueError("%s must be an %s x %d array, got shape %s"
                         % (name, count, cols, a.shape))
    if a.shape[0] == 0:
        return None
    return np.ascontiguousarray(a, dtype=F64)


def rows_exact(x: Any, n: int, cols: int, name: str) -> np.ndarray:
    """An (n, cols) C-contiguous float64 array (n fixed, possibly 0)."""
    a = _numeric(x, name)
    if a.shape != (n, cols) and not (n == 0 and a.size == 0):
        raise ValueError("%s must be a %d x %d array, got shape %s"
                         % (name, n, cols, a.shape))
    return np.ascontiguousarray(a.reshape(n, cols), dtype=F64)


def fixed(x: Any, shapes: Tuple[Tuple[int, ...], ...], name: str) -> np.ndarray:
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
