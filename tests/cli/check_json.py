#!/usr/bin/env python3
"""check_json.py JSON N M [exact]: the output of 'tft solve' has every
required key, the right shapes for N points and M lines, P1 = [I | 0], a
unit-norm tensor, null residuals for absent features and "refinement": null;
with 'exact', residuals below 1e-6 px. Prints the problems, exits 1 if any."""
import json
import math
import sys

KEYS = ["input", "counts", "options", "tensor", "tensor_linear",
        "singular_values", "cameras", "epipoles", "fundamental", "points",
        "points_at_infinity", "lines", "residuals", "refinement"]


def numbers(v, n):
    return (isinstance(v, list) and len(v) == n and
            all(isinstance(x, (int, float)) and not isinstance(x, bool)
                for x in v))


def rows(v, n, cols):
    return isinstance(v, list) and len(v) == n and all(numbers(r, cols)
                                                       for r in v)


def check_shapes(d, n, m, err):
    for k in ("tensor", "tensor_linear", "singular_values"):
        if not numbers(d[k], 27):
            err.append(k + " is not 27 numbers")
    if not rows(d["cameras"], 3, 12):
        err.append("cameras is not 3 x 12")
    for k in ("e21", "e31"):
        if not numbers(d["epipoles"].get(k), 3):
            err.append("epipoles." + k + " is not 3 numbers")
    for k in ("F21", "F31"):
        if not numbers(d["fundamental"].get(k), 9):
            err.append("fundamental." + k + " is not 9 numbers")
    if not rows(d["points"], n, 3):
        err.append("points is not %d x 3" % n)
    if not rows(d["lines"], m, 6):
        err.append("lines is not %d x 6" % m)


def check_values(d, n, m, exact, err):
    if d["counts"] != {"points": n, "lines": m}:
        err.append("counts is %r" % d["counts"])
    if abs(math.sqrt(sum(x * x for x in d["tensor"])) - 1) > 1e-12:
        err.append("tensor is not unit norm")
    if d["cameras"][0] != [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0]:
        err.append("P1 is not [I | 0]")
    lin = d["residuals"].get("linear", {})
    for key, count in (("points_rms", n), ("lines_rms", m)):
        v = lin.get(key, "missing")
        if count == 0 and v is not None:
            err.append("residuals.linear.%s should be null" % key)
        if count and not isinstance(v, (int, float)):
            err.append("residuals.linear.%s is %r" % (key, v))
        if count and exact and isinstance(v, (int, float)) and v > 1e-6:
            err.append("residuals.linear.%s = %g on exact data" % (key, v))
    if d["refinement"] is not None:
        err.append("refinement should be null (not implemented)")
    for k in ("equations", "cameras", "line_reweight", "refine"):
        if k not in d["options"]:
            err.append("options." + k + " missing")


def main():
    n, m = int(sys.argv[2]), int(sys.argv[3])
    exact = len(sys.argv) > 4 and sys.argv[4] == "exact"
    with open(sys.argv[1]) as f:
        d = json.load(f)
    err = ["missing key " + k for k in KEYS if k not in d]
    if not err:
        check_shapes(d, n, m, err)
    if not err:
        check_values(d, n, m, exact, err)
    for e in err:
        print(e)
    return 1 if err else 0


if __name__ == "__main__":
    sys.exit(main())
