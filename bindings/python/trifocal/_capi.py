"""Thin 1:1 ctypes layer over include/trifocal.h.

Every constant and every prototype comes from :mod:`trifocal._generated`,
which ``bindings/abi.py`` writes from the header: nothing here retypes a
value or a signature, so a header change reaches Python by regenerating
that file. The C type spellings are mapped to ctypes once
(:func:`ctype`); every function is then bound under its C name with
``argtypes`` and ``restype`` set.

Functions that return a status raise the matching
:mod:`trifocal._errors` exception for any non-OK code, carrying
``tft_errmsg(p)`` (or ``tft_strerror(code)`` for the functions without a
handle); on success they return ``0``. :data:`unchecked` holds the same
functions returning the bare status, for the hot paths that check it
inline.

Conventions of this layer (the classes above it take care of them):

- a handle (``tft_problem *``) is a plain ``int`` address, obtained from
  :func:`problem_create` and valid until ``tft_problem_destroy``; passing
  a destroyed handle here is undefined behaviour, exactly as in C;
- every pointer argument is an address: an ``int``
  (``ndarray.ctypes.data``), a ctypes array, pointer or ``byref``, or
  ``None`` for NULL (which the library accepts for zero-length arrays);
  the caller guarantees the size;
- strings are ``bytes``.

Nothing here allocates arrays or loops over data.
"""

from __future__ import annotations

from ctypes import (CFUNCTYPE, byref, c_char_p, c_double, c_int, c_size_t,
                    c_uint64, c_void_p)
from typing import Any, Callable, Dict, List, Tuple

from . import _generated
from ._errors import make_error
from ._generated import *  # noqa: F401,F403  (the TFT_* constants)
from ._generated import PROTOTYPES
from ._loader import load

lib, library_path = load()

#: void *(*tft_alloc_fn)(void *ud, void *ptr, size_t old_size, size_t new_size)
tft_alloc_fn = CFUNCTYPE(c_void_p, c_void_p, c_void_p, c_size_t, c_size_t)

#: the C type spellings of _generated.PROTOTYPES that are not pointers
_SCALARS: Dict[str, Any] = {
    "void": None,
    "int": c_int,
    "double": c_double,
    "size_t": c_size_t,
    "uint64_t": c_uint64,
    "const char *": c_char_p,   # static strings in, bytes out
    "tft_alloc_fn": tft_alloc_fn,
}

#: int-returning functions whose result is a value, not a status
VALUE_FUNCTIONS = frozenset({"tft_version_number", "tft_abi_version",
                             "tft_option_count", "tft_status_base"})

_HANDLE_TYPES = ("tft_problem *", "const tft_problem *")


def ctype(spelling: str) -> Any:
    """The ctypes type for a C type as _generated spells it: every data
    pointer is an address (c_void_p), so numpy arrays pass as ints."""
    if spelling in _SCALARS:
        return _SCALARS[spelling]
    if spelling.endswith("*"):
        return c_void_p
    raise TypeError("no ctypes mapping for the C type %r (extend "
                    "trifocal._capi._SCALARS)" % spelling)


def is_status(name: str) -> bool:
    """Whether the C function returns a status code (raise on non-zero)."""
    return PROTOTYPES[name][0] == "int" and name not in VALUE_FUNCTIONS


def takes_handle(name: str) -> bool:
    """Whether the first parameter is the problem handle (the message of a
    failure is then tft_errmsg of it)."""
    params = PROTOTYPES[name][1]
    return bool(params) and params[0] in _HANDLE_TYPES


def _bind(name: str) -> Any:
    """lib[name] (a distinct function object each call) with the
    prototype's argtypes and restype."""
    ret, params = PROTOTYPES[name]
    f = lib[name]
    f.restype = ctype(ret)
    f.argtypes = [ctype(p) for p in params]
    return f


# ---- messages (used by the checks below) ---------------------------------

_strerror = _bind("tft_strerror")
_errmsg = _bind("tft_errmsg")


def message(code: int, handle: Any = None) -> str:
    """The library's explanation of a failure: tft_errmsg(handle) when it
    describes this code (it starts with tft_strerror(code)), else
    tft_strerror(code)."""
    generic: str = _strerror(code).decode("utf-8", "replace")
    if handle:
        specific: str = _errmsg(handle).decode("utf-8", "replace")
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


def _checked(name: str) -> Any:
    f = _bind(name)
    if is_status(name):
        f.errcheck = _check_handle if takes_handle(name) else _check_plain
    return f


#: every C function of the header, in header order
FUNCTIONS: Tuple[str, ...] = tuple(PROTOTYPES)

_namespace = globals()
for _name in FUNCTIONS:
    _namespace[_name] = _checked(_name)
del _name


class _Unchecked:
    """The status-returning functions again, without the status check: they
    return the int status (for hot paths that check it inline with
    :func:`raise_for_status`)."""

    def __init__(self) -> None:
        for name in FUNCTIONS:
            if is_status(name):
                setattr(self, name, _bind(name))

    def __getattr__(self, name: str) -> Any:  # typed access for mypy
        raise AttributeError(name)


#: ``unchecked.tft_get_tensor(p, T)`` returns the status instead of raising
unchecked = _Unchecked()


def __getattr__(name: str) -> Any:
    """The bound functions are set at import from PROTOTYPES; this tells
    type checkers that ``_capi.tft_*`` exist (and is never reached for
    them)."""
    raise AttributeError("module %r has no attribute %r" % (__name__, name))


# ---- helpers for the out-parameter functions --------------------------------

def _out_handle(fn: Callable[..., int], *args: Any) -> int:
    h = c_void_p()
    fn(*args, byref(h))
    assert h.value is not None   # the call raised otherwise
    return h.value


def problem_create() -> int:
    """tft_problem_create(&p) returning p as an int address."""
    return _out_handle(_namespace["tft_problem_create"])


def problem_create_with(fn: Any, ud: Any = None) -> int:
    """tft_problem_create_with(fn, ud, &p) returning p; fn is a
    :data:`tft_alloc_fn` instance that the caller keeps alive until the
    handle is destroyed."""
    return _out_handle(_namespace["tft_problem_create_with"], fn, ud)


def problem_create_in(buf: Any, size: int) -> int:
    """tft_problem_create_in(buf, size, &p) returning p; buf is an address
    (aligned to 16 bytes) of size bytes that the caller keeps alive until
    the handle is destroyed."""
    return _out_handle(_namespace["tft_problem_create_in"], buf, size)


def workspace_size(n_points: int, n_lines: int, flags: int) -> int:
    """tft_workspace_size(n_points, n_lines, flags, &bytes) returning bytes."""
    b = c_size_t()
    _namespace["tft_workspace_size"](n_points, n_lines, flags, byref(b))
    return b.value


def count(p: int) -> Tuple[int, int]:
    """(tft_point_count, tft_line_count) of a live handle."""
    n = c_size_t()
    m = c_size_t()
    _namespace["tft_point_count"](p, byref(n))
    _namespace["tft_line_count"](p, byref(m))
    return n.value, m.value


def add_text(p: int, text: bytes) -> None:
    """tft_add_text(p, text, len(text), &line); a failure raises as
    everywhere, and ParseError and the value errors carry ``.line`` (the
    1-based line the library named, None when it named none)."""
    line = c_size_t(0)
    rc = unchecked.tft_add_text(p, text, len(text), byref(line))
    if rc:
        err = make_error(rc, message(rc, p))
        if line.value:
            err.line = int(line.value)
        raise err


def constants(prefix: str) -> List[Tuple[str, int]]:
    """[(lower-case suffix, value)] of the TFT_<prefix>_* constants in
    header order, e.g. constants("TERM") -> [("convergence", 0), ...]:
    the names of an enum, read from the generated module."""
    head = "TFT_%s_" % prefix
    return [(k[len(head):].lower(), v) for k, v in vars(_generated).items()
            if k.startswith(head) and isinstance(v, int)]


def status_base(code: int) -> int:
    """tft_status_base(code): the family a code refines."""
    base: int = _namespace["tft_status_base"](code)
    return base
