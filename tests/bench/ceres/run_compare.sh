#!/bin/sh
# run_compare.sh BUILD_DIR [ROUNDS] [RUNS] - tft_refine against Ceres Solver.
#
# Each round runs bench_refine (RUNS timed refines per size, exporting the
# start of every size) and then bench_ceres (RUNS solves per size and
# stopping rule) on the exported files, so both programs are timed close
# together; the first round also runs the dense baseline. The machine may be
# shared: the summary gives, per size, the best over all rounds of each
# program's best time (wall and process CPU) and the median over the rounds
# of the per-round ratio Ceres / ours. Logs: $OUT (default
# /tmp/tft_compare), round_<k>_{ours,ceres}.txt; SUMMARY_ONLY=1 only
# summarises the ROUNDS rounds already in $OUT.
# OPENBLAS_NUM_THREADS=1 is set (one thread everywhere). OpenBLAS 0.3.21
# does not recognise every recent CPU and may fall back to its Prescott
# kernels; set OPENBLAS_CORETYPE (e.g. SkylakeX or Haswell) to pick the
# right ones for the dense baseline. Neither our LM nor Ceres (Eigen) uses
# BLAS in its hot loop.
set -eu
BUILD=${1:?usage: run_compare.sh BUILD_DIR [ROUNDS] [RUNS]}
ROUNDS=${2:-5}
RUNS=${3:-9}
OUT=${OUT:-/tmp/tft_compare}
export OPENBLAS_NUM_THREADS=1
REFINE=$BUILD/tests/bench/bench_refine
CERES=$BUILD/tests/bench/bench_ceres
[ -x "$REFINE" ] || { echo "no $REFINE" >&2; exit 1; }
[ -x "$CERES" ] || { echo "no $CERES (Ceres not found at configure time)" >&2; exit 1; }
mkdir -p "$OUT"
k=1
[ "${SUMMARY_ONLY:-0}" = 1 ] && k=$((ROUNDS + 1))
while [ "$k" -le "$ROUNDS" ]; do
    dir=$OUT/start_$k
    mkdir -p "$dir"
    dense=--no-dense
    [ "$k" -eq 1 ] && dense=
    "$REFINE" --runs "$RUNS" --export "$dir" $dense > "$OUT/round_${k}_ours.txt"
    "$CERES" --runs "$RUNS" "$dir"/refine_100_20.txt "$dir"/refine_1000_200.txt \
        "$dir"/refine_10000_2000.txt > "$OUT/round_${k}_ceres.txt"
    echo "round $k of $ROUNDS done" >&2
    k=$((k + 1))
done
cat "$OUT"/round_1_ours.txt
echo
cat "$OUT"/round_1_ceres.txt
echo
echo "Summary over $ROUNDS rounds ($RUNS runs per program, size and round)"
for k in $(seq 1 "$ROUNDS"); do
    grep '^RESULT' "$OUT/round_${k}_ours.txt" "$OUT/round_${k}_ceres.txt" |
        sed "s/^[^:]*:/$k /"
done | awk '
function med(a, n,   i, j, t) {
    for (i = 1; i <= n; i++)
        for (j = i + 1; j <= n; j++)
            if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }
    return n % 2 ? a[(n + 1) / 2] : 0.5 * (a[n / 2] + a[n / 2 + 1])
}
function mn(x, y) { return x == "" || y < x ? y : x }
{
    r = $1; who = $3; key = $4 " " $5
    if (!(key in seen)) { seen[key] = 1; order[++nk] = key }
    if (who == "ours") {
        ow[key, r] = $6; oc[key, r] = $8; oit[key] = $9; ofin[key] = $10
        ow01[key, r] = $12; oc01[key, r] = $13; oi01[key] = $11
        bow[key] = mn(bow[key], $6); boc[key] = mn(boc[key], $8)
        bow01[key] = mn(bow01[key], $12); boc01[key] = mn(boc01[key], $13)
    } else {
        cw[key, r] = $6; cc[key, r] = $8; cit[key] = $9; cfin[key] = $10
        tw[key, r] = $11; tc[key, r] = $13; tit[key] = $14; tfin[key] = $15
        bcw[key] = mn(bcw[key], $6); bcc[key] = mn(bcc[key], $8)
        btw[key] = mn(btw[key], $11); btc[key] = mn(btc[key], $13)
    }
    rounds[r] = 1
}
END {
    printf "%12s | %4s %9s %9s | %4s %9s %9s | %13s %13s %9s | %15s %15s\n",
        "size", "it", "ours s", "ours cpu", "ls", "Ceres s", "Ceres cpu",
        "ours final", "Ceres final", "rel diff", "ratio best w/c", "ratio med w/c"
    for (i = 1; i <= nk; i++) {
        key = order[i]; n = 0
        for (r in rounds) {
            if ((key, r) in ow && (key, r) in cw) {
                n++; a[n] = cw[key, r] / ow[key, r]; b[n] = cc[key, r] / oc[key, r]
            }
        }
        ma = med(a, n); mb = med(b, n)
        printf "%12s | %4d %9.5f %9.5f | %4d %9.5f %9.5f | %13.8f %13.8f %9.1e | %7.2f %7.2f %7.2f %7.2f\n",
            key, oit[key], bow[key], boc[key], cit[key], bcw[key], bcc[key],
            ofin[key], cfin[key], cfin[key] / ofin[key] - 1,
            bcw[key] / bow[key], bcc[key] / boc[key], ma, mb
    }
    print "  Ceres to its own convergence (function/parameter tolerance 1e-12, gradient 1e-14)."
    print ""
    print "Ceres stopped at the first iteration within 0.1% of our final cost, against our"
    print "refine limited to the iterations it needs to get within 0.1% (it01)"
    printf "%12s | %4s %9s %9s | %4s %9s %9s | %13s | %15s %15s\n",
        "size", "it01", "ours s", "ours cpu", "ls", "Ceres s", "Ceres cpu",
        "Ceres final", "ratio best w/c", "ratio med w/c"
    for (i = 1; i <= nk; i++) {
        key = order[i]; n = 0
        for (r in rounds) {
            if ((key, r) in ow01 && (key, r) in tw) {
                n++; a[n] = tw[key, r] / ow01[key, r]; b[n] = tc[key, r] / oc01[key, r]
            }
        }
        ma = med(a, n); mb = med(b, n)
        printf "%12s | %4d %9.5f %9.5f | %4d %9.5f %9.5f | %13.8f | %7.2f %7.2f %7.2f %7.2f\n",
            key, oi01[key], bow01[key], boc01[key], tit[key], btw[key], btc[key],
            tfin[key], btw[key] / bow01[key], btc[key] / boc01[key], ma, mb
    }
    print "  ratio best = best Ceres time / best ours over all rounds (wall, CPU);"
    print "  ratio med = median over the rounds of the per-round ratio of bests."
}'
