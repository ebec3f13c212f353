"""Degeneracy diagnostics (Problem.diagnostic / diagnostics) and the named
degeneracies: planar structure, concurrent lines, coincident centres."""

from __future__ import annotations

import numpy as np
import pytest

import trifocal
from trifocal import _capi as cap
from conftest import (coincident_centres_points, concurrent_lines,
                      make_scene, planar_points)

NAMES = ["null_gap", "sv_ratio", "homography_12", "homography_13",
         "homography_23", "line_concurrency", "image_collinearity"]


def test_diagnostics_of_a_good_solve(scene30):
    pts, segs, _ = scene30
    with trifocal.Problem() as p:
        with pytest.raises(trifocal.NotSolved):
            p.diagnostics()
        p.add_points(pts)
        p.add_lines(segs)
        p.solve()
        d = p.diagnostics()
        assert list(d) == NAMES
        assert all(isinstance(v, float) for v in d.values())
        # the null-space indicators are ratios of the singular values
        sv = p.singular_values()
        assert d["null_gap"] == pytest.approx(sv[25] / sv[0], rel=1e-12)
        assert d["sv_ratio"] == pytest.approx(sv[26] / sv[25], rel=1e-12)
        # general scene: no homography, common point or line fits
        for k in NAMES[2:]:
            assert d[k] > 5.0, k
        for k in NAMES:
            assert p.diagnostic(k) == d[k]
        assert p.diagnostic(cap.TFT_DIAG_SV_RATIO) == d["sv_ratio"]
        with pytest.raises(trifocal.InvalidArgument, match="unknown diagnostic"):
            p.diagnostic("condition")
        with pytest.raises(trifocal.InvalidArgument):
            p.diagnostic(99)            # judged by the library
        p.add_point(pts[0])             # new input drops them
        with pytest.raises(trifocal.NotSolved):
            p.diagnostic("null_gap")


def _failed(points, lines, cls):
    """A Problem whose solve raised exactly cls (kept open)."""
    p = trifocal.Problem()
    if points is not None:
        p.add_points(points)
    if lines is not None:
        p.add_lines(lines)
    with pytest.raises(trifocal.Degenerate) as ei:
        p.solve()
    e = ei.value
    assert type(e) is cls and e.code == cls.code
    assert e.message.startswith(trifocal.strerror(cls.code))
    return p


def test_planar():
    with _failed(planar_points(25), None, trifocal.Planar) as p:
        d = p.diagnostics()               # measured by the failed solve
        assert d["null_gap"] < 1e-9
        for k in ("homography_12", "homography_13", "homography_23"):
            assert d[k] < 1e-6, k
        assert d["image_collinearity"] > 10.0
        with pytest.raises(trifocal.NotSolved):
            p.tensor()


def test_concurrent():
    with _failed(None, concurrent_lines(16), trifocal.Concurrent) as p:
        d = p.diagnostics()
        assert d["line_concurrency"] < 1e-6
        assert d["image_collinearity"] > 10.0


def test_coincident_centres():
    pts = coincident_centres_points(20)
    with _failed(pts, None, trifocal.CoincidentCentres) as p:
        d = p.diagnostics()
        assert d["homography_12"] < 1e-6          # views 1 and 2 only
        assert d["homography_13"] > 5.0 and d["homography_23"] > 5.0


def test_solve_attaches_the_diagnostics():
    with pytest.raises(trifocal.Planar) as ei:
        trifocal.solve(planar_points(25))
    d = ei.value.diagnostics
    assert d is not None and set(d) == set(NAMES)
    assert max(d["homography_12"], d["homography_13"],
               d["homography_23"]) < 1e-6
    # no diagnostics when the solve never got past input validation
    with pytest.raises(trifocal.TooFew) as ei:
        trifocal.solve(make_scene(5, 0)[0])
    assert ei.value.diagnostics is None
    # nor for errors before the solve
    with pytest.raises(trifocal.NonFinite) as ei:
        trifocal.solve(np.full((8, 6), np.nan))
    assert ei.value.diagnostics is None


def test_degeneracies_are_degenerate_errors():
    """Code that caught Degenerate for these scenes before the library
    named their causes still does."""
    for cls in (trifocal.Planar, trifocal.Concurrent,
                trifocal.CoincidentCentres, trifocal.NoGoodSample):
        assert issubclass(cls, trifocal.Degenerate)
        assert not issubclass(cls, ValueError)
    with pytest.raises(trifocal.Degenerate):
        trifocal.solve(None, concurrent_lines(16))
