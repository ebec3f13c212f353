#!/usr/bin/env bash
# footprint.sh BUILD_DIR - the core as an embedded build compiles it.
#
# The sources of src/base, mem, linalg, geom, lm, pipeline, robust and api
# (everything but the CLI) are compiled
# alone with -Os -ffunction-sections -fdata-sections -fstack-usage into
# BUILD_DIR/libtrifocal_core.a, then:
#  1. no object may reference stdio or process exit (nm -u: the printf
#     family, puts, fwrite, fopen, stdout, stderr, abort, exit, perror,
#     __assert_fail ...) and no core source may include <stdio.h>;
#  2. the text size of the library is printed (size -t);
#  3. the 10 largest stack frames (the .su files) are printed, and the run
#     fails if a frame exceeds STACK_BOUND bytes or is unbounded (GCC's
#     "dynamic" without ",bounded": a VLA or alloca; "dynamic,bounded" is a
#     fixed frame plus pushed call arguments, its figure is the bound).
#
# STACK_BOUND: the largest frame allowed to one function (documented in
# the README). Measured with GCC 12 at -Os: tfti_recompute_small (the
# Section 5.2 solve for fixed epipoles, on the stack so that the
# algebraic minimisation allocates nothing) 11.1 KiB, tfti_algebraic_
# epipoles 9.2 KiB, tfti_lm_evaluate 9.1 KiB, tfti_six_point 8.6 KiB;
# 12 KiB is the bound. (solve_in's two 27 x 27 snapshots, 17.7 KiB, moved
# to the heap.)
# Override with STACK_BOUND=<bytes> in the environment.
set -euo pipefail

STACK_BOUND=${STACK_BOUND:-12288}
CC=${CC:-cc}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
OUT=${1:?usage: footprint.sh BUILD_DIR}
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
OBJ="$OUT/footprint-obj"
LIB="$OUT/libtrifocal_core.a"
CORE_DIRS="base mem linalg geom lm pipeline robust api"
FLAGS=(-std=c99 -Os -ffunction-sections -fdata-sections -fstack-usage
       -fvisibility=hidden -DTFT_BUILDING -DNDEBUG -Wall
       -I"$ROOT/include" -I"$ROOT/src")
read -r -a LAPACKE_CFLAGS <<< "$(pkg-config --cflags lapacke 2>/dev/null || true)"

echo "== footprint: the core at -Os ($CC)"
rm -rf "$OBJ" "$LIB"
mkdir -p "$OBJ"
for d in $CORE_DIRS; do
  for src in "$ROOT/src/$d"/*.c; do
    [ -e "$src" ] || continue
    # Directory prefix: two folders may hold files of the same name.
    "$CC" "${FLAGS[@]}" ${LAPACKE_CFLAGS[@]+"${LAPACKE_CFLAGS[@]}"} -c "$src" \
          -o "$OBJ/${d}_$(basename "$src" .c).o"
  done
done
ar rcs "$LIB" "$OBJ"/*.o
echo "$(ls "$OBJ"/*.o | wc -l) objects -> $LIB"

echo "== no stdio, no process exit"
fail=0
if grep -rln '#[[:space:]]*include[[:space:]]*<stdio\.h>' \
     $(for d in $CORE_DIRS; do echo "$ROOT/src/$d"; done); then
  echo "FAIL: the core sources above include <stdio.h>"
  fail=1
fi
FORBIDDEN='^(printf|fprintf|sprintf|snprintf|vprintf|vfprintf|vsprintf|vsnprintf|dprintf|puts|fputs|fputc|putc|putchar|fwrite|fread|fopen|fdopen|freopen|fclose|fflush|fgets|fgetc|getc|getchar|ungetc|scanf|fscanf|sscanf|perror|setbuf|setvbuf|tmpfile|remove|rename|stdin|stdout|stderr|abort|exit|_exit|_Exit|quick_exit|atexit|at_quick_exit|__assert_fail|__assert_perror_fail|__.*printf_chk|__isoc99_.*scanf|__f.*_chk)$'
for o in "$OBJ"/*.o; do
  bad=$(nm -u "$o" | awk '{print $NF}' | sed 's/@.*//' | grep -E "$FORBIDDEN" || true)
  if [ -n "$bad" ]; then
    echo "FAIL: $(basename "$o") references: $(echo $bad)"
    fail=1
  fi
done
[ "$fail" = 0 ] && echo "none of the $(ls "$OBJ"/*.o | wc -l) objects references stdio or exit"

echo "== size of $LIB (size -t)"
size -t "$LIB" | awk 'END {print}' | awk '{printf "text %d B, data %d B, bss %d B (total %d B)\n", $1, $2, $3, $4}'

echo "== largest stack frames (bound $STACK_BOUND B)"
SU=$(cat "$OBJ"/*.su | sed "s|^$ROOT/||")
echo "$SU" | sort -t $'\t' -k2,2nr |
  awk -F '\t' 'NR <= 10 {printf "%8d B  %-16s %s\n", $2, $3, $1}'
over=$(echo "$SU" | awk -F '\t' -v b="$STACK_BOUND" '$2 > b || $3 == "dynamic"')
if [ -n "$over" ]; then
  echo "FAIL: frames over $STACK_BOUND B or unbounded:"
  echo "$over"
  fail=1
fi
[ "$fail" = 0 ] && echo "footprint OK"
exit "$fail"
