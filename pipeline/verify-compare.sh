#!/bin/bash
# verify-compare.sh SCRATCH: a study made into SCRATCH (SCRATCH/out, SCRATCH/figures) against the
# repository, as data (src/analysis/verify.hpp):
#  - each table a figure of make all plots (make print-figure-data) against its committed copy in
#    figures/data/, every number within a relative RTOL (default 1e-6) of the column's scale;
#  - each table of make all in README.md or doc/*.md (a block "<!-- begin NAME -->") against the
#    regenerated one, each number within a unit of its last printed digit, the comparison's
#    verdicts (column "holds") as text; the run-time row, a measurement, left out;
#  - the figures' bytes only as information (they hold on the same gnuplot, cairo and fonts),
#    unless VERIFY_BYTES=1 (make verify-bytes).
# Prints every difference; exit 1 if there is one.
set -eu
S=$1
RTOL=${RTOL:-1e-6}
REPORT=${REPORT:-build/bin/fn-report}
status=0 n=0
for f in $(make -s OUT="$S/out" FIG="$S/figures" print-figure-data); do
  n=$((n + 1))
  c=figures/data/${f##*/}
  if [ ! -f "$c" ]; then echo "verify: $c: not in the repository (make figure-data)"; status=1
  elif ! "$REPORT" diff-data "$c" "$f" --rtol "$RTOL" --output - >/dev/null 2>"$S/diff.txt"; then
    echo "verify: $f differs from $c beyond $RTOL:"; head -n 12 "$S/diff.txt"; status=1; fi
done
# A block, "<!-- begin NAME -->" to "<!-- end NAME -->", of whichever page holds it.
block() { awk -v b="<!-- begin $1 -->" -v e="<!-- end $1 -->" '$0 == e { on = 0 } on { print } $0 == b { on = 1 }' README.md doc/*.md; }
norun() { grep -v '^| run time per simulation |' || true; }
for t in $(make -s print-tables); do
  n=$((n + 1))
  block "$t" | norun >"$S/$t.committed.md"
  norun <"$S/out/tables/$t.md" >"$S/$t.made.md"
  if [ ! -s "$S/$t.committed.md" ]; then echo "verify: no block $t in README.md or doc/*.md"; status=1
  elif ! "$REPORT" diff-table "$S/$t.committed.md" "$S/$t.made.md" --exact holds --output - >/dev/null 2>"$S/diff.txt"; then
    echo "verify: table $t differs from its block in the repository:"; head -n 12 "$S/diff.txt"; status=1; fi
done
same=0 all=0
for f in "$S"/figures/*.png "$S"/figures/*.svg; do
  all=$((all + 1))
  name=figures/${f##*/}
  if [ ! -f "$name" ]; then echo "verify: $name: not in the repository"; status=1
  elif cmp -s "$f" "$name"; then same=$((same + 1))
  elif [ -n "${VERIFY_BYTES:-}" ]; then echo "verify: $name differs in bytes from $f"; status=1; fi
done
echo "verify: figures: $same of $all identical in bytes$([ -n "${VERIFY_BYTES:-}" ] || echo " (information: bytes depend on gnuplot, cairo and fonts)")"
[ $status -eq 0 ] && echo "verify: the data of every figure ($n tables and blocks) agrees with the repository's"
exit $status
