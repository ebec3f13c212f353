"""Shared fixtures: the bundled demo scene, the C CLI (TFT_CLI), the
conformance vectors (TFT_VECTORS_DIR), seeded synthetic scenes (general,
with wrong matches, degenerate), and a counting allocator.

Environment:
  TRIFOCAL_LIBRARY  the library under test (else the package's own lookup)
  TFT_CLI           the built `tft` program; the tests that compare with the
                    C results are skipped (saying so) without it
  TFT_VECTORS_DIR   the conformance vectors folder (*.txt); skipped without
  TFT_INCLUDE_DIR   include/ holding trifocal.h (default: ../../include)
"""

from __future__ import annotations

import ctypes
import json
import os
import subprocess

import numpy as np
import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
PKG_ROOT = os.path.dirname(HERE)
BINDINGS = os.path.dirname(PKG_ROOT)
DEMO_SCENE = os.path.join(BINDINGS, "demo_scene.txt")
INCLUDE_DIR = os.environ.get("TFT_INCLUDE_DIR",
                             os.path.join(BINDINGS, "..", "include"))


def read_scene(path):
    """(points n x 6, lines m x 12) of a correspondence file, parsed in
    Python (independently of the library's parser)."""
    pts, segs = [], []
    with open(path) as f:
        for raw in f:
            line = raw.split("#", 1)[0].split()
            if not line:
                continue
            vals = [float(v) for v in line[1:]]
            (pts if line[0] == "p" else segs).append(vals)
    return (np.array(pts).reshape(-1, 6), np.array(segs).reshape(-1, 12))


def make_scene(n, m, seed=3, noise=0.5):
    """n points and m segments seen by three cameras, seeded (pixels)."""
    rng = np.random.default_rng(seed)
    K = np.array([[700.0, 0, 320], [0, 700.0, 240], [0, 0, 1]])
    cams = []
    for v in range(3):
        a = rng.normal(scale=0.1, size=3) if v else np.zeros(3)
        ax = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
        U, _, Vt = np.linalg.svd(np.eye(3) + ax)
        t = rng.normal(scale=0.5, size=3) if v else np.zeros(3)
        cams.append(K @ np.hstack([U @ Vt, t[:, None]]))

    def project(X):
        out = []
        for P in cams:
            x = (P @ np.vstack([X.T, np.ones(len(X))])).T
            out.append(x[:, :2] / x[:, 2:] +
                       rng.normal(scale=noise, size=(len(X), 2)))
        return out

    X = rng.uniform([-2, -2, 4], [2, 2, 8], size=(n, 3))
    pts = np.hstack(project(X)) if n else np.empty((0, 6))
    A = rng.uniform([-2, -2, 4], [2, 2, 8], size=(m, 3))
    B = A + rng.normal(scale=1.5, size=(m, 3))
    pa, pb = project(A), project(B)
    segs = (np.hstack([np.hstack([pa[v], pb[v]]) for v in range(3)])
            if m else np.empty((0, 12)))
    return pts, segs, np.array(cams)


def project(cams, X, rng=None, noise=0.0):
    """n x 6 images of the 3D points X (n x 3) by the three cameras."""
    out = []
    for P in cams:
        x = (P @ np.vstack([X.T, np.ones(len(X))])).T
        q = x[:, :2] / x[:, 2:]
        if noise:
            q = q + rng.normal(scale=noise, size=q.shape)
        out.append(q)
    return np.hstack(out)


def segments(cams, A, B):
    """m x 12 images of the 3D segments A-B (m x 3 each)."""
    pa, pb = project(cams, A), project(cams, B)
    return np.hstack([np.hstack([pa[:, 2 * v:2 * v + 2],
                                 pb[:, 2 * v:2 * v + 2]]) for v in range(3)])


def wrong_matches(pts, segs, n_bad, m_bad, seed=1):
    """Copies of pts and segs in which n_bad points and m_bad lines have
    their view-3 measurement taken from another correspondence (a cyclic
    shift among them: wrong matches), and the inlier masks of the truth."""
    rng = np.random.default_rng(seed)
    pts, segs = pts.copy(), segs.copy()
    ip = rng.choice(len(pts), n_bad, replace=False)
    il = rng.choice(len(segs), m_bad, replace=False)
    pts[ip, 4:6] = pts[np.roll(ip, 1), 4:6]
    segs[il, 8:12] = segs[np.roll(il, 1), 8:12]
    good_p = np.ones(len(pts), bool)
    good_l = np.ones(len(segs), bool)
    good_p[ip] = False
    good_l[il] = False
    return pts, segs, good_p, good_l


def planar_points(n, seed=1):
    """n exact point correspondences of 3D points on one tilted plane."""
    _, _, cams = make_scene(0, 0)
    rng = np.random.default_rng(seed)
    xy = rng.uniform(-2, 2, size=(n, 2))
    X = np.column_stack([xy, 6 + 0.3 * xy[:, 0] - 0.2 * xy[:, 1]])
    return project(cams, X)


def concurrent_lines(m, seed=1):
    """m exact line correspondences of 3D lines through one point."""
    _, _, cams = make_scene(0, 0)
    rng = np.random.default_rng(seed)
    X0 = np.array([0.2, -0.1, 6.0])
    D = rng.normal(size=(m, 3))
    return segments(cams, X0 + D * rng.uniform(0.5, 1, (m, 1)),
                    X0 - D * rng.uniform(0.5, 1, (m, 1)))


def coincident_centres_points(n, seed=1):
    """n exact point correspondences where camera 2 has camera 1's centre
    (it is camera 1 turned by 4.6 degrees)."""
    _, _, cams = make_scene(0, 0)
    K = np.array([[700.0, 0, 320], [0, 700.0, 240], [0, 0, 1]])
    c, s = np.cos(0.08), np.sin(0.08)
    R = np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    cams[1] = K @ R @ np.linalg.inv(K) @ cams[0]
    rng = np.random.default_rng(seed)
    return project(cams, rng.uniform([-2, -2, 4], [2, 2, 8], size=(n, 3)))


def write_scene(path, pts, segs):
    with open(path, "w") as f:
        for r in pts:
            f.write("p " + " ".join(repr(float(v)) for v in r) + "\n")
        for r in segs:
            f.write("l " + " ".join(repr(float(v)) for v in r) + "\n")


@pytest.fixture(scope="session")
def demo_path():
    if not os.path.isfile(DEMO_SCENE):
        pytest.skip("bundled demo scene %s not found" % DEMO_SCENE)
    return DEMO_SCENE


@pytest.fixture(scope="session")
def demo_scene(demo_path):
    return read_scene(demo_path)


def _cli_exe():
    exe = os.environ.get("TFT_CLI")
    if not exe:
        pytest.skip("TFT_CLI is not set: set it to the built tft program "
                    "(BUILD/src/cli/tft) to compare with the C results")
    if not os.access(exe, os.X_OK):
        pytest.skip("TFT_CLI=%s is not an executable" % exe)
    return exe


@pytest.fixture(scope="session")
def cli_robust():
    """A function running `tft solve --ransac [args] FILE` (refined unless
    args hold --no-refine) and returning its JSON."""
    exe = _cli_exe()

    def run(path, *args):
        out = subprocess.run([exe, "solve", "--ransac", *args, path],
                             check=True, capture_output=True, text=True)
        return json.loads(out.stdout, parse_float=float)
    return run


@pytest.fixture(scope="session")
def cli():
    """A function running `tft solve --no-refine [args] FILE` and returning
    its JSON (numbers parsed by float(): exact for %.17g)."""
    exe = _cli_exe()

    def run(path, *args):
        out = subprocess.run([exe, "solve", "--no-refine", *args, path],
                             check=True, capture_output=True, text=True)
        return json.loads(out.stdout, parse_float=float)
    return run


def vector_files():
    d = os.environ.get("TFT_VECTORS_DIR")
    if not d or not os.path.isdir(d):
        return []
    return sorted(os.path.join(d, f) for f in os.listdir(d)
                  if f.endswith(".txt"))


@pytest.fixture(scope="session")
def scene30():
    return make_scene(30, 10)


class CountingAllocator:
    """A realloc-style allocator over libc that counts live blocks and can
    be told to fail: the (fail_after + 1)-th allocation returns NULL. A
    free or realloc of a block it does not hold (a double free by the
    library) is recorded in bad_frees and not passed to libc, so the test
    fails instead of the process aborting."""

    def __init__(self, fail_after=None):
        libc = ctypes.CDLL(None)
        self.realloc = libc.realloc
        self.realloc.restype = ctypes.c_void_p
        self.realloc.argtypes = [ctypes.c_void_p, ctypes.c_size_t]
        self.free = libc.free
        self.free.restype = None
        self.free.argtypes = [ctypes.c_void_p]
        self.live = {}
        self.bad_frees = []
        self.allocations = 0
        self.fail_after = fail_after

    def __call__(self, ptr, old, new):
        if ptr and ptr not in self.live:
            self.bad_frees.append((ptr, old, new))
            return None
        if new == 0:
            if ptr:
                self.live.pop(ptr, None)
                self.free(ptr)
            return None
        if self.fail_after is not None and self.allocations >= self.fail_after:
            return None
        q = self.realloc(ptr, new)
        if q:
            self.allocations += 1
            if ptr:
                self.live.pop(ptr, None)
            self.live[q] = new
        return q


@pytest.fixture
def counting_allocator():
    return CountingAllocator


def pytest_report_header(config):
    import trifocal
    return ["trifocal %s, library %s (%s)" % (
        trifocal.__version__, trifocal.library_path,
        trifocal.library_version()),
        "package %s" % os.path.dirname(trifocal.__file__),
        "TFT_CLI=%s TFT_VECTORS_DIR=%s" % (os.environ.get("TFT_CLI"),
                                           os.environ.get("TFT_VECTORS_DIR"))]
