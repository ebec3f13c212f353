"""Exceptions: one class per libtrifocal status code.

Every non-OK status returned by the C library becomes an instance of the
class registered for that code, carrying the code and the library's message
(``tft_errmsg`` of the handle, or ``tft_strerror`` of the code for the free
functions).  Classes for input problems also derive from :class:`ValueError`,
:class:`OutOfMemory` from :class:`MemoryError`, so ordinary ``except``
clauses work.  The named degeneracies (:class:`Planar`, :class:`Concurrent`,
:class:`CoincidentCentres`) and :class:`NoGoodSample` derive from
:class:`Degenerate`, which a planar scene raised before the library named
its causes, so ``except Degenerate`` still catches them all.
"""

from __future__ import annotations

from typing import Dict, Optional, Type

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

    code = 1


class NonFinite(TrifocalError, ValueError):
    """TFT_ERR_NONFINITE: a NaN or Inf coordinate or value."""

    code = 2


class ZeroLength(TrifocalError, ValueError):
    """TFT_ERR_ZERO_LENGTH: a segment whose endpoints coincide."""

    code = 3


class TooFew(TrifocalError):
    """TFT_ERR_TOO_FEW: 2 * lines + 4 * points < 26."""

    code = 4


class Coincident(TrifocalError):
    """TFT_ERR_COINCIDENT: all points of one image are identical."""

    code = 5


class Collinear(TrifocalError):
    """TFT_ERR_COLLINEAR: all points of one image lie on a line."""

    code = 6


class Degenerate(TrifocalError):
    """TFT_ERR_DEGENERATE: tensor or cameras not determined."""

    code = 7


class NoConvergence(TrifocalError):
    """TFT_ERR_NO_CONVERGENCE: an iteration did not converge."""

    code = 8


class OutOfMemory(TrifocalError, MemoryError):
    """TFT_ERR_NOMEM: the allocator returned NULL."""

    code = 9


class LapackError(TrifocalError):
    """TFT_ERR_LAPACK: LAPACK reported a failure."""

    code = 10


class Misuse(TrifocalError, ValueError):
    """TFT_ERR_MISUSE: not a live handle.

    The binding raises it itself, without calling the library, for any
    operation on a closed :class:`~trifocal.Problem` (as Python raises
    ``ValueError`` for I/O on a closed file).
    """

    code = 11


class NotSolved(TrifocalError, RuntimeError):
    """TFT_ERR_NOT_SOLVED: a result was asked before solve()/refine()."""

    code = 12


class ParseError(TrifocalError, ValueError):
    """TFT_ERR_PARSE: malformed correspondence text (``.line`` tells where).
    """

    code = 13


class Planar(Degenerate):
    """TFT_ERR_PLANAR: all points on one plane, no line off it."""

    code = 14


class Concurrent(Degenerate):
    """TFT_ERR_CONCURRENT: all lines through one 3D point."""

    code = 15


class CoincidentCentres(Degenerate):
    """TFT_ERR_COINCIDENT_CENTRES: two camera centres coincide."""

    code = 16


class BadThreshold(TrifocalError, ValueError):
    """TFT_ERR_BAD_THRESHOLD: robust threshold <= 0, NaN or Inf."""

    code = 17


class BadConfidence(TrifocalError, ValueError):
    """TFT_ERR_BAD_CONFIDENCE: robust confidence outside (0, 1)."""

    code = 18


class NoGoodSample(Degenerate):
    """TFT_ERR_NO_GOOD_SAMPLE: every robust sample was degenerate."""

    code = 19


class LibraryNotFound(ImportError):
    """The shared library libtrifocal could not be loaded.

    Attributes:
        tried: the candidates tried, in order, each with the loader's reason.
    """

    def __init__(self, message: str, tried: "list[str]") -> None:
        super().__init__(message)
        self.tried = tried


_BY_CODE: Dict[int, Type[TrifocalError]] = {
    cls.code: cls
    for cls in (InvalidArgument, NonFinite, ZeroLength, TooFew, Coincident,
                Collinear, Degenerate, NoConvergence, OutOfMemory,
                LapackError, Misuse, NotSolved, ParseError, Planar,
                Concurrent, CoincidentCentres, BadThreshold, BadConfidence,
                NoGoodSample)
}


def error_class(code: int) -> Type[TrifocalError]:
    """The exception class for a status code (TrifocalError if unknown)."""
    return _BY_CODE.get(code, TrifocalError)


def make_error(code: int, message: str) -> TrifocalError:
    """An exception instance for a non-OK status code."""
    return _BY_CODE.get(code, TrifocalError)(message, code)
