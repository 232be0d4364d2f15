#!/bin/bash
# A library source touched (same bytes, as after editing a comment and undoing it, or a checkout)
# rebuilds the library, installs no tool whose bytes did not change, and reruns no solve. On a
# copy of the sources with a build of its own: the developer's tree and build are not touched.
# Usage: incremental.sh REPO_ROOT (run alone: it builds the copy on every core)
set -eu
ROOT=$1
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
R=$W/repo
mkdir -p "$R"
(cd "$ROOT" && git ls-files -z --cached --others --exclude-standard | tar --null -T - -cf -) | tar -xf - -C "$R"
make -s -C "$R" tools >"$W/log" 2>&1 || { tail -n 20 "$W/log"; exit 1; }
sol=$W/out/sol/s1_d20_p1.5_G110_nu0.1.sol
make -s -C "$R" OUT="$W/out" "$sol" >"$W/log" 2>&1 || { cat "$W/log"; exit 1; }
before=$(stat -c %Y.%N "$R/build/bin/fn-solve") made=$(stat -c %Y "$sol")
sleep 1
touch "$R/src/analysis/stats.cpp" "$R/src/solver/newton.cpp"
make -s -C "$R" tools >"$W/log" 2>&1 || { cat "$W/log"; exit 1; }
status=0
grep -q "Building CXX" "$W/log" || [ "$(find "$R/build" -name '*.o' -newer "$sol" | wc -l)" -gt 0 ] || { echo "FAIL: the touched sources rebuilt nothing"; status=1; }
grep -q "installed" "$W/log" && { echo "FAIL: a tool was reinstalled: $(grep installed "$W/log")"; status=1; }
[ "$(stat -c %Y.%N "$R/build/bin/fn-solve")" = "$before" ] || { echo "FAIL: build/bin/fn-solve changed"; status=1; }
# (a real run: make -q cannot know that the tools' empty recipe leaves them as they were)
make -C "$R" OUT="$W/out" "$sol" >"$W/log2" 2>&1 || { cat "$W/log2"; exit 1; }
grep -q "fn-solve --network" "$W/log2" && { echo "FAIL: the solve was rerun"; status=1; }
[ "$(stat -c %Y "$sol")" = "$made" ] || { echo "FAIL: the solution was remade"; status=1; }
[ $status -eq 0 ] && echo "incremental: 1 passed, 0 failed (on a copy of the sources)"
exit $status
