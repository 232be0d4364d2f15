#!/bin/bash
# What make prints to a user (mk/progress.mk), run as a user runs it (not under make test's own
# make: MAKEFLAGS and MAKELEVEL cleared): a running count "[k/N] TOOL TARGET" with N what is to
# be made, a closing line with what was made and where the results are (and "nothing to do" on a
# rerun), the time kept for make help; V=1 make's own output, every command; one group alone
# (GROUPS=HiAg) runs, its statistics that need two groups left undefined with a note; one network
# (SEEDS=1) draws every figure. (make all's count and closing line: reproduction.sh, on its study.)
# Usage: progress.sh REPO_ROOT
set -u
ROOT=$1
source "$(dirname "$0")/checks.sh"  # a scratch folder W, entered; pass, fail, expect
check() { if eval "$1"; then pass; else fail "$2"; fi; }
user_make() { env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make -C "$ROOT" --no-print-directory OUT="$W/out" FIG="$W/fig" SEEDS="1 2" "$@"; }

user_make GROUPS=HiAg groups >out.txt 2>err.txt; code=$?
check "[ $code -eq 0 ]" "make groups GROUPS=HiAg: exit $code, $(tail -c 300 err.txt)"
n=$(grep -c '^\[[0-9]*/8\] ' out.txt)
check "[ $n -eq 8 ] && grep -q '^\[1/8\] fn-generate $W/out/raw/s1_' out.txt && grep -q '^\[8/8\] fn-stats $W/out/tables/groups-stats.txt' out.txt" \
  "the running count: $n lines [k/8], $(head -c 300 out.txt)"
check "grep -q '^fn-stats: one group (HiAg): its ANOVA and post hoc tests need two or more, and are left undefined' err.txt && [ -s '$W/out/tables/groups-stats.txt' ]" \
  "one group: $(head -c 300 err.txt)"
check "grep -Eq '^make groups: 8 runs \(2 fn-generate, 2 fn-prestretch, 2 fn-solve, 1 fn-stats, 1 fn-summarize\) in [0-9.]+ s; results in $W/out/, figures in $W/fig/\$' out.txt" \
  "the closing line: $(tail -n 1 out.txt)"
help=$(env -u MAKEFLAGS -u MAKELEVEL make -s -C "$ROOT" OUT="$W/out" SEEDS='1 2' GROUPS=HiAg help)
check "[ \"\$(wc -w <'$W/out/times/groups')\" -eq 3 ] && grep -Eq '^  groups .*\[last here: [0-9]+ s, 8 runs, ' <<<\"\$help\"" \
  "make help does not show the time kept: $(cat "$W/out/times/groups" 2>&1)"
user_make GROUPS=HiAg groups >out.txt 2>&1
check "grep -q '^make groups: nothing to do, everything up to date; results in $W/out/' out.txt && ! grep -q '^\[' out.txt" "a rerun: $(head -c 300 out.txt)"
rm "$W/out/tables/groups-stats.txt"
user_make GROUPS=HiAg V=1 groups >out.txt 2>&1
check "grep -q '^build/bin/fn-stats --input $W/out/tables/groups.tsv ' out.txt && ! grep -q '^\[' out.txt" "V=1: $(head -c 300 out.txt)"

# One network, and a sweep with no G below the zoom of Figs. 6-8: every figure is drawn (the
# intervals and tests one network lacks as '-'; the zoom panels on the full range, said so).
env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make -s -C "$ROOT" OUT="$W/one" FIG="$W/one/fig" SEEDS=1 SWEEP_G="110 720" SWEEP_NU="0.1 0.3" groups figures >one.txt 2>&1
code=$? missing=
figs=$(make -s -C "$ROOT" -f Makefile -f <(printf 'print-figures:\n\t@echo $(FIGURES)\n') print-figures)
[ -n "$figs" ] || missing=" (no FIGURES)"
for f in $figs; do [ -s "$W/one/fig/$f.png" ] || missing="$missing $f"; done
check "[ $code -eq 0 ] && [ -z '$missing' ]" "one network, G from 110 Pa: exit $code, no figure$missing, $(grep -v 'No valid data' one.txt | tail -c 300)"

echo "progress: $passes passed, $fails failed"
[ "$fails" -eq 0 ]
