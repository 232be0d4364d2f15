#!/bin/bash
# make strain-path, make minima (both boundaries), make sensitivity and make rve-size, reduced (networks 1 and 2;
# two perturbation amplitudes, one seed each; two values per scan; three sizes, one size
# recalibrated), once (that a rerun gives the same files is determinism.sh's, and make verify's
# for the whole study): every step converged, with a matrix (LoAg, HiAg: a unique minimum) the
# path ends where the one-step solve does (sigma_11^tot and Poisson's ratio to 1e-8), every NoAg
# start ends in a certified minimum, and each study's tables and figures are there.
# Usage: studies.sh REPO_ROOT
set -eu
ROOT=$1
W=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] || rm -rf "$W"' EXIT
make -s -C "$ROOT" OUT="$W/a" FIG="$W/a/figures" SEEDS="1 2" MINIMA_SEEDS=1 MINIMA_PERTURB="0.2 0.5" CELL_SEEDS=1 SENS_E="6.5e6 13e6" SENS_B="3.8 6" SENS_P="2.5 3" SENS_D="120 150"   RVE_D="16 40 120" RVE_CAL_D=40 RVE_CAL_P="2 2.5" strain-path minima sensitivity rve-size >"$W/a.log" 2>&1 || { cat "$W/a.log"; exit 1; }
# The minima on periodic RVEs, with the cell translated and renumbered (one seed), and the
# stiffest group on that cell: where the minimum is unique, the cell described otherwise gives the
# same answer through the whole pipeline (fn-prestretch's seeds, the runs' names).
cell=s1_d120_p2.5_bcper_T1_N1_G720_nu0.1
make -s -C "$ROOT" OUT="$W/a" FIG="$W/a/figures" SEEDS="1 2" MINIMA_SEEDS=1 MINIMA_PERTURB=0.5 CELL_SEEDS=1 BC=periodic minima "$W/a/sol/$cell.sol" >"$W/p.log" 2>&1 || { cat "$W/p.log"; exit 1; }
status=0
"$ROOT/build/bin/fn-report" diff-fields "$W/a/sol/s1_d120_p2.5_bcper_G720_nu0.1.sol" "$W/a/sol/$cell.sol" --fields poisson,sigma_tot_11_Pa,lambda2,mean_fibre_stretch,energy --rtol 1e-8 --atol 0 --output - >"$W/cell.txt" 2>&1 ||
  { echo "FAIL: HiAg on the translated, renumbered cell differs from the cell's own:"; cat "$W/cell.txt"; status=1; }
grep -q '^| s1 | [0-9]*, from 8 starts | ' "$W/a/tables/minima-periodic.md" || { echo "FAIL: network 1 has not 8 NoAg starts in minima-periodic.md"; status=1; }
for k in "translated cell" "renumbered cell" "translated, renumbered cell" "perturbed by 0.5"; do
  grep -q "^| $k | 2 | " "$W/a/tables/minima-periodic.md" || { echo "FAIL: minima-periodic.md has no row '$k' of 2 starts"; status=1; }
done
[ -s "$W/a/figures/minima-periodic.png" ] || { echo "FAIL: no figure minima-periodic"; status=1; }
for f in strain-path.tsv strain-path-grid.txt strain-path-final.tsv strain-path.md strain-path-increments.tsv strain-path-increments.md \
  minima.tsv minima.md sens-E.tsv sens-B-grid.txt sens-P-grid.txt sens-D-grid.txt sensitivity.md readings-grid.txt readings.md \
  strain-measures.md rve-size-grid.txt rve-size-fit.txt rve-size-fit.md rve-size-cal-grid.txt rve-size-calibration.md; do
  [ -s "$W/a/tables/$f" ] || { echo "FAIL: no table $f"; status=1; }
done
steps=$(($(grep -vc '^#' "$W/a/tables/strain-path.tsv") - 1))  # (less the header row)
[ "$steps" -eq 24 ] || { echo "FAIL: $steps path solves, expected 24 (2 networks x 3 groups x 4 steps)"; status=1; }
final=$("$ROOT/build/bin/fn-report" fields "$W/a/tables/strain-path-final.tsv" --fields group,d_sigma_rel,d_poisson --output -) || status=1
awk '$1 != "NoAg" { ds = $2 < 0 ? -$2 : $2; dp = $3 < 0 ? -$3 : $3
    if (ds > 1e-8 || dp > 1e-8) { print "FAIL: " $1 ": the path ends elsewhere than the one-step solve: " $0; bad = 1 } }
  END { exit bad }' <<<"$final" || status=1
[ -s "$W/a/figures/strain-path.png" ] || { echo "FAIL: no figure"; status=1; }
grep -q '^| s1 | [0-9]*, from 8 starts | ' "$W/a/tables/minima.md" || { echo "FAIL: network 1 has not 8 NoAg starts in minima.md"; status=1; }
grep -q '^| renumbered cell | 2 | ' "$W/a/tables/minima.md" || { echo "FAIL: minima.md has no row for the renumbered RVEs (2 starts)"; status=1; }
grep -q '^| perturbed by 0.2 | 2 | ' "$W/a/tables/minima.md" || { echo "FAIL: minima.md has no row for the perturbations by 0.2 (2 starts)"; status=1; }
grep -q '^| 0.500 | 13 | ' "$W/a/tables/sensitivity.md" || { echo "FAIL: the G* scan has no row G* x 0.5 (E_f 13 MPa)"; status=1; }
rows=$(grep -c '^| \(as-read\|agarose-young\|green-no-half\|diameter-as-radius\) | ' "$W/a/tables/readings.md")
[ "$rows" -eq 4 ] || { echo "FAIL: $rows readings in readings.md, expected the 4 of data/readings.txt"; status=1; }
# 2 networks x 3 groups x 4 intervals (the first from the reference)
rows=$(($(grep -vc '^#' "$W/a/tables/strain-path-increments.tsv") - 1))
[ "$rows" -eq 24 ] || { echo "FAIL: $rows path increments, expected 24"; status=1; }
rows=$(grep -c '^| [a-zA-Z]*Ag | ' "$W/a/tables/rve-size-fit.md")
[ "$rows" -eq 8 ] || { echo "FAIL: $rows rows in rve-size-fit.md, expected 8 (NoAg 2 variables, LoAg and HiAg 3)"; status=1; }
grep -q '^\*seed density 40\*' "$W/a/tables/rve-size-calibration.md" || { echo "FAIL: no recalibration at seed density 40"; status=1; }
for f in sensitivity minima strain-path rve-size; do [ -s "$W/a/figures/$f.png" ] && [ -s "$W/a/figures/$f.svg" ] || { echo "FAIL: no $f figure"; status=1; }; done
[ $status -eq 0 ] && echo "studies: 11 passed, 0 failed"
exit $status
