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
# The table's rows, the named columns as fn-report reads them: status G_Pa lambda1 B lambda_min.
rows=$("$ROOT/build/bin/fn-report" fields "$T" --fields status,G_Pa,lambda1,B,lambda_min --output -) || exit 1
cases=$(grep -c . <<<"$rows")
status=0
[ "$cases" -eq 18 ] || { echo "FAIL: $cases cases, expected 18"; status=1; }
# Each case converged or gave one of the model's answers, and these where they are expected only.
awk '{ want = $2 != 0 ? "converged" : $3 == 1.001 ? "undetermined" : ($4 == 30 && $3 == 1.5) ? "collapsed" : "converged"
  if ($1 != want) { print "FAIL: expected " want ": " $0; bad = 1 } } END { exit bad }' <<<"$rows" || status=1
if grep -v '^#' "$T" | grep -Eqi $'(^|\t)[-+]?(nan|inf)(\t|$)'; then echo "FAIL: a non-finite number in the table"; status=1; fi
awk '$1 == "converged" && $5 != "-" && $5 + 0 < -1e-6 { print "FAIL: negative lambda_min: " $0; bad = 1 } END { exit bad }' <<<"$rows" || status=1
# The collapsed cases again with weak matrices (pipeline/collapse-evidence.sh): a row each, the
# lateral stretch at each G solved or the solve's refusal named.
collapsed=$(grep -c '^collapsed' <<<"$rows")
again=$("$ROOT/build/bin/fn-report" fields "$W/out/tables/stability-collapse.tsv" --fields case,lat_G100,lat_G1,refused --output -) || exit 1
[ "$collapsed" -gt 0 ] && [ "$(grep -c . <<<"$again")" -eq "$collapsed" ] ||
  { echo "FAIL: $collapsed collapsed cases, the collapse table has: $again"; status=1; }
awk -F'\t' '($2 == "-" || $3 == "-") && $4 == "none" { print "FAIL: a lateral stretch missing and no refusal: " $0; bad = 1 } END { exit bad }' <<<"$again" || status=1
[ $status -eq 0 ] && echo "stability: $cases cases, each converged and certified or the expected model answer; 1 passed, 0 failed"
exit $status
