"""solve() and Problem: shapes, conventions, refinement, step-by-step use."""

from __future__ import annotations

import numpy as np
import pytest

import trifocal
from conftest import make_scene


def test_result_shapes_and_types(demo_scene):
    pts, segs = demo_scene
    r = trifocal.solve(pts, segs)
    assert r.tensor.shape == (3, 3, 3) and r.tensor.dtype == np.float64
    assert r.tensor_linear.shape == (3, 3, 3)
    assert r.singular_values.shape == (27,)
    assert r.cameras.shape == (3, 3, 4)
    assert set(r.epipoles) == {"e21", "e31"}
    assert all(v.shape == (3,) for v in r.epipoles.values())
    assert set(r.fundamental) == {"F21", "F31"}
    assert all(v.shape == (3, 3) for v in r.fundamental.values())
    assert r.points3d.shape == (30, 3) and r.points_finite.shape == (30,)
    assert r.points_finite.dtype == bool and r.points_finite.all()
    assert r.lines3d.shape == (15, 6)
    assert r.point_residuals.shape == (30,) and r.line_residuals.shape == (15,)
    assert set(r.residuals) == {"linear", "refined"}
    for k in ("linear", "refined"):
        assert set(r.residuals[k]) == {"points_rms", "lines_rms"}
        assert all(isinstance(v, float) for v in r.residuals[k].values())
    assert set(r.refinement) == {
        "iterations", "successful_steps", "unsuccessful_steps",
        "initial_cost", "final_cost", "termination", "cost_evaluations",
        "jacobian_evaluations"}
    assert isinstance(r.refinement["iterations"], int)
    assert r.refinement["termination"] in ("convergence", "no_convergence",
                                           "failure")
    assert "refined rms" in repr(r)


def test_tensor_index_order_is_design_md(demo_scene):
    """tensor[i, j, k] = T_i^{jk} = P2[j][i] P3[k][3] - P2[j][3] P3[k][i]."""
    pts, segs = demo_scene
    for refine in (False, True):
        r = trifocal.solve(pts, segs, refine=refine)
        P1, P2, P3 = r.cameras
        np.testing.assert_array_equal(P1, np.hstack([np.eye(3),
                                                     np.zeros((3, 1))]))
        T = (np.einsum("ji,k->ijk", P2[:, :3], P3[:, 3])
             - np.einsum("j,ki->ijk", P2[:, 3], P3[:, :3]))
        T /= np.linalg.norm(T)
        T *= np.sign(T.flat[np.argmax(np.abs(T))])
        np.testing.assert_allclose(r.tensor, T, atol=1e-12)
        assert abs(np.linalg.norm(r.tensor) - 1) < 1e-14
        assert r.tensor.flat[np.argmax(np.abs(r.tensor))] > 0


def test_reconstruction_reprojects(demo_scene):
    pts, segs = demo_scene
    r = trifocal.solve(pts, segs)
    Xh = np.hstack([r.points3d, np.ones((30, 1))])
    for v in range(3):
        x = Xh @ r.cameras[v].T
        d = x[:, :2] / x[:, 2:] - pts[:, 2 * v:2 * v + 2]
        assert np.sqrt(np.mean(np.sum(d ** 2, axis=1))) < 2.0
    # per-feature RMS aggregate to the overall RMS
    res = r.residuals["refined"]
    assert np.sqrt(np.mean(r.point_residuals ** 2)) == pytest.approx(
        res["points_rms"], rel=1e-12)
    assert np.sqrt(np.mean(r.line_residuals ** 2)) == pytest.approx(
        res["lines_rms"], rel=1e-12)


def test_refinement_lowers_the_cost(demo_scene):
    pts, segs = demo_scene
    r = trifocal.solve(pts, segs)
    s = r.refinement
    assert s["final_cost"] <= s["initial_cost"]
    assert s["termination"] == "convergence"
    lin, ref = r.residuals["linear"], r.residuals["refined"]
    # cost in pixels^2: 3 views x (points x 2 coordinates ... ) -- compare
    # the RMS pair through the cost they add up to
    n, m = 30, 15
    cost = lambda d: 3 * n * d["points_rms"] ** 2 + 6 * m * d["lines_rms"] ** 2
    assert cost(ref) == pytest.approx(s["final_cost"], rel=1e-9)
    assert cost(lin) >= cost(ref)
    # the linear residuals stay those of refine=False
    assert lin == trifocal.solve(pts, segs, refine=False).residuals["linear"]


def test_problem_step_by_step_equals_solve(demo_scene):
    pts, segs = demo_scene
    ref0 = trifocal.solve(pts, segs, refine=False)
    ref1 = trifocal.solve(pts, segs)
    with trifocal.Problem() as p:
        p.add_points(pts[:10])
        p.add_point(pts[10])
        p.add_points(pts[11:])
        p.add_lines(segs[:-1])
        p.add_line(segs[-1])
        assert (p.point_count, p.line_count) == (30, 15)
        p.solve()
        r0 = p.result()
        np.testing.assert_array_equal(p.tensor(), ref0.tensor)
        np.testing.assert_array_equal(p.tensor_linear(), ref0.tensor_linear)
        np.testing.assert_array_equal(p.singular_values(),
                                      ref0.singular_values)
        np.testing.assert_array_equal(p.cameras(), ref0.cameras)
        e = p.epipoles()
        np.testing.assert_array_equal(e["e21"], ref0.epipoles["e21"])
        F = p.fundamental()
        np.testing.assert_array_equal(F["F31"], ref0.fundamental["F31"])
        xyz, fin = p.points()
        np.testing.assert_array_equal(xyz, ref0.points3d)
        assert fin.all()
        Xh = p.points_h()
        np.testing.assert_allclose(Xh[:, :3] / Xh[:, 3:], xyz, rtol=1e-12)
        np.testing.assert_array_equal(p.lines(), ref0.lines3d)
        assert p.lines_h().shape == (15, 8)
        pr, lr = p.feature_residuals()
        np.testing.assert_array_equal(pr, ref0.point_residuals)
        np.testing.assert_array_equal(lr, ref0.line_residuals)
        assert p.residuals() == ref0.residuals["linear"]
        assert r0.refinement is None
        summary = p.refine()
        assert summary == p.refine_info() == ref1.refinement
        r1 = p.result()
        np.testing.assert_array_equal(r1.tensor, ref1.tensor)
        np.testing.assert_array_equal(r1.points3d, ref1.points3d)
        assert p.residuals("refined") == ref1.residuals["refined"]
        assert r1.residuals == ref1.residuals
        p.clear()
        assert p.counts() == (0, 0)


def test_options_roundtrip():
    with trifocal.Problem(equations_per_point=4, loss="huber") as p:
        assert p.get_option("equations_per_point") == 4
        assert p.get_option("loss") == "huber"
        p.set_option("camera_method", "closed-form")
        assert p.get_option("camera_method") == "closed-form"
        p.set_option("camera_method", "CLOSED_FORM")   # any case, '_' too
        assert p.get_option("camera_method") == "closed-form"
        p.set_options(max_iterations=7, loss_scale=2.5, camera_method=2)
        opts = p.options
        assert opts["max_iterations"] == 7 and opts["loss_scale"] == 2.5
        assert opts["camera_method"] == "direct"
        assert p.get_option(trifocal._capi.TFT_OPT_MAX_ITERATIONS) == 7
        assert opts["function_tolerance"] == 1e-12
        assert list(opts) == list(trifocal.option_table())


def test_refinement_options_take_effect(demo_scene):
    pts, segs = demo_scene
    r = trifocal.solve(pts, segs, max_iterations=1)
    assert r.refinement["iterations"] == 1
    assert r.refinement["termination"] == "no_convergence"
    r = trifocal.solve(pts, segs, loss="cauchy", loss_scale=0.5)
    assert r.refinement["final_cost"] <= r.refinement["initial_cost"]


def test_lines_only_and_points_only():
    _, segs, _ = make_scene(0, 20, seed=5)
    r = trifocal.solve(None, segs)
    assert r.points3d.shape == (0, 3) and r.lines3d.shape == (20, 6)
    assert r.points_finite.shape == (0,) and r.point_residuals.shape == (0,)
    assert r.line_residuals.shape == (20,)
    # no points: no points_rms (None, as the CLI's JSON gives null)
    for kind in ("linear", "refined"):
        assert r.residuals[kind]["points_rms"] is None
        assert r.residuals[kind]["lines_rms"] > 0
    r2 = trifocal.solve(np.empty((0, 6)), segs)
    np.testing.assert_array_equal(r.tensor, r2.tensor)
    pts, _, _ = make_scene(12, 0, seed=6)
    r = trifocal.solve(pts)
    assert r.lines3d.shape == (0, 6)
    for kind in ("linear", "refined"):
        assert r.residuals[kind]["lines_rms"] is None
        assert r.residuals[kind]["points_rms"] > 0
    assert r.line_residuals.shape == (0,) and r.points_finite.all()
    assert "lines" not in repr(r).split("linear rms")[1]
    with trifocal.Problem() as p:
        p.add_points(pts)
        p.add_lines(np.empty((0, 12)))          # empty: nothing added
        p.add_lines(None)
        p.solve()
        assert p.residuals()["lines_rms"] is None
        assert p.lines().shape == (0, 6) and p.lines_h().shape == (0, 8)
        pr, lr = p.feature_residuals()
        assert pr.shape == (12,) and lr.shape == (0,)
        p.set_lines_h(np.empty((0, 8)))


def test_set_cameras_and_structure(scene30):
    pts, segs, cams = scene30
    with trifocal.Problem() as p:
        p.add_points(pts)
        p.add_lines(segs)
        p.set_cameras(cams)                 # true cameras, P1 = K [I | 0]
        P = p.cameras()
        np.testing.assert_allclose(P[0], np.hstack([np.eye(3),
                                                    np.zeros((3, 1))]))
        assert p.residuals()["points_rms"] < 2.0
        p.refine()
        assert p.residuals("refined")["points_rms"] < 1.0
        # structure in the caller's frame: give back what a solve found
        p.solve()
        X, L = p.points_h(), p.lines_h()
        before = p.residuals()
        p.set_cameras(p.cameras())          # already canonical: frame = I
        p.set_points_h(X)
        p.set_lines_h(L)
        after = p.residuals()
        assert after["points_rms"] == pytest.approx(before["points_rms"],
                                                    rel=1e-9)
        assert after["lines_rms"] == pytest.approx(before["lines_rms"],
                                                   rel=1e-9)
        p.set_cameras(cams.reshape(3, 12))


def test_add_line_points(scene30):
    pts, segs, _ = scene30
    with trifocal.Problem() as p:
        p.add_points(pts)
        t = np.linspace(0, 1, 5)[:, None]
        views = [segs[0, 4 * v:4 * v + 2] * (1 - t) + segs[0, 4 * v + 2:
                                                            4 * v + 4] * t
                 for v in range(3)]
        p.add_line_points(*views)
        p.add_line_points(views[0][:2], views[1], views[2][1:])
        assert p.counts() == (30, 2)
        p.solve()
        assert p.lines().shape == (2, 6)


def test_add_text(demo_path, demo_scene):
    with open(demo_path) as f:
        text = f.read()
    with trifocal.Problem() as p:
        p.add_text(text)
        p.add_text(b"# nothing\n\n")
        assert p.counts() == (30, 15)
        p.solve()
        np.testing.assert_array_equal(
            p.tensor(), trifocal.solve(*demo_scene, refine=False).tensor)


def test_results_are_independent_arrays(demo_scene):
    r = trifocal.solve(*demo_scene, refine=False)
    assert r.tensor is r.tensor          # made once, then kept
    t = r.tensor.copy()
    r.cameras[...] = 0
    r.points3d[...] = 0
    np.testing.assert_array_equal(r.tensor, t)
    assert r.singular_values[0] > 0
