#!/bin/sh
# run_bench.sh BUILD_DIR [PYTHON] - the linear pipeline's benchmark: C table,
# memory at growing sizes, and C vs numpy at 100 and 10^4 points.
#
# Builds nothing: BUILD_DIR must hold tests/bench/bench_linear (cmake
# --build BUILD_DIR --target bench_linear). PYTHON (default: $TFT_PYTHON,
# else python3) needs numpy and threadpoolctl, e.g. a venv outside the
# project: python3 -m venv VENV && VENV/bin/pip install numpy threadpoolctl.
# Everything runs single-threaded (OPENBLAS_NUM_THREADS=1). Scenes go to a
# temporary folder that is removed at the end. TFT_BENCH_QUICK=1 leaves out
# the 10^6-point rows of the table; TFT_BENCH_SECTIONS (default 0123)
# picks sections: 0 numpy vs the conformance vectors (needs TFT_VECTORS_DIR,
# the shared vectors folder), 1 the C table, 2 memory, 3 C vs numpy.
set -eu

if [ $# -lt 1 ]; then
    echo "usage: $0 BUILD_DIR [PYTHON]" >&2
    exit 2
fi
build=$1
py=${2:-${TFT_PYTHON:-python3}}
here=$(cd "$(dirname "$0")" && pwd)
bench=$build/tests/bench/bench_linear
if [ ! -x "$bench" ]; then
    echo "$0: $bench not found: build the bench_linear target first" >&2
    exit 2
fi
if ! "$py" -c 'import numpy, threadpoolctl' 2>/dev/null; then
    echo "$0: $py lacks numpy or threadpoolctl" >&2
    exit 2
fi

OPENBLAS_NUM_THREADS=1
OMP_NUM_THREADS=1
export OPENBLAS_NUM_THREADS OMP_NUM_THREADS

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT INT TERM

sections=${TFT_BENCH_SECTIONS:-0123}
want() { case $sections in *"$1"*) return 0 ;; esac; return 1; }

if want 0 && [ -n "${TFT_VECTORS_DIR:-}" ]; then
    echo "== 0. numpy_pipeline.py against the conformance vectors"
    "$py" "$here/numpy_pipeline.py" --vectors "$TFT_VECTORS_DIR"
    echo
fi

if want 1; then
    echo "== 1. C: the linear pipeline, three ways"
    if [ "${TFT_BENCH_QUICK:-0}" = 1 ]; then
        "$bench" --quick
    else
        "$bench"
    fi
    echo
fi

if want 2; then
    echo "== 2. C: peak RSS of one tft_solve against the number of points"
    for n in 10000 100000 200000 1000000; do
        "$bench" --memory "$n"
    done
    "$bench" --memory 200000 --lines 0.1
    echo "(for contrast, the whole A with jobu='N':)"
    "$bench" --memory 200000 --mode 2
    echo
fi

want 3 || exit 0
echo "== 3. C vs numpy (same files; numpy_pipeline.py, one BLAS thread)"
for spec in "100 0" "100 0.1" "10000 0" "10000 0.1"; do
    set -- $spec
    "$bench" --dump "$1" "$tmp/scene-$1-$2.txt" --lines "$2"
done
: > "$tmp/c.txt"
: > "$tmp/np.txt"
# C and numpy alternate, file by file, for TFT_BENCH_ROUNDS rounds (default
# 3), and the best of each is kept: a burst of load on the machine then
# hits both sides alike rather than one of them.
# numpy only: a current OpenBLAS runs slowly with OPENBLAS_CORETYPE and
# OPENBLAS_L2_SIZE set (they are set on some processors for older OpenBLAS
# builds); unset both together for its command alone. bench_numpy.py
# prints the kernel in use.
round=0
while [ "$round" -lt "${TFT_BENCH_ROUNDS:-3}" ]; do
    for f in "$tmp"/scene-*.txt; do
        printf '%s ' "$f" >> "$tmp/c.txt"
        "$bench" --time-file "$f" >> "$tmp/c.txt"
        env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE \
            "$py" "$here/bench_numpy.py" --svd both "$f" >> "$tmp/np.txt"
    done
    round=$((round + 1))
done
grep '^#' "$tmp/np.txt" | sort -u

"$py" - "$tmp/c.txt" "$tmp/np.txt" <<'EOF'
import sys

def fields(line):
    parts = line.split()
    d = dict(p.split("=", 1) for p in parts[1:] if "=" in p)
    return parts[0], d

def keep_best(table, key, d):
    if key not in table or float(d["time_s"]) < float(table[key]["time_s"]):
        table[key] = d

c = {}
for line in open(sys.argv[1]):
    if line.strip():
        f, d = fields(line)
        keep_best(c, f, d)
rows = {}
for line in open(sys.argv[2]):
    if line.startswith("#") or not line.strip():
        continue
    f, d = fields(line)
    keep_best(rows.setdefault(f, {}), d["svd"], d)

print("wall time (CLOCK_MONOTONIC / perf_counter), best of all rounds; "
      "cpu: process CPU time, which load on the machine inflates less")
print("%7s %6s  %11s  %11s  %7s  %11s  %7s  %8s  %s" % (
    "points", "lines", "C", "numpy", "ratio", "numpy(qr)", "ratio",
    "cpu ratio", "points_rms C/numpy, lines_rms C/numpy"))
worst = worst_cpu = None
for f in sorted(rows, key=lambda k: (int(c[k]["points"]) + int(c[k]["lines"]), k)):
    tc = float(c[f]["time_s"])
    n = rows[f]["svd"]
    q = rows[f].get("qr", n)
    tn, tq = float(n["time_s"]), float(q["time_s"])
    r = tn / tc
    rc = float(n["cpu_s"]) / float(c[f]["cpu_s"])
    worst = r if worst is None else min(worst, r)
    worst_cpu = rc if worst_cpu is None else min(worst_cpu, rc)
    print("%7s %6s  %8.3f ms  %8.3f ms  %6.1fx  %8.3f ms  %6.1fx  %8.1fx  %.9g/%.9g, %.9g/%.9g" % (
        c[f]["points"], c[f]["lines"], 1e3 * tc, 1e3 * tn, r, 1e3 * tq,
        tq / tc, rc, float(c[f]["points_rms"]), float(n["points_rms"]),
        float(c[f]["lines_rms"]), float(n["lines_rms"])))
print("smallest C/numpy speed-up: %.1fx wall, %.1fx cpu (target: >= 20x)"
      % (worst, worst_cpu))
EOF
