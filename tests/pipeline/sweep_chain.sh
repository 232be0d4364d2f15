#!/bin/bash
# make sweep SWEEP_CHAIN=1 (the solves chained along nu_m, each started from the previous
# equilibrium) gives the cold sweep's answer where the matrix makes the minimum unique: every
# sweep mean at G >= 110 Pa agrees to 1e-8 relative (reduced: 2 networks, 3 x 3 points), with
# fewer Newton iterations. (Below the matrix groups' G a chained run may end in another minimum:
# not checked here, and why the default stays cold; mk/paper.mk.)
# Usage: sweep_chain.sh REPO_ROOT
set -eu
ROOT=$1
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
source "$(dirname "$0")/reduced.sh"
for chain in 0 1; do
  study_args "$W/$chain"  # (its OUT is $W/$chain/out)
  make -s -C "$ROOT" "${REDUCED[@]}" SWEEP_CHAIN=$chain \
    "$W/$chain/out/tables/sweep-grid.txt" "$W/$chain/out/tables/sweep-stats.txt" "$W/$chain/out/tables/groups-stats.txt" >"$W/log" 2>&1 || { cat "$W/log"; exit 1; }
  "$ROOT/build/bin/fn-report" key-numbers "$W/$chain/out/tables/"{groups-stats.txt,sweep-grid.txt,sweep-stats.txt} --output "$W/$chain.keys"
done
status=0
[ -n "$(ls "$W/1/out/chain"/*.state 2>/dev/null)" ] || { echo "FAIL: no chained solve"; status=1; }
# Every key number to 1e-8, but the sweep's below the matrix groups' G (the study's SWEEP_G < 110).
below=
for v in "${REDUCED[@]}"; do
  [ "${v%%=*}" = SWEEP_G ] || continue
  for g in ${v#*=}; do awk -v g="$g" 'BEGIN { exit !(g < 110) }' && below="$below,sweep.G$g.*"; done
done
"$ROOT/build/bin/fn-report" diff-fields "$W/0.keys" "$W/1.keys" ${below:+--skip "${below#,}"} --rtol 1e-8 --atol 1e-12 --output - >"$W/diff" 2>&1 ||
  { echo "FAIL: chained against cold: $(head -n 5 "$W/diff")"; status=1; }
[ -n "$below" ] || { echo "FAIL: no sweep G below 110 in the reduced study: the skip above is untested"; status=1; }
its() { "$ROOT/build/bin/fn-report" fields "$1" --fields iterations --output - | awk '{ n += $1 } END { print n }'; }  # the Newton iterations of a summary
cold=$(its "$W/0/out/tables/sweep.tsv") warm=$(its "$W/1/out/tables/sweep.tsv")
[ "$warm" -lt "$cold" ] || { echo "FAIL: chained $warm Newton iterations, cold $cold"; status=1; }
[ $status -eq 0 ] && echo "sweep_chain: the key numbers at G >= 110 Pa (and the groups) equal to 1e-8; $warm Newton iterations chained, $cold cold; 1 passed, 0 failed"
exit $status
