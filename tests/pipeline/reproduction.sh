#!/bin/bash
# A reduced reproduction of the paper (2 networks, a 3 x 3 sweep, every figure and table: make
# all), run once through the Makefile (that a rerun gives the same files is determinism.sh's for
# the tools, and make verify's for the whole study from its seeds):
#  1. every file it makes is there: the tables and both forms of every figure; make printed a
#     running count of every run and a closing line (mk/progress.mk);
#  2. its key numbers match tests/reference/reduced.txt to a relative 1e-6 (absolute 1e-9), so
#     a change that moves a result fails until the reference is updated on purpose
#     (make reference, which makes this study: reduced.sh);
#  3. two makes at once into one out/ rebuild the same figures without colliding;
#  4. every study target has its rules after it (targets.sh);
#  5. columns are found by name (columns.sh).
# Usage: reproduction.sh REPO_ROOT
set -eu
ROOT=$1
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
source "$(dirname "$0")/reduced.sh"
study_args "$W/run"
# (as a user runs it, not under make test's make: its running count and closing line, mk/progress.mk)
env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make -C "$ROOT" --no-print-directory "${REDUCED[@]}" all >"$W/make.out" 2>"$W/make.log" || { cat "$W/make.log"; exit 1; }
status=0
n=$(grep -o '^\[1/[0-9]*\]' "$W/make.out" | tr -dc 0-9 | cut -c2-) counted=$(grep -c '^\[[0-9]*/[0-9]*\] ' "$W/make.out")
if [ -z "$n" ] || [ "$counted" -ne "$n" ] || ! grep -Eq "^make all: $n runs \(.*[0-9]+ fn-solve.*\) in [0-9.]+ s; results in $W/run/out/, figures in $W/run/figures/\$" "$W/make.out"; then
  echo "FAIL: make all's count and closing line: $counted lines of ${n:-?}, $(tail -n 1 "$W/make.out")"; status=1
fi
for f in groups-stats.txt sweep-grid.txt sweep-stats.txt comparison.md headline.md; do
  [ -s "$W/run/out/tables/$f" ] || { echo "FAIL: no table $f"; status=1; }
done
# (every figure of make all, both forms: the Makefile's FIGURES)
figs=$(make -s -C "$ROOT" -f Makefile -f <(printf 'print-figures:\n\t@echo $(FIGURES)\n') print-figures)
[ -n "$figs" ] || { echo "FAIL: no FIGURES"; status=1; }
for f in $figs; do [ -s "$W/run/figures/$f.png" ] && [ -s "$W/run/figures/$f.svg" ] || { echo "FAIL: make all made no figure $f"; status=1; }; done
"$ROOT/build/bin/fn-report" key-numbers "$W/run/out/tables/"{groups-stats.txt,sweep-grid.txt,sweep-stats.txt} --output "$W/numbers.txt"
"$ROOT/build/bin/fn-report" diff-fields "$ROOT/tests/reference/reduced.txt" "$W/numbers.txt" --rtol 1e-6 --atol 1e-9 --output - 2>&1 | sed 's/^/FAIL: /'
[ "${PIPESTATUS[0]}" -eq 0 ] || status=1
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
