#!/usr/bin/env python3
"""compare_vector.py OUT.json EXPECTED.json: 'tft solve' output against a
conformance vector (see the vectors' README): tensors, epipoles and
fundamental matrices up to scale and sign, linear residuals relative."""
import json
import math
import sys

TOL = 1e-8      # unit-norm quantities, up to sign
RES_TOL = 1e-5  # residuals, relative


def unit(v):
    s = math.sqrt(sum(x * x for x in v))
    return [x / s for x in v]


def distance_up_to_sign(a, b):
    a, b = unit(a), unit(b)
    plus = max(abs(x - y) for x, y in zip(a, b))
    minus = max(abs(x + y) for x, y in zip(a, b))
    return min(plus, minus)


def main():
    with open(sys.argv[1]) as f:
        got = json.load(f)
    with open(sys.argv[2]) as f:
        want = json.load(f)
    pairs = [("tensor", got["tensor"], want["tensor"]),
             ("tensor_linear", got["tensor_linear"], want["tensor_linear"])]
    for k in ("e21", "e31"):
        pairs.append((k, got["epipoles"][k], want["epipoles"][k]))
    for k in ("F21", "F31"):
        pairs.append((k, got["fundamental"][k], want["fundamental"][k]))
    bad = 0
    for name, a, b in pairs:
        d = distance_up_to_sign(a, b)
        if d > TOL:
            print("%s differs by %.3g" % (name, d))
            bad = 1
    for k in ("points_rms", "lines_rms"):
        a = got["residuals"]["linear"][k]
        b = want["residuals_linear"][k]
        if (a is None) != (b is None):
            print("%s: %r, expected %r" % (k, a, b))
            bad = 1
        elif b is not None and abs(a - b) > max(RES_TOL * b, 1e-9):
            print("%s: %.12g, expected %.12g" % (k, a, b))
            bad = 1
    return bad


if __name__ == "__main__":
    sys.exit(main())
