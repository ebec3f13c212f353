"""Finding the shared library: TRIFOCAL_LIBRARY, the copy inside the package,
the system; a clear error listing every candidate tried. Each case runs in
a fresh interpreter with a controlled environment."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys

import pytest

import trifocal

PKG_DIR = os.path.dirname(os.path.abspath(trifocal.__file__))
REAL_LIB = os.path.realpath(trifocal.library_path) if os.path.sep in \
    trifocal.library_path else None

PROBE = ("import trifocal, sys; print(trifocal.library_path); "
         "print(trifocal.library_version())")


def run(env_extra, pkg_parent=None, code=PROBE, cwd=None):
    env = {k: v for k, v in os.environ.items()
           if k not in ("TRIFOCAL_LIBRARY", "LD_LIBRARY_PATH", "PYTHONPATH")}
    env.update(env_extra)
    if pkg_parent:
        env["PYTHONPATH"] = pkg_parent
    return subprocess.run([sys.executable, "-c", code], env=env,
                          capture_output=True, text=True,
                          cwd=cwd or pkg_parent or os.getcwd())


@pytest.fixture
def lib_file():
    if not REAL_LIB:
        pytest.skip("the library under test was loaded by name, not path")
    return REAL_LIB


@pytest.fixture
def bare_package(tmp_path):
    """A copy of the package with no library inside."""
    dst = tmp_path / "site"
    shutil.copytree(PKG_DIR, dst / "trifocal",
                    ignore=shutil.ignore_patterns("libtrifocal*",
                                                  "__pycache__"))
    return dst


def test_env_var(lib_file, bare_package):
    r = run({"TRIFOCAL_LIBRARY": lib_file}, str(bare_package))
    assert r.returncode == 0, r.stderr
    assert r.stdout.split("\n")[0] == lib_file


def test_env_var_wrong_path_is_an_error_listing_it(bare_package, lib_file):
    bad = "/nonexistent/dir/libtrifocal.so"
    r = run({"TRIFOCAL_LIBRARY": bad,
             "LD_LIBRARY_PATH": os.path.dirname(lib_file)},
            str(bare_package))
    assert r.returncode != 0
    assert "LibraryNotFound" in r.stderr
    assert "cannot load libtrifocal; tried:" in r.stderr
    assert "TRIFOCAL_LIBRARY=%s" % bad in r.stderr
    assert "No such file" in r.stderr or "cannot open" in r.stderr
    # no silent fall-back to the library on LD_LIBRARY_PATH
    assert "unset it" in r.stderr


def test_env_var_not_libtrifocal(bare_package):
    import ctypes.util
    libm = ctypes.util.find_library("m")
    if not libm:
        pytest.skip("no libm to load")
    r = run({"TRIFOCAL_LIBRARY": libm}, str(bare_package))
    assert r.returncode != 0 and "no tft_abi_version" in r.stderr


def test_copy_next_to_the_package(tmp_path, bare_package, lib_file):
    shutil.copy(lib_file, bare_package / "trifocal" / "libtrifocal.so")
    r = run({}, str(bare_package))
    assert r.returncode == 0, r.stderr
    assert r.stdout.split("\n")[0] == str(bare_package / "trifocal" /
                                          "libtrifocal.so")


def test_system_loader(bare_package, lib_file):
    r = run({"LD_LIBRARY_PATH": os.path.dirname(lib_file)},
            str(bare_package))
    assert r.returncode == 0, r.stderr
    assert "libtrifocal" in r.stdout.split("\n")[0]


def test_nothing_found_lists_every_candidate(bare_package):
    r = run({}, str(bare_package))
    if r.returncode == 0:
        pytest.skip("libtrifocal is installed system-wide (%s)"
                    % r.stdout.split("\n")[0])
    err = r.stderr
    assert "cannot load libtrifocal; tried:" in err
    assert "inside the package: %s" % os.path.join(
        str(bare_package), "trifocal", "libtrifocal.so*") in err
    assert "ctypes.util.find_library('trifocal')" in err
    assert "the system loader: libtrifocal.so.1" in err
    assert "TRIFOCAL_LIBRARY" in err


def test_installed_package_uses_its_own_copy(tmp_path):
    """pip install puts the library inside the package; without
    TRIFOCAL_LIBRARY that copy wins over any other."""
    import glob
    if not glob.glob(os.path.join(PKG_DIR, "libtrifocal.so*")):
        pytest.skip("no library inside %s (a source checkout)" % PKG_DIR)
    r = run({}, code=PROBE, cwd=str(tmp_path))
    assert r.returncode == 0, r.stderr
    assert os.path.dirname(r.stdout.split("\n")[0]) == PKG_DIR


def test_env_var_overrides_the_packaged_copy(tmp_path, lib_file):
    """TRIFOCAL_LIBRARY wins even over a library inside the package."""
    other = tmp_path / "elsewhere" / "libtrifocal.so.1"
    other.parent.mkdir()
    shutil.copy(lib_file, other)
    r = run({"TRIFOCAL_LIBRARY": str(other)}, cwd=str(tmp_path))
    assert r.returncode == 0, r.stderr
    assert r.stdout.split("\n")[0] == str(other)


def test_error_object():
    from trifocal import _loader
    old = os.environ.get("TRIFOCAL_LIBRARY")
    os.environ["TRIFOCAL_LIBRARY"] = "/nonexistent.so"
    try:
        with pytest.raises(trifocal.LibraryNotFound) as ei:
            _loader.load()
    finally:
        if old is None:
            del os.environ["TRIFOCAL_LIBRARY"]
        else:
            os.environ["TRIFOCAL_LIBRARY"] = old
    assert len(ei.value.tried) == 1
    assert ei.value.tried[0].startswith("TRIFOCAL_LIBRARY=/nonexistent.so")
