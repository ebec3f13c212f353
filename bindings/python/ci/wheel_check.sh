#!/usr/bin/env bash
# The wheel as a user gets it, end to end (CI runs this):
#   1. the sdist (python -m build --sdist) carries the C sources, and a
#      wheel builds from it alone, away from the repository;
#   2. pip wheel ./bindings/python gives a platform-tagged wheel holding
#      libtrifocal and the tft program;
#   3. auditwheel show, then auditwheel repair to the manylinux tag this
#      machine's glibc allows, OpenBLAS/LAPACKE bundled;
#   4. with every build tree deleted, the repaired wheel in a fresh venv
#      solves from an unrelated directory with no TRIFOCAL_LIBRARY or
#      LD_LIBRARY_PATH, using only the libraries inside it, and `tft` /
#      `python -m trifocal` print what the C CLI prints (ci/wheel_smoke.py).
#
#   bash bindings/python/ci/wheel_check.sh [WORKDIR]
#
# PYTHON: the interpreter for the venvs (default python3). TOOLS_VENV: a
# venv that already has build, auditwheel and patchelf (default: one is
# made in WORKDIR). TFT_CLI: the C CLI built from the repository, compared
# byte for byte when set.
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
PKG=$(dirname "$HERE")
ROOT=$(cd "$PKG/../.." && pwd)
WORK=${1:-$(mktemp -d)}
PY=${PYTHON:-python3}
rm -rf "$WORK"
mkdir -p "$WORK"
WORK=$(cd "$WORK" && pwd)
say() { echo "wheel_check: $*"; }

if [ -n "${TOOLS_VENV:-}" ]; then
  T="$TOOLS_VENV/bin"
else
  say "tools (build, auditwheel, patchelf) in $WORK/tools"
  "$PY" -m venv "$WORK/tools"
  T="$WORK/tools/bin"
  "$T/pip" install --quiet build auditwheel patchelf
fi
export PATH="$T:$PATH"               # auditwheel runs patchelf from PATH

say "1. sdist, and a wheel from the sdist alone"
python -m build --sdist --outdir "$WORK/sdist" "$PKG" >/dev/null
SDIST=$(ls "$WORK"/sdist/trifocal-*.tar.gz)
# (listings are read whole: grep -q would close a pipe under pipefail)
has() { grep -qx "$2" <<<"$1" || { say "$3 lacks ${2//\\/}"; exit 1; }; }
MEMBERS=$(tar -tzf "$SDIST" | sed 's|^[^/]*/||')
for f in CMakeLists.txt include/trifocal.h src/CMakeLists.txt \
         src/cli/CMakeLists.txt cmake/trifocal.pc.in examples/CMakeLists.txt; do
  has "$MEMBERS" "libtrifocal/$f" "the sdist"
done
mkdir "$WORK/sdist-src"
tar -xzf "$SDIST" -C "$WORK/sdist-src"
pip wheel --quiet --no-deps -w "$WORK/from-sdist" "$WORK"/sdist-src/trifocal-*
say "   $(basename "$SDIST") -> $(basename "$WORK"/from-sdist/*.whl)"

say "2. pip wheel ./bindings/python"
(cd "$ROOT" && pip wheel --quiet --no-deps -w "$WORK/dist" ./bindings/python)
WHEEL=$(ls "$WORK"/dist/trifocal-*.whl)
case "$WHEEL" in
  *-py3-none-linux_*.whl) ;;
  *) say "not a platform-tagged py3 wheel: $WHEEL"; exit 1 ;;
esac
MEMBERS=$(python -m zipfile -l "$WHEEL" | awk 'NR > 1 {print $1}')
for f in trifocal/libtrifocal.so.1 trifocal/bin/tft trifocal/_generated.py; do
  has "$MEMBERS" "$f" "the wheel"
done
say "   tag before repair: $(basename "$WHEEL")"

say "3. auditwheel show and repair"
auditwheel show "$WHEEL"
auditwheel repair --wheel-dir "$WORK/wheelhouse" "$WHEEL" >/dev/null
FIXED=$(ls "$WORK"/wheelhouse/trifocal-*.whl)
auditwheel show "$FIXED"
case "$FIXED" in
  *-py3-none-manylinux_*.whl) ;;
  *) say "auditwheel gave no manylinux tag: $FIXED"; exit 1 ;;
esac
MEMBERS=$(python -m zipfile -l "$FIXED" | awk 'NR > 1 {print $1}')
has "$MEMBERS" 'trifocal\.libs/libopenblas.*' "the repaired wheel"
has "$MEMBERS" 'trifocal\.libs/liblapacke.*' "the repaired wheel"
say "   tag after repair: $(basename "$FIXED")"

say "4. build trees deleted; the repaired wheel in a fresh venv"
rm -rf "$WORK/dist" "$WORK/from-sdist" "$WORK/sdist-src" "$WORK/sdist"
"$PY" -m venv "$WORK/venv"
"$WORK/venv/bin/pip" install --quiet "$FIXED"
mkdir "$WORK/elsewhere"
cp "$ROOT/bindings/demo_scene.txt" "$HERE/wheel_smoke.py" "$WORK/elsewhere/"
(
  cd "$WORK/elsewhere"
  env -u TRIFOCAL_LIBRARY -u LD_LIBRARY_PATH -u PYTHONPATH \
      PATH="$WORK/venv/bin:/usr/bin:/bin" \
      "$WORK/venv/bin/python" wheel_smoke.py demo_scene.txt ${TFT_CLI:+"$TFT_CLI"}
)
say "OK: $(basename "$FIXED")"
