#!/usr/bin/env bash
# valgrind memcheck over the whole Check suite: every suite of
# tests/support/suites.h in its own valgrind process (nproc at a time),
# in the suite's light mode (TFT_TEST_LIGHT=1: fewer statistical trials,
# strided allocation sweeps; every test and code path still runs), without
# Check's fork per test (CK_FORK=no: a leak check per forked test costs
# 5x the suite). Any memcheck error or definite/possible leak makes the
# process exit 99 and fails the run. Usage: .ci/valgrind.sh BUILD_DIR
set -euo pipefail
BUILD=${1:?usage: valgrind.sh BUILD_DIR}
cd "$(dirname "$0")/.."
command -v valgrind >/dev/null || sh .ci/setup
SUITES=$(sed -n 's/^Suite \*\([a-z0-9_]*\)_suite(void);$/\1/p' tests/support/suites.h)
LOG=$(mktemp -d)
run_one() {
  local s=$1 log=$2/$1.log
  if CK_FORK=no CK_RUN_SUITE=$s TFT_TEST_LIGHT=1 OPENBLAS_NUM_THREADS=1 \
     valgrind -q --error-exitcode=99 --leak-check=full \
       --errors-for-leak-kinds=definite,possible \
       "$3/tests/tft_tests" >"$log" 2>&1; then
    echo "memcheck $s: $(grep -o '[0-9]*%: Checks: [0-9]*, Failures: [0-9]*, Errors: [0-9]*' "$log")"
  else
    echo "memcheck $s: FAILED"; cat "$log"; return 1
  fi
}
export -f run_one
start=$(date +%s)
echo "$SUITES" | xargs -P "$(nproc)" -I{} bash -c 'run_one "$@"' _ {} "$LOG" "$BUILD"
echo "memcheck: $(echo "$SUITES" | wc -l) suites, 0 errors, $(( $(date +%s) - start )) s"
