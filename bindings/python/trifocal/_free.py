"""The free functions of the library (no handle) on numpy arrays."""

from __future__ import annotations

from typing import Tuple

import numpy as np

from . import _capi as cap
from ._arrays import (CAMERA_SHAPES, MATRIX3_SHAPES, TENSOR_SHAPES,
                      ArrayInput, FloatArray, fixed)

_V2 = ((2,),)
_V3 = ((3,),)


def tensor_from_cameras(P1: ArrayInput, P2: ArrayInput,
                        P3: ArrayInput) -> FloatArray:
    """The (3, 3, 3) tensor of three 3 x 4 cameras (eq. 3, any P1 of rank
    3), unit norm, largest entry positive. Degenerate if it vanishes."""
    a = [fixed(P, CAMERA_SHAPES, "P%d" % (i + 1))
         for i, P in enumerate((P1, P2, P3))]
    out = np.empty((3, 3, 3))
    cap.tft_tensor_from_cameras(a[0].ctypes.data, a[1].ctypes.data,
                                a[2].ctypes.data, out.ctypes.data)
    return out


def transfer_point(T: ArrayInput, x1: ArrayInput,
                   x2: ArrayInput) -> FloatArray:
    """Point transfer to view 3 (eq. 7) from x1, x2 (pixels): (2,)."""
    t = fixed(T, TENSOR_SHAPES, "T")
    a = fixed(x1, _V2, "x1")
    b = fixed(x2, _V2, "x2")
    out = np.empty(2)
    cap.tft_transfer_point(t.ctypes.data, a.ctypes.data, b.ctypes.data,
                           out.ctypes.data)
    return out


def transfer_line(T: ArrayInput, l2: ArrayInput,
                  l3: ArrayInput) -> FloatArray:
    """Line transfer to view 1 (eq. 4), l1_i ~ l2_j l3_k T_i^{jk}: (3,),
    unit norm."""
    t = fixed(T, TENSOR_SHAPES, "T")
    a = fixed(l2, _V3, "l2")
    b = fixed(l3, _V3, "l3")
    out = np.empty(3)
    cap.tft_transfer_line(t.ctypes.data, a.ctypes.data, b.ctypes.data,
                          out.ctypes.data)
    return out


def tensor_transform(T: ArrayInput, H1: ArrayInput, H2: ArrayInput,
                     H3: ArrayInput) -> FloatArray:
    """The tensor in new image coordinates x'_v = H_v x_v (eq. 12):
    (3, 3, 3), unit norm, largest entry positive."""
    t = fixed(T, TENSOR_SHAPES, "T")
    h = [fixed(H, MATRIX3_SHAPES, "H%d" % (i + 1))
         for i, H in enumerate((H1, H2, H3))]
    out = np.empty((3, 3, 3))
    cap.tft_tensor_transform(t.ctypes.data, h[0].ctypes.data,
                             h[1].ctypes.data, h[2].ctypes.data,
                             out.ctypes.data)
    return out


def epipoles_from_tensor(T: ArrayInput) -> Tuple[FloatArray, FloatArray]:
    """(e21, e31) of a tensor (Proposition 2), third coordinate 1."""
    t = fixed(T, TENSOR_SHAPES, "T")
    out = np.empty((2, 3))
    a = out.ctypes.data
    cap.tft_epipoles_from_tensor(t.ctypes.data, a, a + 24)
    return out[0], out[1]


def fundamental_from_tensor(T: ArrayInput) -> Tuple[FloatArray, FloatArray]:
    """(F21, F31) of a tensor (eq. 15), each (3, 3), unit norm."""
    t = fixed(T, TENSOR_SHAPES, "T")
    out = np.empty((2, 3, 3))
    a = out.ctypes.data
    cap.tft_fundamental_from_tensor(t.ctypes.data, a, a + 72)
    return out[0], out[1]
