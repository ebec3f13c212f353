"""The work of one task: solve triples with trifocal and make table rows.

This module is what the workers import (the driver uploads it to them with
its two data modules): it needs only numpy and the trifocal wheel. A row
holds the counts, the linear and refined residuals, the refinement's
figures, the 27 tensor entries and the tensor's distance from the
reference cameras' tensor; a triple the library refuses gives a row with
its error and NaNs, so one bad triple does not stop a batch.
"""

from __future__ import annotations

import math
import os
import platform
import time
from typing import Any, Dict, List, Sequence

# one BLAS thread per worker process: the 27 x 27 problems gain nothing
# from more, and several workers share the cores (read when the library
# loads, so before importing trifocal)
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402
import numpy.typing as npt  # noqa: E402
import trifocal  # noqa: E402

from synthetic_scenes import scene  # noqa: E402
from vgg_reader import Triple  # noqa: E402

Row = Dict[str, Any]
FloatArray = npt.NDArray[np.float64]

#: the columns compared between two runs (everything but timing and place)
RESULT_COLUMNS = (
    ["points", "lines", "linear_points_rms", "linear_lines_rms",
     "refined_points_rms", "refined_lines_rms", "iterations", "termination",
     "tensor_error", "error"] + ["T%d" % k for k in range(27)])
COLUMNS = ["triple"] + RESULT_COLUMNS + ["seconds", "worker"]


def _normalising(xy: FloatArray) -> FloatArray:
    """The similarity taking an image's points to centroid 0 and mean
    distance sqrt(2) (Hartley's normalisation): the frame in which two
    tensors of the same views are compared."""
    c = xy.mean(axis=0)
    s = math.sqrt(2.0) / max(float(np.linalg.norm(xy - c, axis=1).mean()),
                             1e-300)
    return np.array([[s, 0.0, -s * c[0]], [0.0, s, -s * c[1]],
                     [0.0, 0.0, 1.0]])


def tensor_error(t: Triple, T: FloatArray) -> float:
    """Largest entry of |T - T_ref| (sign aligned), both unit tensors in
    each view's normalised frame, T_ref the reference cameras' tensor."""
    views = [np.vstack([t.points[:, 2 * v:2 * v + 2],
                        t.lines[:, 4 * v:4 * v + 2],
                        t.lines[:, 4 * v + 2:4 * v + 4]]) for v in range(3)]
    H = [_normalising(x) for x in views]
    a = trifocal.tensor_transform(T, *H)
    b = trifocal.tensor_transform(trifocal.tensor_from_cameras(*t.cameras),
                                  *H)
    return float(min(np.abs(a - b).max(), np.abs(a + b).max()))


def warm_up() -> str:
    """Run on every worker when the client connects: importing this
    module there has loaded the library; says which one."""
    return trifocal.library_path


def solve_one(t: Triple, options: Dict[str, Any]) -> Row:
    """The row of one triple, solved with trifocal.solve(**options)."""
    row: Row = {k: math.nan for k in COLUMNS}
    row.update(triple=t.name, points=len(t.points), lines=len(t.lines),
               error="", termination="",
               worker="%s:%d" % (platform.node(), os.getpid()))
    start = time.perf_counter()
    try:
        r = trifocal.solve(t.points, t.lines, **options)
    except trifocal.TrifocalError as e:
        row.update(error="%s: %s" % (type(e).__name__, e.message),
                   seconds=time.perf_counter() - start)
        return row
    row["seconds"] = time.perf_counter() - start
    for kind, rms in (("linear", r.residuals["linear"]),
                      ("refined", r.residuals["refined"])):
        if rms is not None:                 # None: absent kind -> NaN
            for feature, value in (("points", rms["points_rms"]),
                                   ("lines", rms["lines_rms"])):
                if value is not None:
                    row["%s_%s_rms" % (kind, feature)] = value
    if r.refinement is not None:
        row.update(iterations=r.refinement["iterations"],
                   termination=r.refinement["termination"])
    row.update(("T%d" % k, float(v)) for k, v in enumerate(r.tensor.ravel()))
    row["tensor_error"] = tensor_error(t, r.tensor)
    return row


def solve_triples(triples: Sequence[Triple],
                  options: Dict[str, Any]) -> List[Row]:
    """A task: the rows of several triples."""
    return [solve_one(t, options) for t in triples]


def solve_seeds(seeds: Sequence[int], options: Dict[str, Any]) -> List[Row]:
    """A task of the synthetic batch: the scenes are made here, on the
    worker, from their seeds (nothing but integers is shipped)."""
    return [solve_one(scene(s), options) for s in seeds]
