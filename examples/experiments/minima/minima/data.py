"""The Oxford VGG multi-view sets (../shared/data; its README gives the
formats): consecutive view triples as point and segment correspondences.

Data: Visual Geometry Group, University of Oxford, "VGG Multiview Dataset",
http://www.robots.ox.ac.uk/~vgg/data/data-mview.html.  The project does not
copy them (redistribution terms unknown): they are read from the folder
given on the command line or in TFT_DATA_DIR.

Facts used (from the data README): file names are <prefix>NNN.corners
("x y" per line, the 0-based line number is the corner id) and
<prefix>NNN.lines ("x0 y0 x1 y1", Model House has two more columns to
ignore); <prefix>nview-corners / nview-lines have one row per 3D feature and
one column per view in file-id order, holding 0-based row indices into that
view's file, '*' where the feature is not seen.
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass
from typing import List

import numpy as np

#: set folder -> file name prefix
SETS = {"model_house": "house.", "corridor": "bt.",
        "merton_college_1": "", "merton_college_2": "",
        "merton_college_3": ""}


@dataclass
class Triple:
    """The points and lines matched in all three views of one triple."""

    set_name: str
    views: List[str]     # file ids, e.g. ["000", "001", "002"]
    pts: np.ndarray      # (n, 6) pixels
    segs: np.ndarray     # (m, 12) pixels

    @property
    def name(self) -> str:
        return "%s %s" % (self.set_name, "-".join(self.views))


def _table(path: str) -> np.ndarray:
    """An nview table as ints, -1 for '*'."""
    with open(path) as f:
        rows = [[-1 if t == "*" else int(t) for t in line.split()]
                for line in f if line.strip()]
    return np.array(rows, dtype=int)


def _numbers(path: str, cols: int) -> np.ndarray:
    with open(path) as f:
        return np.array([[float(t) for t in line.split()[:cols]]
                         for line in f if line.strip()])


def view_ids(folder: str, prefix: str) -> List[str]:
    """File ids of a set, in order."""
    pat = re.compile(re.escape(prefix) + r"(\d{3})\.corners$")
    return sorted(m.group(1) for m in map(pat.match, os.listdir(folder)) if m)


def load_set(data_dir: str, set_name: str) -> List[Triple]:
    """Every consecutive triple of a set."""
    folder = os.path.join(data_dir, set_name)
    prefix = SETS[set_name]
    ids = view_ids(folder, prefix)
    corners = [_numbers(os.path.join(folder, prefix + v + ".corners"), 2)
               for v in ids]
    lines = [_numbers(os.path.join(folder, prefix + v + ".lines"), 4)
             for v in ids]
    pt_tab = _table(os.path.join(folder, prefix + "nview-corners"))
    ln_tab = _table(os.path.join(folder, prefix + "nview-lines"))
    out = []
    for k in range(len(ids) - 2):
        cols = [k, k + 1, k + 2]
        pr = pt_tab[np.all(pt_tab[:, cols] >= 0, axis=1)][:, cols]
        lr = ln_tab[np.all(ln_tab[:, cols] >= 0, axis=1)][:, cols]
        pts = np.hstack([corners[c][pr[:, i]] for i, c in enumerate(cols)])
        segs = np.hstack([lines[c][lr[:, i]] for i, c in enumerate(cols)])
        out.append(Triple(set_name, ids[k:k + 3], pts.reshape(-1, 6),
                          segs.reshape(-1, 12)))
    return out


def load_all(data_dir: str) -> List[Triple]:
    """Every consecutive triple of every set present that has both points
    and lines in all three views."""
    out = []
    for name in SETS:
        if os.path.isdir(os.path.join(data_dir, name)):
            out += [t for t in load_set(data_dir, name)
                    if len(t.pts) and len(t.segs)]
    return out
