"""Exceptions: one class per libtrifocal status code.

Every non-OK status returned by the C library becomes an instance of the
class registered for that code, carrying the code and the library's message
(``tft_errmsg`` of the handle, or ``tft_strerror`` of the code for the free
functions).  Classes for input problems also derive from :class:`ValueError`,
:class:`OutOfMemory` from :class:`MemoryError`, so ordinary ``except``
clauses work.

The class tree follows the library's families (``tft_status_base``): a
code that refines an older one derives from the older one's class, so code
written before the refinement still catches it. :class:`Planar`,
:class:`Concurrent`, :class:`CoincidentCentres` and :class:`NoGoodSample`
are :class:`Degenerate`; :class:`BadThreshold`, :class:`BadConfidence` and
:class:`OutOfRange` are :class:`InvalidArgument`; every other code (also
:class:`AtInfinity` and :class:`Unsupported`) is its own family.

The codes come from :mod:`trifocal._generated` (written from the header);
this module does not load the library, so the loader can raise
:class:`LibraryNotFound` before anything is bound.
"""

from __future__ import annotations

from typing import Dict, List, Optional, Type

from . import _generated as g

__all__ = [
    "TrifocalError",
    "InvalidArgument",
    "NonFinite",
    "ZeroLength",
    "TooFew",
    "Coincident",
    "Collinear",
    "Degenerate",
    "NoConvergence",
    "OutOfMemory",
    "LapackError",
    "Misuse",
    "NotSolved",
    "ParseError",
    "Planar",
    "Concurrent",
    "CoincidentCentres",
    "BadThreshold",
    "BadConfidence",
    "NoGoodSample",
    "OutOfRange",
    "AtInfinity",
    "Unsupported",
    "LibraryNotFound",
    "error_class",
    "make_error",
]


class TrifocalError(Exception):
    """Base class of every error reported by libtrifocal.

    Attributes:
        code: the library's status code (``TFT_ERR_*`` value, an ``int``).
        message: the library's explanation (``tft_errmsg``/``tft_strerror``).
        line: for errors in correspondence text (``Problem.add_text``), the
            1-based line number the library reported, else None.
        diagnostics: for a failed solve in :func:`trifocal.solve`, the
            degeneracy indicators the library measured
            (:meth:`Problem.diagnostics`), else None.
    """

    code: int = -1
    line: Optional[int] = None
    diagnostics: Optional[Dict[str, float]] = None

    def __init__(self, message: str, code: Optional[int] = None) -> None:
        super().__init__(message)
        if code is not None:
            self.code = code
        self.message = message

    def __str__(self) -> str:
        return self.message

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.message!r}, code={self.code})"


class InvalidArgument(TrifocalError, ValueError):
    """TFT_ERR_INVALID_ARGUMENT: NULL pointer, count 0, bad option value."""

    code = g.TFT_ERR_INVALID_ARGUMENT


class NonFinite(TrifocalError, ValueError):
    """TFT_ERR_NONFINITE: a NaN or Inf coordinate or value."""

    code = g.TFT_ERR_NONFINITE


class ZeroLength(TrifocalError, ValueError):
    """TFT_ERR_ZERO_LENGTH: a segment whose endpoints coincide."""

    code = g.TFT_ERR_ZERO_LENGTH


class TooFew(TrifocalError):
    """TFT_ERR_TOO_FEW: 2 * lines + 4 * points < 26."""

    code = g.TFT_ERR_TOO_FEW


class Coincident(TrifocalError):
    """TFT_ERR_COINCIDENT: all points of one image are identical."""

    code = g.TFT_ERR_COINCIDENT


class Collinear(TrifocalError):
    """TFT_ERR_COLLINEAR: all points of one image lie on a line."""

    code = g.TFT_ERR_COLLINEAR


class Degenerate(TrifocalError):
    """TFT_ERR_DEGENERATE: tensor or cameras not determined."""

    code = g.TFT_ERR_DEGENERATE


class NoConvergence(TrifocalError):
    """TFT_ERR_NO_CONVERGENCE: an iteration did not converge."""

    code = g.TFT_ERR_NO_CONVERGENCE


class OutOfMemory(TrifocalError, MemoryError):
    """TFT_ERR_NOMEM: the allocator returned NULL."""

    code = g.TFT_ERR_NOMEM


class LapackError(TrifocalError):
    """TFT_ERR_LAPACK: LAPACK reported a failure."""

    code = g.TFT_ERR_LAPACK


class Misuse(TrifocalError, ValueError):
    """TFT_ERR_MISUSE: not a live handle.

    The binding raises it itself, without calling the library, for any
    operation on a closed :class:`~trifocal.Problem` (as Python raises
    ``ValueError`` for I/O on a closed file).
    """

    code = g.TFT_ERR_MISUSE


class NotSolved(TrifocalError, RuntimeError):
    """TFT_ERR_NOT_SOLVED: a result was asked before solve()/refine()."""

    code = g.TFT_ERR_NOT_SOLVED


class ParseError(TrifocalError, ValueError):
    """TFT_ERR_PARSE: malformed correspondence text (``.line`` tells where).
    """

    code = g.TFT_ERR_PARSE


class Planar(Degenerate):
    """TFT_ERR_PLANAR: all points on one plane, no line off it."""

    code = g.TFT_ERR_PLANAR


class Concurrent(Degenerate):
    """TFT_ERR_CONCURRENT: all lines through one 3D point."""

    code = g.TFT_ERR_CONCURRENT


class CoincidentCentres(Degenerate):
    """TFT_ERR_COINCIDENT_CENTRES: two camera centres coincide."""

    code = g.TFT_ERR_COINCIDENT_CENTRES


class BadThreshold(InvalidArgument):
    """TFT_ERR_BAD_THRESHOLD: robust threshold <= 0, NaN or Inf."""

    code = g.TFT_ERR_BAD_THRESHOLD


class BadConfidence(InvalidArgument):
    """TFT_ERR_BAD_CONFIDENCE: robust confidence outside (0, 1)."""

    code = g.TFT_ERR_BAD_CONFIDENCE


class NoGoodSample(Degenerate):
    """TFT_ERR_NO_GOOD_SAMPLE: every robust sample was degenerate, or no
    model reached enough inliers for the final solve."""

    code = g.TFT_ERR_NO_GOOD_SAMPLE


class OutOfRange(InvalidArgument):
    """TFT_ERR_OUT_OF_RANGE: a coordinate beyond +-1e100 pixels."""

    code = g.TFT_ERR_OUT_OF_RANGE


class AtInfinity(TrifocalError):
    """TFT_ERR_AT_INFINITY: the quantity asked for (an epipole, a 3D point)
    is at infinity, so it has no covariance in pixels or coordinates."""

    code = g.TFT_ERR_AT_INFINITY


class Unsupported(TrifocalError):
    """TFT_ERR_UNSUPPORTED: not in this build (the minimal core of the C
    library, TFT_MINIMAL, leaves the feature out)."""

    code = g.TFT_ERR_UNSUPPORTED


class LibraryNotFound(ImportError):
    """The shared library libtrifocal could not be loaded.

    Attributes:
        tried: the candidates tried, in order, each with the loader's reason.
    """

    def __init__(self, message: str, tried: List[str]) -> None:
        super().__init__(message)
        self.tried = tried


_BY_CODE: Dict[int, Type[TrifocalError]] = {
    cls.code: cls
    for cls in (InvalidArgument, NonFinite, ZeroLength, TooFew, Coincident,
                Collinear, Degenerate, NoConvergence, OutOfMemory,
                LapackError, Misuse, NotSolved, ParseError, Planar,
                Concurrent, CoincidentCentres, BadThreshold, BadConfidence,
                NoGoodSample, OutOfRange, AtInfinity, Unsupported)
}


def error_class(code: int) -> Type[TrifocalError]:
    """The exception class for a status code (TrifocalError if unknown)."""
    return _BY_CODE.get(code, TrifocalError)


def make_error(code: int, message: str) -> TrifocalError:
    """An exception instance for a non-OK status code."""
    return _BY_CODE.get(code, TrifocalError)(message, code)
