"""Robust estimation: Problem.solve_robust, inliers, robust_info and
trifocal.solve(ransac=True) on scenes with injected wrong matches, the
robust errors, and bit-identity with `tft solve --ransac`."""

from __future__ import annotations

import math

import numpy as np
import pytest

import trifocal
from conftest import make_scene, planar_points, wrong_matches, write_scene

RINFO_KEYS = {"samples", "degenerate_samples", "models", "inlier_points",
              "inlier_lines", "score", "required_samples"}


@pytest.fixture(scope="module")
def outlier_scene():
    """60 points and 16 lines, 0.5 px noise, 15 points and 3 lines with a
    wrong view-3 match; (points, lines, truth masks)."""
    pts, segs, _ = make_scene(60, 16, seed=11)
    return wrong_matches(pts, segs, 15, 3, seed=1)


def test_robust_solve_rejects_wrong_matches(outlier_scene):
    pts, segs, good_p, good_l = outlier_scene
    try:  # least squares over 25 % wrong matches: pulled away, or refused
        plain = trifocal.solve(pts, segs)
    except trifocal.Degenerate:  # its residuals make a homography look as good
        plain = None
    r = trifocal.solve(pts, segs, ransac=True, threshold=2.0, seed=1)
    # the wrong matches are far from consistent (a wrong match can happen
    # to fit the geometry: not in this scene) ...
    assert r.point_residuals[~good_p].min() > 10.0
    assert r.line_residuals[~good_l].min() > 10.0
    # ... and every one is rejected; no more than 5 % of the good ones
    assert not (r.inliers["points"] & ~good_p).any()
    assert not (r.inliers["lines"] & ~good_l).any()
    assert r.inliers["points"][good_p].mean() >= 0.95
    assert r.inliers["lines"][good_l].mean() >= 0.95
    assert r.inliers["points"].dtype == bool
    assert r.inliers["points"].shape == (60,) and r.inliers["lines"].shape == (16,)
    # the figures agree with the masks
    assert set(r.robust) == RINFO_KEYS
    assert r.robust["inlier_points"] == int(r.inliers["points"].sum())
    assert r.robust["inlier_lines"] == int(r.inliers["lines"].sum())
    # stopped by the adaptive rule (not the 100000 cap): it was met
    assert r.robust["samples"] >= r.robust["required_samples"] >= 1
    assert r.robust["models"] >= r.robust["samples"] - \
        r.robust["degenerate_samples"]
    assert all(isinstance(r.robust[k], int) for k in RINFO_KEYS - {"score"})
    # the residuals (of the inliers) are those of 0.5 px noise; the plain
    # least-squares solution is pulled away by the wrong matches
    assert r.residuals["refined"]["points_rms"] < 1.0
    assert r.residuals["refined"]["lines_rms"] < 1.0
    assert plain is None or plain.residuals["refined"]["points_rms"] > 5.0
    assert r.refinement is not None and "inliers" in repr(r)
    # close to the solution of the good correspondences alone
    clean = trifocal.solve(pts[good_p], segs[good_l])
    d = min(np.abs(r.tensor - s * clean.tensor).max() for s in (1, -1))
    assert d < 0.02


def test_robust_is_deterministic_and_refine_false(outlier_scene):
    pts, segs, _, _ = outlier_scene
    a = trifocal.solve(pts, segs, ransac=True, seed=7)
    b = trifocal.solve(pts, segs, ransac=True, seed=7)
    np.testing.assert_array_equal(a.tensor, b.tensor)
    np.testing.assert_array_equal(a.inliers["points"], b.inliers["points"])
    assert a.robust == b.robust
    lin = trifocal.solve(pts, segs, ransac=True, seed=7, refine=False)
    assert lin.refinement is None and lin.residuals["refined"] is None
    assert lin.robust is not None and lin.inliers is not None


def test_problem_solve_robust_equals_solve(outlier_scene):
    pts, segs, _, _ = outlier_scene
    ref = trifocal.solve(pts, segs, ransac=True, threshold=3.0, seed=4)
    with trifocal.Problem() as p:
        p.add_points(pts)
        p.add_lines(segs)
        info = p.solve_robust(threshold=3.0, seed=4)
        assert info == p.robust_info() == ref.robust
        inl = p.inliers()
        np.testing.assert_array_equal(inl["points"], ref.inliers["points"])
        np.testing.assert_array_equal(inl["lines"], ref.inliers["lines"])
        r = p.result()
        np.testing.assert_array_equal(r.tensor, ref.tensor)
        np.testing.assert_array_equal(r.points3d, ref.points3d)
        assert r.refinement == ref.refinement
        assert r.robust == ref.robust
        # a plain solve replaces the robust results (over the wrong matches
        # it may also be refused as degenerate: then there are none at all)
        try:
            p.solve()
            assert p.result().robust is None and p.result().inliers is None
        except trifocal.Degenerate:
            pass
        with pytest.raises(trifocal.NotSolved):
            p.inliers()
        with pytest.raises(trifocal.NotSolved):
            p.robust_info()


def test_robust_options(outlier_scene):
    pts, segs, good_p, _ = outlier_scene
    with trifocal.Problem(ransac_sampler="six_point", ransac_local_rounds=0,
                          ransac_max_samples=5000) as p:
        assert p.get_option("ransac_sampler") == "six-point"
        assert p.get_option("ransac_local_rounds") == 0
        assert p.get_option("ransac_max_samples") == 5000
        p.add_points(pts)
        p.solve_robust()
        assert not (p.inliers()["points"] & ~good_p).any()
    # the cap on the samples is honoured
    free = trifocal.solve(pts, segs, ransac=True, ransac_sampler="linear")
    assert free.robust["samples"] > 20
    try:
        r = trifocal.solve(pts, segs, ransac=True, ransac_max_samples=20,
                           ransac_sampler="linear")
        assert r.robust["samples"] <= 20
    except trifocal.NoGoodSample as e:  # 20 samples found no supported model
        assert "after 20 samples" in str(e)
    with trifocal.Problem() as p:
        assert p.get_option("ransac_sampler") == "auto"
        p.set_option("ransac_sampler", "linear")
        assert p.get_option("ransac_sampler") == "linear"
        for bad in ({"ransac_sampler": 3}, {"ransac_max_samples": 0},
                    {"ransac_local_rounds": -1}, {"ransac_local_rounds": 1.5}):
            with pytest.raises(trifocal.InvalidArgument):
                p.set_options(**bad)
        with pytest.raises(trifocal.InvalidArgument,
                           match="option ransac_sampler: 'seven_point' is "
                                 "not one of the names linear, six-point, "
                                 "auto"):
            p.set_option("ransac_sampler", "seven_point")
        assert p.get_option("ransac_sampler") == "linear"


# ---- errors -----------------------------------------------------------------

@pytest.mark.parametrize("threshold", [0.0, -1.0, math.nan, math.inf])
def test_bad_threshold(threshold):
    pts, _, _ = make_scene(20, 0)
    with pytest.raises(ValueError) as ei:
        trifocal.solve(pts, ransac=True, threshold=threshold)
    assert type(ei.value) is trifocal.BadThreshold
    assert ei.value.code == 17
    assert ei.value.message.startswith(trifocal.strerror(17))


@pytest.mark.parametrize("confidence", [0.0, 1.0, 1.5, -0.5, math.nan])
def test_bad_confidence(confidence):
    pts, _, _ = make_scene(20, 0)
    with trifocal.Problem() as p:
        p.add_points(pts)
        with pytest.raises(ValueError) as ei:
            p.solve_robust(confidence=confidence)
        assert type(ei.value) is trifocal.BadConfidence
        assert ei.value.code == 18
        with pytest.raises(trifocal.NotSolved):
            p.inliers()


def test_too_few_and_no_good_sample():
    with pytest.raises(trifocal.TooFew):
        trifocal.solve(make_scene(6, 0)[0], ransac=True)
    # every sample of points on one plane is degenerate
    with pytest.raises(trifocal.NoGoodSample) as ei:
        trifocal.solve(planar_points(40), ransac=True,
                       ransac_sampler="linear")
    e = ei.value
    assert type(e) is trifocal.NoGoodSample and e.code == 19
    assert isinstance(e, trifocal.Degenerate)
    assert e.message.startswith(trifocal.strerror(19))


def test_robust_arguments_checked_in_python():
    pts, _, _ = make_scene(20, 0)
    with pytest.raises(TypeError, match="threshold: '2' is not a number"):
        trifocal.solve(pts, ransac=True, threshold="2")
    with trifocal.Problem() as p:
        with pytest.raises(TypeError, match="confidence: None is not a"):
            p.solve_robust(confidence=None)
    for seed in (-1, 1 << 64):
        with pytest.raises(ValueError, match="seed"):
            trifocal.solve(pts, ransac=True, seed=seed)
    with pytest.raises(TypeError):
        trifocal.solve(pts, ransac=True, seed=1.5)
    r = trifocal.solve(pts, ransac=True, seed=(1 << 64) - 1)   # the largest
    assert r.robust["inlier_points"] == 20


@pytest.mark.parametrize("kwargs", [
    {"threshold": 3.0}, {"confidence": 0.99}, {"seed": 5},
    {"ransac_sampler": "linear"}, {"ransac_max_samples": 10},
    {"ransac-local-rounds": 0}, {"threshold": 1.0, "seed": 2}])
def test_robust_settings_need_ransac(kwargs):
    """Settings that only a robust solve reads are an error without
    ransac=True, not silently ignored."""
    pts, _, _ = make_scene(20, 0)
    with pytest.raises(TypeError) as ei:
        trifocal.solve(pts, **kwargs)
    msg = str(ei.value)
    assert msg.startswith("solve(): " + ", ".join(kwargs))
    assert "need ransac=True" in msg or "needs ransac=True" in msg
    trifocal.solve(pts, ransac=True, **kwargs)     # fine with it
    with trifocal.Problem(**{k: v for k, v in kwargs.items()
                             if k.startswith("ransac")}):
        pass                                       # a Problem may hold them


# ---- the C CLI ------------------------------------------------------------------

def assert_robust_same(r, j):
    """Result r of a robust solve equals `tft solve --ransac` JSON j bit for
    bit (the CLI prints %.17g)."""
    n, m = j["counts"]["points"], j["counts"]["lines"]
    eq = np.testing.assert_array_equal
    eq(r.tensor.ravel(), np.array(j["tensor"]))
    eq(r.tensor_linear.ravel(), np.array(j["tensor_linear"]))
    eq(r.singular_values, np.array(j["singular_values"]))
    eq(r.cameras.reshape(3, 12), np.array(j["cameras"]))
    eq(r.epipoles["e21"], np.array(j["epipoles"]["e21"], dtype=float))
    eq(r.fundamental["F31"].ravel(), np.array(j["fundamental"]["F31"]))
    eq(r.points3d, np.array(j["points"], dtype=float).reshape(n, 3))
    eq(r.lines3d, np.array(j["lines"], dtype=float).reshape(m, 6))
    mask = np.concatenate([r.inliers["points"], r.inliers["lines"]])
    eq(mask.astype(int), np.array(j["inliers"]))
    for k in RINFO_KEYS:
        assert r.robust[k] == j["robust"][k], k
    assert r.residuals["linear"] == j["residuals"]["linear"]
    ref = j["residuals"].get("refined")
    if ref is None:
        assert r.residuals["refined"] is None and r.refinement is None
    else:
        assert r.residuals["refined"] == ref
        assert r.refinement["iterations"] == j["refinement"]["iterations"]
        assert r.refinement["final_cost"] == j["refinement"]["final_cost"]


@pytest.mark.parametrize("threshold,seed,kwargs,args", [
    (2.0, 1, {}, []),
    (3.5, 7, {}, []),
    (1.5, 12345, {"refine": False}, ["--no-refine"]),
    (2.0, 3, {"ransac_sampler": "linear"}, ["--sampler", "linear"]),
    (2.5, 9, {"ransac_sampler": "six_point", "confidence": 0.99},
     ["--sampler", "six-point", "--confidence", "0.99"]),
])
def test_robust_equals_c(cli_robust, tmp_path, outlier_scene, threshold,
                         seed, kwargs, args):
    pts, segs, _, _ = outlier_scene
    path = str(tmp_path / "outliers.txt")
    write_scene(path, pts, segs)
    j = cli_robust(path, "--threshold", repr(threshold), "--seed",
                   str(seed), *args)
    assert j["robust"]["threshold"] == threshold
    assert j["robust"]["seed"] == seed
    r = trifocal.solve(pts, segs, ransac=True, threshold=threshold,
                       seed=seed, **kwargs)
    assert_robust_same(r, j)


def test_robust_demo_scene_equals_c(cli_robust, demo_path, demo_scene):
    r = trifocal.solve(*demo_scene, ransac=True)
    assert_robust_same(r, cli_robust(demo_path))
    assert r.inliers["points"].all() and r.inliers["lines"].all()
