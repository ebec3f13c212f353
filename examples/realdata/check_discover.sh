#!/bin/sh
# check_discover.sh VGG_TRIPLES DATA_DIR [EMULATOR [ARG...]] - sets are
# found by their files: a VGG-format set under a name the program never
# heard of is read, a folder that is itself a set is read, and a folder
# with no set fails. With EMULATOR (a cross build's
# CMAKE_CROSSCOMPILING_EMULATOR) the program runs under it.
set -u
bin=$1 data=$2
shift 2
emu="$*"
# shellcheck disable=SC2086 # the emulator is a command line
run() { $emu "$bin" "$@"; }
t=$(mktemp -d "${TMPDIR:-/tmp}/vggfind.XXXXXX") || exit 2
trap 'rm -rf "$t"' EXIT
fail=0
mkdir "$t/renamed" "$t/empty"
ln -s "$data/merton_college_1" "$t/renamed/my_own_set"
if run "$t/renamed" >"$t/out" 2>&1 && grep -q "^my_own_set " "$t/out"
then echo "ok   - a set under another name"
else echo "FAIL - a set under another name"; cat "$t/out"; fail=1; fi
if run "$data/merton_college_1" >"$t/out" 2>&1 &&
   grep -q "^merton_college_1 " "$t/out"
then echo "ok   - the data folder itself a set"
else echo "FAIL - the data folder itself a set"; cat "$t/out"; fail=1; fi
run "$t/empty" >"$t/out" 2>&1; rc=$?
if [ "$rc" -eq 2 ] && grep -q "no set in VGG format" "$t/out"
then echo "ok   - no set: exit 2"
else echo "FAIL - no set: exit $rc"; cat "$t/out"; fail=1; fi
exit $fail
