#!/bin/bash
# The same seed and parameters give byte-identical files. Solution files carry wall-clock
# times (fields time_*), the one thing that may differ; everything else must match.
# Usage: determinism.sh BIN_DIR
set -eu
BIN=$1
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
for run in a b; do
  mkdir -p "$W/$run" && cd "$W/$run"
  "$BIN/fn-generate" --seed 11 --density 40 --points p.pts --output raw.net
  "$BIN/fn-prestretch" --input raw.net --stretch 2 --output rve.net
  "$BIN/fn-prestretch" --input raw.net --omega11 0.6 --output rve-omega.net
  "$BIN/fn-solve" --network rve.net --output s.sol --G 110 --fibres s.fib
  "$BIN/fn-summarize" --output sum.tsv s.sol
  "$BIN/fn-stats" --input sum.tsv --output stats.txt --columns poisson --test poisson 2>/dev/null || true
  grep -v '^time_' s.sol >s.notime
  cd - >/dev/null
done
status=0
for f in p.pts raw.net rve.net rve-omega.net s.fib s.notime; do
  if cmp -s "$W/a/$f" "$W/b/$f"; then echo "identical: $f"; else echo "FAIL: $f differs"; status=1; fi
done
# A different seed gives a different network.
"$BIN/fn-generate" --seed 12 --density 40 --points "$W/q.pts" --output "$W/raw12.net"
if cmp -s "$W/q.pts" "$W/a/p.pts"; then echo "FAIL: seeds 11 and 12 gave the same points"; status=1; fi
[ $status -eq 0 ] && echo "determinism: 7 passed, 0 failed"
exit $status
