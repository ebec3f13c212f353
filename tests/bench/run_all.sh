#!/bin/sh
# run_all.sh - every speed benchmark of the library against its baselines,
# in one run and one table (issue 12: each stage, each size, ours against
# each baseline side by side, and the ratio).
#
#   tests/bench/run_all.sh [--quick] [--big] [--only STAGE[,STAGE...]]
#                          [--python PY] BUILD
#
# STAGE: solve (tft_solve at 7-10^4 points against BoofCV, and the LAPACK
# floor), large (paper mode without per-point refinement at 100, 10^4 and,
# with --big, 10^6 points against the vectorised numpy pipeline; peak
# memory), robust (tft_solve_robust, ours only, with the issue's targets),
# refine (tft_refine against Ceres from the same start). Default: all four.
# --quick: few repetitions and small sizes only (a smoke run for CI that
# checks every part runs; its figures mean little). --big adds the 10^6
# rows. PY (default $TFT_BENCH_PYTHON, else python3) runs
# numpy_vectorised.py and needs numpy and threadpoolctl.
#
# Builds nothing: BUILD must hold the benchmarks (cmake --build BUILD; the
# bench targets are part of all). The baselines are optional, each says
# "skipped" with the reason when it is missing: BoofCV (boofcv/run.sh:
# Maven + a JDK >= 17, or the jar built before), numpy (PY), Ceres
# (BUILD/tests/bench/bench_ceres, built when CMake found Ceres).
#
# Every program runs one thread: OPENBLAS_NUM_THREADS=1 (and OMP, MKL),
# the JVM with the serial collector (run.sh's JAVA_OPTS), Ceres with one
# thread. Each figure is the median over repeated runs, with the smallest
# and largest in brackets (a noisy machine shows as a wide spread); a ratio
# is the baseline's median over ours (> 1: ours is faster). Scenes are
# files written by bench_speed --dump (its table's scenes, 0.5 px noise),
# and every program of a row reads the same file. Output format: header,
# then one row per line "stage size | ours | baseline | ratio | target";
# it is kept stable (the README's speed section quotes it). Exit status:
# 0, 1 when a program failed (the table says which), 2 bad usage.
# tests/bench/README.md describes each program.
set -u

usage() {
    echo "usage: $0 [--quick] [--big] [--only solve|large|robust|refine[,...]] [--python PY] BUILD" >&2
    exit 2
}

QUICK=0
BIG=0
ONLY=solve,large,robust,refine
PY=${TFT_BENCH_PYTHON:-python3}
BUILD=
while [ $# -gt 0 ]; do
    case $1 in
    --quick) QUICK=1 ;;
    --big) BIG=1 ;;
    --only) [ $# -ge 2 ] || usage; ONLY=$2; shift ;;
    --python) [ $# -ge 2 ] || usage; PY=$2; shift ;;
    -h | --help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0 ;;
    -*) usage ;;
    *) [ -z "$BUILD" ] || usage; BUILD=$1 ;;
    esac
    shift
done
[ -n "$BUILD" ] || usage
for s in $(echo "$ONLY" | tr , ' '); do
    case $s in solve | large | robust | refine) ;; *) usage ;; esac
done
want() { case ",$ONLY," in *,"$1",*) return 0 ;; esac; return 1; }

HERE=$(cd "$(dirname "$0")" && pwd)
BENCH=$BUILD/tests/bench
for prog in bench_speed bench_lapack_floor bench_refine bench_linear; do
    if [ ! -x "$BENCH/$prog" ]; then
        echo "run_all: $BENCH/$prog not found: build first (cmake --build $BUILD)" >&2
        exit 2
    fi
done

OPENBLAS_NUM_THREADS=1
OMP_NUM_THREADS=1
MKL_NUM_THREADS=1
export OPENBLAS_NUM_THREADS OMP_NUM_THREADS MKL_NUM_THREADS

TMP=$(mktemp -d "${TMPDIR:-/tmp}/tft_run_all.XXXXXX") || exit 1
trap 'rm -rf "$TMP"' EXIT
trap 'exit 130' INT TERM
ROWS=$TMP/rows.tsv
FAILED=

# Repetitions: ours (runs of >= 20 ms each), BoofCV (run.sh time options),
# numpy (--repeat, empty: its own >= 5 runs and >= 2 s), Ceres/refine runs,
# robust scenes, floor runs.
if [ "$QUICK" = 1 ]; then
    REPS=3 NP_REPEAT="--repeat 3" REFINE_RUNS=3 SCENES=1 FLOOR_REPS=3
    BOOF_OPTS="--warmup 50 --warmup-seconds 0.2 --reps 3 --min-rep-ms 5"
    SOLVE_CASES="7 12" BOOF_CASES="7 12" LARGE_CASES="paper0:100"
    MEM_SIZES="10000"
else
    REPS=9 NP_REPEAT= REFINE_RUNS=9 SCENES=9 FLOOR_REPS=15 BOOF_OPTS=
    SOLVE_CASES="7 12 100 90+10 house 1000 10^4" BOOF_CASES="7 12 100"
    LARGE_CASES="paper0:100 paper0:10^4" MEM_SIZES="10000 100000"
fi
if [ "$BIG" = 1 ]; then
    LARGE_CASES="$LARGE_CASES paper0:10^6" MEM_SIZES="$MEM_SIZES 1000000"
fi

# run OUT NAME CMD...: CMD's stdout to OUT (appended); on failure its
# stderr is shown and the run is marked failed.
run() {
    out=$1 name=$2
    shift 2
    if ! "$@" >>"$out" 2>"$TMP/err"; then
        echo "run_all: $name failed: $*" >&2
        tail -n 20 "$TMP/err" >&2
        FAILED="$FAILED $name"
        return 1
    fi
    return 0
}

progress() { echo "run_all: $*" >&2; }

file_of() { echo "$TMP/scene-$(echo "$1" | tr ':^+' '_p_').txt"; }

# --------------------------------------------------------------- header --

cache() { sed -n "s/^$1:[A-Z]*=//p" "$BUILD/CMakeCache.txt" 2>/dev/null | head -n 1; }

cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo 2>/dev/null | head -n 1)
[ -n "$cpu" ] || cpu=$(sed -n 's/^Model[[:space:]]*: //p' /proc/cpuinfo 2>/dev/null | head -n 1)
[ -n "$cpu" ] || cpu=$(uname -m)
# (GNU nproc honours OMP_NUM_THREADS, set to 1 above)
cores=$(env -u OMP_NUM_THREADS -u OMP_THREAD_LIMIT nproc 2>/dev/null || getconf _NPROCESSORS_ONLN)
load=$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null)
"$BENCH/bench_lapack_floor" --info >"$TMP/info" 2>&1
blas=$(sed -n 's/^blas //p' "$TMP/info")
kernel=$(sed -n 's/^kernel //p' "$TMP/info")
compiler=$(sed -n 's/^compiler //p' "$TMP/info")
# the LAPACK the library itself loads (liblapack.so.3 may be an alternative)
liblapack=$(ldd "$BUILD/src/libtrifocal.so" 2>/dev/null | awk '$1 ~ /^liblapack\.so/ { print $3; exit }')
[ -n "$liblapack" ] && liblapack=$(readlink -f "$liblapack")
btype=$(cache CMAKE_BUILD_TYPE)
bflags=$(cache "CMAKE_C_FLAGS_$(echo "$btype" | tr a-z A-Z)")
lib=$("$BUILD/src/cli/tft" --version 2>/dev/null | sed -n 's/.*(\(libtrifocal [^,)]*\).*/\1/p')
src=$(cache CMAKE_HOME_DIRECTORY)
commit=$(git -C "${src:-$HERE}" describe --always --dirty 2>/dev/null || echo unknown)

# BoofCV: run.sh builds the jar when needed and says "skipped" without
# Maven/JDK (exit 0); its version line names BoofCV and the JVM.
BOOF=
if want solve; then
    progress "BoofCV: boofcv/run.sh version (a Maven build first when the jar is out of date)"
    bv=$(sh "$HERE/boofcv/run.sh" version 2>&1)
    case $bv in
    "bench_boofcv: skipped"*) BOOF_SKIP=${bv#bench_boofcv: } ;;
    BoofCV*) BOOF=$bv ;;
    *) BOOF_SKIP="skipped: run.sh failed: $(echo "$bv" | tail -n 1)"; FAILED="$FAILED boofcv" ;;
    esac
fi
NUMPY=
if want large; then
    if ! command -v "$PY" >/dev/null 2>&1; then
        NP_SKIP="skipped: no Python '$PY' (--python PY or TFT_BENCH_PYTHON)"
    elif ! NUMPY=$("$PY" -c 'import numpy, threadpoolctl; print(numpy.__version__)' 2>/dev/null); then
        NUMPY= NP_SKIP="skipped: $PY lacks numpy or threadpoolctl"
    fi
fi
CERES=
if want refine; then
    if [ -x "$BENCH/bench_ceres" ]; then
        cdir=$(cache Ceres_DIR)
        CERES=$(sed -n 's/^set(PACKAGE_VERSION "\(.*\)")/\1/p' "$cdir/CeresConfigVersion.cmake" 2>/dev/null)
        CERES="Ceres ${CERES:-(version unknown)}"
    else
        CE_SKIP="skipped: $BENCH/bench_ceres not built (Ceres not found at configure time)"
    fi
fi

echo "libtrifocal speed: tests/bench/run_all.sh$([ "$QUICK" = 1 ] && echo ' --quick')$([ "$BIG" = 1 ] && echo ' --big') (stages: $ONLY)"
echo "date      $(date -u '+%Y-%m-%d %H:%M UTC')"
echo "machine   $cpu, $cores cores, $(uname -sm); load average $load at the start"
echo "BLAS      ${blas:-unknown} (kernel ${kernel:-unknown})${liblapack:+; LAPACK of the library: $liblapack}"
echo "compiler  ${compiler:-unknown}, CMAKE_BUILD_TYPE=${btype:-none} ${bflags}"
echo "library   ${lib:-libtrifocal (version unknown)}, commit $commit"
echo "threads   one everywhere: OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1; JVM ${JAVA_OPTS:--Xms512m -Xmx512m -XX:+UseSerialGC}; Ceres num_threads=1"
want solve && echo "BoofCV    ${BOOF:-$BOOF_SKIP}"
want large && echo "numpy     $([ -n "$NUMPY" ] && echo "numpy $NUMPY ($PY), tests/bench/numpy_vectorised.py" || echo "$NP_SKIP")"
want refine && echo "Ceres     ${CERES:-$CE_SKIP}"
echo "figures   median [min-max] over repeated runs, in ms; ratio = baseline median / ours median (> 1: ours faster);"
echo "          CPU time ratio: the same with the median CPU time per call (steadier when the machine is shared)"
echo

# ------------------------------------------------------------- the table --

# row LABEL OURS OURS_NOTE BASE_NAME BASE BASE_NOTE TARGET NOTE
#   OURS, BASE: "median min max [cpu]" in seconds (cpu: the median CPU
#   time; when both sides have it the row adds their ratio), "-" (none),
#   "skipped" or "n/a" (the program failed: the run ends with FAILED);
#   TARGET: comma-separated checks: t<=S (our median, seconds), r>=X (the
#   ratio), it (ours iterations <= the baseline's: OURS_NOTE and BASE_NOTE
#   start with them), or "-".
row() {
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$@" >>"$ROWS"
}

# Print the rows collected since the last call, aligned.
flush_rows() {
    [ -s "$ROWS" ] || return 0
    awk -F'\t' '
    function ms(x,   v) {
        v = 1e3 * x
        if (v < 1) return sprintf("%.3f", v)
        if (v < 10) return sprintf("%.2f", v)
        if (v < 100) return sprintf("%.1f", v)
        return sprintf("%.0f", v)
    }
    function num(s) { return s ~ /^[-+]?([0-9]|\.[0-9])/ }
    function cell(s, note,   a) {
        if (!num(s)) return s
        split(s, a, " ")
        return ms(a[1]) " ms [" ms(a[2]) "-" ms(a[3]) "]" (note == "" ? "" : " " note)
    }
    function ratio(r) { return r < 1 ? sprintf("%.2fx", r) : sprintf("%.1fx", r) }
    function checks(spec, o, r, on, bn,   n, t, i, out, k, v, ok, a, b) {
        if (spec == "-" || spec == "") return ""
        n = split(spec, t, ",")
        out = ""
        for (i = 1; i <= n; i++) {
            if (t[i] ~ /^t<=/) {
                v = substr(t[i], 4) + 0
                k = "<= " ms(v) " ms"
                ok = o == "" ? "" : (o <= v ? "met" : "not met")
            } else if (t[i] ~ /^r>=/) {
                v = substr(t[i], 4) + 0
                k = ">= " v "x"
                ok = r == "" ? "" : (r >= v ? "met" : "not met")
            } else if (t[i] == "it") {
                split(on, a, " "); split(bn, b, " ")
                k = "it <= baseline"
                ok = (on == "" || bn == "") ? "" : (a[1] + 0 <= b[1] + 0 ? "met" : "not met")
            }
            out = out (out == "" ? "" : "; ") k (ok == "" ? "" : ": " ok)
        }
        return out
    }
    {
        split($2, o, " "); split($5, b, " ")
        om = num($2) ? o[1] : ""
        r = (om == "" || !num($5) || o[1] <= 0) ? "" : b[1] / o[1]
        base = $4 == "" ? cell($5, $6) : $4 " " cell($5, $6)
        line = sprintf("%-25s | %-29s | %-44s | %7s", $1, cell($2, $3), base,
                       r == "" ? "-" : ratio(r))
        tg = checks($7, om, r, $3, $6)
        nt = $8
        if (r != "" && o[4] != "" && b[4] != "" && o[4] > 0)
            nt = nt (nt == "" ? "" : "; ") "CPU time ratio " ratio(b[4] / o[4])
        if (tg != "") line = line " | " tg
        if (nt != "") line = line (tg == "" ? " | " : "; ") nt
        print line
    }' "$ROWS"
    : >"$ROWS"
}

printf '%-25s | %-29s | %-44s | %7s | %s\n' "stage size" "ours" "baseline" "ratio" "target (issue 12)"
printf '%-25s-+-%-29s-+-%-44s-+-%7s-+-%s\n' "-------------------------" "-----------------------------" \
    "--------------------------------------------" "-------" "------------------"

# ----------------------------------------------------------------- solve --

# lookups in the RESULT files: "median min max" in seconds, or "n/a"
ours_file() { # MODE FILE
    awk -v m="$1" -v f="$2" '$1 == "RESULT" && $2 == "file" && $3 == m && $NF == f {
        printf "%.9g %.9g %.9g %.9g\n", $6, $7, $8, $11; found = 1; exit }
        END { if (!found) print "n/a" }' "$TMP/ours.txt"
}
boof_file() { # METHOD TRIANGULATION FILE
    [ -n "$BOOF" ] || { echo skipped; return; }
    awk -v m="$1" -v t="$2" -v f="$3" '$1 == "RESULT" && $2 == "boofcv" && $3 == m && $4 == t && $NF == f {
        printf "%.9g %.9g %.9g %.9g\n", $6 * 1e-6, $9 * 1e-6, $10 * 1e-6, $11 * 1e-6; found = 1; exit }
        END { if (!found) print "n/a" }' "$TMP/boof.txt"
}

# issue 12's targets (item 1), by mode and case
solve_target() { # MODE CASE
    case $1:$2 in
    default:7) echo "t<=0.0003" ;;
    default:12) echo "t<=0.0003,r>=8" ;;
    default:100) echo "t<=0.00035,r>=8" ;;
    default:house) echo "t<=0.00035" ;;
    default:10^4) echo "t<=0.008" ;;
    paper:7) echo "t<=0.00018" ;;
    paper:12) echo "r>=2.5" ;;
    paper:100) echo "r>=4" ;;
    *) echo - ;;
    esac
}

if want solve; then
    progress "solve: ours, BoofCV, floor"
    : >"$TMP/ours.txt"
    : >"$TMP/boof.txt"
    : >"$TMP/floor.txt"
    for c in $SOLVE_CASES; do
        f=$(file_of "$c")
        run "$TMP/dump.txt" "bench_speed --dump" "$BENCH/bench_speed" --dump "$c" "$f" || continue
        modes=default,paper
        case " $BOOF_CASES " in *" $c "*) modes=default,default0,paper,paper0 ;; esac
        run "$TMP/ours.txt" "bench_speed --file" "$BENCH/bench_speed" --file "$f" --modes "$modes" --reps "$REPS"
    done
    if [ -n "$BOOF" ]; then
        files=
        for c in $BOOF_CASES; do files="$files $(file_of "$c")"; done
        for mt in "algebraic geometric" "algebraic dlt" "linear geometric" "linear dlt"; do
            set -- $mt
            # shellcheck disable=SC2086
            run "$TMP/boof.txt" "boofcv/run.sh time $1 $2" sh "$HERE/boofcv/run.sh" time "$1" \
                --triangulation "$2" $BOOF_OPTS $files
        done
    fi
    run "$TMP/floor.txt" bench_lapack_floor "$BENCH/bench_lapack_floor" --reps "$FLOOR_REPS"

    echo "-- solve: tft_solve (bench_speed --file) vs BoofCV (boofcv/run.sh time) on the same files, in-process, warm"
    for c in $SOLVE_CASES; do
        f=$(file_of "$c")
        label=$c
        [ "$c" = house ] && label="house 20+34"
        for mode in default default0 paper paper0; do
            boofed=0
            case " $BOOF_CASES " in *" $c "*) boofed=1 ;; esac
            [ "$boofed" = 1 ] || case $mode in default0 | paper0) continue ;; esac
            case $mode in
            default) bm=algebraic bt=geometric bn="BoofCV alg. DLT+LS" ;;
            default0) bm=algebraic bt=dlt bn="BoofCV alg. DLT" ;;
            paper) bm=linear bt=geometric bn="BoofCV lin. DLT+LS" ;;
            paper0) bm=linear bt=dlt bn="BoofCV lin. DLT" ;;
            esac
            if [ "$boofed" = 1 ]; then
                row "solve $mode $label" "$(ours_file "$mode" "$f")" "" "$bn" \
                    "$(boof_file "$bm" "$bt" "$f")" "" "$(solve_target "$mode" "$c")" ""
            else
                row "solve $mode $label" "$(ours_file "$mode" "$f")" "" "" "-" "" \
                    "$(solve_target "$mode" "$c")" ""
            fi
        done
    done
    flush_rows
    cat <<'EOF'
   ours: default = 4 equations per point, algebraic epipoles, recomputation, DLT + per-point LM
   triangulation; default0 = the same with TFT_OPT_TRIANGULATION_ITERATIONS 0 (DLT points only);
   paper = 9 equations, Proposition 2's epipoles, DLT + LM; paper0 = paper mode, DLT only.
   BoofCV 1.1.7: tensor + cameras + triangulation of every point; alg. = ALGEBRAIC_7 (H&Z Alg.
   16.2), lin. = LINEAR_7; DLT = TriangulateProjectiveLinearDLT, DLT+LS = that DLT refined by
   TriangulateRefineProjectiveLS on the pixel reprojection error (the work of our LM).
EOF
    [ -n "$BOOF" ] || echo "   BoofCV: $BOOF_SKIP"
    floor_of() { awk -v w="$1" '$1 == "RESULT" && $2 " " $3 " " $4 " " $5 == w {
        printf "%.9g %.9g %.9g\n", $6, $7, $8; found = 1; exit }
        END { if (!found) print "n/a" }' "$TMP/floor.txt"; }
    # the floor's "median min max cpu"
    floor_sum() { awk '$1 == "RESULT" && $2 == "floor" { printf "%.9g %.9g %.9g %.9g\n", $4, $5, $6, $8; found = 1; exit }
        END { if (!found) print "n/a" }' "$TMP/floor.txt"; }
    echo "-- floor: LAPACKE_dgesvd_work jobu='N', LAPACK's minimum work (bench_lapack_floor), one call"
    row "dgesvd V^T 27x27" "$(floor_of "dgesvd A 27 27")" "" "" "-" "" "-" "the tensor (Section 4)"
    row "dgesvd V^T 27x15" "$(floor_of "dgesvd A 27 15")" "" "" "-" "" "-" "the recomputation (Section 5.2)"
    row "floor 27x27+27x15" "$(floor_sum | cut -d' ' -f1-3)" "" "" "-" "" "-" "the two calls of a paper-mode 7-point solve"
    row "dgesvd V^T 27x18" "$(floor_of "dgesvd A 27 18")" "" "" "-" "" "-" "for reference"
    row "dgesvd no V^T 27x27" "$(floor_of "dgesvd N 27 27")" "" "" "-" "" "-" "for reference (jobvt='N')"
    flush_rows
    p7=$(ours_file paper "$(file_of 7)")
    fl=$(floor_sum)
    if [ "$p7" != n/a ] && [ "$fl" != n/a ]; then
        # wall medians, then CPU medians (p7: median min max cpu)
        echo "$p7 $fl" | awk '{ printf "   paper mode, 7 points: %.3f ms = %.2fx the floor (%.3f ms), %.3f ms above it", 1e3 * $1, $1 / $5, 1e3 * $5, 1e3 * ($1 - $5)
            if (NF >= 8 && $8 > 0) printf "; CPU time %.3f ms = %.2fx the floor'"'"'s %.3f ms", 1e3 * $4, $4 / $8, 1e3 * $8
            printf "; target <= 0.180 ms\n" }'
    fi
    echo
fi

# ----------------------------------------------------------------- large --

np_file() { # FILE -> "median min max" from numpy_vectorised.py --time
    [ -n "$NUMPY" ] || { echo skipped; return; }
    awk -v f="$1" '$1 == f {
        for (i = 2; i <= NF; i++) { split($i, kv, "="); v[kv[1]] = kv[2] }
        printf "%.9g %.9g %.9g %.9g\n", v["median_s"], v["min_s"], v["max_s"], v["cpu_s"]; found = 1; exit }
        END { if (!found) print "n/a" }' "$TMP/numpy.txt"
}

if want large; then
    progress "large: ours, numpy, memory"
    : >"$TMP/ours.txt"
    : >"$TMP/numpy.txt"
    : >"$TMP/mem.txt"
    for c in $LARGE_CASES; do
        f=$(file_of "$c")
        run "$TMP/dump.txt" "bench_speed --dump" "$BENCH/bench_speed" --dump "$c" "$f" || continue
        r=$REPS
        [ "$c" = "paper0:10^6" ] && r=3
        run "$TMP/ours.txt" "bench_speed --file" "$BENCH/bench_speed" --file "$f" --modes paper0 --reps "$r"
        if [ -n "$NUMPY" ]; then
            rep=$NP_REPEAT
            [ "$c" = "paper0:10^6" ] && rep="--repeat 3"
            # numpy's own OpenBLAS runs slowly with OPENBLAS_CORETYPE /
            # OPENBLAS_L2_SIZE set for an older one (run_bench.sh): unset.
            # shellcheck disable=SC2086
            run "$TMP/numpy.txt" "numpy_vectorised.py --time" env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE \
                "$PY" "$HERE/numpy_vectorised.py" --time $rep "$f"
        fi
    done
    for n in $MEM_SIZES; do
        run "$TMP/mem.txt" "bench_linear --memory" "$BENCH/bench_linear" --memory "$n"
    done

    echo "-- large: paper mode without per-point refinement (paper0) vs numpy_vectorised.py --time, same files"
    for c in $LARGE_CASES; do
        f=$(file_of "$c")
        n=${c#paper0:}
        case $n in 100) tg="r>=10" ;; 10^4) tg="r>=20" ;; 10^6) tg="t<=1.5" ;; *) tg=- ;; esac
        row "paper0 $n" "$(ours_file paper0 "$f")" "" "numpy vectorised" "$(np_file "$f")" "" "$tg" ""
    done
    flush_rows
    echo "   both: 9 equations per point, Proposition 2's epipoles, recomputation, DLT points, residuals."
    [ -n "$NUMPY" ] && sed -n 's/^# numpy /   numpy /p' "$TMP/numpy.txt" | sort -u
    [ -n "$NUMPY" ] || echo "   numpy: $NP_SKIP"
    echo "   (numpy_pipeline.py, the older and much slower numpy reference, is not a baseline: not run)"
    awk '/^memory/ {
        n = $2; sub(/^N= */, "", n); if (n == "") n = $3
        match($0, /during the solve +[0-9.]+ MiB/)
        d = substr($0, RSTART, RLENGTH); sub(/during the solve +/, "", d)
        s = s (s == "" ? "" : ", ") n " points " d }
        END { if (s != "") print "   memory: peak RSS during one paper-mode tft_solve (bench_linear --memory): " s }' "$TMP/mem.txt"
    echo
fi

# ---------------------------------------------------------------- robust --

if want robust; then
    progress "robust"
    : >"$TMP/robust.txt"
    run "$TMP/robust.txt" "bench_speed --only robust" "$BENCH/bench_speed" --only robust --results --scenes "$SCENES"
    echo "-- robust: tft_solve_robust, 2 px, confidence 0.999, 1 px noise (bench_speed --only robust), ours only"
    for cw in "200+0 30" "200+0 50" "200+0 70" "150+50 50"; do
        set -- $cw
        case $1:$2 in 200+0:50) tg="t<=0.010" ;; 200+0:70) tg="t<=0.150" ;; 150+50:50) tg="t<=0.020" ;; *) tg=- ;; esac
        vals=$(awk -v c="$1" -v w="$2" '$1 == "RESULT" && $2 == "robust" && $3 == c && $4 == w {
            printf "%.9g %.9g %.9g\t%s samples, recall %s\n", $5, $6, $7, $9, $10; found = 1; exit }
            END { if (!found) print "n/a\t" }' "$TMP/robust.txt")
        t=$(echo "$vals" | cut -f1)
        note=$(echo "$vals" | cut -f2)
        row "robust $1 $2% wrong" "$t" "" "" "-" "" "$tg" "$note"
    done
    flush_rows
    echo "   median [min-max] over $SCENES seeded scene(s) per row (the spread includes the scenes' own variation);"
    echo "   wrong matches: views 2 and 3 matched to random features; recall = true inliers found."
    echo
fi

# ---------------------------------------------------------------- refine --

if want refine; then
    progress "refine: ours, Ceres"
    : >"$TMP/refine.txt"
    : >"$TMP/ceres.txt"
    mkdir -p "$TMP/start"
    sz=
    [ "$QUICK" = 1 ] && sz="--size 100 20"
    # shellcheck disable=SC2086
    run "$TMP/refine.txt" bench_refine "$BENCH/bench_refine" --runs "$REFINE_RUNS" --no-dense \
        --export "$TMP/start" $sz
    starts=$(ls "$TMP"/start/refine_*.txt 2>/dev/null)
    if [ -n "$CERES" ] && [ -n "$starts" ]; then
        # shellcheck disable=SC2086
        run "$TMP/ceres.txt" bench_ceres "$BENCH/bench_ceres" --converge-only --runs "$REFINE_RUNS" $starts
    fi
    echo "-- refine: tft_refine (bench_refine) vs Ceres (bench_ceres, converge rule) from the same start, same cost"
    # RESULT ours N M best median best_cpu iterations final it01 best01
    #   best01_cpu worst accepted (bench_refine.c)
    awk '$1 == "RESULT" && $2 == "ours"' "$TMP/refine.txt" |
    while read -r _ _ n m best med _ it fin _ _ _ worst acc _; do
        cline=$(awk -v n="$n" -v m="$m" '$1 == "RESULT" && $2 == "ceres" && $3 == n && $4 == m' \
            "$TMP/ceres.txt" | head -n 1)
        base=n/a
        [ -n "$CERES" ] || base=skipped
        bnote=
        note=$(awk -v a="$fin" -v it="$it" -v acc="$acc" 'BEGIN {
            printf "iterations: ours %d (%d accepted); final cost %.6f", it, acc, a }')
        if [ -n "$cline" ]; then
            # RESULT ceres N M best median best_cpu solves final (target
            #   rule: 5 fields) initial iterations termination worst
            #   accepted (bench_ceres.cc)
            set -- $cline
            base="$6 $5 ${18}" bnote="${16} it"
            note=$(awk -v a="$fin" -v b="$9" -v it="$it" -v acc="$acc" -v cit="${16}" \
                -v cacc="${19}" -v cls="$8" -v t="${17}" 'BEGIN {
                d = (b - a) / a; if (d < 0) d = -d
                printf "iterations: ours %d (%d accepted), Ceres %d (%d accepted, %d linear solves); ", it, acc, cit, cacc, cls
                printf "final cost %.6f, rel. diff %.1e%s; Ceres %s", a, d,
                    d <= 1e-9 ? "" : " (> 1e-9: NOT the same minimum)", t }')
        fi
        row "refine $n+$m" "$med $best $worst" "$it it" "Ceres" "$base" "$bnote" "r>=5,it" "$note"
        flush_rows
    done
    echo "   1 px noise, start: the paper-mode linear solution; cost = sum of squared pixel residuals;"
    echo "   Ceres: LM trust region, DENSE_SCHUR, analytic Jacobians, tolerances as ours, one thread."
    echo "   it = iterations: ours make one linear solve each; Ceres's count (Summary::iterations) can"
    echo "   leave out a last step that it solved for and stopped on, which its linear solves include."
    [ -n "$CERES" ] || echo "   Ceres: $CE_SKIP"
    echo
fi

if [ -n "$FAILED" ]; then
    echo "FAILED:$FAILED"
    exit 1
fi
exit 0
