#!/usr/bin/env python3
"""Solve the bundled demo scene (bindings/demo_scene.txt) with libtrifocal
and print the residuals.

    python demo.py [FILE] [--no-refine] [--hex]

--hex prints only the 27 tensor entries T[9i + 3j + k] = T_i^{jk}, one per
line, as float.hex() (the refined tensor; with --no-refine the tensor of the
linear pipeline, as `tft solve --no-refine` prints it).
"""

import argparse
import os
import sys
from typing import Optional

import trifocal

DEMO = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                    "demo_scene.txt")


def px(rms: Optional[float]) -> str:
    """An RMS in pixels; "none" for a kind of feature the file lacks."""
    return "none" if rms is None else "%.6f px" % rms


def main() -> int:
    ap = argparse.ArgumentParser(description="Solve a correspondence file "
                                             "(default: the demo scene).")
    ap.add_argument("file", nargs="?", default=DEMO)
    ap.add_argument("--no-refine", action="store_true",
                    help="stop after the linear pipeline")
    ap.add_argument("--hex", action="store_true",
                    help="print only the tensor, float.hex(), one per line")
    args = ap.parse_args()

    try:
        with trifocal.Problem() as p:
            p.add_file(args.file)
            n, m = p.counts()
            p.solve()
            if not args.no_refine:
                p.refine()
            r = p.result()
    except (OSError, trifocal.TrifocalError) as e:
        line = e.line if isinstance(e, trifocal.TrifocalError) else None
        where = ":%d" % line if line else ""
        print("demo: %s%s: %s" % (args.file, where, e), file=sys.stderr)
        return 1

    if args.hex:
        for t in r.tensor.ravel():
            print(float(t).hex())
        return 0
    print("scene: %s (%d points, %d lines)"
          % (os.path.normpath(args.file), n, m))
    for kind in ("linear", "refined"):
        res = r.residuals[kind]
        if res is not None:
            print("%-8s residuals: points %s, lines %s"
                  % (kind, px(res["points_rms"]), px(res["lines_rms"])))
    s = r.refinement
    if s is not None:
        print("refinement: %d iterations, cost %.6g -> %.6g px^2 (%s)"
              % (s["iterations"], s["initial_cost"], s["final_cost"],
                 s["termination"]))
    e21 = r.epipoles["e21"]
    print("epipole e21: (%.3f, %.3f, %.3f)" % tuple(e21))
    print("tensor T_3^{11} = %.9f" % r.tensor[2, 0, 0])
    return 0


if __name__ == "__main__":
    sys.exit(main())
