#!/bin/bash
# calibrate-verdict.sh GRID RECORDED: the calibration's choice (data/calibration.txt explains the
# rule) from the grid that make calibrate computes, and whether the recorded values are it.
set -eu
grid=$1 recorded=$2
read -r d p nf nu < <(awk '!/^#/ && NF && $4 >= 550 && $4 <= 850 { e = $7 - 3; if (e < 0) e = -e;
  if (best == "" || e < best) { best = e; line = $1 " " $2 " " $4 " " $7 } } END { print line }' "$grid")
rd=$(awk '$1 == "seed_density" { print $2 }' "$recorded")
rp=$(awk '$1 == "prestretch" { print $2 }' "$recorded")
echo "# fibnet calibration verdict (from $grid)"
echo "# rule: mean fibres in [550, 850], mean NoAg Poisson's ratio nearest 3"
printf 'chosen seed_density %s prestretch %s: %.0f fibres, NoAg Poisson ratio %.3f\n' "$d" "$p" "$nf" "$nu"
if [ "$d" = "$rd" ] && [ "$p" = "$rp" ]; then
  echo "recorded in data/calibration.txt: seed_density $rd prestretch $rp: agrees"
else
  echo "recorded in data/calibration.txt: seed_density $rd prestretch $rp: DIFFERS from the verdict"
fi
