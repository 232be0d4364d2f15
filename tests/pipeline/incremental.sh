#!/bin/bash
# A library source touched (same bytes, as after editing a comment and undoing it, or a checkout)
# rebuilds the library, installs no tool whose bytes did not change, and reruns no solve; and the
# tools' build (what make all builds) links no test, though the library every test links changed.
# In the tree make test built (its build/, tests included), on a solution in a scratch folder;
# the touched source gets its modification time back at the end, so the tree is as it was.
# Usage: incremental.sh REPO_ROOT (run alone: no other test may use the build meanwhile)
set -eu
ROOT=$1
B=$ROOT/build
W=$(mktemp -d)
src=$ROOT/src/core/format.cpp
when=$(stat -c %.9Y "$src")
trap 'touch -d "@$when" "$src"; rm -rf "$W"' EXIT
probe=$B/stage/test_rve
[ -x "$probe" ] || { echo "FAIL: $probe is not built (make test builds the tests first)"; exit 1; }
sol=$W/out/sol/s1_d20_p1.5_G110_nu0.1.sol
make -s -C "$ROOT" OUT="$W/out" "$sol" >"$W/log" 2>&1 || { cat "$W/log"; exit 1; }
# (times to the nanosecond, which make and the build compare: the touch below is later without a
# pause, but where the filesystem keeps seconds only)
tool=$(stat -c %.9Y "$B/bin/fn-solve") test_made=$(stat -c %.9Y "$probe") made=$(stat -c %.9Y "$sol")
case $made in *.000000000) sleep 1 ;; esac
touch "$src"
make -s -C "$ROOT" tools >"$W/log" 2>&1 || { cat "$W/log"; exit 1; }
status=0
[ "$(find "$B" -name '*.o' -newer "$sol" | wc -l)" -gt 0 ] || { echo "FAIL: the touched source rebuilt nothing"; status=1; }
grep -q "installed" "$W/log" && { echo "FAIL: a tool was reinstalled: $(grep installed "$W/log")"; status=1; }
[ "$(stat -c %.9Y "$B/bin/fn-solve")" = "$tool" ] || { echo "FAIL: build/bin/fn-solve changed"; status=1; }
[ "$(stat -c %.9Y "$probe")" = "$test_made" ] || { echo "FAIL: make tools relinked a test ($probe)"; status=1; }
# (a real run: make -q cannot know that the tools' empty recipe leaves them as they were)
make -C "$ROOT" OUT="$W/out" "$sol" >"$W/log2" 2>&1 || { cat "$W/log2"; exit 1; }
grep -q "fn-solve --network" "$W/log2" && { echo "FAIL: the solve was rerun"; status=1; }
[ "$(stat -c %.9Y "$sol")" = "$made" ] || { echo "FAIL: the solution was remade"; status=1; }
[ $status -eq 0 ] && echo "incremental: 6 checks passed (a library source touched: rebuilt, no tool installed, fn-solve as it was, no test linked, no solve rerun, the solution as it was)"
exit $status
