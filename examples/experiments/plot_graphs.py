#!/usr/bin/env python3
"""Plot the CSVs of paper_graphs (Hartley 1997, Section 7, Graphs 1-5).

Reads graph1.csv .. graph5.csv and summary.csv from DIR and writes
graph1.png .. graph5.png, ml_check.png and graphs.png (all six panels)
into DIR. Curves are the mean over trials of the per-trial RMS residual.

    python3 plot_graphs.py [DIR]     (default: figures/ beside this script)
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

GRAPHS = [
    ("graph1", "Graph 1: 10 points",
     [("points_linear", "points, linear"),
      ("points_refined", "points, refined")]),
    ("graph2", "Graph 2: 7 points and 10 lines",
     [("points_linear", "points, linear"), ("lines_linear", "lines, linear"),
      ("points_refined", "points, refined"),
      ("lines_refined", "lines, refined")]),
    ("graph3", "Graph 3: houses, linear",
     [("points_linear", "points"), ("lines_linear", "lines")]),
    ("graph4", "Graph 4: houses, refined",
     [("points_refined", "points"), ("lines_refined", "lines")]),
    ("graph5", "Graph 5: houses, point error",
     [("points_linear", "linear"), ("points_refined", "refined")]),
]
STYLE = {"linear": "--", "refined": "-"}
PNG_META = {"Software": None}  # keep the PNGs reproducible


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def column(rows, name):
    return [float(r[name]) for r in rows]


def style_of(key):
    return STYLE["refined" if key.endswith("refined") else "linear"]


def noise_reference(ax, x):
    ax.plot(x, x, ":", color="grey", lw=1, label="injected noise")


def finish(ax, title):
    ax.set_title(title, fontsize=10)
    ax.set_xlabel("injected noise sigma (px)")
    ax.set_ylabel("residual RMS (px)")
    ax.set_xlim(0, 10)
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)


def plot_graph(ax, rows, title, curves):
    x = column(rows, "noise_px")
    noise_reference(ax, x)
    for key, label in curves:
        ax.plot(x, column(rows, key + "_mean"), style_of(key), marker="o",
                ms=3, label=label)
    fails = sum(int(r["failed_solve"]) + int(r["failed_refine"])
                for r in rows)
    if fails:
        title += " (%d failed trials)" % fails
    finish(ax, title)


def plot_ml(ax, summary):
    """Combined RMS sqrt(cost / N), pooled over trials, against the ML
    expectation sigma sqrt((N - d) / N)."""
    names = []
    for r in summary:
        if r["experiment"] not in names:
            names.append(r["experiment"])
    for i, name in enumerate(names):
        rows = [r for r in summary if r["experiment"] == name]
        x = column(rows, "noise_px")
        c = "C%d" % i
        short = name.split(": ", 1)[-1].split(" (")[0]
        ax.plot(x, column(rows, "all_refined_pooled"), "-", color=c,
                marker="o", ms=3, label=short + ", refined")
        ax.plot(x, column(rows, "ml_expected"), ":", color=c, lw=2,
                label="ML expectation")
    finish(ax, "Combined RMS (pooled) vs ML expectation")


def save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=110, metadata=PNG_META)
    plt.close(fig)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    d = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "figures")
    data = [(n, t, c, read_rows(os.path.join(d, n + ".csv")))
            for n, t, c in GRAPHS]
    summary = read_rows(os.path.join(d, "summary.csv"))
    for name, title, curves, rows in data:
        fig, ax = plt.subplots(figsize=(5, 3.8))
        plot_graph(ax, rows, title, curves)
        save(fig, os.path.join(d, name + ".png"))
    fig, ax = plt.subplots(figsize=(5, 3.8))
    plot_ml(ax, summary)
    save(fig, os.path.join(d, "ml_check.png"))
    fig, axes = plt.subplots(2, 3, figsize=(15, 8.5))
    for ax, (name, title, curves, rows) in zip(axes.flat, data):
        plot_graph(ax, rows, title, curves)
    plot_ml(axes.flat[5], summary)
    save(fig, os.path.join(d, "graphs.png"))


if __name__ == "__main__":
    main()
