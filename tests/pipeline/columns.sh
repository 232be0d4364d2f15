#!/bin/bash
# Columns are found by name, end to end: a reduced study is made; then the columns of every
# summary table and per-fibre file are put in reverse order, and everything made from them is
# made again: the statistics and grids the figures plot, the figures (SVG) and the README's
# tables are byte-identical. A script that took a column by its position would plot another
# quantity, or fail.
# Usage: columns.sh REPO_ROOT [STUDY]: STUDY, the reduced study (reduced.sh) that reproduction.sh
# has made (reversed in place, then remade), instead of making one (CTest runs it so, from
# reproduction.sh: the same study is not made twice).
set -eu
ROOT=$1
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
source "$(dirname "$0")/reduced.sh"
S=${2:-$W/study}
study_args "$S"
O=$S/out
mk() { make -s -C "$ROOT" "${REDUCED[@]}" all >"$W/log" 2>&1 || { cat "$W/log"; exit 1; }; }
[ -n "${2:-}" ] || mk
mkdir "$W/first"
cp -r "$O/tables" "$S/figures" "$W/first/"
# Reverse the columns of each table (its header row and every row; '#' lines and blank lines
# as they are), and date it after everything made from it.
reverse() {
  awk -F'\t' -v OFS='\t' '/^#/ || !NF { print; next }
    { s = $NF; for (i = NF - 1; i >= 1; i--) s = s OFS $i; print s }' "$1" >"$1.rev" && mv "$1.rev" "$1"
}
n=0
for f in "$O/tables/groups.tsv" "$O/tables/sweep.tsv" "$O/fib/"*.fib; do
  reverse "$f"
  n=$((n + 1))
done
coarse_clock_pause "$O/tables/groups.tsv"
touch "$O/tables/groups.tsv" "$O/tables/sweep.tsv" "$O/fib/"*.fib
touch "$W/stamp"
head -n 20 "$O/tables/groups.tsv" | grep -q $'^time_krylov_s\treused_steps\t' || { echo "FAIL: the summary was not reversed"; exit 1; }
mk
status=0 compared=0
for f in tables/groups-stats.txt tables/sweep-grid.txt tables/sweep-stats.txt tables/groups.md tables/stats.md tables/sweep.md \
  figures/fig1b.svg figures/fig3.svg figures/fig4.svg figures/fig5.svg figures/fig6.svg figures/fig7.svg; do
  compared=$((compared + 1))
  now=$S/${f/#tables/out/tables}
  [ "$now" -nt "$W/stamp" ] || { echo "FAIL: $f was not made again"; status=1; }
  # (a table's header records its input's SHA-256, which the reordering changes: masked)
  case $f in *.txt) same() { cmp -s <("$ROOT/build/bin/fn-report" mask "$1" --output -) <("$ROOT/build/bin/fn-report" mask "$2" --output -); } ;;
    *) same() { cmp -s "$1" "$2"; } ;; esac
  same "$W/first/$f" "$now" || { echo "FAIL: $f differs after the columns were reordered"; status=1; }
done
# (the comparison reads the run times too: only its rows without them)
cmp -s <(grep -v '^| run time' "$W/first/tables/comparison.md") <(grep -v '^| run time' "$O/tables/comparison.md") ||
  { echo "FAIL: comparison.md differs after the columns were reordered"; status=1; }
[ $status -eq 0 ] && echo "columns: $n tables reversed, $((compared + 1)) outputs identical; 1 passed, 0 failed"
exit $status
