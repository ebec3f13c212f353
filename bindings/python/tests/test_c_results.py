"""The binding against the C library's own results on the same data: the
`tft` CLI (TFT_CLI) prints every result with %.17g, so every number must be
equal to the last bit (the tensor included)."""

from __future__ import annotations

import os

import numpy as np
import pytest

import trifocal
from conftest import make_scene, read_scene, vector_files, write_scene


def assert_same(r, j):
    """Result r equals CLI JSON j bit for bit."""
    n, m = j["counts"]["points"], j["counts"]["lines"]
    eq = np.testing.assert_array_equal
    eq(r.tensor.ravel(), np.array(j["tensor"]))
    eq(r.tensor_linear.ravel(), np.array(j["tensor_linear"]))
    eq(r.singular_values, np.array(j["singular_values"]))
    eq(r.cameras.reshape(3, 12), np.array(j["cameras"]))
    eq(r.epipoles["e21"], np.array(j["epipoles"]["e21"], dtype=float))
    eq(r.epipoles["e31"], np.array(j["epipoles"]["e31"], dtype=float))
    eq(r.fundamental["F21"].ravel(), np.array(j["fundamental"]["F21"]))
    eq(r.fundamental["F31"].ravel(), np.array(j["fundamental"]["F31"]))
    eq(r.points3d, np.array(j["points"], dtype=float).reshape(n, 3))
    eq(r.lines3d, np.array(j["lines"], dtype=float).reshape(m, 6))
    eq(np.flatnonzero(~r.points_finite), np.array(j["points_at_infinity"],
                                                  dtype=int))
    # the RMS pair equals the JSON's, null (None) for an absent kind
    assert r.residuals["linear"] == j["residuals"]["linear"]
    assert r.residuals["refined"] is None and r.refinement is None


def test_demo_scene_solve_equals_c(cli, demo_path, demo_scene):
    pts, segs = demo_scene
    assert pts.shape == (30, 6) and segs.shape == (15, 12)
    assert_same(trifocal.solve(pts, segs, refine=False), cli(demo_path))


def test_demo_scene_problem_add_file_equals_c(cli, demo_path):
    with trifocal.Problem() as p:
        p.add_file(demo_path)
        assert p.counts() == (30, 15)
        p.solve()
        r = p.result()
    assert_same(r, cli(demo_path))


@pytest.mark.parametrize("path", vector_files() or [None],
                         ids=lambda p: os.path.basename(p) if p else "none")
def test_conformance_vectors_equal_c(cli, path):
    if path is None:
        pytest.skip("TFT_VECTORS_DIR is not set (or holds no *.txt): the "
                    "conformance vectors are not compared")
    pts, segs = read_scene(path)
    assert_same(trifocal.solve(pts, segs, refine=False), cli(path))


@pytest.mark.parametrize("kwargs,args", [
    ({"equations_per_point": 4}, ["--equations", "4"]),
    ({"camera_method": "closed_form"}, ["--cameras", "closed-form"]),
    ({"camera_method": "direct"}, ["--cameras", "direct"]),
    ({"line_reweight": 2}, ["--line-reweight", "2"]),
    ({"equations_per_point": 4, "camera_method": "direct",
      "line_reweight": 1}, ["--equations", "4", "--cameras", "direct",
                            "--line-reweight", "1"]),
])
def test_options_equal_c(cli, demo_path, demo_scene, kwargs, args):
    pts, segs = demo_scene
    assert_same(trifocal.solve(pts, segs, refine=False, **kwargs),
                cli(demo_path, *args))


@pytest.mark.parametrize("n,m", [(100, 0), (0, 20), (5, 8), (40, 40)])
def test_synthetic_scenes_equal_c(cli, tmp_path, n, m):
    pts, segs, _ = make_scene(n, m, seed=n + 7 * m)
    path = str(tmp_path / "scene.txt")
    write_scene(path, pts, segs)
    r = trifocal.solve(pts if n else None, segs if m else None, refine=False)
    assert_same(r, cli(path))


def test_input_layouts_give_identical_results(demo_scene):
    """Lists, float32-exact values, Fortran order and strided views convert
    to the same doubles: the results are bit-identical."""
    pts, segs = demo_scene
    ref = trifocal.solve(pts, segs, refine=False)
    big = np.zeros((30, 12))
    big[:, ::2] = pts
    variants = [
        (pts.tolist(), segs.tolist()),
        (np.asfortranarray(pts), np.asfortranarray(segs)),
        (big[:, ::2], segs[::1]),
    ]
    ro_p, ro_s = pts.copy(), segs.copy()
    ro_p.flags.writeable = False
    ro_s.flags.writeable = False
    variants.append((ro_p, ro_s))             # read-only arrays
    for p, s in variants:
        r = trifocal.solve(p, s, refine=False)
        np.testing.assert_array_equal(r.tensor, ref.tensor)
        np.testing.assert_array_equal(r.points3d, ref.points3d)
    ints = np.rint(pts).astype(np.int32)
    np.testing.assert_array_equal(
        trifocal.solve(ints, None, refine=False).tensor,
        trifocal.solve(ints.astype(float), None, refine=False).tensor)
