#!/bin/bash
# The model's dimensionless groups (doc/model.md 3): E_f, A, s and G enter the equilibrium only
# through G* = G s^2 / (E_f A). On a group network (network 1 of the study, LoAg), E_f x 2 and
# G / 2 give the same solution, every dimensionless field (stretches, J, Poisson's ratios, fibre
# stretch, the matrix's share, G*) to 1e-9, and stresses in Pa in the ratio 2; the fibre radius
# cancels (r x 2: the same solution, stresses to 1e-9); the collagen concentration does not
# (phi x 2 is G* / 2 again, stresses x 2). And G* itself matters: G / 2 is not the as-read answer.
# Usage: groups.sh REPO_ROOT
set -eu
ROOT=$1
. "$(dirname "$0")/repo.sh"
s=$("$BIN/fn-report" fields "$ROOT/data/seeds.txt" --fields seed --output - | head -n 1)
"$BIN/fn-generate" --seed "$s" --density "$(value seed_density)" --points "$W/p.pts" --output "$W/raw.net"
"$BIN/fn-prestretch" --input "$W/raw.net" --stretch "$(value prestretch)" --output "$W/rve.net"
solve() { out=$1; shift; "$BIN/fn-solve" --network "$W/rve.net" --config "$ROOT/data/model.txt" --nu-m 0.1 --output "$W/$out.sol" "$@"; }
solve as-read --G 110
solve stiffer --G 110 --fibre-modulus 13e6
solve softer --G 55
solve radius --G 110 --fibre-radius 70
solve denser --G 110 --concentration 2
status=0
# same A B RATIO: every dimensionless field of A and B equal to 1e-9 (relative), and every stress
# field of A equal to RATIO times B's, the fields read by fn-report.
DIMENSIONLESS=lambda1,lambda2,lambda3,J,poisson,poisson_log,poisson_green,mean_fibre_stretch,nfm_share,G_star
STRESSES=$(for v in "" V0; do for p in col nfm tot; do for c in 11 22 33; do printf 'sigma%s_%s_%s_Pa,' "$v" $p $c; done; done; done)pressure_nfm_Pa
read_fields() { "$BIN/fn-report" fields "$W/$1.sol" --fields "$2" --output -; }
same() {
  "$BIN/fn-report" diff-fields "$W/$1.sol" "$W/$2.sol" --fields $DIMENSIONLESS --rtol 1e-9 --atol 1e-12 --output - >"$W/diff" 2>&1 ||
    { echo "FAIL: $1 against $2: $(head -n 3 "$W/diff")"; status=1; }
  paste <(tr , '\n' <<<"$STRESSES") <(read_fields "$1" "$STRESSES") <(read_fields "$2" "$STRESSES") | awk -v ratio="$3" -v what="$1 against $2" '
    { d = $2 - ratio * $3; m = $2 < 0 ? -$2 : $2; if (d < 0) d = -d
      if (d > 1e-9 * m + 1e-9) { printf "FAIL: %s: %s %.17g, %.17g\n", what, $1, $2, ratio * $3; fail = 1 } n++ }
    END { if (n != 19) { print "FAIL: " what ": " n " stresses compared, not 19"; fail = 1 } exit fail }' || status=1
}
same stiffer softer 2
same radius as-read 1
same denser softer 2
# Not vacuous: a G* other than the as-read one is another solution.
rc=0
"$BIN/fn-report" diff-fields "$W/as-read.sol" "$W/softer.sol" --fields poisson --rtol 0 --atol 1e-3 --output - 2>/dev/null || rc=$?
case $rc in
  1) ;;  # (they differ: the comparison above can fail)
  0) echo "FAIL: G / 2 gives the as-read Poisson's ratio: the comparison above proves nothing"; status=1 ;;
  *) echo "FAIL: fn-report diff-fields could not compare as-read.sol and softer.sol"; status=1 ;;
esac
[ $status -eq 0 ] && echo "groups: E_f x 2 = G / 2 = concentration x 2 (stresses x 2), radius x 2 = as read, on network $s (LoAg)"
exit $status
