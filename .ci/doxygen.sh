#!/usr/bin/env bash
# The Doxygen reference of include/trifocal.h: the `docs` target of BUILD
# (docs/Doxyfile.in; any Doxygen warning fails it), then
# .ci/check_reference.py on its XML (enumerators described, every status
# function's codes listed). Output: BUILD/docs/c/html (not committed).
# Usage: .ci/doxygen.sh BUILD   (BUILD: a configured tree of this repository)
set -euo pipefail
BUILD=${1:?usage: doxygen.sh BUILD}
cd "$(dirname "$0")/.."
T0=$SECONDS
if ! command -v doxygen >/dev/null; then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends doxygen >/dev/null
fi
# Configure again: a tree configured before doxygen was installed has no
# docs target yet.
cmake "$BUILD" >/dev/null
rm -rf "$BUILD/docs/c"
cmake --build "$BUILD" --target docs
python3 .ci/check_reference.py "$BUILD/docs/c/xml"
echo "Doxygen reference: $BUILD/docs/c/html/index.html ($((SECONDS - T0)) s)"
