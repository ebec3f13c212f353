"""The scene families of the study, as lists of Case.

* "VGG triples": every consecutive triple of every VGG set (data.py).
* "VGG k points + lines" (k = 20, 40): k points drawn at random (seeded)
  with all the triple's lines: line-dominated real data.
* "VGG lines only": all lines of a triple, no points (triples with fewer
  than 13 lines are left out: 2 * lines + 4 * points >= 26 is needed).
* "synthetic line-heavy": 3-7 points + 20-40 lines at 1-5 px noise.
* "minimal ...": 7 points, 8 points, 13 lines, 3 points + 7 lines at
  0.5-2 px: the fewest correspondences the linear method accepts.

Synthetic scenes are the project's own (src/synth/scene.c: a 50 mm lens on
36 mm film, f = 50/36 * 600 px, 600 x 600 images, the scene about 5 units
in front; each view sees its own sub-segment of a 3D segment), written by
`tft demo --seed S --points N --lines M --noise SIGMA --dump -`, so the
study uses exactly the scenes the project's tests and demos use.
"""

from __future__ import annotations

import subprocess
from dataclasses import dataclass
from typing import Dict, List, Optional, Sequence

import numpy as np

from . import data


@dataclass
class Case:
    family: str
    name: str
    pts: np.ndarray   # (n, 6)
    segs: np.ndarray  # (m, 12)
    truth: Optional[np.ndarray] = None  # (3, 12) true cameras (synthetic)


def feasible(n: int, m: int) -> bool:
    """Enough correspondences for the linear method (DESIGN.md)."""
    return 2 * m + 4 * n >= 26


# ------------------------------------------------------------------ real --

def vgg_cases(triples: Sequence[data.Triple], seeds: Sequence[int],
              sizes: Sequence[int] = (20, 40), lines_only: bool = True,
              full: bool = True) -> List[Case]:
    """The real-data families from the given triples."""
    out = []
    for t in triples:
        if full:
            out.append(Case("VGG triples", t.name, t.pts, t.segs))
    for k in sizes:
        for t in triples:
            if len(t.pts) < k:
                continue
            for s in seeds:
                rng = np.random.default_rng([k, s])
                idx = np.sort(rng.choice(len(t.pts), size=k, replace=False))
                out.append(Case("VGG %d points + lines" % k,
                                "%s, seed %d" % (t.name, s), t.pts[idx], t.segs))
    if lines_only:
        for t in triples:
            if feasible(0, len(t.segs)):
                out.append(Case("VGG lines only", t.name,
                                np.zeros((0, 6)), t.segs))
    return out


# ------------------------------------------------------------- synthetic --

def demo_scene(tft: str, seed: int, n: int, m: int, noise: float):
    """(pts, segs, true cameras (3, 12)) of `tft demo` scene: seeded, with
    N(0, noise^2) noise on every image coordinate."""
    out = subprocess.run([tft, "demo", "--seed", str(seed), "--points", str(n),
                          "--lines", str(m), "--noise", repr(noise),
                          "--dump", "-"], capture_output=True, text=True,
                         check=True).stdout
    rows: Dict[str, list] = {"p": [], "l": []}
    cams = []
    for line in out.splitlines():
        f = line.split()
        if f and f[0] in rows:
            rows[f[0]].append([float(x) for x in f[1:]])
        elif line.startswith("# true camera"):
            cams.append([float(x) for x in line.split(":", 1)[1].split()])
    return (np.array(rows["p"]).reshape(-1, 6),
            np.array(rows["l"]).reshape(-1, 12), np.array(cams).reshape(3, 12))


def synthetic_cases(tft: str, points: Sequence[int], lines: Sequence[int],
                    noises: Sequence[float], seeds: Sequence[int]) -> List[Case]:
    """Line-heavy synthetic scenes: every (points, lines, noise, seed)."""
    out = []
    for n in points:
        for m in lines:
            for sigma in noises:
                for s in seeds:
                    seed = 1000 * s + 100 * n + m  # distinct scenes per config
                    pts, segs, P = demo_scene(tft, seed, n, m, sigma)
                    out.append(Case("synthetic line-heavy",
                                    "%d points + %d lines, %g px, seed %d"
                                    % (n, m, sigma, seed), pts, segs, P))
    return out


#: (family, points, lines) of the minimal-count scenes
MINIMAL = [("minimal: 7 points", 7, 0), ("minimal: 8 points", 8, 0),
           ("minimal: 13 lines", 0, 13), ("minimal: 3 points + 7 lines", 3, 7)]


def minimal_cases(tft: str, noises: Sequence[float],
                  seeds: Sequence[int]) -> List[Case]:
    out = []
    for family, n, m in MINIMAL:
        for sigma in noises:
            for s in seeds:
                seed = 50000 + 1000 * s + 10 * n + m
                pts, segs, P = demo_scene(tft, seed, n, m, sigma)
                out.append(Case(family, "%g px, seed %d" % (sigma, seed),
                                pts, segs, P))
    return out
