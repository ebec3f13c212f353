"""libtrifocal for Python: the trifocal tensor from points and lines in three
views (Hartley, "Lines and Points in Three Views and the Trifocal Tensor",
IJCV 1997), through ctypes.

>>> import trifocal
>>> r = trifocal.solve(points, lines)           # n x 6, m x 12 arrays
>>> r.tensor.shape, r.cameras.shape             # ((3, 3, 3), (3, 3, 4))
>>> r.residuals["refined"]["points_rms"]        # pixels
>>> r = trifocal.solve(points, lines, ransac=True, threshold=2.0, seed=1)
>>> r.inliers["points"], r.robust["samples"]    # (n,) bool, robust figures
>>> r = trifocal.solve(points, lines, covariance=True)
>>> r.covariance["tensor"].shape, r.covariance["sigma"]  # (27, 27), pixels

``solve`` is the one-call entry point; :class:`Problem` exposes the library
handle step by step.  Errors are :class:`TrifocalError` subclasses, one per
library status code, carrying ``.code`` and ``.message``.  Options are the
library's own table (:func:`option_table`).  The shared library is the copy
installed inside this package, unless ``TRIFOCAL_LIBRARY`` names another
(see :mod:`trifocal._loader`); the wheel also installs the C program
``tft`` (``python -m trifocal`` runs it too).
"""

from typing import Mapping

from . import _capi
from ._arrays import ArrayInput, BoolArray, FloatArray
from ._covariance import Covariance, EpipoleCovariances
from ._errors import (AtInfinity, BadConfidence, BadThreshold, Coincident,
                      CoincidentCentres, Collinear, Concurrent, Degenerate,
                      InvalidArgument, LapackError, LibraryNotFound, Misuse,
                      NoConvergence, NoGoodSample, NonFinite, NotSolved,
                      OutOfMemory, OutOfRange, ParseError, Planar, TooFew,
                      TrifocalError, Unsupported, ZeroLength)
from ._figures import Diagnostics, Inliers, Refinement, RobustInfo
from ._free import (epipoles_from_tensor, fundamental_from_tensor,
                    tensor_from_cameras, tensor_transform, transfer_line,
                    transfer_point)
from ._generated import VERSION as __version__
from ._options import OptionInfo, OptionValue
from ._options import OPTIONS as _OPTIONS
from ._problem import Allocator, Problem, workspace_size
from ._result import RMS, Epipoles, Fundamental, Residuals, Result
from ._solve import solve

#: path (or name) the shared library was loaded from
library_path: str = _capi.library_path


def library_version() -> str:
    """Version of the loaded shared library, "M.m.p"."""
    v: str = _capi.tft_version().decode("ascii")
    return v


def strerror(code: int) -> str:
    """The library's English description of a status code."""
    s: str = _capi.tft_strerror(code).decode("utf-8", "replace")
    return s


def option_table() -> Mapping[str, OptionInfo]:
    """The library's options by keyword name, in key order: type, range,
    default, enum value names and help of each (tft_option_info)."""
    return _OPTIONS


__all__ = [
    "solve", "Problem", "Result", "Residuals", "RMS", "Refinement",
    "Epipoles", "Fundamental", "Allocator", "Inliers", "RobustInfo",
    "Diagnostics", "Covariance", "EpipoleCovariances", "OptionInfo",
    "OptionValue", "option_table",
    "ArrayInput", "FloatArray", "BoolArray",
    "workspace_size",
    "tensor_from_cameras", "transfer_point", "transfer_line",
    "tensor_transform", "epipoles_from_tensor", "fundamental_from_tensor",
    "TrifocalError", "InvalidArgument", "NonFinite", "ZeroLength", "TooFew",
    "Coincident", "Collinear", "Degenerate", "NoConvergence", "OutOfMemory",
    "LapackError", "Misuse", "NotSolved", "ParseError", "Planar",
    "Concurrent", "CoincidentCentres", "BadThreshold", "BadConfidence",
    "NoGoodSample", "OutOfRange", "AtInfinity", "Unsupported",
    "LibraryNotFound",
    "library_path", "library_version", "strerror", "__version__",
]
