#!/bin/bash
# fn-solve --initial on every group network of the study (seeds of data/seeds.txt, density and
# prestretch of data/calibration.txt): with a matrix (the groups of data/groups.txt with G > 0) the minimum is unique,
# so a warm start from the nu_m = 0.1 equilibrium reproduces the cold solve at nu_m = 0.15 to
# 1e-8 (Poisson's ratio, sigma_11^tot and ^col, mean fibre stretch), in fewer iterations. A
# state of another network, or of another axis, is refused with exit 2.
# Usage: warm_start.sh REPO_ROOT
set -eu
ROOT=$1
. "$(dirname "$0")/repo.sh"
density=$(value seed_density) p=$(value prestretch)
status=0 n=0 cold_it=0 warm_it=0
column() { "$BIN/fn-report" fields "$ROOT/data/$1.txt" --fields "$2" --output -; }  # FILE COLUMN: a data table's column
for s in $(column seeds seed); do
  "$BIN/fn-generate" --seed "$s" --density "$density" --points "$W/p$s.pts" --output "$W/raw$s.net"
  "$BIN/fn-prestretch" --input "$W/raw$s.net" --stretch "$p" --output "$W/rve$s.net"
  for G in $(column groups G_Pa); do
    awk -v g="$G" 'BEGIN { exit !(g > 0) }' || continue  # (the group without a matrix: its minima are not unique)
    "$BIN/fn-solve" --network "$W/rve$s.net" --output "$W/a.sol" --G "$G" --nu-m 0.1 --state "$W/a.state"
    "$BIN/fn-solve" --network "$W/rve$s.net" --output "$W/cold.sol" --G "$G" --nu-m 0.15
    "$BIN/fn-solve" --network "$W/rve$s.net" --output "$W/warm.sol" --G "$G" --nu-m 0.15 --initial "$W/a.state"
    if ! "$BIN/fn-report" diff-fields "$W/cold.sol" "$W/warm.sol" --fields poisson,sigma_tot_11_Pa,sigma_col_11_Pa,mean_fibre_stretch \
      --rtol 1e-8 --atol 1e-12 --output - 2>"$W/diff.txt"; then echo "FAIL: warm against cold (network $s, G = $G Pa): $(cat "$W/diff.txt")"; status=1; fi
    c=$("$BIN/fn-report" fields "$W/cold.sol" --fields iterations --output -) w=$("$BIN/fn-report" fields "$W/warm.sol" --fields iterations --output -)
    [ "$w" -lt "$c" ] || { echo "FAIL: network $s, G = $G Pa: warm start took $w iterations, cold $c"; status=1; }
    n=$((n + 1)) cold_it=$((cold_it + c)) warm_it=$((warm_it + w))
  done
done
[ "$n" -ge 2 ] || { echo "FAIL: $n network x G pairs: the seeds or the groups were not read"; status=1; }
# A state of another network (network 1's, given to network 2), or along another axis.
if "$BIN/fn-solve" --network "$W/rve2.net" --output "$W/x.sol" --G 110 --initial "$W/a.state" 2>"$W/err"; then
  echo "FAIL: a state of another network was accepted"; status=1; fi
grep -q "not a state of this network\|nodes, the network" "$W/err" || { echo "FAIL: message: $(cat "$W/err")"; status=1; }
"$BIN/fn-solve" --network "$W/rve1.net" --output "$W/b.sol" --G 110 --axis 2 --state "$W/b.state"
if "$BIN/fn-solve" --network "$W/rve1.net" --output "$W/x.sol" --G 110 --initial "$W/b.state" 2>"$W/err"; then
  echo "FAIL: a state of axis 2 was accepted for axis 1"; status=1; fi
[ ! -e "$W/x.sol" ] || { echo "FAIL: a refused warm start left its output"; status=1; }
echo "warm_start: $n network x G pairs; iterations cold $cold_it, warm $warm_it in all"
[ $status -eq 0 ] && echo "warm_start: 3 passed, 0 failed"
exit $status
