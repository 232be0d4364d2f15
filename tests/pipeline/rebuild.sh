#!/bin/bash
# A table follows the set of runs it is made of: a sweep made with one nu_m value, then asked
# for with two, then with one again, has 1, 2 and 1 rows per (network, G) (the manifest in
# $(OUT)/manifests; without it .SECONDARY left the first table standing, silently stale).
# Usage: rebuild.sh REPO_ROOT
set -eu
ROOT=$1
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
status=0
for nu in "0.1" "0.1 0.3" "0.3"; do
  make -s -C "$ROOT" OUT="$W/out" FIG="$W/fig" SEEDS=1 SWEEP_G=110 SWEEP_NU="$nu" "$W/out/tables/sweep.tsv" >"$W/log" 2>&1 || { cat "$W/log"; exit 1; }
  want=$(wc -w <<<"$nu")
  got=$(($(grep -vc '^#' "$W/out/tables/sweep.tsv") - 1))  # (less the header row)
  [ "$got" -eq "$want" ] || { echo "FAIL: SWEEP_NU='$nu': the sweep table has $got rows, not $want"; status=1; }
  for v in $nu; do grep -q "_nu${v}"$'\t' "$W/out/tables/sweep.tsv" || { echo "FAIL: SWEEP_NU='$nu': no row for nu_m = $v"; status=1; }; done
done
[ $status -eq 0 ] && echo "rebuild: 1 passed, 0 failed"
exit $status
