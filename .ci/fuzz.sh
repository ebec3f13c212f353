#!/usr/bin/env bash
# libFuzzer run (tests/fuzz): builds the targets with clang, ASan and UBSan
# in their own build folder, then runs each one for TFT_FUZZ_SECONDS
# (default 60) on a temporary copy of its seed corpus. Fails on any crash,
# broken contract, leak, timeout, memory blow-up or sanitizer report.
#   TFT_FUZZ_SECONDS  time per target (s)       TFT_FUZZ_BUILD  build folder
#   TFT_FUZZ_TARGETS  "parse api" or a subset
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
SECS="${TFT_FUZZ_SECONDS:-60}"
BUILD="${TFT_FUZZ_BUILD:-$ROOT/build-fuzz}"
TARGETS="${TFT_FUZZ_TARGETS:-parse api}"

if ! command -v clang >/dev/null 2>&1; then
  echo "== installing clang (Debian package clang)"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq >/dev/null
  apt-get install -y -qq clang >/dev/null
fi

echo "== fuzz build ($BUILD)"
CC=clang cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DTFT_FUZZ=ON -DTFT_WERROR=ON -DTFT_BUILD_TESTS=OFF \
  -DTFT_BUILD_BENCH=OFF -DTFT_BUILD_CLI=OFF >/dev/null
cmake --build "$BUILD" -j2 --target $(printf 'fuzz_%s ' $TARGETS) >/dev/null

# One BLAS thread: inputs are small, and runs stay reproducible.
export OPENBLAS_NUM_THREADS=1
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:allocator_may_return_null=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ARTIFACTS="$BUILD/fuzz-artifacts"
FINDING='ERROR: (libFuzzer|AddressSanitizer|LeakSanitizer)|runtime error|contract broken'
mkdir -p "$ARTIFACTS"

status=0 passed=0 failed=0
for t in $TARGETS; do
  work=$(mktemp -d)
  cp tests/fuzz/corpus/"$t"/* "$work"/
  log="$BUILD/fuzz_$t.log"
  echo "== fuzz_$t for ${SECS}s (seeds: $(ls "$work" | wc -l))"
  rc=0
  "$BUILD/tests/fuzz/fuzz_$t" "$work" -max_total_time="$SECS" \
    -detect_leaks=1 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$ARTIFACTS/$t-" >"$log" 2>&1 || rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  echo "fuzz_$t: ${execs:-?} executions, exit $rc"
  if [ "$rc" -ne 0 ] || grep -qE "$FINDING" "$log"; then
    echo "fuzz_$t FAILED; the end of its log ($log):"
    tail -n 60 "$log"
    ls -l "$ARTIFACTS" || true
    status=1 failed=$((failed + 1))
  else
    passed=$((passed + 1))
  fi
  rm -rf "$work"
done
echo "fuzz: $passed passed, $failed failed"
exit "$status"
