#!/bin/sh
# check_clean.sh BUILD_DIR - the tensor convention check on noise-free scenes.
#
# Makes noise-free point-only scenes (tft demo --noise 0 --lines 0, 7, 12 and
# 20 points, three seeds each), solves each with libtrifocal
# (tft solve --no-refine) and with BoofCV's LINEAR_7 and ALGEBRAIC_7 (run.sh
# estimate), and checks that BoofCV's tensor, mapped to libtrifocal's
# convention, equals libtrifocal's to 1e-9 (max abs entry difference, both at
# unit norm) and that every points_rms is below 1e-6 px. Needs python3 for the
# JSON; prints a "skipped" line and exits 0 without it or without Maven/JDK.
set -eu
BUILD=${1:?usage: check_clean.sh BUILD_DIR}
HERE=$(cd "$(dirname "$0")" && pwd)
TFT=$BUILD/src/cli/tft
[ -x "$TFT" ] || { echo "check_clean: no $TFT" >&2; exit 1; }
command -v python3 >/dev/null 2>&1 || { echo "check_clean: skipped: no python3"; exit 0; }
out=$("$HERE/run.sh" --build)
case $out in *skipped*) echo "$out"; exit 0 ;; esac

DIR=$(mktemp -d)
trap 'rm -rf "$DIR"' EXIT
files=
for n in 7 12 20; do
    for seed in 1 2 3; do
        f=$DIR/clean_${n}_$seed.txt
        "$TFT" demo --noise 0 --lines 0 --points "$n" --seed "$seed" --dump "$f" >/dev/null
        "$TFT" solve --no-refine "$f" >"$f.tft.json"
        files="$files $f"
    done
done
# shellcheck disable=SC2086
"$HERE/run.sh" estimate linear $files >"$DIR/linear.jsonl"
# shellcheck disable=SC2086
"$HERE/run.sh" estimate algebraic $files >"$DIR/algebraic.jsonl"

python3 - "$DIR" <<'PY'
import json, os, sys
d = sys.argv[1]
passed = failed = 0
print("%-20s %-9s %11s %12s %12s" % ("scene", "method", "max|dT|", "boofcv rms", "tft rms"))
for method in ("linear", "algebraic"):
    for line in open(os.path.join(d, method + ".jsonl")):
        b = json.loads(line)
        t = json.load(open(b["file"] + ".tft.json"))
        dt = max(abs(x - y) for x, y in zip(b["tensor"], t["tensor"]))
        trms = t["residuals"]["linear"]["points_rms"]
        ok = dt < 1e-9 and b["points_rms"] < 1e-6 and trms < 1e-6
        passed += ok
        failed += not ok
        print("%-20s %-9s %11.2e %12.2e %12.2e %s" % (os.path.basename(b["file"]), method, dt,
              b["points_rms"], trms, "ok" if ok else "FAIL"))
print("check_clean: %d passed, %d failed" % (passed, failed))
sys.exit(1 if failed else 0)
PY
