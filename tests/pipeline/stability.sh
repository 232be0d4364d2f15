#!/bin/bash
# A reduced make stability (network 1; B in {0, 30}; lambda_1 in {1.001, 1.5, 0.9};
# G in {0, 1e5} Pa; nu_m in {0, 0.499}): every case converges to a certified equilibrium or
# ends in one of the model's own answers (undetermined, collapsed), none fails, and no result
# holds NaN or infinity. Without matrix, lambda_1 = 1.001 is taken up by floppy modes at zero
# energy (undetermined) and B = 30 at lambda_1 = 1.5 closes the sides (collapsed).
# Usage: stability.sh REPO_ROOT
set -eu
ROOT=$1
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
make -s -C "$ROOT" -j2 OUT="$W/out" SEEDS=1 STAB_SEEDS=1 STAB_B="0 30" STAB_L="1.001 1.5 0.9" STAB_G="0 1e5" \
  STAB_NU="0 0.499" stability >"$W/log" 2>&1 || { cat "$W/log"; exit 1; }
T=$W/out/tables/stability.tsv
# The table's rows, each field by its column name (c["status"]).
byname() { awk -F'\t' '/^#/ { next } !h++ { for (i = 1; i <= NF; i++) c[$i] = i; next } '"$1" "$T"; }
cases=$(byname '{ n++ } END { print n + 0 }')
status=0
[ "$cases" -eq 18 ] || { echo "FAIL: $cases cases, expected 18"; status=1; }
byname '{ s = $c["status"] } s != "converged" && s != "undetermined" && s != "collapsed" { print "FAIL: " $0; bad = 1 } END { exit bad }' || status=1
# The two model answers where they are expected, and only there.
byname '{ want = $c["G_Pa"] != 0 ? "converged" : $c["lambda1"] == 1.001 ? "undetermined" : ($c["B"] == 30 && $c["lambda1"] == 1.5) ? "collapsed" : "converged"
  if ($c["status"] != want) { print "FAIL: expected " want ": " $0; bad = 1 } } END { exit bad }' || status=1
if grep -v '^#' "$T" | grep -Eqi $'(^|\t)[-+]?(nan|inf)(\t|$)'; then echo "FAIL: a non-finite number in the table"; status=1; fi
byname '$c["status"] == "converged" && $c["lambda_min"] != "-" && $c["lambda_min"] + 0 < -1e-6 { print "FAIL: negative lambda_min: " $0; bad = 1 } END { exit bad }' || status=1
[ $status -eq 0 ] && echo "stability: $cases cases, each converged and certified or the expected model answer; 1 passed, 0 failed"
exit $status
