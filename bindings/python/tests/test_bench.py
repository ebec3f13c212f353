"""The overhead benchmark runs (a tiny, untimed configuration): its C side
compiles against the header and every side gives the same tensor."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys

import pytest

from conftest import INCLUDE_DIR, PKG_ROOT


def test_bench_overhead_smoke():
    if shutil.which(os.environ.get("CC", "cc")) is None:
        pytest.skip("no C compiler")
    if not os.path.isfile(os.path.join(INCLUDE_DIR, "trifocal.h")):
        pytest.skip("trifocal.h not found in %s" % INCLUDE_DIR)
    r = subprocess.run([sys.executable,
                        os.path.join(PKG_ROOT, "bench", "bench_overhead.py"),
                        "--points", "30", "--lines", "5", "--iterations", "2",
                        "--batches", "2", "--include", INCLUDE_DIR],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "tensor bit-identical across sides: True" in r.stdout
    assert "overhead of solve vs C" in r.stdout


def test_standalone_c_timer(tmp_path):
    """bench/bench_solve.c also builds as a program (the same sequence,
    timed in C alone) and agrees with trifocal.solve bit for bit."""
    import numpy as np
    import trifocal
    from conftest import make_scene
    cc = os.environ.get("CC", "cc")
    lib = trifocal.library_path
    if shutil.which(cc) is None or os.path.sep not in lib:
        pytest.skip("no C compiler, or the library was loaded by name")
    exe = str(tmp_path / "bench_solve")
    subprocess.run([cc, "-std=c99", "-O2", "-Wall", "-Wextra", "-Werror",
                    "-I", INCLUDE_DIR,
                    os.path.join(PKG_ROOT, "bench", "bench_solve.c"), "-o",
                    exe, os.path.abspath(lib),
                    "-Wl,-rpath," + os.path.dirname(os.path.abspath(lib))],
                   check=True)
    pts, segs, _ = make_scene(12, 3)
    data = tmp_path / "scene.txt"
    data.write_text("%d %d\n" % (len(pts), len(segs)) + "".join(
        " ".join(repr(float(v)) for v in row) + "\n"
        for row in list(pts) + list(segs)))
    out = subprocess.run([exe, str(data), "3", "3"], check=True,
                         capture_output=True, text=True).stdout.split("\n")
    assert out[0].startswith("us_per_call ")
    T = np.array([float.fromhex(s) for s in out[1:28]])
    np.testing.assert_array_equal(
        T, trifocal.solve(pts, segs, refine=False).tensor.ravel())
