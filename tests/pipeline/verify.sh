#!/bin/bash
# make verify compares data, not bytes (pipeline/verify-compare.sh): a study made of the
# repository's own committed data agrees with it, even with a figure drawn in another font (its
# bytes differ: reported as information, a failure only under VERIFY_BYTES=1); one number changed
# by 1e-4 of its value in a figure's table, or one verdict of the comparison, is a failure.
# Usage: verify.sh REPO_ROOT
set -eu
ROOT=$1
cd "$ROOT"
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
S=$W/s
# The scratch study: the committed figure data where make all would write it ...
for f in $(make -s OUT="$S/out" FIG="$S/figures" print-figure-data); do mkdir -p "${f%/*}"; cp "figures/data/${f##*/}" "$f"; done
# ... the README's tables ...
block() { awk -v b="<!-- begin $1 -->" -v e="<!-- end $1 -->" '$0 == e { on = 0 } on { print } $0 == b { on = 1 }' README.md doc/*.md; }
for t in $(make -s print-tables); do block "$t" >"$S/out/tables/$t.md"; done
# ... and the figures, Fig. 3 redrawn from its committed data in another font.
mkdir -p "$S/figures" "$W/gp/figures"
cp figures/*.png figures/*.svg "$S/figures/"
cp figures/*.gp "$W/gp/figures/"
sed -i "s/font 'Sans,%d'/font 'Serif,%d'/g" "$W/gp/figures/common.gp"
groups=$(make -s print-group-labels)
(cd "$W/gp" && gnuplot -e "out='$S/figures/fig3'; groups='$groups'; stats='$ROOT/figures/data/groups-stats.txt'" figures/fig3.gp)
status=0
pipeline/verify-compare.sh "$S" >"$W/ok.log" 2>&1 || { echo "FAIL: the committed data, one figure in another font, did not verify:"; cat "$W/ok.log"; status=1; }
n=$(ls "$S"/figures/*.png "$S"/figures/*.svg | wc -l)
grep -q "figures: $((n - 2)) of $n identical in bytes (information" "$W/ok.log" || { echo "FAIL: the redrawn figure is not reported as information:"; tail -n 2 "$W/ok.log"; status=1; }
if VERIFY_BYTES=1 pipeline/verify-compare.sh "$S" >/dev/null 2>&1; then echo "FAIL: VERIFY_BYTES=1 passed with a figure in another font"; status=1; fi
# One number of a figure's data, changed by 1e-4 of itself: the first mean Poisson's ratio of fig3's table.
cp "$S/out/tables/groups-stats.txt" "$W/stats.txt"
awk -F'\t' -v OFS='\t' '/^variable\t/ { for (i = 1; i <= NF; i++) c[$i] = i }
  !done && $1 == "poisson" && c["mean"] { $(c["mean"]) = $(c["mean"]) * (1 + 1e-4); done = 1 } { print }' "$W/stats.txt" >"$S/out/tables/groups-stats.txt"
cmp -s "$W/stats.txt" "$S/out/tables/groups-stats.txt" && { echo "FAIL: the test did not change a number"; status=1; }
if pipeline/verify-compare.sh "$S" >"$W/bad.log" 2>&1; then echo "FAIL: a number changed by 1e-4 passed"; status=1; fi
grep -q "groups-stats.txt differs" "$W/bad.log" || { echo "FAIL: the changed table is not named:"; cat "$W/bad.log"; status=1; }
cp "$W/stats.txt" "$S/out/tables/groups-stats.txt"
# One verdict of the comparison.
sed -i '0,/| yes |/s//| no |/' "$S/out/tables/comparison.md"
if pipeline/verify-compare.sh "$S" >"$W/bad.log" 2>&1; then echo "FAIL: a changed verdict passed"; status=1; fi
grep -q "column 'holds'" "$W/bad.log" || { echo "FAIL: the changed verdict is not named:"; cat "$W/bad.log"; status=1; }
[ $status -eq 0 ] && echo "verify: data compared, fonts ignored, a changed number and a changed verdict caught"
exit $status
