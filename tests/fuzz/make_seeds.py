#!/usr/bin/env python3
"""Writes the generated seeds of the fuzz corpus (run from anywhere):

  corpus/api/*.bin        programs for fuzz_api (encoding: fuzz_decode.h,
                          layout and operation numbers: fuzz_api.c)
  corpus/parse/exact_scene.txt  an exact (noise-free) synthetic scene as text

The scene is made here (no data files are copied): three cameras around a
box of points and 3D segments, each view seeing its own sub-segment.
Deterministic; the hand-written parse seeds sit beside these files.
"""
import math
import os
import random
import struct

HERE = os.path.dirname(os.path.abspath(__file__))

# Operation numbers of fuzz_api.c (enum order).
OP_POINT, OP_POINTS, OP_LINE, OP_LINES, OP_LINE_POINTS, OP_TEXT = range(6)
(OP_OPTION, OP_GET_OPTION, OP_SOLVE, OP_REFINE, OP_SET_CAMERAS,
 OP_SET_POINTS, OP_SET_LINES, OP_CLEAR, OP_NULLS) = range(6, 15)
(OP_FREE_CAMERAS, OP_TRANSFER_POINT, OP_TRANSFER_LINE, OP_TRANSFORM,
 OP_EPIPOLAR, OP_STRERROR) = range(15, 21)
OP_ROBUST, OP_WORKSPACE = 21, 22

# Selectors of fuzz_decode.h.
NAN, PINF, NINF, HUGE, NHUGE, DENORM, NDENORM, ZERO, NZERO, SAME, NEXT, \
    SMALLINT, RAW, BIG, DMAX, TINY = [bytes([0x80 | k]) for k in range(16)]

# Option keys of include/trifocal.h.
OPT_EQUATIONS, OPT_CAMERA_METHOD, OPT_LINE_REWEIGHT, OPT_TRI_ITERS, \
    OPT_MAX_ITERS, OPT_FTOL, OPT_PTOL, OPT_GTOL, OPT_DAMPING, OPT_LOSS, \
    OPT_LOSS_SCALE = range(1, 12)


def raw(v):
    return RAW + struct.pack("<d", v)


def pixel(v):
    """A value on the 1/16 grid in [-1024, 1024)."""
    code = int(round(v * 16)) + 16384
    assert 0 <= code < 0x8000
    return bytes([code >> 8, code & 255])


def header(mode=0, k=0):
    return bytes([mode, k & 255, k >> 8])


def mat_vec(P, X):
    return [sum(P[r][c] * X[c] for c in range(4)) for r in range(3)]


def rot(ax, ay):
    cx, sx, cy, sy = math.cos(ax), math.sin(ax), math.cos(ay), math.sin(ay)
    Rx = [[1, 0, 0], [0, cx, -sx], [0, sx, cx]]
    Ry = [[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]]
    return [[sum(Rx[i][k] * Ry[k][j] for k in range(3)) for j in range(3)]
            for i in range(3)]


def camera(ax, ay, t, f=833.0, c=300.0):
    R = rot(ax, ay)
    Rt = [R[r] + [t[r]] for r in range(3)]
    K = [[f, 0, c], [0, f, c], [0, 0, 1]]
    return [[sum(K[r][k] * Rt[k][col] for k in range(3)) for col in range(4)]
            for r in range(3)]


def project(P, X):
    x = mat_vec(P, X + [1.0])
    return [x[0] / x[2], x[1] / x[2]]


def scene(n_points, n_lines, seed):
    rng = random.Random(seed)
    cams = [camera(0, 0, [0, 0, 0]), camera(0.05, -0.12, [0.6, 0.05, 0.1]),
            camera(-0.04, 0.15, [-0.5, 0.1, 0.2])]

    def point():
        return [rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5),
                rng.uniform(4, 7)]

    pts = []
    for _ in range(n_points):
        X = point()
        pts.append(sum((project(P, X) for P in cams), []))
    segs = []
    for _ in range(n_lines):
        A, B = point(), point()
        row = []
        for P in cams:  # each view sees its own piece of the 3D segment
            s, t = rng.uniform(0, 0.3), rng.uniform(0.7, 1)
            for u in (s, t):
                row += project(P, [a + u * (b - a) for a, b in zip(A, B)])
        segs.append(row)
    return cams, pts, segs


def doubles(vals):
    return b"".join(raw(v) for v in vals)


def add_scene(pts, segs):
    out = bytes([OP_POINTS, len(pts)]) + doubles(sum(pts, []))
    if segs:
        out += bytes([OP_LINES, len(segs)]) + doubles(sum(segs, []))
    return out


def option(key, value_bytes):
    return bytes([OP_OPTION, key + 1]) + value_bytes


def using_handle_tensor(mode=1):
    """Free functions on the handle's tensor (mode 1) or linear one (2)."""
    h = doubles([1, 0, 3, 0, 1, -2, 0, 0, 1])
    return (bytes([OP_TRANSFER_POINT, mode]) + pixel(300) + pixel(310) +
            pixel(290) + pixel(305) +
            bytes([OP_TRANSFER_LINE, mode]) + doubles([0, 1, -300, 1, 0, -280])
            + bytes([OP_TRANSFORM, mode]) + h + h + h +
            bytes([OP_EPIPOLAR, mode]) + bytes([OP_FREE_CAMERAS, 1]))


def line_points(cams, rng):
    """One line given by 3..6 collinear points per view."""
    A = [rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(4, 6)]
    B = [rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(4, 6)]
    out = bytes([OP_LINE_POINTS])
    for P in cams:
        k = rng.randint(3, 6)
        xy = []
        for i in range(k):
            u = i / (k - 1)
            xy += project(P, [a + u * (b - a) for a, b in zip(A, B)])
        out += bytes([k]) + doubles(xy)
    return out


def text_op(text):
    data = text.encode()
    assert len(data) <= 255
    return bytes([OP_TEXT, len(data)]) + data


def api_seeds():
    cams, pts, segs = scene(9, 6, 1)
    full = header() + add_scene(pts, segs)
    solve_refine = bytes([OP_SOLVE, OP_REFINE])
    rng = random.Random(7)
    seeds = {
        "exact_scene": full + solve_refine + using_handle_tensor(1) +
        bytes([OP_SET_CAMERAS, 2, OP_SET_POINTS, 1, OP_SET_LINES, 1,
               OP_REFINE]) + using_handle_tensor(2) + bytes([OP_CLEAR]),
        "options": header() + option(OPT_EQUATIONS, bytes([0x80 | 11, 4])) +
        option(OPT_CAMERA_METHOD, bytes([0x80 | 11, 1])) +
        option(OPT_LOSS, bytes([0x80 | 11, 2])) +
        option(OPT_LINE_REWEIGHT, bytes([0x80 | 11, 2])) +
        option(OPT_DAMPING, TINY) + option(OPT_FTOL, ZERO) +
        option(OPT_MAX_ITERS, HUGE) + option(OPT_LOSS_SCALE, NAN) +
        bytes([OP_GET_OPTION, 5, OP_GET_OPTION, 0]) +
        add_scene(pts, segs) + solve_refine +
        option(OPT_CAMERA_METHOD, bytes([0x80 | 11, 2])) + solve_refine,
        "points_only": header() + add_scene(scene(8, 0, 2)[1], []) +
        solve_refine,
        "lines_only": header() + add_scene([], scene(0, 14, 3)[2]) +
        solve_refine,
        "line_points": header() + add_scene(pts[:6], []) +
        b"".join(line_points(cams, rng) for _ in range(3)) + solve_refine,
        "specials": header() + bytes([OP_POINT]) + NAN + PINF + NINF + HUGE +
        NHUGE + DENORM + bytes([OP_POINT]) + NDENORM + ZERO + NZERO + SAME +
        NEXT + BIG + bytes([OP_LINE]) + pixel(1) + pixel(2) + SAME * 2 +
        pixel(3) * 8 + bytes([OP_LINE]) + HUGE + ZERO + NEXT + ZERO +
        DMAX + ZERO + HUGE + pixel(1) + pixel(5) * 4 +
        bytes([OP_POINTS, 7]) + DENORM * 42 + bytes([OP_SOLVE]),
        "identical": header() + bytes([OP_POINTS, 8]) + pixel(100) * 48 +
        bytes([OP_SOLVE, OP_POINTS, 8]) + (pixel(10) + pixel(20)) * 24 +
        bytes([OP_SOLVE]),
        "nomem_one": header(2, 9) + add_scene(pts, segs) + solve_refine,
        "nomem_from": header(3, 14) + add_scene(pts, segs) + solve_refine,
        "nulls_text": header() + bytes([OP_NULLS]) +
        text_op("p 1 2 3 4 5 6\n# c\nl 0 0 1 1 2 2 3 4 5 5 6 7\n") +
        text_op("p 1 nan 3 4 5 6\n") + bytes([OP_STRERROR, 140]),
        "set_cameras": header() + add_scene(pts, segs) +
        bytes([OP_SET_CAMERAS, 0]) + doubles(sum(cams[0] + cams[1] + cams[2],
                                                 [])) +
        bytes([OP_REFINE, OP_SET_CAMERAS, 1]) + pixel(1) * 24 +
        bytes([OP_SET_POINTS, 2]) + pixel(3) * 36 + bytes([OP_SET_LINES, 0]),
        "robust": full + bytes([OP_ROBUST]) + doubles([2.0, 0.99]) +
        bytes([5]) + bytes([OP_ROBUST]) + NAN + doubles([0.5]) + bytes([1]) +
        bytes([OP_ROBUST]) + doubles([2.0, 1.0]) + bytes([1]),
        "workspace": header() + bytes([OP_WORKSPACE, 9, 6, 1]) +
        doubles(sum(pts, []) + sum(segs, [])) +
        bytes([OP_WORKSPACE, 7, 0, 3]) + doubles(sum(pts[:7], [])) +
        bytes([OP_WORKSPACE, 3, 3, 9]),
        "free_raw": header() + bytes([OP_FREE_CAMERAS, 0]) +
        doubles(sum(cams[0] + cams[1] + cams[2], [])) +
        bytes([OP_EPIPOLAR, 0]) + pixel(1) * 27 +
        bytes([OP_TRANSFER_POINT, 0]) + ZERO * 31,
    }
    return seeds


def fmt(vals):
    return " ".join(repr(v) for v in vals)


def parse_seed():
    _, pts, segs = scene(9, 6, 1)
    lines = ["# exact synthetic scene (make_seeds.py), 9 points, 6 lines"]
    lines += ["p " + fmt(p) for p in pts] + ["l " + fmt(s) for s in segs]
    return "\n".join(lines) + "\n"


def main():
    api_dir = os.path.join(HERE, "corpus", "api")
    os.makedirs(api_dir, exist_ok=True)
    for name, data in api_seeds().items():
        with open(os.path.join(api_dir, name + ".bin"), "wb") as f:
            f.write(data)
    with open(os.path.join(HERE, "corpus", "parse", "exact_scene.txt"),
              "w") as f:
        f.write(parse_seed())


if __name__ == "__main__":
    main()
