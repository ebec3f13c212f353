#!/usr/bin/env python3
"""check_json.py JSON N M [exact] [norefine] [covariance]: the output of
'tft solve' has
every required key, the right shapes for N points and M lines, P1 = [I | 0],
a unit-norm tensor equal to the tensor of the cameras (eq. 3), null
residuals for absent features, and either (default) a refinement whose
summary is complete, whose final cost is the refined residuals' sum of
squares and not above the linear one, or (norefine) "refinement": null and
no refined residuals. With 'exact', residuals below 1e-6 px. With
'covariance' (and whenever the member is there) "covariance" holds sigma
and its estimate (numbers or null), symmetric matrices with non-negative
diagonals or null: the tensor's 27 x 27 with the tensor in its null space,
e21 and e31 2 x 2, the cameras' 24 x 24 with P2 and P3 in its null space,
and one 3 x 3 per point. Prints the problems, exits 1 if any."""
import json
import math
import sys

KEYS = ["input", "counts", "options", "tensor", "tensor_linear",
        "singular_values", "cameras", "epipoles", "fundamental", "points",
        "points_at_infinity", "lines", "residuals", "refinement"]
SUMMARY = ["iterations", "successful_steps", "unsuccessful_steps",
           "initial_cost", "final_cost", "termination", "cost_evaluations",
           "jacobian_evaluations"]
TERMINATIONS = ("convergence", "no_convergence", "failure")


def is_number(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def numbers(v, n):
    return isinstance(v, list) and len(v) == n and all(map(is_number, v))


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


def tensor_of_cameras(P):
    """Eq. (3) for P1 = [I | 0], unit norm, sign of the reported tensor."""
    P2, P3 = P[1], P[2]
    T = [P2[4 * j + i] * P3[4 * k + 3] - P2[4 * j + 3] * P3[4 * k + i]
         for i in range(3) for j in range(3) for k in range(3)]
    s = math.sqrt(sum(x * x for x in T))
    return [x / s for x in T]


def check_rms(d, kind, n, m, exact, err):
    res = d["residuals"].get(kind, {})
    for key, count in (("points_rms", n), ("lines_rms", m)):
        v = res.get(key, "missing")
        if count == 0 and v is not None:
            err.append("residuals.%s.%s should be null" % (kind, key))
        if count and not is_number(v):
            err.append("residuals.%s.%s is %r" % (kind, key, v))
        if count and exact and is_number(v) and v > 1e-6:
            err.append("residuals.%s.%s = %g on exact data" % (kind, key, v))


def rms_cost(d, kind, n, m):
    """3 n points_rms^2 + 6 m lines_rms^2: the sum of squared residuals."""
    res = d["residuals"][kind]
    return (3 * n * (res["points_rms"] or 0) ** 2 +
            6 * m * (res["lines_rms"] or 0) ** 2)


def check_refinement(d, n, m, err):
    s = d["refinement"]
    if not isinstance(s, dict):
        err.append("refinement is %r, expected an object" % (s,))
        return
    for k in SUMMARY:
        if k not in s:
            err.append("refinement.%s missing" % k)
    if err:
        return
    if s["termination"] not in TERMINATIONS:
        err.append("refinement.termination is %r" % s["termination"])
    if s["iterations"] != s["successful_steps"] + s["unsuccessful_steps"]:
        err.append("iterations != successful + unsuccessful steps")
    if not s["final_cost"] <= s["initial_cost"]:
        err.append("final cost %g above initial %g" % (s["final_cost"],
                                                      s["initial_cost"]))
    if "robust" in d:  # the residual summaries cover the inliers
        n, m = d["robust"]["inlier_points"], d["robust"]["inlier_lines"]
        if len(d.get("inliers", [])) != len(d["points"]) + len(d["lines"]):
            err.append("inliers has the wrong length")
    lin, ref = rms_cost(d, "linear", n, m), rms_cost(d, "refined", n, m)
    if not ref <= lin * (1 + 1e-12) + 1e-20:
        err.append("refined residuals (%g px^2) above linear (%g)" %
                   (ref, lin))
    if d["options"].get("loss") == "none" and \
            abs(ref - s["final_cost"]) > 1e-9 * max(ref, 1e-12):
        err.append("final_cost %g is not the refined residuals' %g" %
                   (s["final_cost"], ref))


def check_values(d, n, m, exact, refined, err):
    if d["counts"] != {"points": n, "lines": m}:
        err.append("counts is %r" % d["counts"])
    if abs(math.sqrt(sum(x * x for x in d["tensor"])) - 1) > 1e-12:
        err.append("tensor is not unit norm")
    if d["cameras"][0] != [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0]:
        err.append("P1 is not [I | 0]")
    Tc = tensor_of_cameras(d["cameras"])
    if max(abs(a - b) for a, b in zip(Tc, d["tensor"])) > 1e-9:
        err.append("tensor is not the tensor of the cameras")
    check_rms(d, "linear", n, m, exact, err)
    for k in ("equations_per_point", "camera_method", "line_reweight", "refine",
              "max_iterations", "loss", "loss_scale"):
        if k not in d["options"]:
            err.append("options." + k + " missing")
    if d["options"].get("refine") is not refined:
        err.append("options.refine is %r" % d["options"].get("refine"))
    if not refined:
        if d["refinement"] is not None:
            err.append("refinement should be null with --no-refine")
        if "refined" in d["residuals"]:
            err.append("residuals.refined present with --no-refine")
        return
    if "refined" not in d["residuals"]:
        err.append("residuals.refined missing")
        return
    check_rms(d, "refined", n, m, exact, err)
    if not err:
        check_refinement(d, n, m, err)


def symmetric(v, k):
    """k x k rows, symmetric, diagonal >= 0."""
    if not rows(v, k, k):
        return False
    big = max(abs(x) for r in v for x in r) or 1.0
    return all(abs(v[a][b] - v[b][a]) <= 1e-12 * big and v[a][a] >= 0
               for a in range(k) for b in range(k))


def null_direction(C, x, err, what):
    """|C x| small against |C| |x|."""
    big = max(abs(y) for r in C for y in r)
    Cx = [sum(a * b for a, b in zip(r, x)) for r in C]
    if max(abs(y) for y in Cx) > 1e-9 * big * max(abs(y) for y in x):
        err.append("covariance: %s is not in the null space" % what)


def check_covariance(d, n, err):
    c = d.get("covariance")
    if not isinstance(c, dict):
        err.append("covariance is %r" % (c,))
        return
    for k in ("sigma", "sigma_estimated"):
        if c.get(k) is not None and not (is_number(c[k]) and c[k] >= 0):
            err.append("covariance.%s is %r" % (k, c.get(k)))
    shapes = [("tensor", c.get("tensor"), 27), ("cameras", c.get("cameras"),
                                                24)]
    shapes += [("epipoles." + e, c.get("epipoles", {}).get(e, "missing"), 2)
               for e in ("e21", "e31")]
    shapes += [("points[%d]" % i, p, 3)
               for i, p in enumerate(c.get("points", []))]
    if len(c.get("points", [])) != n:
        err.append("covariance.points is not %d entries" % n)
    for what, v, k in shapes:
        if v is not None and not symmetric(v, k):
            err.append("covariance.%s is not a symmetric %d x %d" % (what, k,
                                                                    k))
    if err or c["tensor"] is None:
        return
    null_direction(c["tensor"], d["tensor"], err, "the tensor")
    for v in (1, 2):
        x = [0.0] * 24
        x[12 * (v - 1):12 * v] = d["cameras"][v]
        null_direction(c["cameras"], x, err, "P%d" % (v + 1))


def main():
    n, m = int(sys.argv[2]), int(sys.argv[3])
    flags = sys.argv[4:]
    with open(sys.argv[1]) as f:
        d = json.load(f)
    err = ["missing key " + k for k in KEYS if k not in d]
    if not err:
        check_shapes(d, n, m, err)
    if not err:
        check_values(d, n, m, "exact" in flags, "norefine" not in flags,
                     err)
    if "covariance" in flags and "covariance" not in d:
        err.append("missing key covariance")
    if not err and "covariance" in d:
        check_covariance(d, n, err)
    for e in err:
        print(e)
    return 1 if err else 0


if __name__ == "__main__":
    sys.exit(main())
