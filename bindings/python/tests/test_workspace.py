"""Caller-owned memory: workspace_size (tft_workspace_size) and
Problem.in_buffer (tft_problem_create_in, a ctypes buffer kept alive by the
Problem)."""

from __future__ import annotations

import gc
from ctypes import addressof, c_char, c_void_p, byref

import numpy as np
import pytest

import trifocal
from trifocal import _capi as cap
from conftest import make_scene, wrong_matches


def test_workspace_size_grows_with_the_work():
    # small problems: the solve's fixed temporaries dominate
    small = [trifocal.workspace_size(30, 15, refine=r, robust=b)
             for r, b in ((False, False), (True, False), (False, True))]
    assert 0 < small[0] <= small[1] < small[2]
    solve = trifocal.workspace_size(300, 15)
    refine = trifocal.workspace_size(300, 15, refine=True)
    robust = trifocal.workspace_size(300, 15, robust=True)
    assert small[0] < solve < refine < robust
    assert trifocal.workspace_size(300, 150) > solve
    assert trifocal.workspace_size(0, 0) > 0
    with pytest.raises(ValueError):
        trifocal.workspace_size(-1, 0)
    with pytest.raises(TypeError):
        trifocal.workspace_size(2.5, 0)
    with pytest.raises(trifocal.InvalidArgument):       # overflows size_t
        trifocal.workspace_size(1 << 62, 0)
    with pytest.raises(trifocal.InvalidArgument):       # unknown flag bit
        cap.workspace_size(10, 0, 4)


def test_in_buffer_gives_the_same_results(demo_scene):
    pts, segs = demo_scene
    ref = trifocal.solve(pts, segs)
    with trifocal.Problem.in_buffer(len(pts), len(segs)) as p:
        p.add_points(pts)
        p.add_lines(segs)
        p.solve()
        p.refine()
        r = p.result()
    np.testing.assert_array_equal(r.tensor, ref.tensor)
    np.testing.assert_array_equal(r.points3d, ref.points3d)
    assert r.residuals == ref.residuals


def test_in_buffer_robust_and_options():
    pts, segs, _ = make_scene(40, 10, seed=21)
    pts, segs, _, _ = wrong_matches(pts, segs, 8, 2, seed=2)
    ref = trifocal.solve(pts, segs, ransac=True, seed=3, max_iterations=40)
    p = trifocal.Problem.in_buffer(40, 10, robust=True, max_iterations=40)
    assert p.get_option("max_iterations") == 40
    p.add_points(pts)
    p.add_lines(segs)
    gc.collect()                   # only the Problem holds the buffer
    p.solve_robust(seed=3)
    r = p.result()
    np.testing.assert_array_equal(r.tensor, ref.tensor)
    np.testing.assert_array_equal(r.inliers["points"], ref.inliers["points"])
    p.close()


def test_in_buffer_memory_is_fixed(demo_scene):
    """Input beyond what the buffer was sized for: OutOfMemory, nothing
    added, the Problem still works for what fits."""
    pts, segs = demo_scene
    with trifocal.Problem.in_buffer(10, 0, refine=False) as p:
        with pytest.raises(trifocal.OutOfMemory):
            p.add_points(make_scene(5000, 0)[0])
        assert p.counts() == (0, 0)
        p.add_points(make_scene(200, 0)[0])      # fits, its solve does not
        with pytest.raises(trifocal.OutOfMemory):
            p.solve()
        p.clear()
        p.add_points(pts[:10])
        p.solve()
        np.testing.assert_array_equal(
            p.tensor(), trifocal.solve(pts[:10], refine=False).tensor)


def test_in_buffer_is_freed_like_any_problem(demo_scene):
    p = trifocal.Problem.in_buffer(30, 15)
    p.add_points(demo_scene[0])
    p.close()
    assert p.closed
    with pytest.raises(trifocal.Misuse):
        p.solve()
    q = trifocal.Problem.in_buffer(30, 15)
    q.add_points(demo_scene[0])
    del q                          # the finalizer destroys, then the buffer goes
    gc.collect()
    with pytest.raises(TypeError):
        trifocal.Problem.in_buffer(30, 15, colour="blue")
    with pytest.raises(ValueError):
        trifocal.Problem.in_buffer(-3, 15)


def test_create_in_raw_errors():
    buf = (c_char * 4096)()
    start = addressof(buf) + (-addressof(buf) % 16)
    with pytest.raises(trifocal.OutOfMemory):      # too small for a handle
        cap.problem_create_in(start, 16)
    with pytest.raises(trifocal.InvalidArgument):  # misaligned
        cap.problem_create_in(start + 8, 4000)
    with pytest.raises(trifocal.InvalidArgument):
        cap.tft_problem_create_in(None, 4096, byref(c_void_p()))
    with pytest.raises(trifocal.InvalidArgument):
        cap.tft_problem_create_in(start, 4000, None)
