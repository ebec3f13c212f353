"""The free functions agree with the handle's results."""

from __future__ import annotations

import numpy as np
import pytest

import trifocal


@pytest.fixture(scope="module")
def solved(demo_scene):
    return trifocal.solve(*demo_scene), demo_scene


def test_tensor_from_cameras(solved):
    r, _ = solved
    T = trifocal.tensor_from_cameras(*r.cameras)
    assert T.shape == (3, 3, 3)
    np.testing.assert_allclose(T, r.tensor, atol=1e-13)
    T2 = trifocal.tensor_from_cameras(*[P.ravel() for P in r.cameras])
    np.testing.assert_array_equal(T, T2)


def test_epipoles_and_fundamental_from_tensor(solved):
    r, _ = solved
    e21, e31 = trifocal.epipoles_from_tensor(r.tensor)
    np.testing.assert_allclose(e21, r.epipoles["e21"], rtol=1e-8)
    np.testing.assert_allclose(e31, r.epipoles["e31"], rtol=1e-8)
    F21, F31 = trifocal.fundamental_from_tensor(r.tensor.ravel())
    assert F21.shape == F31.shape == (3, 3)
    np.testing.assert_allclose(F21, r.fundamental["F21"], atol=1e-9)
    np.testing.assert_allclose(F31, r.fundamental["F31"], atol=1e-9)


def test_transfer(solved):
    r, (pts, segs) = solved
    for row in pts[:5]:
        x3 = trifocal.transfer_point(r.tensor, row[0:2], row[2:4])
        assert x3.shape == (2,)
        assert np.linalg.norm(x3 - row[4:6]) < 5.0
    s = segs[0]
    l2 = np.cross([*s[4:6], 1], [*s[6:8], 1])
    l3 = np.cross([*s[8:10], 1], [*s[10:12], 1])
    l1 = trifocal.transfer_line(r.tensor, l2, l3)
    assert abs(np.linalg.norm(l1) - 1) < 1e-12
    for x in (s[0:2], s[2:4]):
        assert abs(l1 @ [*x, 1]) / np.hypot(*l1[:2]) < 5.0


def test_tensor_transform(solved):
    r, _ = solved
    I = np.eye(3)
    np.testing.assert_allclose(trifocal.tensor_transform(r.tensor, I, I, I),
                               r.tensor, atol=1e-15)
    H = np.array([[2.0, 0, 5], [0, 2.0, -3], [0, 0, 1]])
    T2 = trifocal.tensor_transform(r.tensor, H, H.ravel(), I)
    back = trifocal.tensor_transform(T2, np.linalg.inv(H), np.linalg.inv(H),
                                     I)
    np.testing.assert_allclose(back, r.tensor, atol=1e-12)
