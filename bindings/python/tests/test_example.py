"""examples/demo.py runs, prints the residuals, and --hex gives the tensor
bits (equal to the C CLI's with --no-refine)."""

from __future__ import annotations

import os
import subprocess
import sys

import numpy as np

import trifocal
from conftest import PKG_ROOT

DEMO = os.path.join(PKG_ROOT, "examples", "demo.py")


def run(*args):
    return subprocess.run([sys.executable, DEMO, *args], capture_output=True,
                          text=True)


def test_demo_prints_residuals(demo_scene):
    r = run()
    assert r.returncode == 0, r.stderr
    ref = trifocal.solve(*demo_scene)
    assert "(30 points, 15 lines)" in r.stdout
    assert "linear   residuals: points %.6f px" % (
        ref.residuals["linear"]["points_rms"]) in r.stdout
    assert "refined  residuals: points %.6f px, lines %.6f px" % (
        ref.residuals["refined"]["points_rms"],
        ref.residuals["refined"]["lines_rms"]) in r.stdout
    assert "refinement:" in r.stdout


def test_demo_hex(demo_scene):
    for args, refine in (((), True), (("--no-refine",), False)):
        r = run("--hex", *args)
        assert r.returncode == 0, r.stderr
        lines = r.stdout.split()
        assert len(lines) == 27
        T = np.array([float.fromhex(s) for s in lines])
        np.testing.assert_array_equal(
            T, trifocal.solve(*demo_scene, refine=refine).tensor.ravel())


def test_demo_hex_equals_cli(cli, demo_path):
    r = run("--hex", "--no-refine")
    T = [float.fromhex(s) for s in r.stdout.split()]
    assert T == cli(demo_path)["tensor"]


def test_demo_bad_file(tmp_path):
    bad = tmp_path / "bad.txt"
    bad.write_text("p 1 2 3 4 5 6\np 1 2\n")
    r = run(str(bad))
    assert r.returncode == 1
    assert "bad.txt:2: malformed correspondence text" in r.stderr
    r = run(str(tmp_path / "missing.txt"))
    assert r.returncode == 1 and "No such file" in r.stderr
