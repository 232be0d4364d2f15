#!/bin/bash
# A reduced make stability (network 1; B in {0, 30}; lambda_1 in {1.001, 1.5, 0.9};
# G in {0, 1e5} Pa; nu_m in {0, 0.499}): every case converges to a certified equilibrium or
# fails with a reason, and no result holds NaN or infinity. These cases all converge today, so
# a failure among them is a regression.
# Usage: stability.sh REPO_ROOT
set -eu
ROOT=$1
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
make -s -C "$ROOT" -j2 OUT="$W/out" SEEDS=1 STAB_SEEDS=1 STAB_B="0 30" STAB_L="1.001 1.5 0.9" STAB_G="0 1e5" \
  STAB_NU="0 0.499" stability >"$W/log" 2>&1 || { cat "$W/log"; exit 1; }
T=$W/out/tables/stability.tsv
cases=$(grep -vc '^#' "$T")
status=0
[ "$cases" -eq 18 ] || { echo "FAIL: $cases cases, expected 18"; status=1; }
awk '!/^#/ && $6 != "converged" { print "FAIL: " $0; bad = 1 } END { exit bad }' "$T" || status=1
if grep -v '^#' "$T" | grep -Eqi '(^| )[-+]?(nan|inf)( |$)'; then echo "FAIL: a non-finite number in the table"; status=1; fi
awk '!/^#/ && $6 == "converged" && $12 != "-" && $12 + 0 < -1e-6 { print "FAIL: negative lambda_min: " $0; bad = 1 } END { exit bad }' "$T" || status=1
[ $status -eq 0 ] && echo "stability: $cases cases converged and certified; 1 passed, 0 failed"
exit $status
