"""Covariances of the refined solution: Result.covariance equals the C
CLI's "covariance" member (tft solve --covariance) for the same file, the
blocks have their shapes, are symmetric and positive semi-definite with the
null directions the library documents, scale with sigma^2, the transfer's
covariance is the tensor's pushed through eq. 7, and the undefined blocks
(at infinity, outliers) are None in the Result and AtInfinity / NotSolved
from Problem.covariance."""

from __future__ import annotations

import json
import subprocess

import numpy as np
import pytest

import trifocal
from trifocal import _capi as cap
from conftest import (_cli_exe, project, read_scene, segments, write_scene,
                      wrong_matches)

REL = 1e-12     # binding against the CLI's %.17g JSON (same calls: equal)


def cli_covariance(path, *args):
    out = subprocess.run([_cli_exe(), "solve", "--covariance", *args, path],
                         check=True, capture_output=True, text=True)
    return json.loads(out.stdout, parse_float=float)["covariance"]


def same_block(got, want, what):
    """A block of the binding (array, float or None) against the JSON's
    (nested lists, number or null): both null, or equal to REL relative to
    the block's largest entry."""
    if want is None or got is None:
        assert got is None and want is None, what
        return
    w = np.asarray(want, dtype=float)
    g = np.asarray(got)
    assert g.shape == w.shape, what
    assert np.max(np.abs(g - w)) <= REL * np.max(np.abs(w)), what


def same_covariance(got, want):
    assert set(got) == set(want) == {"sigma", "sigma_estimated", "tensor",
                                     "epipoles", "cameras", "points"}
    for k in ("sigma", "sigma_estimated", "tensor", "cameras"):
        same_block(got[k], want[k], k)
    for e in ("e21", "e31"):
        same_block(got["epipoles"][e], want["epipoles"][e], e)
    assert len(got["points"]) == len(want["points"])
    for i, (g, w) in enumerate(zip(got["points"], want["points"])):
        same_block(g, w, "point %d" % i)


@pytest.fixture(scope="module")
def demo_cov(demo_scene):
    pts, segs = demo_scene
    return trifocal.solve(pts, segs, covariance=True)


# ---- the C CLI's JSON -------------------------------------------------------

@pytest.mark.parametrize("sigma", [None, 0.5])
def test_result_covariance_equals_the_cli(demo_path, demo_scene, sigma):
    pts, segs = demo_scene
    args = [] if sigma is None else ["--sigma", str(sigma)]
    kw = {} if sigma is None else {"noise_sigma": sigma}
    r = trifocal.solve(pts, segs, covariance=True, **kw)
    same_covariance(r.covariance, cli_covariance(demo_path, *args))


def test_robust_covariance_equals_the_cli(tmp_path, demo_scene):
    """With wrong matches: the inliers' refinement; the outliers' points
    are None here and null there."""
    pts, segs, good_p, _ = wrong_matches(*demo_scene, 4, 2, seed=2)
    path = str(tmp_path / "bad.txt")
    write_scene(path, pts, segs)
    r = trifocal.solve(pts, segs, ransac=True, covariance=True)
    assert r.inliers is not None
    assert np.array_equal(r.inliers["points"], good_p)
    c = r.covariance
    assert [p is None for p in c["points"]] == list(~good_p)
    same_covariance(c, cli_covariance(path, "--ransac"))
    with trifocal.Problem() as p:
        p.add_points(pts)
        p.add_lines(segs)
        p.solve_robust()
        outlier = int(np.flatnonzero(~good_p)[0])
        with pytest.raises(trifocal.NotSolved) as ei:
            p.covariance("point", outlier)
        assert "point %d" % outlier in ei.value.message
        inlier = int(np.flatnonzero(good_p)[0])
        assert np.array_equal(p.covariance("point", inlier),
                              c["points"][inlier])


# ---- properties of the blocks -------------------------------------------------

def test_shapes_symmetry_and_null_directions(demo_cov):
    r = demo_cov
    c = r.covariance
    n = r.points3d.shape[0]
    assert isinstance(c["sigma"], float) and c["sigma"] > 0
    assert c["sigma"] == c["sigma_estimated"]     # noise_sigma not given
    assert c["tensor"].shape == (27, 27) and c["cameras"].shape == (24, 24)
    assert c["epipoles"]["e21"].shape == c["epipoles"]["e31"].shape == (2, 2)
    assert len(c["points"]) == n
    blocks = [c["tensor"], c["cameras"], c["epipoles"]["e21"],
              c["epipoles"]["e31"]] + c["points"]
    for C in blocks:
        assert C.dtype == np.float64
        # symmetric to rounding (a point's 3 x 3 is A C A^T summed in two
        # orders; the others are exactly symmetric)
        assert np.max(np.abs(C - C.T)) <= 1e-13 * np.max(np.abs(C))
        w = np.linalg.eigvalsh(C)
        assert w[-1] > 0 and w[0] >= -1e-12 * w[-1]
    # the unit tensor is a null direction of its covariance, P2 and P3 of
    # the cameras' (the scale of each is fixed), both of rank 18
    t = r.tensor.ravel()
    big = np.max(np.abs(c["tensor"]))
    assert np.max(np.abs(c["tensor"] @ t)) <= 1e-12 * big
    for v in (1, 2):
        x = np.zeros(24)
        x[12 * (v - 1):12 * v] = r.cameras[v].ravel()
        assert np.max(np.abs(c["cameras"] @ x)) <= 1e-12 * np.max(
            np.abs(c["cameras"]))
    # rank 18: the other directions are null to rounding of the largest,
    # and the 18th eigenvalue stands clear of them (on this scene it is
    # 3e-13 of the largest: a barely constrained direction)
    for C, gap in ((c["tensor"], 1e2), (c["cameras"], 1e3)):
        w = np.linalg.eigvalsh(C)[::-1]
        assert w[18] <= 1e-13 * w[0] and w[17] > gap * w[18], w[16:20]


def test_covariances_scale_with_sigma_squared(demo_scene, demo_cov):
    est = demo_cov.covariance
    r = trifocal.solve(*demo_scene, covariance=True, noise_sigma=0.25)
    c = r.covariance
    assert c["sigma"] == 0.25
    assert c["sigma_estimated"] == est["sigma_estimated"]
    k = (0.25 / est["sigma"]) ** 2
    for a, b in [(c["tensor"], est["tensor"]), (c["cameras"], est["cameras"]),
                 (c["epipoles"]["e31"], est["epipoles"]["e31"]),
                 (c["points"][5], est["points"][5])]:
        assert np.max(np.abs(a - k * b)) <= 1e-13 * np.max(np.abs(a))


def test_problem_covariance_by_kind(demo_scene, demo_cov):
    c = demo_cov.covariance
    with trifocal.Problem() as p:
        p.add_points(demo_scene[0])
        p.add_lines(demo_scene[1])
        p.solve()
        with pytest.raises(trifocal.NotSolved):     # before the refinement
            p.covariance("tensor")
        p.refine()
        assert np.array_equal(p.covariance("tensor"), c["tensor"])
        assert np.array_equal(p.covariance("cameras"), c["cameras"])
        assert np.array_equal(p.covariance(cap.TFT_COV_E21),
                              c["epipoles"]["e21"])
        assert np.array_equal(p.covariance("e31"), c["epipoles"]["e31"])
        assert np.array_equal(p.covariance("point", 29), c["points"][29])
        assert p.covariance("sigma") == c["sigma"]
        assert p.covariance("sigma-estimated") == c["sigma_estimated"]
        same_covariance(p.covariances(),
                        json.loads(json.dumps(_as_lists(c))))
        got = p.result(covariance=True).covariance
        assert got is not None
        assert np.array_equal(got["tensor"], c["tensor"])
        assert p.result().covariance is None
        with pytest.raises(trifocal.InvalidArgument, match="beyond"):
            p.covariance("point", 30)
        with pytest.raises(trifocal.InvalidArgument, match="index must be 0"):
            p.covariance("tensor", 1)
        with pytest.raises(trifocal.InvalidArgument, match="one of tensor"):
            p.covariance("tensors")
        with pytest.raises(trifocal.InvalidArgument):
            p.covariance(99)
        with pytest.raises(ValueError):
            p.covariance("point", -1)
        # noise_sigma is read when a covariance is asked, after the refine
        p.set_option("noise_sigma", 2.0)
        assert p.covariance("sigma") == 2.0
        k = (2.0 / c["sigma"]) ** 2
        e = p.covariance("e21")
        assert np.max(np.abs(e - k * c["epipoles"]["e21"])) <= 1e-13 * \
            np.max(np.abs(e))
        p.add_point(demo_scene[0][0])                # a new solution to come
        with pytest.raises(trifocal.NotSolved):
            p.covariances()


def _as_lists(c):
    """A Covariance as the JSON's nested lists (None as null)."""
    def lists(v):
        return None if v is None else np.asarray(v).tolist()
    return {"sigma": c["sigma"], "sigma_estimated": c["sigma_estimated"],
            "tensor": lists(c["tensor"]),
            "epipoles": {e: lists(c["epipoles"][e]) for e in ("e21", "e31")},
            "cameras": lists(c["cameras"]),
            "points": [lists(q) for q in c["points"]]}


def test_kinds_and_sizes_are_the_librarys():
    from trifocal import _covariance
    assert _covariance.KINDS == {
        "tensor": 1, "e21": 2, "e31": 3, "cameras": 4, "point": 5,
        "sigma": 6, "sigma_estimated": 7}
    assert [_covariance.SIZES[k] for k in range(1, 8)] == [
        27 * 27, 4, 4, 24 * 24, 9, 1, 1]


# ---- transfer with covariance (guided matching) ----------------------------------

def _transfer_jacobians(T, x1, x2):
    """d x3 / d T (2 x 27) and d x3 / d(x1, x2) (2 x 4) of eq. 7, by central
    differences of trifocal.transfer_point."""
    JT = np.empty((2, 27))
    for k in range(27):
        h = 1e-6 * abs(T[k])
        Tp, Tm = T.copy(), T.copy()
        Tp[k] += h
        Tm[k] -= h
        JT[:, k] = (trifocal.transfer_point(Tp, x1, x2) -
                    trifocal.transfer_point(Tm, x1, x2)) / (2 * h)
    Jx = np.empty((2, 4))
    x = np.r_[x1, x2]
    for k in range(4):
        a, b = x.copy(), x.copy()
        a[k] += 1e-4
        b[k] -= 1e-4
        Jx[:, k] = (trifocal.transfer_point(T, a[:2], a[2:]) -
                    trifocal.transfer_point(T, b[:2], b[2:])) / 2e-4
    return JT, Jx


def test_transfer_point_cov_is_the_tensors_through_eq7(demo_scene):
    pts, segs = demo_scene
    with trifocal.Problem() as p:
        p.add_points(pts)
        p.add_lines(segs)
        p.solve()
        with pytest.raises(trifocal.NotSolved):
            p.transfer_point_cov([1, 2], [3, 4])
        p.refine()
        T = p.tensor().ravel()
        CT = p.covariance("tensor")
        for i in (0, 11, 23):                        # near, not on, a point
            x1 = pts[i, 0:2] + [3.0, -2.0]
            x2 = pts[i, 2:4] + [2.5, -1.5]
            x3, c3 = p.transfer_point_cov(x1, x2)
            assert x3.shape == (2,) and c3.shape == (2, 2)
            assert np.array_equal(x3, trifocal.transfer_point(T, x1, x2))
            JT, Jx = _transfer_jacobians(T, x1, x2)
            want = JT @ CT @ JT.T
            assert np.max(np.abs(c3 - want)) <= 1e-5 * np.max(np.abs(want))
            s2 = 0.3 ** 2
            C12 = s2 * np.eye(4)
            C12[0, 2] = C12[2, 0] = 0.5 * s2          # correlated x1, x2
            x3b, c3b = p.transfer_point_cov(x1, x2, C12)
            assert np.array_equal(x3b, x3)
            meas = Jx @ C12 @ Jx.T
            assert np.max(np.abs((c3b - c3) - meas)) <= 1e-5 * np.max(
                np.abs(meas))
            _, c3c = p.transfer_point_cov(x1, x2, C12.ravel())
            assert np.array_equal(c3c, c3b)
        bad = np.eye(4)
        bad[0, 1] = 0.5
        with pytest.raises(trifocal.InvalidArgument, match="symmetric"):
            p.transfer_point_cov(x1, x2, bad)
        with pytest.raises(trifocal.InvalidArgument, match="negative"):
            p.transfer_point_cov(x1, x2, -np.eye(4))
        with pytest.raises(trifocal.NonFinite):
            p.transfer_point_cov([np.nan, 1.0], x2)
        with pytest.raises(ValueError):
            p.transfer_point_cov(x1, x2, np.eye(3))
        with pytest.raises(ValueError):
            p.transfer_point_cov([1, 2, 3], x2)


# ---- at infinity -------------------------------------------------------------

def _rig(n=12, m=4, seed=5):
    """A noise-free scene whose camera 2 moved parallel to camera 1's image
    plane (e21 at infinity, e31 finite), and whose point 0 is a direction
    (at infinity), seen exactly: cameras, image points, segments and the
    homogeneous structure."""
    K = np.array([[700.0, 0, 320], [0, 700.0, 240], [0, 0, 1]])
    centres = [np.zeros(3), np.array([0.5, 0, 0]), np.array([0.2, 0.3, 1.0])]
    cams = np.array([K @ np.hstack([np.eye(3), -c[:, None]])
                     for c in centres])
    rng = np.random.default_rng(seed)
    X = rng.uniform([-2, -2, 4], [2, 2, 8], size=(n, 3))
    A = rng.uniform([-2, -2, 4], [2, 2, 8], size=(m, 3))
    B = A + rng.normal(scale=1.5, size=(m, 3))
    Xh = np.hstack([X, np.ones((n, 1))])
    Xh[0] = [0.1, 0.05, 1.0, 0.0]
    pts = project(cams, X)
    pts[0] = np.hstack([(P @ Xh[0])[:2] / (P @ Xh[0])[2] for P in cams])
    L = np.hstack([A, np.ones((m, 1)), B, np.ones((m, 1))])
    return cams, pts, segments(cams, A, B), Xh, L


def test_at_infinity_is_none_and_at_infinity_error():
    cams, pts, segs, Xh, L = _rig()
    with trifocal.Problem(noise_sigma=1.0) as p:
        p.add_points(pts)
        p.add_lines(segs)
        p.set_cameras(cams)
        p.set_points_h(Xh)
        p.set_lines_h(L)
        p.refine()
        e = p.epipoles()
        assert abs(e["e21"][2]) < 1e-12 and e["e31"][2] == 1.0
        assert not p.points()[1][0] and p.points()[1][1:].all()
        with pytest.raises(trifocal.AtInfinity) as ei:
            p.covariance("e21")
        assert ei.value.code == cap.TFT_ERR_AT_INFINITY == 21
        assert ei.value.message.startswith(trifocal.strerror(21))
        assert "e21" in ei.value.message
        with pytest.raises(trifocal.AtInfinity, match=r"point 0\b"):
            p.covariance("point", 0)
        assert p.covariance("e31").shape == (2, 2)
        c = p.covariances()
        assert c["epipoles"]["e21"] is None
        assert c["epipoles"]["e31"] is not None
        assert c["points"][0] is None
        assert all(q is not None for q in c["points"][1:])
        assert c["sigma"] == 1.0
        # exact data: the estimate is ~0, the given sigma is used
        assert c["sigma_estimated"] is not None
        assert c["sigma_estimated"] < 1e-9


# ---- the keyword rules of solve() -----------------------------------------------

def test_solve_covariance_keyword_rules(demo_scene):
    pts, segs = demo_scene
    with pytest.raises(TypeError, match="drop refine=False"):
        trifocal.solve(pts, segs, refine=False, covariance=True)
    with pytest.raises(TypeError, match="drop refine=False"):
        trifocal.solve(pts, segs, ransac=True, refine=False, covariance=True)
    with pytest.raises(TypeError, match="noise_sigma needs covariance=True"):
        trifocal.solve(pts, segs, noise_sigma=0.5)
    with pytest.raises(TypeError, match="noise-sigma needs covariance=True"):
        trifocal.solve(pts, segs, **{"noise-sigma": 0.5})
    with pytest.raises(trifocal.InvalidArgument, match="noise_sigma"):
        trifocal.solve(pts, segs, covariance=True, noise_sigma=-1.0)
    assert trifocal.solve(pts, segs).covariance is None
    r = trifocal.solve(pts, segs, covariance=True)
    assert "sigma" in repr(r)


def test_noise_sigma_is_an_option_of_the_table():
    info = trifocal.option_table()["noise_sigma"]
    assert info.key == cap.TFT_OPT_NOISE_SIGMA and info.type == "real"
    assert info.default == 0.0 and info.min == 0.0
    assert info.max == float("inf") and not info.min_or_max
    with trifocal.Problem(noise_sigma=0.7) as p:
        assert p.get_option("noise_sigma") == 0.7
