#!/bin/sh
# run_cli_tests.sh TFT_BINARY [VECTORS_DIR [EMULATOR [EMULATOR_ARG...]]]
#
# End-to-end tests of the tft program: JSON output, exit codes, error
# messages naming FILE:LINE, PLY output and the demo. Input files are made
# here (mostly by 'tft demo --dump'). With VECTORS_DIR, every NAME.txt
# that has a NAME.expected.json is solved and compared (compare_vector.py);
# a missing folder is reported and skipped. Needs python3 for the JSON.
#
# With EMULATOR (or, when none is given, $TFT_EMULATOR: a command split
# at blanks), tft runs as EMULATOR [EMULATOR_ARG...] TFT_BINARY ARGS: a
# cross-built tft under qemu-user. ctest passes CMake's
# CMAKE_CROSSCOMPILING_EMULATOR (see cmake/toolchain-*.cmake).

set -u
USAGE="usage: run_cli_tests.sh TFT_BINARY [VECTORS_DIR [EMULATOR [ARG...]]]"
TFT=${1:?$USAGE}
VEC=${2:-}
shift
[ $# -gt 0 ] && shift
# shellcheck disable=SC2086 # TFT_EMULATOR is a command line
[ $# -eq 0 ] && [ -n "${TFT_EMULATOR:-}" ] && set -- $TFT_EMULATOR
HERE=$(cd "$(dirname "$0")" && pwd)
T=$(mktemp -d "${TMPDIR:-/tmp}/tftcli.XXXXXX") || exit 2
trap 'rm -rf "$T"' EXIT
trap 'exit 130' INT TERM
if [ $# -gt 0 ]; then
    # $T/tft-emulated: exec EMULATOR ARG... TFT_BINARY "$@", each word
    # single-quoted, so that the rest of the script runs it as it would tft.
    quote() { printf "'%s'" "$(printf '%s' "$1" | sed "s/'/'\\\\''/g")"; }
    {
        printf '#!/bin/sh\nexec'
        for w in "$@" "$TFT"; do printf ' %s' "$(quote "$w")"; done
        printf ' "$@"\n'
    } >"$T/tft-emulated" && chmod +x "$T/tft-emulated" || exit 2
    echo "# tft runs as: $(sed -n 2p "$T/tft-emulated")"
    TFT=$T/tft-emulated
fi
pass=0
fail=0

ok() { pass=$((pass + 1)); echo "ok   - $1"; }
bad() {
    fail=$((fail + 1))
    echo "FAIL - $1"
    for f in "$T/out" "$T/err"; do
        [ -s "$f" ] && sed -n '1,8s/^/       | /p' "$f"
    done
    return 0
}

# run ARGS...: run tft, keep stdout, stderr and the exit code.
run() { "$TFT" "$@" >"$T/out" 2>"$T/err"; rc=$?; }
# runin FILE ARGS...: the same with FILE on stdin.
runin() { f=$1; shift; "$TFT" "$@" <"$f" >"$T/out" 2>"$T/err"; rc=$?; }

# expect NAME CODE [TEXT [STREAM]]: exit code CODE and TEXT in stderr
# (or in STREAM: out or err).
expect() {
    if [ "$rc" -ne "$2" ]; then
        bad "$1: exit $rc, expected $2"
    elif [ -n "${3:-}" ] && ! grep -F -q -- "$3" "$T/${4:-err}"; then
        bad "$1: '$3' not in std${4:-err}"
    else
        ok "$1"
    fi
}

# json NAME N M [exact] [norefine]: the last stdout is a complete solve
# result (refined unless norefine).
json() {
    jn=$1 jp=$2 jl=$3
    shift 3
    if [ "$rc" -ne 0 ]; then
        bad "$jn: exit $rc"
    elif python3 "$HERE/check_json.py" "$T/out" "$jp" "$jl" "$@" \
            >"$T/why" 2>&1; then
        ok "$jn"
    else
        cat "$T/why" >>"$T/err"
        bad "$jn: $(head -n 1 "$T/why")"
    fi
}

# pyexpr NAME EXPR: EXPR (Python, d = the JSON of the last stdout) is true;
# EXPR may span lines.
pyexpr() {
    if python3 -c 'import json,sys; d=json.load(open(sys.argv[1]));
sys.exit(0 if eval("(" + sys.argv[2] + ")") else 1)' "$T/out" "$2" \
            2>"$T/why"; then
        ok "$1"
    else
        bad "$1: $2"
    fi
}

# dump NAME ARGS...: a correspondence file $T/NAME.txt from the demo scene.
dump() { n=$1; shift; "$TFT" demo "$@" --dump "$T/$n.txt" 2>"$T/err"; }

# ---- program basics -----------------------------------------------------
if ! command -v python3 >/dev/null 2>&1; then
    echo "python3 not found: the JSON checks cannot run"
    exit 1
fi

run; expect "no arguments: usage, exit 64" 64 "tft solve"
run help; expect "help" 0 "tft demo" out
run --help; expect "--help" 0 "exit codes" out
run frobnicate; expect "unknown command" 64 "unknown command"
run version
if [ "$rc" -eq 0 ] && grep -Eq '^tft [0-9]+\.[0-9]+\.[0-9]+ ' "$T/out"; then
    ok "version"
else
    bad "version"
fi

# ---- solve: valid JSON on exact data ---------------------------------------
dump exact12 --points 12 --lines 0 --noise 0
if [ "$(grep -c '^p ' "$T/exact12.txt" 2>/dev/null)" = 12 ]; then
    ok "demo --dump writes 12 points"
else
    bad "demo --dump writes 12 points"
fi
run solve "$T/exact12.txt"; json "solve: 12 exact points" 12 0 exact
pyexpr "solve: lines_rms null without lines" \
    'd["residuals"]["linear"]["lines_rms"] is None and d["lines"] == []'
pyexpr "solve: refined by default, options echoed" \
    'd["refinement"]["termination"] == "convergence" and
d["options"]["equations_per_point"] == 4 and d["options"]["epipoles"] == "algebraic" and
d["options"]["point_reweight"] == 0 and d["options"]["refine"] is True and
d["options"]["loss"] == "none" and d["options"]["max_iterations"] >= 1'
runin "$T/exact12.txt" solve -; json "solve - (stdin)" 12 0 exact

dump mixed --points 8 --lines 6 --noise 0 --seed 7
run solve "$T/mixed.txt"; json "solve: 8 points + 6 lines" 8 6 exact
dump lines13 --points 0 --lines 13 --noise 0 --seed 3
run solve "$T/lines13.txt"; json "solve: 13 lines only" 0 13 exact
pyexpr "solve: points_rms null without points" \
    'd["residuals"]["linear"]["points_rms"] is None'
dump edge --points 6 --lines 1 --noise 0 --seed 5
run solve "$T/edge.txt"; json "solve: 6 points + 1 line (26 equations)" 6 1

# ---- solve options ----------------------------------------------------------
run solve --equations 4 "$T/mixed.txt"; json "--equations 4" 8 6 exact
pyexpr "--equations 4 echoed" 'd["options"]["equations_per_point"] == 4'
run solve --equations=9 "$T/mixed.txt"; json "--equations=9" 8 6 exact
for m in recompute closed-form direct; do
    run solve --cameras "$m" "$T/mixed.txt"; json "--cameras $m" 8 6 exact
    pyexpr "--cameras $m echoed" "d['options']['camera_method'] == '$m'"
done
run solve --line-reweight 2 "$T/mixed.txt"; json "--line-reweight 2" 8 6
pyexpr "--line-reweight echoed" 'd["options"]["line_reweight"] == 2'
run solve --epipoles paper --point-reweight 2 "$T/mixed.txt"
json "--epipoles paper --point-reweight 2" 8 6 exact
pyexpr "--epipoles, --point-reweight echoed" \
    'd["options"]["epipoles"] == "paper" and d["options"]["point_reweight"] == 2'
run solve --paper "$T/mixed.txt"; json "--paper" 8 6 exact
pyexpr "--paper: the paper's method echoed" \
    'd["options"]["equations_per_point"] == 9 and d["options"]["epipoles"] == "paper" and
d["options"]["point_reweight"] == 0 and d["options"]["line_reweight"] == 0'
run solve --paper --equations 4 "$T/mixed.txt"; json "--paper --equations 4" 8 6 exact
pyexpr "--paper: explicit options override it" 'd["options"]["equations_per_point"] == 4'
run solve --epipoles foo "$T/mixed.txt"
expect "--epipoles foo: usage" 64 "--epipoles takes paper or algebraic"
run solve --point-reweight -1 "$T/mixed.txt"
expect "--point-reweight -1: usage" 64 \
    "option point_reweight: -1 is out of range: it takes [0, 100]"
run solve --no-refine "$T/mixed.txt"; json "--no-refine" 8 6 exact norefine
pyexpr "--no-refine: refinement null" \
    'd["options"]["refine"] is False and d["refinement"] is None'
run solve --help; expect "solve --help" 0 "usage: tft solve" out

# ---- refinement ----------------------------------------------------------
# Noisy data: the refined solution replaces the linear one everywhere but
# in tensor_linear, the singular values and residuals.linear.
dump noisy --points 20 --lines 10 --noise 1 --seed 4
run solve --no-refine "$T/noisy.txt"; cp "$T/out" "$T/noisy-linear.json"
json "noisy, --no-refine" 20 10 norefine
run solve "$T/noisy.txt"; cp "$T/out" "$T/noisy-refined.json"
json "noisy, refined (refined <= linear residuals)" 20 10
pyexpr "refined: linear parts as with --no-refine" \
    'all(d[k] == json.load(open("'"$T/noisy-linear.json"'"))[k] for k in
("tensor_linear", "singular_values")) and d["residuals"]["linear"] ==
json.load(open("'"$T/noisy-linear.json"'"))["residuals"]["linear"]'
pyexpr "refined: tensor, cameras, points, lines are the refined ones" \
    'all(d[k] != json.load(open("'"$T/noisy-linear.json"'"))[k] for k in
("tensor", "cameras", "points", "lines", "epipoles", "fundamental"))'
pyexpr "refined: cost went down, summary counts" \
    'd["refinement"]["final_cost"] < d["refinement"]["initial_cost"] and
d["refinement"]["iterations"] >= 1 and
d["refinement"]["jacobian_evaluations"] >= 1 and
d["refinement"]["cost_evaluations"] > d["refinement"]["iterations"]'
run solve --max-iterations 0 "$T/noisy.txt"
json "--max-iterations 0" 20 10
pyexpr "--max-iterations 0: no step, no_convergence" \
    'd["refinement"]["iterations"] == 0 and d["options"]["max_iterations"]
== 0 and d["refinement"]["termination"] == "no_convergence" and
d["refinement"]["final_cost"] == d["refinement"]["initial_cost"]'
run solve --max-iterations=1 "$T/noisy.txt"
pyexpr "--max-iterations=1" 'd["refinement"]["iterations"] <= 1'
for l in huber cauchy; do
    run solve --loss "$l" --loss-scale 2 "$T/noisy.txt"
    json "--loss $l --loss-scale 2" 20 10
    pyexpr "--loss $l echoed" \
        "d['options']['loss'] == '$l' and d['options']['loss_scale'] == 2"
done
run solve --loss none "$T/noisy.txt"; json "--loss none" 20 10

# ---- covariance (--covariance, --sigma) -------------------------------------
run solve --covariance "$T/noisy.txt"; cp "$T/out" "$T/cov.json"
json "--covariance" 20 10 covariance
pyexpr "--covariance: sigma estimated, sqrt(cost / (N - d)), N - d = 62" \
    'd["covariance"]["sigma"] == d["covariance"]["sigma_estimated"] and
abs(d["covariance"]["sigma"] - (d["refinement"]["final_cost"] / 62) ** 0.5)
<= 1e-9 * d["covariance"]["sigma"] and d["options"]["noise_sigma"] == 0'
pyexpr "--covariance: every point and both epipoles defined, the rest as without it" \
    'None not in d["covariance"]["points"] and None not in
d["covariance"]["epipoles"].values() and d["options"]["covariance"] is True
and {k: v for k, v in d.items() if k not in ("covariance", "options")} == {k:
v for k, v in json.load(open("'"$T/noisy-refined.json"'")).items() if k !=
"options"}'
run solve --covariance --sigma 2 "$T/noisy.txt"
json "--covariance --sigma 2" 20 10 covariance
pyexpr "--sigma 2: sigma given, covariances scale with sigma^2" \
    '(lambda c, c0: c["sigma"] == 2 and c["sigma_estimated"] ==
c0["sigma_estimated"] and all(abs(x - y * (2 / c0["sigma"]) ** 2) <= 1e-12 *
abs(y) + 1e-300 for r, r0 in zip(c["tensor"] + c["cameras"], c0["tensor"] +
c0["cameras"]) for x, y in zip(r, r0)))(d["covariance"],
json.load(open("'"$T/cov.json"'"))["covariance"])'
run solve --covariance --no-refine "$T/noisy.txt"
expect "--covariance --no-refine: usage" 64 "drop --no-refine"
run solve --covariance --sigma -1 "$T/noisy.txt"
expect "--sigma -1: usage" 64 "option noise_sigma: -1 is out of range"
run demo --covariance
expect "demo --covariance without --json: usage" 64 "add --json"
run demo --json --covariance --points 12 --lines 4
pyexpr "demo --json --covariance" \
    'len(d["covariance"]["points"]) == 12 and len(d["covariance"]["tensor"]) == 27'

# ---- PLY --------------------------------------------------------------------
run solve --ply "$T/out.ply" "$T/mixed.txt"
if [ "$rc" -eq 0 ] && grep -qx 'element vertex 20' "$T/out.ply" &&
   grep -qx 'element edge 6' "$T/out.ply" &&
   [ "$(sed '1,/^end_header$/d' "$T/out.ply" | wc -l)" -eq 26 ]; then
    ok "--ply: 8 + 2*6 vertices, 6 edges"
else
    bad "--ply: 8 + 2*6 vertices, 6 edges"
fi
run solve --ply /nonexistent-dir/x.ply "$T/mixed.txt"
expect "--ply to an unwritable path" 1 "/nonexistent-dir/x.ply"

# ---- malformed input: exit 2, FILE:LINE ----------------------------------
good='p 1 2 3 4 5 6'
printf '%s\n%s\np 1 2 x 4 5 6\n' "$good" "$good" >"$T/badtoken.txt"
run solve "$T/badtoken.txt"; expect "bad token at line 3" 2 "badtoken.txt:3:"
[ -s "$T/out" ] && bad "nothing on stdout after an error"
printf '%s\np 1 2 3 4 5\n' "$good" >"$T/count.txt"
run solve "$T/count.txt"; expect "wrong number count at line 2" 2 \
    "count.txt:2:"
printf '%s\n%s\n%s\nq 1 2 3 4 5 6\n' "$good" "$good" "$good" >"$T/rec.txt"
run solve "$T/rec.txt"; expect "unknown record at line 4" 2 "rec.txt:4:"
printf '%s\n%s\n' "$good" "$good 7" >"$T/trail.txt"
run solve "$T/trail.txt"; expect "trailing number at line 2" 2 "trail.txt:2:"
printf '# comment\n\n  # indented comment\n%s # ok\np 1 nan 3 4 5 6\n' \
    "$good" >"$T/nan.txt"
run solve "$T/nan.txt"; expect "NaN at line 5 (after comments)" 2 "nan.txt:5:"
printf 'l 1 1 1 1  0 0 5 5  0 0 5 5\n' >"$T/zero.txt"
run solve "$T/zero.txt"; expect "zero-length segment at line 1" 2 \
    "zero.txt:1:"
runin "$T/badtoken.txt" solve -; expect "stdin: bad token at line 3" 2 ":3:"
run solve "$T/no-such-file.txt"
expect "missing file: exit 2 with the path" 2 "no-such-file.txt: "
run solve "$T"; expect "a directory: exit 2" 2 "$T"

# ---- too few correspondences: exit 3 -------------------------------------
grep "^p " "$T/exact12.txt" | head -n 6 >"$T/six.txt"
run solve "$T/six.txt"; expect "6 points: too few, exit 3" 3 "too few"
: >"$T/empty.txt"
run solve "$T/empty.txt"; expect "empty file: too few, exit 3" 3 "too few"
dump lines12 --points 0 --lines 12 --noise 0
run solve "$T/lines12.txt"; expect "12 lines: too few, exit 3" 3 "too few"

# ---- degenerate configurations: exit 4 ---------------------------------
i=0; : >"$T/same.txt"
while [ $i -lt 8 ]; do echo "$good" >>"$T/same.txt"; i=$((i + 1)); done
run solve "$T/same.txt"; expect "8 identical points: exit 4" 4
i=0; : >"$T/collinear.txt"
while [ $i -lt 9 ]; do
    echo "p $i $((2 * i)) $((3 * i)) $i $((i + 1)) $((5 * i))" \
        >>"$T/collinear.txt"
    i=$((i + 1))
done
run solve "$T/collinear.txt"; expect "collinear points: exit 4" 4

# ---- numbers and line ends --------------------------------------------------
printf 'p 0x1p3 2 3 4 5 6\n' >"$T/hex.txt"
run solve "$T/hex.txt"
expect "hex float: FILE:LINE" 2 "$T/hex.txt:1: malformed correspondence text: not a decimal number"
printf 'p 1 2 3 4 5 6\np 1e400 2 3 4 5 6\n' >"$T/huge.txt"
run solve "$T/huge.txt"
expect "1e400: FILE:LINE" 2 "$T/huge.txt:2: malformed correspondence text: number too large for a double"
printf 'p 1 2 3 4 5 6\np 1e-400 2 3 4 5 6\n' >"$T/tiny.txt"
run solve "$T/tiny.txt"
expect "1e-400: FILE:LINE" 2 "number too small for a double"
tr '\n' '\r' <"$T/exact12.txt" >"$T/cr.txt"
run solve "$T/cr.txt"; json "CR-only line endings" 12 0 exact
LC_ALL=de_DE.UTF-8 run solve "$T/exact12.txt"; json "LC_ALL=de_DE.UTF-8" 12 0 exact

# ---- usage errors: exit 64 -------------------------------------------------
run solve --frobnicate "$T/exact12.txt"
expect "unknown option" 64 "usage: tft solve"
run solve --equations 5 "$T/exact12.txt"
expect "--equations 5" 64 "option equations_per_point: 5 is out of range: it takes one of 4, 9"
run solve --cameras best "$T/exact12.txt"; expect "--cameras best" 64 "best"
run solve --line-reweight -1 "$T/exact12.txt"
expect "--line-reweight -1" 64 "usage:"
run solve "$T/exact12.txt" --equations; expect "missing value" 64 "needs"
run solve; expect "missing FILE" 64 "missing FILE"
run solve "$T/exact12.txt" "$T/mixed.txt"; expect "two files" 64 "one FILE"
run solve --max-iterations -1 "$T/exact12.txt"
expect "--max-iterations -1" 64 "--max-iterations"
run solve --max-iterations 2.5 "$T/exact12.txt"
expect "--max-iterations 2.5" 64 "--max-iterations"
run solve --loss l2 "$T/exact12.txt"; expect "--loss l2" 64 "huber"
run solve --loss-scale 0 "$T/exact12.txt"; expect "--loss-scale 0" 64 "(0, inf)"
run solve --loss-scale nan "$T/exact12.txt"
expect "--loss-scale nan" 64 "--loss-scale"
run solve "$T/exact12.txt" --loss-scale; expect "--loss-scale: no value" 64 \
    "needs"
run demo --points many; expect "demo --points many" 64 "usage: tft demo"
run demo --bogus; expect "demo unknown option" 64 "usage: tft demo"

# ---- demo ----------------------------------------------------------------
run demo; expect "demo: exit 0, residuals" 0 "residuals" out
expect "demo: linear and true-camera residuals" 0 "true cameras" out
if grep -q '^  refined  ' "$T/out" && grep -q '^refinement: .* iterations' \
        "$T/out"; then
    ok "demo: refined residuals and the refinement"
else
    bad "demo: refined residuals and the refinement"
fi
run demo --no-refine
if [ "$rc" -eq 0 ] && ! grep -q '^  refined  ' "$T/out" &&
   grep -q '^refinement: skipped' "$T/out"; then
    ok "demo --no-refine: linear and true only"
else
    bad "demo --no-refine: linear and true only"
fi
run demo --json --house --loss huber --max-iterations 20
json "demo --json --house --loss huber" 20 34
run demo --json; json "demo --json: 30 points, 15 lines" 30 15
run demo --json --noise 0; json "demo --json --noise 0 is exact" 30 15 exact
run demo --house --json
pyexpr "demo --house --json" 'd["counts"]["points"] > 0'
run demo --dump - --points 9 --lines 2
if [ "$rc" -eq 0 ] && [ "$(grep -c '^[pl] ' "$T/out")" -eq 11 ]; then
    ok "demo --dump - (stdout)"
else
    bad "demo --dump - (stdout)"
fi
# The dump is exact (%.17g), so solving it reproduces the demo bit for bit.
dump seed9 --seed 9
# ---- robust estimation (--ransac) ------------------------------------------
dump robust --seed 4 --points 40 --lines 12 --noise 0.5
# wrong matches: view-3 x of every 4th point moved by 60 px
awk 'BEGIN{k=0} /^p /{k++; if (k % 4 == 0) $6 = $6 + 60} {print}' \
    "$T/robust.txt" >"$T/robust_bad.txt"
run solve --ransac --threshold 2 --seed 3 "$T/robust_bad.txt"
json "solve --ransac: 40 points, 12 lines" 40 12
pyexpr "solve --ransac: inliers flag exactly the moved points" \
    'len(d["inliers"]) == 52 and all(d["inliers"][i] == (0 if (i + 1) % 4 == 0
else 1) for i in range(40)) and all(d["inliers"][40:]) and
d["robust"]["inlier_points"] == 30 and d["robust"]["seed"] == 3'
cp "$T/out" "$T/ransac1.json"
run solve --ransac --threshold 2 --seed 3 "$T/robust_bad.txt"
pyexpr "solve --ransac: same seed, same JSON" \
    'd == json.load(open("'"$T/ransac1.json"'"))'
run solve --ransac --threshold 2 --seed 3 --covariance "$T/robust_bad.txt"
json "solve --ransac --covariance" 40 12 covariance
pyexpr "--ransac --covariance: the inliers', null for outlier points" \
    'all((p is None) == (not i) for p, i in zip(d["covariance"]["points"],
d["inliers"])) and d["covariance"]["sigma"] < 1'
run solve --ransac --sampler six-point "$T/robust_bad.txt"
pyexpr "solve --ransac --sampler six-point" 'sum(d["inliers"]) == 42'
run solve "$T/robust.txt"
pyexpr "solve without --ransac has no inliers member" '"inliers" not in d'
run solve --ransac --threshold 0 "$T/robust.txt"
expect "solve --threshold 0" 64 "--threshold takes"
run solve --ransac --confidence 1 "$T/robust.txt"
expect "solve --confidence 1" 64 "--confidence takes"
run solve --ransac --sampler nine "$T/robust.txt"
expect "solve --sampler nine" 64 "--sampler takes"
run solve --ransac --max-samples 20 --seed 2 "$T/robust_bad.txt"
pyexpr "solve --ransac --max-samples 20" \
    'd["robust"]["samples"] <= 20 and d["options"]["ransac_max_samples"] == 20'
# robust options without --ransac are refused, not ignored
for o in "--sampler six-point" "--max-samples 10" "--local-rounds 2" \
         "--threshold 1" "--confidence 0.9" "--seed 4"; do
    set -- $o
    run solve "$1" "$2" "$T/robust.txt"
    expect "solve $o without --ransac" 64 "$1 needs --ransac"
done
# a threshold no model can meet ends with its own message, quickly
dump many --seed 5 --points 300 --lines 0 --noise 1
run solve --ransac --threshold 0.01 "$T/many.txt"
expect "solve --ransac --threshold 0.01: no model" 4 \
    "no model reaches 7 inliers beyond its sample (or 4 per point + 2 per line >= 26) at threshold 0.01 px"

run demo --seed 9 --json; cp "$T/out" "$T/demo9.json"
run solve "$T/seed9.txt"
pyexpr "solve of a dump equals the demo" \
    'd["tensor"] == json.load(open("'"$T/demo9.json"'"))["tensor"]'

# ---- conformance vectors ------------------------------------------------
if [ -n "$VEC" ] && [ -d "$VEC" ]; then
    for f in "$VEC"/*.txt; do
        e=${f%.txt}.expected.json
        [ -f "$e" ] || continue
        name=$(basename "$f" .txt)
        # The vectors hold the paper's linear algorithm's results.
        run solve --paper --no-refine "$f"
        if [ "$rc" -ne 0 ]; then
            bad "vector $name: exit $rc"
        elif python3 "$HERE/compare_vector.py" "$T/out" "$e" >"$T/err"; then
            ok "vector $name"
        else
            bad "vector $name"
        fi
        cp "$T/out" "$T/vec-linear.json"
        run solve --paper "$f"
        pyexpr "vector $name refined: linear parts unchanged" \
            'd["tensor_linear"] == json.load(open("'"$T/vec-linear.json"'"))[
"tensor_linear"] and d["refinement"]["final_cost"] <=
d["refinement"]["initial_cost"]'
    done
else
    echo "skip - conformance vectors: folder '${VEC:-(none given)}' absent"
fi

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
