"""The ctypes layer matches include/trifocal.h: every declared function is
bound with argtypes and restype, every enum value agrees."""

from __future__ import annotations

import ctypes
import os
import re

import pytest

import trifocal
from trifocal import _capi as cap
from conftest import INCLUDE_DIR


@pytest.fixture(scope="module")
def header():
    path = os.path.join(INCLUDE_DIR, "trifocal.h")
    if not os.path.isfile(path):
        pytest.skip("trifocal.h not found in %s (set TFT_INCLUDE_DIR)"
                    % INCLUDE_DIR)
    with open(path) as f:
        return f.read()


def test_every_header_function_is_bound(header):
    declared = set(re.findall(r"^TFT_API[^;]*?\b(tft_[a-z0-9_]+)\s*\(",
                              header, re.M | re.S))
    assert len(declared) > 40
    assert declared == set(cap.FUNCTIONS)
    for name in declared:
        f = getattr(cap.lib, name)
        assert f.argtypes is not None, name
        assert hasattr(cap, name), name


def test_header_constants_match(header):
    body = re.sub(r"/\*.*?\*/", "", header, flags=re.S)
    consts = dict((k, int(v)) for k, v in re.findall(
        r"\b(TFT_[A-Z0-9_]+)\s*=\s*(\d+)", body))
    consts.update((k, int(v)) for k, v in re.findall(
        r"#define\s+(TFT_(?:ABI_VERSION))\s+(\d+)", body))
    assert len(consts) > 40
    for k, v in consts.items():
        assert getattr(cap, k) == v, k
    ours = [k for k in dir(cap) if re.fullmatch(r"TFT_[A-Z0-9_]+", k)]
    assert set(ours) <= set(consts)


def test_status_functions_raise_and_others_do_not():
    no_status = {"tft_version", "tft_version_number", "tft_abi_version",
                 "tft_strerror", "tft_errmsg", "tft_problem_destroy",
                 "tft_add_text"}
    for name in cap.FUNCTIONS:
        f = getattr(cap.lib, name)
        if name in no_status:
            continue
        assert f.restype is ctypes.c_int, name
        assert f.errcheck in (cap._check_handle, cap._check_plain), name


def test_versions(header):
    ver = re.search(r'#define TFT_VERSION_STRING "([^"]+)"', header).group(1)
    num = int(re.search(r"#define TFT_VERSION_NUMBER (\d+)", header).group(1))
    assert trifocal.library_version() == ver == trifocal.__version__
    assert cap.tft_version_number() == num
    assert cap.tft_abi_version() == cap.TFT_ABI_VERSION == 1


def test_strings():
    assert trifocal.strerror(0) == "success"
    assert trifocal.strerror(-5) == "unknown status code"
    assert cap.tft_errmsg(None) == b"no handle (NULL)"
    h = cap.problem_create()
    try:
        assert cap.tft_errmsg(h) == b""
        with pytest.raises(trifocal.TooFew) as ei:
            cap.tft_solve(h)
        assert ei.value.message == cap.tft_errmsg(h).decode()
    finally:
        cap.tft_problem_destroy(h)


def test_raw_layer_errors():
    """The thin layer raises for the library's own argument checks."""
    h = cap.problem_create()
    try:
        with pytest.raises(trifocal.InvalidArgument) as ei:
            cap.tft_add_points(h, None, 3)          # NULL
        assert ei.value.message.endswith("points array")
        with pytest.raises(trifocal.InvalidArgument):
            cap.tft_add_lines(h, None, 0)
        with pytest.raises(trifocal.InvalidArgument):
            cap.tft_point_count(h, None)
        with pytest.raises(trifocal.InvalidArgument):
            cap.tft_problem_create(None)
        with pytest.raises(trifocal.InvalidArgument):
            cap.tft_add_text(h, None, 0)
        with pytest.raises(trifocal.InvalidArgument):
            cap.tft_tensor_from_cameras(None, None, None, None)
        with pytest.raises(trifocal.InvalidArgument):
            cap.tft_problem_clear(None)             # NULL handle
        with pytest.raises(trifocal.NotSolved):
            cap.tft_get_tensor(h, (ctypes.c_double * 27)())
        assert cap.count(h) == (0, 0)
    finally:
        cap.tft_problem_destroy(h)
    cap.tft_problem_destroy(None)                   # a no-op
