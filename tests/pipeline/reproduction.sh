#!/bin/bash
# A reduced reproduction of the paper (2 networks, a 3 x 3 sweep, every figure and table: make
# all), run twice through the Makefile:
#  1. the rerun is byte-identical, file by file (solution files and tables without their
#     wall-clock "time_" fields, and the comparison table without its run-time row: the
#     measurements, the one thing that differs between runs);
#  2. its key numbers match tests/reference/reduced.txt to a relative 1e-6 (absolute 1e-9), so
#     a change that moves a result fails until the reference is updated on purpose
#     (make reference);
#  3. two makes at once into one out/ rebuild the same figures without colliding;
#  4. every study target has its rules after it (targets.sh on the rerun);
#  5. columns are found by name (columns.sh on the rerun).
# Usage: reproduction.sh REPO_ROOT
set -eu
ROOT=$1
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
source "$(dirname "$0")/reduced.sh"
# (both runs in the same folder, $W/run, its out/ and figures/: paths are recorded in the headers)
study_args "$W/run"
run() { make -s -C "$ROOT" "${REDUCED[@]}" all 2>"$W/make.log" >/dev/null || { cat "$W/make.log"; exit 1; }; }
run && mv "$W/run" "$W/first"
run
status=0 n=0
strip_time() {
  case ${1##*/} in
    comparison.md | comparison-brief.md) grep -v '^| run time' "$1" ;;  # its median solve time is a measurement
    *.md | *.png | *.svg) cat "$1" ;;
    *) "$ROOT/build/bin/fn-report" mask "$1" --output - ;;  # time_ fields masked
  esac
}
while IFS= read -r f; do
  rel=${f#"$W/first/"}
  n=$((n + 1))
  if ! cmp -s <(strip_time "$f") <(strip_time "$W/run/$rel"); then echo "FAIL: rerun differs: $rel"; status=1; fi
done < <(find "$W/first" -type f | sort)
echo "reproduction: $n files compared between two runs"
[ "$(find "$W/run" -type f | wc -l)" -eq "$n" ] || { echo "FAIL: the runs made different sets of files"; status=1; }
"$ROOT/build/bin/fn-report" key-numbers "$W/run/out/tables/"{groups-stats.txt,sweep-grid.txt,sweep-stats.txt} --output "$W/numbers.txt"
if ! awk 'NR == FNR { ref[$1] = $2; next }
  { if (!($1 in ref)) { print "FAIL: " $1 " is not in the reference"; bad = 1; next }
    d = $2 - ref[$1]; if (d < 0) d = -d; m = ref[$1] < 0 ? -ref[$1] : ref[$1]
    if (d > 1e-6 * m + 1e-9) { printf "FAIL: %s = %.12g, reference %.12g\n", $1, $2, ref[$1]; bad = 1 }; seen[$1] = 1 }
  END { for (k in ref) if (!(k in seen)) { print "FAIL: " k " missing"; bad = 1 } exit bad }' "$ROOT/tests/reference/reduced.txt" "$W/numbers.txt"; then
  status=1
fi
echo "reproduction: $(wc -l <"$W/numbers.txt") key numbers checked against tests/reference/reduced.txt"
# Two makes at once into one out/ (say, two make all) rebuild the same figure without colliding.
for i in 1 2; do
  make -s -C "$ROOT" "${REDUCED[@]}" -W figures/fig3.gp -W figures/fig6.gp \
    "$W/run/figures/fig3.png" "$W/run/figures/fig6.png" >"$W/concurrent$i.log" 2>&1 &
  pids[i]=$!
done
for i in 1 2; do wait "${pids[i]}" || { echo "FAIL: concurrent make $i: $(head -c 400 "$W/concurrent$i.log")"; status=1; }; done
if compgen -G "$W/run/figures/.*" >/dev/null; then echo "FAIL: temporaries left in figures/"; status=1; fi
[ -s "$W/run/figures/fig3.png" ] && [ -s "$W/run/figures/fig6.svg" ] || { echo "FAIL: the figures are missing"; status=1; }
# 4. Every target has its rules after this make all (targets.sh), and 5. columns are found by
# name (columns.sh), both on this study: it is not made a third time.
bash "$(dirname "$0")/targets.sh" "$ROOT" "$W/run" || status=1
bash "$(dirname "$0")/columns.sh" "$ROOT" "$W/run" || status=1
[ $status -eq 0 ] && echo "reproduction: 5 passed, 0 failed"
exit $status
