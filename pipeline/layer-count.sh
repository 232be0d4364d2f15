#!/bin/bash
# layer-count.sh [REV...]: the size of the pipeline layer at each git revision (default HEAD):
# lines of Make (Makefile), of shell (pipeline/*.sh, tests excluded), of gnuplot (figures/*.gp),
# the number of awk programs in them, and of gnuplot "using" specs that name a column by number.
set -eu
[ $# -gt 0 ] || set -- HEAD
printf '%-10s %6s %6s %8s %5s %14s\n' revision make shell gnuplot awk gp_col_numbers
for rev in "$@"; do
  files() { git ls-tree -r --name-only "$rev" -- "$@" 2>/dev/null; }
  count() { local n=0 f; for f in "$@"; do n=$((n + $(git show "$rev:$f" | wc -l))); done; echo "$n"; }
  mk=$(count Makefile)
  sh=$(count $(files pipeline | grep '\.sh$'))
  gp=$(count $(files figures | grep '\.gp$'))
  awk_n=0
  for f in Makefile $(files pipeline | grep '\.sh$') $(files figures | grep '\.gp$'); do
    awk_n=$((awk_n + $(git show "$rev:$f" | grep -o '\bawk\b' | wc -l)))
  done
  # "using 1:2", "$4", "column(13)": a column found by its position
  cols=0
  for f in $(files figures | grep '\.gp$'); do
    cols=$((cols + $(git show "$rev:$f" | grep -v '^ *#' | grep -Eo 'using [0-9]+:|\$[0-9]+|column\([0-9]+\)' | wc -l)))
  done
  printf '%-10s %6s %6s %8s %5s %14s\n' "$(git rev-parse --short "$rev")" "$mk" "$sh" "$gp" "$awk_n" "$cols"
done
