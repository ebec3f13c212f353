#!/usr/bin/env bash
# footprint.sh BUILD_DIR - the core as embedded builds compile it.
#
# The sources of src/base, mem, linalg, geom, lm, pipeline, robust and api
# (everything but the CLI) are compiled alone, with -ffunction-sections
# -fdata-sections -fstack-usage -fcallgraph-info=su, for x86-64 (the host
# compiler, CC) and armhf Thumb-2 (ARM_CC, arm-linux-gnueabihf-gcc; -mthumb
# -march=armv7-a -mfpu=vfpv3-d16 -mfloat-abi=hard), each as the full core at
# -Os (MinSizeRel) and -O3 (Release) and as the minimal core
# (src/minimal.txt, -DTFT_MINIMAL) at -Os and -O3: eight archives under
# BUILD_DIR. Then, for every one of them:
#  1. no object may reference stdio or process exit (nm -u: the printf
#     family, puts, fwrite, fopen, stdout, stderr, abort, exit, perror,
#     __assert_fail ...) and no core source may include <stdio.h>;
#  2. no stack frame (the .su files) may exceed FRAME_BOUND bytes or be
#     unbounded (GCC's "dynamic" without ",bounded": a VLA or alloca;
#     "dynamic,bounded" is a fixed frame plus pushed call arguments, its
#     figure is the bound);
#  3. the deepest call chain of the public entry points (tft_*) is computed
#     from those frames and the call graph (.ci/stack_chains.py) and
#     printed; at -Os (MinSizeRel, where the embedded figures are taken) it
#     may not exceed CHAIN_BOUND bytes. Leaves, counted as 0 bytes: the
#     functions the core does not define (libc, libm, LAPACKE/BLAS: the
#     figure is the core's own stack; LAPACK's is measured apart, see 6)
#     and indirect calls to the caller's allocator hook; indirect calls to
#     the core's own functions (its two allocator hooks, normalize.c's
#     callbacks) are followed (stack_chains.py lists them);
#  4. the text size (size -t: code and read-only data) is printed; the
#     minimal core's on armhf at -Os may not exceed MINIMAL_TEXT_BOUND;
#  5. the external symbols the minimal core needs (nm -u less what it
#     defines) are listed, and any that is not libm, LAPACKE/BLAS, a libc
#     memory or string function, the default allocator's realloc/free or a
#     compiler runtime helper (__aeabi_*, the linker's GOT) fails the run.
#  6. A note, not a check: the stack OpenBLAS itself uses under the core's
#     LAPACK calls and the whole stack of solves, measured by painting
#     (.ci/lapack_stack.c, host only).
#
# Bounds (the README's embedded section states them): FRAME_BOUND 4 KiB,
# CHAIN_BOUND 12 KiB, MINIMAL_TEXT_BOUND 40 KiB (issue 14's goal); override
# in the environment. With the default ARM_CC the script installs the
# cross compiler and the armhf headers (.ci/cross_packages.sh armhf); it
# fails without them: the armhf figures are goals.
set -euo pipefail

FRAME_BOUND=${FRAME_BOUND:-4096}
CHAIN_BOUND=${CHAIN_BOUND:-12288}
MINIMAL_TEXT_BOUND=${MINIMAL_TEXT_BOUND:-40960}
CC=${CC:-cc}
ARM_CC=${ARM_CC:-arm-linux-gnueabihf-gcc}
ARM_FLAGS=(-mthumb -march=armv7-a -mfpu=vfpv3-d16 -mfloat-abi=hard)
ROOT=$(cd "$(dirname "$0")/.." && pwd)
OUT=${1:?usage: footprint.sh BUILD_DIR}
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
CORE_DIRS="base mem linalg geom lm pipeline robust api"
JOBS=$(nproc 2>/dev/null || echo 2)
fail=0

# The armhf headers (cblas.h is per architecture) and the cross compiler
# come from Debian multiarch, as for the cross tests.
if [ "$ARM_CC" = arm-linux-gnueabihf-gcc ]; then
  bash "$ROOT/.ci/cross_packages.sh" armhf >/dev/null
fi
command -v "$ARM_CC" >/dev/null 2>&1 || {
  echo "FAIL: no $ARM_CC (apt-get install gcc-arm-linux-gnueabihf)"; exit 1; }
read -r -a LAPACKE_CFLAGS <<< "$(pkg-config --cflags lapacke 2>/dev/null || true)"

# The sources of the full core (no left_out.c) or of the minimal one.
sources() {
  local left_out="" f
  if [ "$1" = minimal ]; then
    left_out=$(cd "$ROOT/src" && grep -v '^#' minimal.txt |
               while read -r g; do [ -n "$g" ] && ls $g; done)
  fi
  for d in $CORE_DIRS; do
    for f in "$ROOT/src/$d"/*.c; do
      [ -e "$f" ] || continue
      local rel=${f#"$ROOT/src/"}
      if [ "$1" = minimal ]; then
        grep -qxF "$rel" <<< "$left_out" && continue
      else
        [ "$(basename "$f")" = left_out.c ] && continue
      fi
      echo "$f"
    done
  done
}

# build NAME CC OPT full|minimal FLAGS...: objects, .su and .ci files and
# the archive libtrifocal_core.a under $OUT/NAME.
build() {
  local name=$1 cc=$2 opt=$3 kind=$4
  shift 4
  local dir="$OUT/$name" defs=(-DTFT_BUILDING -DNDEBUG)
  [ "$kind" = minimal ] && defs+=(-DTFT_MINIMAL)
  rm -rf "$dir"
  mkdir -p "$dir"
  # One compiler command per object (src obj), JOBS at a time.
  { printf '#!/bin/sh\nexec'
    printf ' %q' "$cc" -std=c99 "$opt" -ffunction-sections -fdata-sections \
      -fstack-usage -fcallgraph-info=su -fvisibility=hidden "${defs[@]}" \
      -Wall -I"$ROOT/include" -I"$ROOT/src" "$@"
    printf ' -c "$1" -o "$2"\n'; } > "$dir/cc.sh"
  chmod +x "$dir/cc.sh"
  sources "$kind" | while read -r src; do
    rel=${src#"$ROOT/src/"}
    # Folder prefix: two folders may hold files of the same name.
    echo "$src $dir/$(echo "${rel%.c}" | tr / _).o"
  done | xargs -P "$JOBS" -n 2 "$dir/cc.sh"
  ar rcs "$dir/libtrifocal_core.a" "$dir"/*.o
}

FORBIDDEN='^(printf|fprintf|sprintf|snprintf|vprintf|vfprintf|vsprintf|vsnprintf|dprintf|puts|fputs|fputc|putc|putchar|fwrite|fread|fopen|fdopen|freopen|fclose|fflush|fgets|fgetc|getc|getchar|ungetc|scanf|fscanf|sscanf|perror|setbuf|setvbuf|tmpfile|remove|rename|stdin|stdout|stderr|abort|exit|_exit|_Exit|quick_exit|atexit|at_quick_exit|__assert_fail|__assert_perror_fail|__.*printf_chk|__isoc99_.*scanf|__f.*_chk)$'
# What the minimal core may need from outside: libm, LAPACKE/BLAS, libc
# memory and string functions, the default allocator's realloc and free,
# the compiler's runtime helpers (ARM EABI division) and the linker's GOT.
LIBM='sqrt|cbrt|hypot|fabs|floor|ceil|round|lround|trunc|fmod|fmin|fmax|exp|expm1|log|log1p|log10|log2|pow|sin|cos|tan|sincos|asin|acos|atan|atan2|copysign|nextafter|frexp|ldexp|scalbn|isnan|isinf|finite'
ALLOWED="^(($LIBM)f?|LAPACKE_[a-z0-9_]+|cblas_[a-z0-9_]+|[sdcz][a-z0-9]+_|mem(cpy|move|set|cmp|chr)|str(len|cmp|ncmp|chr|rchr)|realloc|free|__aeabi_[a-z0-9]+|_GLOBAL_OFFSET_TABLE_)\$"

# The external symbols of archive $1: undefined and not defined in it.
externals() {
  local nm=$2
  comm -23 <("$nm" -u "$1" | awk 'NF == 2 {print $2}' | sed 's/@.*//' |
             sort -u) \
           <("$nm" --defined-only "$1" | awk 'NF == 3 {print $3}' | sort -u)
}

# check NAME NM full|minimal OPT: the checks of the header on $OUT/NAME.
check() {
  local name=$1 nm=$2 kind=$3 opt=$4 dir="$OUT/$1" bad text
  echo "== $name ($(ls "$dir"/*.o | wc -l) objects)"
  for o in "$dir"/*.o; do
    bad=$("$nm" -u "$o" | awk '{print $NF}' | sed 's/@.*//' |
          grep -E "$FORBIDDEN" || true)
    if [ -n "$bad" ]; then
      echo "FAIL: $(basename "$o") references: $(echo $bad)"
      fail=1
    fi
  done
  text=$(size -t "$dir/libtrifocal_core.a" | awk 'END {print $1}')
  size -t "$dir/libtrifocal_core.a" |
    awk 'END {printf "text %d B (%.1f KiB), data %d B\n", $1, $1 / 1024, $2}'
  if [ "$name" = armhf-minimal-Os ] && [ "$text" -gt "$MINIMAL_TEXT_BOUND" ]; then
    echo "FAIL: minimal core text $text B > $MINIMAL_TEXT_BOUND B"
    fail=1
  fi
  echo "largest frames:"
  cat "$dir"/*.su | sed "s|^$ROOT/||" | sort -t $'\t' -k2,2nr |
    awk -F '\t' 'NR <= 4 {printf "  %6d B  %-16s %s\n", $2, $3, $1}'
  local chain=(--chain-bound "$CHAIN_BOUND")
  [ "$opt" = -Os ] || chain=(--chain-bound 0 --brief) # Release: not bounded
  if ! python3 "$ROOT/.ci/stack_chains.py" --root "$ROOT" --top 4 \
         --frame-bound "$FRAME_BOUND" "${chain[@]}" "$dir"/*.ci; then
    fail=1
  fi
  if [ "$kind" = minimal ]; then
    bad=$(externals "$dir/libtrifocal_core.a" "$nm" | grep -vE "$ALLOWED" || true)
    echo "external symbols: $(externals "$dir/libtrifocal_core.a" "$nm" | tr '\n' ' ')"
    if [ -n "$bad" ]; then
      echo "FAIL: the minimal core needs $(echo $bad)"
      fail=1
    fi
  fi
}

echo "== no core source includes <stdio.h>"
if grep -rln '#[[:space:]]*include[[:space:]]*<stdio\.h>' \
     $(for d in $CORE_DIRS; do echo "$ROOT/src/$d"; done); then
  echo "FAIL: the core sources above include <stdio.h>"
  fail=1
fi

ARM_NM=${ARM_CC%gcc}nm
for kind in full minimal; do
  for opt in -Os -O3; do
    build "x86-64-$kind$opt" "$CC" "$opt" "$kind" ${LAPACKE_CFLAGS[@]+"${LAPACKE_CFLAGS[@]}"}
    check "x86-64-$kind$opt" nm "$kind" "$opt"
    build "armhf-$kind$opt" "$ARM_CC" "$opt" "$kind" "${ARM_FLAGS[@]}"
    check "armhf-$kind$opt" "$ARM_NM" "$kind" "$opt"
  done
done

# note ARCH CC RUNNER FLAGS...: .ci/lapack_stack.c against ARCH's full
# core at -Os, run (through RUNNER: qemu-arm for armhf).
note() {
  local arch=$1 cc=$2 runner=$3
  shift 3
  echo "== note: stack painted by OpenBLAS's calls and whole solves ($arch)"
  if "$cc" -std=c99 -O2 "$@" -o "$OUT/lapack_stack-$arch" \
       "$ROOT/.ci/lapack_stack.c" -I"$ROOT/include" \
       "$OUT/$arch-full-Os/libtrifocal_core.a" -llapacke -lopenblas -lm \
       -lpthread 2>"$OUT/lapack_stack-$arch.log"; then
    OPENBLAS_NUM_THREADS=1 $runner "$OUT/lapack_stack-$arch" ||
      echo "(the measurement failed)"
  else
    echo "(not built: $(head -1 "$OUT/lapack_stack-$arch.log"))"
  fi
}
note x86-64 "$CC" "" ${LAPACKE_CFLAGS[@]+"${LAPACKE_CFLAGS[@]}"}
# qemu-arm without -L: the multiarch armhf loader serves (issue 14).
if command -v qemu-arm >/dev/null 2>&1; then
  note armhf "$ARM_CC" qemu-arm "${ARM_FLAGS[@]}"
else
  echo "== note: no qemu-arm, OpenBLAS's armhf stack not measured"
fi

[ "$fail" = 0 ] && echo "footprint OK"
exit "$fail"
