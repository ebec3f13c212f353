"""Finding and loading the shared library libtrifocal.

Lookup order (the first that loads and reports the header's ABI version,
``TFT_ABI_VERSION``, wins):

1. the environment variable ``TRIFOCAL_LIBRARY``: the library file's path.
   When it is set it is the only candidate: a wrong path is an error, never
   a silent fall-back to some other copy;
2. the copy inside this package (``trifocal/libtrifocal.so*``, ``.dylib``,
   ``trifocal.dll``), as the wheel installs it: an installed package uses
   the library it was built with, whatever else is on the system;
3. ``ctypes.util.find_library("trifocal")`` (ldconfig cache, LD_LIBRARY_PATH
   through the compiler, ...);
4. the plain SONAME ``libtrifocal.so.1`` (the dynamic loader's own search:
   LD_LIBRARY_PATH, rpath, the system directories).

If nothing loads, :class:`~trifocal.LibraryNotFound` (an ImportError) lists
every candidate tried with the loader's reason.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import glob
import os
import sys
from typing import List, Tuple

from ._errors import LibraryNotFound
from ._generated import TFT_ABI_VERSION as ABI_VERSION

ENV_VAR = "TRIFOCAL_LIBRARY"


def _packaged() -> List[str]:
    here = os.path.dirname(os.path.abspath(__file__))
    if sys.platform == "darwin":
        patterns = ["libtrifocal*.dylib"]
    elif sys.platform == "win32":
        patterns = ["trifocal*.dll", "libtrifocal*.dll"]
    else:
        patterns = ["libtrifocal.so*"]
    found: List[str] = []
    for pat in patterns:
        found.extend(sorted(glob.glob(os.path.join(here, pat))))
    return found


def _soname() -> str:
    if sys.platform == "darwin":
        return "libtrifocal.%d.dylib" % ABI_VERSION
    if sys.platform == "win32":
        return "trifocal.dll"
    return "libtrifocal.so.%d" % ABI_VERSION


def candidates() -> Tuple[List[Tuple[str, str]], bool]:
    """The candidates in lookup order as (label, path) and whether they come
    from TRIFOCAL_LIBRARY alone."""
    env = os.environ.get(ENV_VAR)
    if env:
        return [("%s=%s" % (ENV_VAR, env), env)], True
    out = [("inside the package: %s" % p, p) for p in _packaged()]
    if not out:
        here = os.path.dirname(os.path.abspath(__file__))
        out.append(("inside the package: %s" % os.path.join(
            here, "libtrifocal.so*"), ""))
    found = ctypes.util.find_library("trifocal")
    out.append(("ctypes.util.find_library('trifocal') -> %s" % found,
                found or ""))
    out.append(("the system loader: %s" % _soname(), _soname()))
    return out, False


def load() -> Tuple[ctypes.CDLL, str]:
    """Load libtrifocal; returns the CDLL and the path (or name) it came
    from. Raises LibraryNotFound listing every candidate tried."""
    cands, from_env = candidates()
    tried: List[str] = []
    for label, path in cands:
        if not path:
            tried.append("%s: not found" % label)
            continue
        try:
            lib = ctypes.CDLL(path)
        except OSError as exc:
            tried.append("%s: %s" % (label, exc))
            continue
        try:
            fn = lib.tft_abi_version
        except AttributeError:
            tried.append("%s: loads, but has no tft_abi_version (not "
                         "libtrifocal)" % label)
            continue
        fn.argtypes = []
        fn.restype = ctypes.c_int
        abi = fn()
        if abi != ABI_VERSION:
            tried.append("%s: ABI version %d, this binding needs %d"
                         % (label, abi, ABI_VERSION))
            continue
        return lib, path
    hint = ("check the path in %s, or unset it to search the default places"
            % ENV_VAR) if from_env else (
        "install the package with pip (it builds and ships the library), "
        "or set %s to a built library file, e.g. "
        "BUILD/src/libtrifocal.so" % ENV_VAR)
    msg = "cannot load libtrifocal; tried:\n  " + "\n  ".join(tried) + \
        "\n" + hint
    raise LibraryNotFound(msg, tried)
