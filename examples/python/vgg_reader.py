"""Reader of the Oxford VGG multi-view sets (format: shared/data/README.md).

A set is a folder of per-view files <prefix>NNN.P (3x4 camera, row-major),
<prefix>NNN.corners (x y per row) and <prefix>NNN.lines (x0 y0 x1 y1 per
row; Model House has two more columns, ignored), and two match tables,
<prefix>nview-corners and <prefix>nview-lines: one row per 3D feature, one
column per view, each entry the 0-based row of that view's file or '*'.
The prefix is whatever precedes "NNN.P" ("house.", "bt.", or nothing).

Only what a three-view solve needs is read: the measurements of the
features matched in all three views of a triple, and the reference
cameras (to score the solved tensor). This is a reader of its own, written
for this example from the format description (the C programs in
examples/realdata read the same files in C).
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass
from typing import Dict, Iterator, List, Tuple

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]

_CAMERA = re.compile(r"^(?P<prefix>.*?)(?P<id>\d{3})\.P$")


@dataclass(frozen=True)
class Triple:
    """The correspondences of three views, ready for trifocal.solve."""

    name: str            #: "set/000-001-002"
    points: FloatArray   #: n x 6: x1 y1 x2 y2 x3 y3
    lines: FloatArray    #: m x 12: x0 y0 x1 y1 in views 1, 2, 3
    cameras: FloatArray  #: 3 x 3 x 4 reference cameras


def _table(path: str) -> List[List[str]]:
    with open(path) as f:
        return [row for row in (line.split() for line in f) if row]


def _numbers(path: str, cols: int) -> FloatArray:
    """The first `cols` columns of a numeric file."""
    rows = [[float(v) for v in row[:cols]] for row in _table(path)]
    return np.array(rows, dtype=np.float64).reshape(-1, cols)


def _matches(path: str) -> IntArray:
    """An nview table, '*' as -1."""
    rows = [[-1 if v == "*" else int(v) for v in row]
            for row in _table(path)]
    return np.array(rows, dtype=np.int64)


@dataclass(frozen=True)
class VggSet:
    """One set: per-view measurements and cameras, the match tables."""

    name: str
    cameras: List[FloatArray]
    corners: List[FloatArray]
    segments: List[FloatArray]
    point_matches: IntArray
    line_matches: IntArray
    first_id: int = 0    #: file id of view 0 (000 or 001)

    @property
    def views(self) -> int:
        return len(self.cameras)

    def triple(self, views: Tuple[int, int, int]) -> Triple:
        """The features matched in all three views (0-based indices)."""
        v = list(views)
        pm = self.point_matches[:, v]
        pm = pm[(pm >= 0).all(axis=1)]
        lm = self.line_matches[:, v]
        lm = lm[(lm >= 0).all(axis=1)]
        pts = np.hstack([self.corners[k][pm[:, j]] for j, k in enumerate(v)])
        seg = np.hstack([self.segments[k][lm[:, j]]
                         for j, k in enumerate(v)])
        label = "-".join("%03d" % (k + self.first_id) for k in v)
        return Triple("%s/%s" % (self.name, label),
                      pts.reshape(-1, 6), seg.reshape(-1, 12),
                      np.array([self.cameras[k] for k in v]))

    def consecutive(self) -> Iterator[Triple]:
        """Every triple of consecutive views: (0,1,2), (1,2,3), ..."""
        for v in range(self.views - 2):
            yield self.triple((v, v + 1, v + 2))


def read_set(folder: str) -> VggSet:
    """The set in folder (its name is the folder's)."""
    found: Dict[int, str] = {}
    prefix = None
    for f in sorted(os.listdir(folder)):
        m = _CAMERA.match(f)
        if m:
            found[int(m.group("id"))] = f
            prefix = m.group("prefix")
    if prefix is None:
        raise FileNotFoundError("no <prefix>NNN.P camera in " + folder)
    ids = sorted(found)
    if ids != list(range(ids[0], ids[0] + len(ids))) or len(ids) < 3:
        raise ValueError("%s: views %s are not 3 or more consecutive ids"
                         % (folder, ids))

    def at(name: str) -> str:
        return os.path.join(folder, prefix + name)

    cams = [_numbers(at("%03d.P" % i), 4).reshape(3, 4) for i in ids]
    corners = [_numbers(at("%03d.corners" % i), 2) for i in ids]
    segments = [_numbers(at("%03d.lines" % i), 4) for i in ids]
    pm, lm = _matches(at("nview-corners")), _matches(at("nview-lines"))
    for what, table, per_view in (("corners", pm, corners),
                                  ("lines", lm, segments)):
        if table.ndim != 2 or table.shape[1] != len(ids):
            raise ValueError("%s: nview-%s has %s columns for %d views"
                             % (folder, what, table.shape[1:], len(ids)))
        for k, rows in enumerate(per_view):
            if table[:, k].max() >= len(rows):
                raise ValueError("%s: nview-%s refers past the rows of "
                                 "view %d" % (folder, what, ids[k]))
    return VggSet(os.path.basename(os.path.normpath(folder)), cams, corners,
                  segments, pm, lm, first_id=ids[0])


def read_sets(data_dir: str) -> List[VggSet]:
    """Every set (sub-folder holding *.P files) of a data folder."""
    sets = []
    for name in sorted(os.listdir(data_dir)):
        path = os.path.join(data_dir, name)
        if os.path.isdir(path) and any(_CAMERA.match(f)
                                       for f in os.listdir(path)):
            sets.append(read_set(path))
    return sets
