#!/bin/sh
# check_discover.sh VGG_TRIPLES DATA_DIR - sets are found by their files:
# a VGG-format set under a name the program never heard of is read, a
# folder that is itself a set is read, and a folder with no set fails.
set -u
prog=$1 data=$2
t=$(mktemp -d "${TMPDIR:-/tmp}/vggfind.XXXXXX") || exit 2
trap 'rm -rf "$t"' EXIT
fail=0
mkdir "$t/renamed" "$t/empty"
ln -s "$data/merton_college_1" "$t/renamed/my_own_set"
if "$prog" "$t/renamed" >"$t/out" 2>&1 && grep -q "^my_own_set " "$t/out"
then echo "ok   - a set under another name"
else echo "FAIL - a set under another name"; cat "$t/out"; fail=1; fi
if "$prog" "$data/merton_college_1" >"$t/out" 2>&1 &&
   grep -q "^merton_college_1 " "$t/out"
then echo "ok   - the data folder itself a set"
else echo "FAIL - the data folder itself a set"; cat "$t/out"; fail=1; fi
"$prog" "$t/empty" >"$t/out" 2>&1; rc=$?
if [ "$rc" -eq 2 ] && grep -q "no set in VGG format" "$t/out"
then echo "ok   - no set: exit 2"
else echo "FAIL - no set: exit $rc"; cat "$t/out"; fail=1; fi
exit $fail
