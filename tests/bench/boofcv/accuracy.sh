#!/bin/sh
# accuracy.sh FILE... - per file, the point reprojection RMS (pixels) of
# BoofCV's algebraic (ALGEBRAIC_7) and linear (LINEAR_7) pipelines, one
# tab-separated line each: FILE POINTS ALGEBRAIC_RMS LINEAR_RMS (after a '#'
# header), to set beside libtrifocal's residuals.linear.points_rms of
# `tft solve --no-refine FILE`. Prints a "skipped" line and exits 0 without
# Maven or a JDK (see run.sh).
set -eu
[ $# -gt 0 ] || { echo "usage: accuracy.sh FILE..." >&2; exit 2; }
exec "$(cd "$(dirname "$0")" && pwd)/run.sh" accuracy "$@"
