#!/bin/bash
# make periodic and make rve-size BC=periodic, reduced (networks 1 and 2; two sweep cells; three
# sizes, one recalibrated), and the periodic tools as a user runs them: the _bcper networks are
# periodic unit RVEs (a period line, no face codes, shifts on their fibres) and regenerate byte
# for byte; every periodic solve converged; each table has its rows (the groups side by side, the
# claims under both boundaries, the orientation of both kinds of network, the answer per group);
# the figures are drawn; and the tools refuse what has no periodic form, each with one line.
# Usage: periodic.sh REPO_ROOT
set -u
ROOT=$1
BIN=$ROOT/build/bin
source "$(dirname "$0")/checks.sh"  # W (the working directory), pass, fail, expect
R=$W/run
make -s -C "$ROOT" OUT="$R" FIG="$R/figures" SEEDS="1 2" SWEEP_G="110 720" SWEEP_NU="0.1 0.3" RVE_D="16 40 120" RVE_CAL_D=40 RVE_CAL_P="2 2.5" \
  RVE_PER_D="16 40 120" periodic rve-size BC=periodic >make.log 2>&1 || { cat make.log; fail "make periodic rve-size BC=periodic"; echo "periodic: $passes passed, $fails failed"; exit 1; }
net=$R/rve/s1_d120_p2.5_bcper.net
grep -qx '# period = 1 1 1' "$net" && pass || fail "$net has no '# period = 1 1 1'"
grep -qx '# columns = id a b s1 s2 s3' "$net" && pass || fail "$net's fibres have no shift columns"
faces=$("$BIN/fn-report" fields "$net" --fields face --output -) && [ -n "$faces" ] && ! grep -qvx 0 <<<"$faces" && pass || fail "$net has a node on a face"
shifts=$("$BIN/fn-report" fields "$net" --fields s1,s2,s3 --output -) && grep -qvx $'0\t0\t0' <<<"$shifts" && pass || fail "no fibre of $net crosses the box"
# (the same but for the header lines that name the files and hash the inputs)
"$BIN/fn-generate" --seed 1 --density 120 --periodic 2.5 --points again.pts --output again.net &&
  "$BIN/fn-prestretch" --input again.net --stretch 2.5 --config "$ROOT/data/model.txt" --output again-rve.net
same() { cmp -s <(grep -v '^# \(param\.\|input_sha256\.\)' "$1") <(grep -v '^# \(param\.\|input_sha256\.\)' "$2"); }
same again.net "$R/raw/s1_d120_p2.5_bcper.net" && same again-rve.net "$net" && pass || fail "the periodic network does not regenerate byte for byte"
bad=$(grep -L '^status converged' "$R"/sol/*_bcper_*.sol | wc -l)
[ "$bad" -eq 0 ] && pass || fail "$bad periodic solves did not converge"
rows=$(grep -c '^| \(NoAg\|LoAg\|HiAg\) | ' "$R/tables/periodic.md")
[ "$rows" -eq 27 ] && pass || fail "$rows rows in periodic.md, expected 27 (3 groups x 9 variables)"
grep -q '^Affine boundary: ' "$R/tables/periodic-comparison.md" && grep -q '^Periodic: ' "$R/tables/periodic-comparison.md" && pass ||
  fail "periodic-comparison.md has not both count lines"
rows=$(grep -c '^| \(40\|120\) | \(2\|2.5\) | 2, ' "$R/tables/alignment.md")
[ "$rows" -eq 4 ] && pass || fail "$rows rows in alignment.md, expected 4 (2 densities x 2 prestretches)"
rows=$(grep -c '^\*\*\(NoAg\|LoAg\|HiAg\)\.\*\* ' "$R/tables/boundary-answer.md")
[ "$rows" -eq 3 ] && pass || fail "$rows groups in boundary-answer.md, expected 3"
rows=$(grep -c '^| [a-zA-Z]*Ag | ' "$R/tables/rve-size-periodic-fit.md")
[ "$rows" -eq 8 ] && pass || fail "$rows rows in rve-size-periodic-fit.md, expected 8"
for f in rve-size-periodic boundaries; do [ -s "$R/figures/$f.png" ] && [ -s "$R/figures/$f.svg" ] && pass || fail "no $f figure"; done
# What has no periodic form is refused, with one line.
raw=$R/raw/s1_d120_p2.5_bcper.net
expect 2 "tessellated for its prestretch: give --stretch P" -- "$BIN/fn-prestretch" --input "$raw" --omega11 0.6 --output x.net
expect 2 "maps the periodic box 0.4 x 1 x 1 to 0.8 x 1 x 1, not the unit RVE \(a side off by 0.19999999999999996, more than 1e-09; generate it with fn-generate --periodic 2\)" -- "$BIN/fn-prestretch" --input "$raw" --stretch 2 --output x.net
expect 2 "periodic network of period 0.4.*, not the unit RVE" -- "$BIN/fn-solve" --network "$raw" --output x.sol
expect 2 "seed points are too few for the box" -- "$BIN/fn-generate" --seed 1 --density 500 --periodic 100 --points x.pts --output x.net
[ ! -e x.net ] && [ ! -e x.sol ] && [ ! -e x.pts ] && pass || fail "a refused run left an output"
echo "periodic: $passes passed, $fails failed"
[ "$fails" -eq 0 ]
