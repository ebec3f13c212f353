#!/usr/bin/env bash
# cross.sh ARCH - cross-build libtrifocal for ARCH (armhf: 32-bit ARM
# hard-float, Thumb-2; arm64: AArch64) and run its tests under qemu-user.
#
#  1. install (.ci/cross_packages.sh, idempotent, Debian multiarch): the
#     cross compiler, qemu-user and ARCH's libc6-dev, libopenblas-dev,
#     liblapacke-dev and check;
#  2. configure build-ARCH with cmake/toolchain-ARCH.cmake (Release,
#     -Werror, no benchmarks, no fuzzers) and build it;
#  3. armhf: no object of the build may call the 32-bit-offset form of a
#     file function (fopen, stat, readdir, fseeko ... instead of fopen64,
#     stat64, readdir64 ...): every program has large-file support;
#  4. ctest through the emulator, nproc tests at a time: the Check suite
#     in light mode, one test per suite (unit_<suite>: the vectors suite
#     must have checked the conformance vectors, the files suite reads a
#     2 GiB input file), the CLI tests with the vectors (cli), noheap,
#     threads and the examples (minimal, solve_file, and on the real data
#     vgg_triples and robust_house). The paper's experiments
#     (paper_graphs_quick, weighting_quick: 2.2 CPU-minutes more for both
#     targets) only with TFT_CROSS_EXPERIMENTS=1;
#  5. with a native build at build/ (CI's), every vector and the bindings'
#     demo scene are solved by both tft programs (paper mode unrefined,
#     and the defaults), which must agree to the vectors' tolerances
#     (tests/cli/compare_vector.py);
#  6. the time of each phase and of each test.
#
# Vectors: $TFT_VECTORS_DIR, else ../shared/vectors (required); real
# data: $TFT_DATA_DIR, else ../shared/data (used when present).
# Usage: .ci/cross.sh armhf|arm64
set -euo pipefail
ARCH=${1:-}
case "$ARCH" in
  armhf) TRIPLET=arm-linux-gnueabihf QEMU=qemu-arm ;;
  arm64) TRIPLET=aarch64-linux-gnu QEMU=qemu-aarch64 ;;
  *) echo "usage: .ci/cross.sh armhf|arm64" >&2; exit 64 ;;
esac
cd "$(dirname "$0")/.."
ROOT=$PWD
SHARED="${TFT_SHARED:-$ROOT/../shared}"
VEC="${TFT_VECTORS_DIR:-$SHARED/vectors}"
DATA="${TFT_DATA_DIR:-$SHARED/data}"
BUILD="$ROOT/build-$ARCH"
JOBS=$(nproc)
TMP=$(mktemp -d "${TMPDIR:-/tmp}/tftcross.XXXXXX")
trap 'rm -rf "$TMP"' EXIT
[ -d "$VEC" ] || { echo "cross $ARCH: vectors folder $VEC absent"; exit 1; }
VEC=$(cd "$VEC" && pwd)

TIMES=""
CPU0=0
now() { date +%s.%N; }
# cpu_read: CPU seconds (user + system) of this shell's finished
# children, from the output of bash's times, which done_phase writes: it
# must run in this shell (a subshell has accounts of its own).
cpu_read() {
  tail -1 "$TMP/times" | awk '{
    for (i = 1; i <= 2; i++) { split($i, a, "m"); s += a[1] * 60 + a[2] }
    printf "%.1f", s }'
}
# done_phase NAME START: record and print the time since START and the
# CPU time since the last phase (which, unlike the elapsed time, does not
# grow with other load on the machine).
done_phase() {
  local t c
  t=$(awk -v a="$2" -v b="$(now)" 'BEGIN {printf "%.1f", b - a}')
  times >"$TMP/times"
  c=$(cpu_read)
  TIMES="$TIMES$1 $t s (CPU $(awk -v a="$CPU0" -v b="$c" \
    'BEGIN {printf "%.1f", b - a}') s), "
  CPU0=$c
  echo "cross $ARCH: $1 took $t s"
}
START=$(now)

echo "== cross $ARCH: packages"
t=$(now)
bash .ci/cross_packages.sh "$ARCH"
done_phase install "$t"

echo "== cross $ARCH: configure and build ($BUILD)"
t=$(now)
cmake -S . -B "$BUILD" \
      -DCMAKE_TOOLCHAIN_FILE="$ROOT/cmake/toolchain-$ARCH.cmake" \
      -DCMAKE_BUILD_TYPE=Release -DTFT_WERROR=ON -DTFT_BUILD_BENCH=OFF \
      -DTFT_FUZZ=OFF -DTFT_VECTORS_DIR="$VEC" -DTFT_DATA_DIR="$DATA" \
      >/dev/null
done_phase configure "$t"
t=$(now)
cmake --build "$BUILD" -j"$JOBS" >/dev/null
done_phase build "$t"
LIB=$(find "$BUILD/src" -name 'libtrifocal.so.*.*' | head -1)
"$TRIPLET-readelf" -h "$LIB" |
  sed -n 's/^ *\(Class\|Machine\|Flags\): *//p' | paste -sd' ' |
  sed "s|^|$(basename "$LIB"): |"
if [ "$ARCH" = armhf ]; then # the compiler's default code: Thumb-2
  "$TRIPLET-readelf" -A "$LIB" |
    sed -n 's/^ *Tag_\(CPU_name\|THUMB_ISA_use\|FP_arch\|ABI_VFP_args\): /\1 /p' |
    paste -sd',' | sed 's/,/, /g'
  "$TRIPLET-readelf" -sW "$LIB" | awk '$4 == "FUNC" && $7 != "UND" {n++;
    if (index("13579bdf", substr($2, length($2)))) t++}
    END {print t + 0 " of " n " functions are Thumb code (odd address)"}'
fi

if [ "$ARCH" = armhf ]; then
  echo "== cross $ARCH: large-file support in every object"
  # The 32-bit-offset names of the functions that have a *64 twin; with
  # _FILE_OFFSET_BITS=64 glibc's headers rename the calls to the twins.
  FUNCS='open|openat|creat|fopen|freopen|fseeko|ftello|fgetpos|fsetpos'
  FUNCS="$FUNCS|tmpfile|mkstemp|mkostemp|mkstemps|mkostemps|stat|fstat"
  FUNCS="$FUNCS|lstat|fstatat|statfs|fstatfs|statvfs|fstatvfs|readdir"
  FUNCS="$FUNCS|readdir_r|scandir|scandirat|alphasort|versionsort|glob"
  FUNCS="$FUNCS|globfree|ftw|nftw|lseek|pread|pwrite|preadv|pwritev"
  FUNCS="$FUNCS|truncate|ftruncate|lockf|fcntl|posix_fadvise"
  FUNCS="$FUNCS|posix_fallocate|mmap|sendfile|getrlimit|setrlimit|prlimit"
  find "$BUILD" -name '*.o' -print0 | xargs -0 "$TRIPLET-nm" -A -u |
    awk '{sub(/:$/, "", $1); print $NF, $1}' | sed 's/@[^ ]*//' \
    >"$TMP/undef"
  grep -E "^($FUNCS) " "$TMP/undef" >"$TMP/nonlfs" || true
  if [ -s "$TMP/nonlfs" ]; then
    echo "FAIL: calls without large-file support (function, object):"
    sed "s|$BUILD/||" "$TMP/nonlfs"
    exit 1
  fi
  echo "$(find "$BUILD" -name '*.o' | wc -l) objects:" \
       "$(grep -cE "^($FUNCS)64 " "$TMP/undef" || true) calls to the" \
       "*64 functions, none to their 32-bit forms"
fi

echo "== cross $ARCH: ctest under $QEMU (light mode, $JOBS at a time)"
t=$(now)
EXCLUDE='^(paper_graphs_quick|weighting_quick)$'
[ "${TFT_CROSS_EXPERIMENTS:-0}" = 1 ] && EXCLUDE='^$'
# OPENBLAS_NUM_THREADS=1: one BLAS thread per emulated process (the
# matrices are small). CK_TIMEOUT_MULTIPLIER: Check's per-test limit,
# sized for sanitizer builds, doubled for the emulator.
status=0
TFT_TEST_LIGHT=1 OPENBLAS_NUM_THREADS=1 CK_TIMEOUT_MULTIPLIER=2 \
TFT_VECTORS_DIR="$VEC" TFT_DATA_DIR="$DATA" \
  ctest --test-dir "$BUILD" --output-on-failure -j"$JOBS" -E "$EXCLUDE" \
  >"$TMP/ctest" 2>&1 || status=$?
cat "$TMP/ctest"
done_phase ctest "$t"
TESTS=$(sed -n 's/^ *[0-9]*\/[0-9]* Test *#[0-9]*: \([a-z_0-9]*\) [ .]*\**\([A-Za-z]*\).* \([0-9.]*\) sec$/\1 \3 s (\2)/p' \
          "$TMP/ctest" | paste -sd, | sed 's/,/, /g')
[ "$status" -eq 0 ] || { echo "cross $ARCH: ctest FAILED"; exit 1; }
LOG="$BUILD/Testing/Temporary/LastTest.log"
nvec=$(sed -n 's/^vectors: \([0-9]*\) vectors checked in .*/\1/p' "$LOG" |
         head -1)
ncli=$(grep -c '^ok   - vector [^ ]*$' "$LOG" || true)
if [ "${nvec:-0}" -eq 0 ] || [ "$ncli" -eq 0 ]; then
  echo "cross $ARCH: the conformance vectors did not run" \
       "(Check suite: ${nvec:-0}, CLI: $ncli)"
  exit 1
fi
echo "conformance vectors: $nvec in the Check suite, $ncli through the CLI"
grep -E '^noheap: (no allocator call|FAILED)' "$LOG" || true

HOST_TFT="$ROOT/build/src/cli/tft"
if [ -x "$HOST_TFT" ] && "$HOST_TFT" version >/dev/null 2>&1; then
  echo "== cross $ARCH: tft on $ARCH against tft on $(uname -m)"
  t=$(now)
  n=0
  for f in "$VEC"/*.txt bindings/demo_scene.txt; do
    for opts in "--paper --no-refine" ""; do
      # shellcheck disable=SC2086
      "$HOST_TFT" solve $opts "$f" >"$TMP/host.json"
      # shellcheck disable=SC2086
      OPENBLAS_NUM_THREADS=1 "$QEMU" "$BUILD/src/cli/tft" solve $opts "$f" \
        >"$TMP/target.json"
      python3 -c 'import json, sys
d = json.load(open(sys.argv[1]))
json.dump({"tensor": d["tensor"], "tensor_linear": d["tensor_linear"],
           "epipoles": d["epipoles"], "fundamental": d["fundamental"],
           "residuals_linear": d["residuals"]["linear"]}, sys.stdout)' \
        "$TMP/host.json" >"$TMP/want.json"
      if ! python3 tests/cli/compare_vector.py "$TMP/target.json" \
             "$TMP/want.json"; then
        echo "FAIL: tft solve $opts $(basename "$f"): $ARCH differs"
        exit 1
      fi
      n=$((n + 1))
    done
  done
  echo "$n solves agree (tensors, epipoles and fundamental matrices to" \
       "1e-8, linear residuals to 1e-5)"
  done_phase compare "$t"
else
  echo "skip - no native build/src/cli/tft: not compared with $(uname -m)"
fi

CPU0=0
done_phase total "$START"
echo "cross $ARCH times: ${TIMES%, }"
echo "cross $ARCH tests: $TESTS"
