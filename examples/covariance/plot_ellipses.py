#!/usr/bin/env python3
"""Draw the guided-matching figure from the CSVs of guided_matching.

Reads transfers.csv and view3.csv from DIR and writes OUT (default
docs/covariance_ellipses.png beside this repository's README): on the left
the view-3 measurements of Model House 000-001-002 (points, segments) with
the held-out points; on the right, for six of them, the measured view-3
point, its transfers (eq. 7) by the two estimates and their 3-sigma search
regions (tensor + measurement noise of x1, x2, x3), and the 3-sigma ellipse
of the tensor's part alone.

    python3 plot_ellipses.py DIR [OUT]
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Ellipse  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_OUT = os.path.join(HERE, "..", "..", "docs", "covariance_ellipses.png")
PNG_META = {"Software": None}  # keep the PNG reproducible
STYLE = {"all": ("tab:blue", "-", "all 248 points + 30 lines"),
         "sparse": ("tab:orange", "--", "15 points")}
INSETS = 6
MIN_HALF = 3.0  # smallest inset half-width, pixels


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def axes(c11, c12, c22):
    """Eigenvalues of [c11 c12; c12 c22], larger first."""
    tr, det = c11 + c22, c11 * c22 - c12 * c12
    disc = math.sqrt(max(tr * tr / 4 - det, 0.0))
    return tr / 2 + disc, max(tr / 2 - disc, 0.0)


def ellipse(x, y, c11, c12, c22, k=3.0, **kw):
    """The k-sigma ellipse of the 2 x 2 covariance [c11 c12; c12 c22]."""
    l1, l2 = axes(c11, c12, c22)
    angle = math.degrees(math.atan2(l1 - c11, c12)) if c12 else (
        0.0 if c11 >= c22 else 90.0)
    return Ellipse((x, y), 2 * k * math.sqrt(l1), 2 * k * math.sqrt(l2),
                   angle=angle, fill=False, **kw)


def chosen(rows):
    """Six held-out points spread over the image (by x3), by id."""
    ids = sorted({int(r["point"]) for r in rows},
                 key=lambda i: next(float(r["x3"]) for r in rows
                                    if int(r["point"]) == i))
    step = (len(ids) - 1) / (INSETS - 1)
    return [ids[round(k * step)] for k in range(INSETS)]


def overview(ax, view3, rows, picks):
    for r in view3:
        if r["kind"] == "l":
            ax.plot([float(r["x0"]), float(r["x1"])],
                    [float(r["y0"]), float(r["y1"])], color="0.6", lw=0.8)
    pts = [(float(r["x0"]), float(r["y0"])) for r in view3 if r["kind"] == "p"]
    ax.plot(*zip(*pts), ".", color="0.55", ms=2.5, label="view-3 points")
    sparse = [(float(r["x0"]), float(r["y0"])) for r in view3
              if r["role"] == "sparse"]
    ax.plot(*zip(*sparse), "s", color="tab:orange", ms=4,
            label="points of the 15-point estimate")
    held = [r for r in rows if r["estimate"] == "all"]
    ax.plot([float(r["x3"]) for r in held], [float(r["y3"]) for r in held],
            "o", mfc="none", color="tab:blue", ms=5, label="held out")
    for k, i in enumerate(picks):
        r = next(r for r in held if int(r["point"]) == i)
        ax.annotate(chr(ord("a") + k), (float(r["x3"]), float(r["y3"])),
                    xytext=(6, 6), textcoords="offset points", fontsize=9,
                    weight="bold")
    ax.set_xlim(0, 768)
    ax.set_ylim(576, 0)
    ax.set_aspect("equal")
    ax.set_title("Model House 000-001-002, view 3", fontsize=10)
    ax.legend(loc="lower left", fontsize=7)


def half_width(mine, mx, my):
    """Half the inset: every 3-sigma region and transfer inside."""
    h = MIN_HALF
    for r in mine:
        reach = 3 * math.sqrt(axes(float(r["r11"]), float(r["r12"]),
                                   float(r["r22"]))[0])
        h = max(h, abs(float(r["tx3"]) - mx) + reach,
                abs(float(r["ty3"]) - my) + reach)
    return 1.05 * h


def inset(ax, rows, i, letter):
    mine = [r for r in rows if int(r["point"]) == i]
    mx, my = float(mine[0]["x3"]), float(mine[0]["y3"])
    half = half_width(mine, mx, my)
    for r in mine:
        color, ls, _ = STYLE[r["estimate"]]
        tx, ty = float(r["tx3"]), float(r["ty3"])
        ax.add_patch(ellipse(tx, ty, float(r["r11"]), float(r["r12"]),
                             float(r["r22"]), color=color, ls=ls, lw=1.3))
        ax.add_patch(ellipse(tx, ty, float(r["t11"]), float(r["t12"]),
                             float(r["t22"]), color=color, ls=":", lw=1.0))
        ax.plot(tx, ty, "+", color=color, ms=8)
    ax.plot(mx, my, "x", color="black", ms=7)
    ax.set_xlim(mx - half, mx + half)
    ax.set_ylim(my + half, my - half)
    ax.set_aspect("equal")
    ax.set_title("(%s) point %d" % (letter, i), fontsize=9)
    ax.tick_params(labelsize=7)


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    rows = read(os.path.join(sys.argv[1], "transfers.csv"))
    view3 = read(os.path.join(sys.argv[1], "view3.csv"))
    out = sys.argv[2] if len(sys.argv) > 2 else DEFAULT_OUT
    picks = chosen(rows)
    fig = plt.figure(figsize=(12, 4.8))
    grid = fig.add_gridspec(2, 4, width_ratios=[2.6, 1, 1, 1])
    overview(fig.add_subplot(grid[:, 0]), view3, rows, picks)
    for k, i in enumerate(picks):
        inset(fig.add_subplot(grid[k // 3, 1 + k % 3]), rows, i,
              chr(ord("a") + k))
    handles = [plt.Line2D([], [], color=c, ls=ls, label=lab + ": 3-sigma "
                          "search region")
               for c, ls, lab in STYLE.values()]
    handles += [plt.Line2D([], [], color="0.3", ls=":", label="the "
                           "tensor's part alone"),
                plt.Line2D([], [], color="black", marker="x", ls="none",
                           label="measured view-3 point"),
                plt.Line2D([], [], color="0.3", marker="+", ls="none",
                           label="transferred (eq. 7)")]
    fig.legend(handles=handles, loc="lower center", ncol=3, fontsize=8,
               frameon=False)
    fig.subplots_adjust(left=0.04, right=0.99, top=0.93, bottom=0.17,
                        wspace=0.3, hspace=0.35)
    fig.savefig(out, dpi=110, metadata=PNG_META)
    print("wrote", out)


if __name__ == "__main__":
    main()
