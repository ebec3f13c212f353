"""Synthetic triples: three cameras with a 50 mm lens on 36 mm film
(f = 50/36 * 600 px for 600 x 600 images) around a box of points and
segments about 5 units in front, measured with 0.5-1 px of noise.

A scene is a pure function of its seed, so a batch is shipped to the
workers as seeds, not data, and any worker regenerates any scene exactly.
"""

from __future__ import annotations

from typing import Tuple

import numpy as np
import numpy.typing as npt

from vgg_reader import Triple

FloatArray = npt.NDArray[np.float64]

IMAGE = 600.0                       #: width and height, pixels
FOCAL = 50.0 / 36.0 * IMAGE         #: 50 mm lens on 36 mm film, pixels
K = np.array([[FOCAL, 0.0, IMAGE / 2], [0.0, FOCAL, IMAGE / 2],
              [0.0, 0.0, 1.0]])
CENTRE = np.array([0.0, 0.0, 5.0])  #: the box's centre, camera 1 at 0
HALF = 0.9                          #: half the box's side: in every image


def _look_at(position: FloatArray) -> FloatArray:
    """K [R | -R c] of a camera at `position` looking at the box centre
    (y of the image down, as in pixel coordinates)."""
    z = CENTRE - position
    z /= np.linalg.norm(z)
    x = np.cross([0.0, 1.0, 0.0], z)
    x /= np.linalg.norm(x)
    R = np.vstack([x, np.cross(z, x), z])
    P: FloatArray = K @ np.hstack([R, (-R @ position)[:, None]])
    return P


def cameras(rng: np.random.Generator) -> FloatArray:
    """Camera 1 at the origin, 2 and 3 about a unit to its sides."""
    spots = [np.zeros(3)]
    for side in (-1.0, 1.0):
        spots.append(np.array([side, 0.0, 0.0]) * rng.uniform(0.6, 1.2)
                     + rng.normal(scale=0.15, size=3))
    return np.array([_look_at(c) for c in spots])


def _project(P: FloatArray, X: FloatArray) -> FloatArray:
    x = X @ P[:, :3].T + P[:, 3]
    return x[:, :2] / x[:, 2:]


def _measure(cams: FloatArray, X: FloatArray, rng: np.random.Generator,
             noise: float) -> FloatArray:
    """n x 6 noisy images of the 3D points X in the three views."""
    return np.hstack([_project(P, X) + rng.normal(scale=noise,
                                                  size=(len(X), 2))
                      for P in cams])


def scene(seed: int, points: Tuple[int, int] = (20, 60),
          lines: Tuple[int, int] = (5, 20)) -> Triple:
    """The triple of seed: a random count of points and segments in the
    given ranges, noise sigma drawn from [0.5, 1] px."""
    rng = np.random.default_rng(seed)
    cams = cameras(rng)
    noise = rng.uniform(0.5, 1.0)
    n = int(rng.integers(points[0], points[1] + 1))
    m = int(rng.integers(lines[0], lines[1] + 1))
    box = (CENTRE - HALF, CENTRE + HALF)
    X = rng.uniform(*box, size=(n, 3))
    A = rng.uniform(*box, size=(m, 3))
    d = rng.normal(size=(m, 3))
    B = A + 0.8 * d / np.linalg.norm(d, axis=1, keepdims=True)
    a, b = _measure(cams, A, rng, noise), _measure(cams, B, rng, noise)
    seg = np.hstack([np.hstack([a[:, 2 * v:2 * v + 2], b[:, 2 * v:2 * v + 2]])
                     for v in range(3)])
    return Triple("synthetic/%d" % seed, _measure(cams, X, rng, noise),
                  seg.reshape(m, 12), cams)
