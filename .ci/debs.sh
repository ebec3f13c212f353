#!/usr/bin/env bash
# The packages of cmake/packaging.cmake, made, checked, installed and used.
# Usage: .ci/debs.sh BUILD   (BUILD: a built tree of this repository)
#
# 1. .tar.gz: `cpack -G TGZ` in BUILD; the archive must hold what
#    `cmake --install BUILD` installs; unpacked in a temporary folder it
#    serves find_package (examples/installed/), pkg-config (rpath from the
#    .pc file) and its own bin/tft, also after being moved.
# 2. .deb set: BUILD/deb is configured with prefix /usr (library and CLI
#    only) and `cpack -G DEB` makes libtrifocal<ABI>, libtrifocal-dev and
#    trifocal-tools. Checked: every installed file in exactly one package,
#    the file libtrifocal.so.<release> with SONAME libtrifocal.so.<ABI>
#    (the header's TFT_ABI_VERSION) in the package named after it, its
#    shlibs line and ldconfig trigger, the dependencies, no rpath.
# 3. The debs installed with dpkg (as root; apt-get fetches any missing
#    dependency), examples/installed/ and examples/minimal.c built against
#    the system copy (find_package, pkg-config, no variable) and run,
#    /usr/bin/tft run, then the packages purged and the machine checked
#    clean, also when a step fails.
# TFT_LINTIAN=1 also runs lintian (if installed) and fails on its errors.
set -euo pipefail
BUILD=$(cd "${1:?usage: debs.sh BUILD}" && pwd)
cd "$(dirname "$0")/.."
T0=$SECONDS
field() { sed -n "s/^#define TFT_$1 \([0-9]*\)$/\1/p" include/trifocal.h; }
V="$(field VERSION_MAJOR).$(field VERSION_MINOR).$(field VERSION_PATCH)"
ABI=$(field ABI_VERSION)
RUNTIME=libtrifocal$ABI
PKGS="trifocal-tools libtrifocal-dev $RUNTIME"
OUT=$BUILD/packages
TMP=$(mktemp -d)
fail() { echo "debs.sh: $*" >&2; exit 1; }
# Files and symlinks below a folder, relative to it, sorted.
listing() { (cd "$1" && find . ! -type d | sed 's|^\./||' | sort); }

# cpack_in TREE GENERATOR: the packages into $OUT, the log shown on failure.
cpack_in() {
  (cd "$1" && cpack -G "$2" -B "$OUT" >"$TMP/cpack-$2.log" 2>&1) ||
    { cat "$TMP/cpack-$2.log" >&2; fail "cpack -G $2 in $1 failed"; }
}

# ---- 1. the tarball ----------------------------------------------------------
tarball() {
  rm -rf "$OUT" && mkdir -p "$OUT"
  cpack_in "$BUILD" TGZ
  local tgz=("$OUT"/trifocal-"$V"-*.tar.gz) top
  top=$(basename "${tgz[0]}" .tar.gz)
  mkdir "$TMP/tgz" "$TMP/ref"
  tar -xzf "${tgz[0]}" -C "$TMP/tgz"
  DESTDIR="$TMP/ref" cmake --install "$BUILD" --prefix /p >/dev/null
  diff <(listing "$TMP/ref/p") <(listing "$TMP/tgz/$top") >&2 ||
    fail "the tarball differs from cmake --install"
  local p="$TMP/tgz/$top" lib
  lib=$(sed -n 's/^CMAKE_INSTALL_LIBDIR:PATH=//p' "$BUILD/CMakeCache.txt")
  consume "$TMP/tgz-use" "$p/$lib/cmake/trifocal" -DCMAKE_PREFIX_PATH="$p"
  PKG_CONFIG_PATH="$p/$lib/pkgconfig" pc_program "$TMP/tgz-use/minimal_pc"
  mv "$p" "$TMP/moved"
  tft_runs "$TMP/moved/bin/tft"
  echo "tarball $(basename "${tgz[0]}"): find_package, pkg-config and tft OK"
}

# consume DIR CONFIG_DIR [CMAKE_ARG...]: examples/installed/ built in DIR
# and run; find_package must have found CONFIG_DIR.
consume() {
  local dir=$1 want=$2 found; shift 2
  env -u CMAKE_PREFIX_PATH -u PKG_CONFIG_PATH \
    cmake -S examples/installed -B "$dir" "$@" >/dev/null
  found=$(sed -n 's/^trifocal_DIR:PATH=//p' "$dir/CMakeCache.txt")
  [ "$found" = "$want" ] || fail "find_package found $found, not $want"
  cmake --build "$dir" >/dev/null
  env -u LD_LIBRARY_PATH "$dir/minimal" >/dev/null
}

# examples/minimal.c through pkg-config (PKG_CONFIG_PATH as given), run
# with no loader variable.
pc_program() {
  # shellcheck disable=SC2046 # pkg-config's flags are words
  cc -std=c99 -Wall -Werror examples/minimal.c -o "$1" \
     $(pkg-config --cflags --libs trifocal)
  env -u LD_LIBRARY_PATH "$1" >/dev/null
}

tft_runs() {
  local got
  got=$(env -u LD_LIBRARY_PATH "$1" --version)
  [ "$got" = "tft $V (libtrifocal $V, ABI $ABI)" ] || fail "$1 --version: $got"
  env -u LD_LIBRARY_PATH "$1" solve bindings/demo_scene.txt >/dev/null
}

# ---- 2. the Debian packages --------------------------------------------------
make_debs() {
  cmake -S . -B "$BUILD/deb" -DCMAKE_BUILD_TYPE=Release \
        -DCMAKE_INSTALL_PREFIX=/usr -DTFT_BUILD_TESTS=OFF \
        -DTFT_BUILD_BENCH=OFF -DCMAKE_SKIP_INSTALL_ALL_DEPENDENCY=ON >/dev/null
  cmake --build "$BUILD/deb" -j"$(nproc)" --target trifocal trifocal_static tft >/dev/null
  cpack_in "$BUILD/deb" DEB
  ARCH=$(dpkg --print-architecture)
  # GNUInstallDirs' libdir for /usr: lib/<multiarch> on Debian
  LIBDIR=$(sed -n 's/^CMAKE_INSTALL_LIBDIR:PATH=//p' "$BUILD/deb/CMakeCache.txt")
  for p in $PKGS; do
    DEB[$p]=$OUT/${p}_${V}_$ARCH.deb
    [ -f "${DEB[$p]}" ] || fail "no ${DEB[$p]}"
    dpkg-deb -x "${DEB[$p]}" "$TMP/deb/$p"
  done
}

check_coverage() {
  DESTDIR="$TMP/deb/all" cmake --install "$BUILD/deb" >/dev/null
  diff <(listing "$TMP/deb/all") \
       <(for p in $PKGS; do listing "$TMP/deb/$p"; done | sort) >&2 ||
    fail "cmake --install and the packages differ (a file in no or two packages)"
}

check_runtime() {
  local d=$TMP/deb/$RUNTIME/usr/$LIBDIR soname
  [ "$(listing "$d")" = "$(printf 'libtrifocal.so.%s\nlibtrifocal.so.%s' "$ABI" "$V")" ] ||
    fail "$RUNTIME must hold libtrifocal.so.$V and libtrifocal.so.$ABI only"
  [ "$(readlink "$d/libtrifocal.so.$ABI")" = "libtrifocal.so.$V" ] ||
    fail "libtrifocal.so.$ABI does not point to libtrifocal.so.$V"
  soname=$(readelf -d "$d/libtrifocal.so.$V" | sed -n 's/.*(SONAME).*\[\(.*\)\]/\1/p')
  [ "$soname" = "libtrifocal.so.$ABI" ] || fail "SONAME $soname, not libtrifocal.so.$ABI"
  # Debian Policy 8.1: SONAME libNAME.so.N lives in package libNAMEN, and
  # its shlibs line says so.
  [ "$(dpkg-deb -I "${DEB[$RUNTIME]}" shlibs)" = "libtrifocal $ABI $RUNTIME (>= $V)" ] ||
    fail "shlibs of $RUNTIME: $(dpkg-deb -I "${DEB[$RUNTIME]}" shlibs)"
  dpkg-deb -I "${DEB[$RUNTIME]}" triggers | grep -qx 'activate-noawait ldconfig' ||
    fail "$RUNTIME has no ldconfig trigger"
  no_rpath "$d/libtrifocal.so.$V"
  depends "$RUNTIME" 'liblapacke' 'libopenblas0'
}

check_dev() {
  local d=$TMP/deb/libtrifocal-dev/usr
  cmp include/trifocal.h "$d/include/trifocal.h"
  [ "$(readlink "$d/$LIBDIR/libtrifocal.so")" = "libtrifocal.so.$ABI" ] ||
    fail "libtrifocal.so does not point to the SONAME"
  for f in libtrifocal.a pkgconfig/trifocal.pc cmake/trifocal/trifocalConfig.cmake \
           cmake/trifocal/trifocalConfigVersion.cmake cmake/trifocal/trifocalTargets.cmake; do
    [ -f "$d/$LIBDIR/$f" ] || fail "libtrifocal-dev lacks $LIBDIR/$f"
  done
  ! grep -q rpath "$d/$LIBDIR/pkgconfig/trifocal.pc" || fail "trifocal.pc adds an rpath in /usr"
  depends libtrifocal-dev "$RUNTIME (= $V)" 'liblapacke-dev' 'libopenblas-dev'
}

check_tools() {
  [ "$(listing "$TMP/deb/trifocal-tools")" = "usr/bin/tft" ] || fail "trifocal-tools: not just usr/bin/tft"
  no_rpath "$TMP/deb/trifocal-tools/usr/bin/tft"
  depends trifocal-tools "$RUNTIME (>= $V)"
}

no_rpath() {
  ! readelf -d "$1" | grep -qE '\((RPATH|RUNPATH)\)' || fail "$1 has an rpath"
}

# depends PACKAGE ENTRY...: each ENTRY starts an item of Depends.
depends() {
  local p=$1 dep item; shift
  dep=$(dpkg-deb -f "${DEB[$p]}" Depends)
  for item in "$@"; do
    grep -qE "(^|, )$(printf '%s' "$item" | sed 's/[().]/\\&/g')" <<<"$dep" ||
      fail "$p Depends ($dep) lacks $item"
  done
}

# ---- 3. installed on this machine ----------------------------------------------
installed() { dpkg-query -W -f='${Status}\n' "$1" 2>/dev/null | grep -q 'ok installed'; }

purge() {
  local p
  for p in $PKGS; do
    if dpkg-query -W "$p" >/dev/null 2>&1; then dpkg --purge "$p" >/dev/null; fi
  done
}

install_debs() {
  local p
  purge # a run that was killed may have left them
  for f in /usr/include/trifocal.h "/usr/$LIBDIR/libtrifocal.so.$ABI" /usr/bin/tft; do
    [ ! -e "$f" ] || fail "$f exists outside these packages; not overwriting it"
  done
  trap 'purge; rm -rf "$TMP"' EXIT
  if ! dpkg -i "${DEB[$RUNTIME]}" "${DEB[libtrifocal-dev]}" "${DEB[trifocal-tools]}" >/dev/null; then
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq -f >/dev/null
  fi
  for p in $PKGS; do installed "$p" || fail "$p did not install"; done
}

use_system_copy() {
  consume "$TMP/sys-use" "/usr/$LIBDIR/cmake/trifocal"
  local lib
  lib=$(ldd "$TMP/sys-use/minimal" | awk -v so="libtrifocal.so.$ABI" '$1 == so { print $3 }')
  [ "$(readlink -f "$lib")" = "$(readlink -f "/usr/$LIBDIR/libtrifocal.so.$ABI")" ] ||
    fail "minimal loads '$lib', not /usr/$LIBDIR/libtrifocal.so.$ABI"
  (unset PKG_CONFIG_PATH; pc_program "$TMP/minimal_pc")
  no_rpath "$TMP/minimal_pc"
  tft_runs /usr/bin/tft
}

check_clean() {
  local p left
  for p in $PKGS; do ! dpkg-query -W "$p" >/dev/null 2>&1 || fail "$p still known to dpkg"; done
  left=$(ls /usr/include/trifocal.h /usr/bin/tft "/usr/$LIBDIR"/libtrifocal* \
            "/usr/$LIBDIR/cmake/trifocal" 2>/dev/null || true)
  [ -z "$left" ] || fail "left behind: $left"
  ! ldconfig -p | grep -q libtrifocal || fail "ldconfig still lists libtrifocal"
}

lintian_errors() {
  [ "${TFT_LINTIAN:-0}" = 1 ] && command -v lintian >/dev/null || return 0
  ! lintian "${DEB[@]}" 2>/dev/null | grep '^E:' || fail "lintian errors"
}

# dpkg -i needs root; CPack's DEB generator needs dpkg-shlibdeps and file.
[ "$(id -u)" -eq 0 ] || fail "run as root (dpkg -i, dpkg --purge)"
tools=""
command -v dpkg-shlibdeps >/dev/null || tools="$tools dpkg-dev"
command -v file >/dev/null || tools="$tools file"
if [ -n "$tools" ]; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $tools >/dev/null
fi
declare -A DEB
mkdir -p "$TMP/deb"
trap 'rm -rf "$TMP"' EXIT
tarball
make_debs
check_coverage
check_runtime
check_dev
check_tools
lintian_errors
echo "debs: $(cd "$OUT" && ls ./*.deb | sed 's|^\./||' | tr '\n' ' ')checked (SONAME libtrifocal.so.$ABI, shlibs, dependencies, no rpath)"
install_debs
use_system_copy
purge
trap 'rm -rf "$TMP"' EXIT
check_clean
echo "debs installed, used (find_package, pkg-config, tft) and purged; $((SECONDS - T0)) s"
