#!/bin/bash
# Every target works from a fresh make all: after a reduced make all into an empty OUT, make -n
# of every study's target finds a rule for each prerequisite (no "No rule to make target", no
# file read that does not exist yet), and make minima, whose chains of solves (the continuation in
# G, the strain path) start from nothing, runs alone to its table. make help lists every figure,
# and every target and variable of a make command in README.md and doc/*.md.
# Usage: targets.sh REPO_ROOT [STUDY]: STUDY, the reduced study (reduced.sh: a make all into an
# empty OUT) that reproduction.sh has made (CTest runs it so, from reproduction.sh: the same study
# is not made again), instead of making one.
set -eu
ROOT=$1
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
source "$(dirname "$0")/reduced.sh"
S=${2:-$W/study}
study_args "$S"
O=$S/out
reduced=("${REDUCED[@]}" MINIMA_SEEDS=1 MINIMA_PERTURB=0.5)
[ -n "${2:-}" ] || make -s -C "$ROOT" "${reduced[@]}" all >"$W/all.log" 2>&1 || { tail -n 20 "$W/all.log"; exit 1; }
status=0
for t in calibrate strain-path minima sensitivity rve-size periodic accuracy stability readme verify bench "rve-size BC=periodic" "minima BC=periodic" connectivity-control; do
  make -n -C "$ROOT" "${reduced[@]}" $t >"$W/n.log" 2>&1 || { echo "FAIL: make -n $t after make all:"; tail -n 3 "$W/n.log"; status=1; }
done
make -n -C "$ROOT" "${reduced[@]}" rve-size BC=neither >"$W/n.log" 2>&1 && { echo "FAIL: make rve-size BC=neither was not refused"; status=1; }
grep -q "BC='neither': one of: affine periodic" "$W/n.log" || { echo "FAIL: make rve-size BC=neither: $(tail -n 1 "$W/n.log")"; status=1; }
make -s -C "$ROOT" "${reduced[@]}" -j2 minima >"$W/minima.log" 2>&1 || { echo "FAIL: make minima after make all:"; tail -n 5 "$W/minima.log"; status=1; }
[ -s "$O/tables/minima.md" ] || { echo "FAIL: make minima made no table"; status=1; }
# The connectivity control: the study again on Delaunay networks of the same seeds, beside this one.
make -s -C "$ROOT" "${reduced[@]}" connectivity-control >"$W/conn.log" 2>&1 || { echo "FAIL: make connectivity-control after make all:"; tail -n 5 "$W/conn.log"; status=1; }
c=$O/variants/delaunay/changes.md
grep -qE '^\| NoAg \| mean interior degree \| 4\.0000 ± 0\.0000 \| 1[2-9]\.[0-9]+ ± ' "$c" ||
  { echo "FAIL: $c: no NoAg row of the interior degree, 4 on the Voronoi networks and 12-19 on the Delaunay ones"; status=1; }
grep -qE '^([0-9]+ verdicts? differs?|No verdict)' "$c" || { echo "FAIL: $c says no count of the verdicts that differ"; status=1; }
[ -s "$O/variants/delaunay/out/rve/s1_d120_p2.5_Cdelaunay.net" ] || { echo "FAIL: no Delaunay RVE of network 1"; status=1; }
help=$(make -s -C "$ROOT" help)
for f in $(make -s -C "$ROOT" -f Makefile -f <(printf 'print-figures:\n\t@echo $(FIGURES) $(STUDY_FIGURES)\n') print-figures); do
  grep -q "figures/$f.png: " <<<"$help" || { echo "FAIL: make help does not list $f"; status=1; }
done
# make clean-figures removes every figure the repository holds (make all's and the studies').
cleaned=$(make -n -s -C "$ROOT" clean-figures)
for f in "$ROOT"/figures/*.png "$ROOT"/figures/*.svg; do
  grep -q " figures/${f##*/}\( \|\$\)" <<<"$cleaned" || { echo "FAIL: make clean-figures leaves figures/${f##*/}"; status=1; }
done
# ... and every target and variable that the documentation's make commands name.
docs=$(cd "$ROOT" && { grep -ohE '`make [^`]*`' README.md doc/*.md; grep -hE '^ +(\$ )?make ' README.md doc/*.md | sed 's/#.*//'; } | tr -d '`')
named=0
for t in $(tr ' ' '\n' <<<"$docs" | grep -E '^[a-z][a-z0-9-]*$' | grep -vx make | sort -u); do
  named=$((named + 1))
  grep -qE "^  $t( |\$)" <<<"$help" || { echo "FAIL: the docs name make $t; make help does not list it"; status=1; }
done
for v in $(grep -oE '(^| )[A-Z][A-Z_]*=' <<<"$docs" | tr -d ' =' | sort -u); do
  named=$((named + 1))
  grep -qE "^  $v " <<<"$help" || { echo "FAIL: the docs name make $v=; make help does not list it"; status=1; }
done
[ $named -ge 30 ] || { echo "FAIL: only $named targets and variables found in the docs"; status=1; }
[ $status -eq 0 ] && echo "targets: every study target has its rules after make all; make minima runs from there; make help lists the $named targets and variables the docs name"
exit $status
