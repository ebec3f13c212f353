#!/usr/bin/env bash
# The API reference (Sphinx autodoc over the installed package), built the
# way CI builds it: every warning is an error.
#
#   bash bindings/python/ci/docs.sh [OUTDIR] [PYTHON]
#
# PYTHON (default python3) must have trifocal installed; Sphinx is
# installed into it when missing. The pages are written to OUTDIR (default
# build/python-docs), never into the repository.
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
OUT=${1:-build/python-docs}
PY=${2:-python3}
"$PY" -c "import sphinx" 2>/dev/null || "$PY" -m pip install --quiet sphinx
# conf.py writes options.rst from the library's table: build from a copy
SRC=$(mktemp -d)
trap 'rm -rf "$SRC"' EXIT
cp "$HERE"/../docs/*.rst "$HERE"/../docs/conf.py "$SRC/"
"$PY" -m sphinx -W --keep-going -q -b html "$SRC" "$OUT"
echo "docs: $OUT/index.html"
