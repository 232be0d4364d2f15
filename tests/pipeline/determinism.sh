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
  "$BIN/fn-solve" --network rve.net --output s.sol --G 110 --fibres s.fib --label A
  "$BIN/fn-solve" --network rve-omega.net --output s2.sol --G 110 --label A
  "$BIN/fn-solve" --network rve.net --output t.sol --G 720 --label B
  "$BIN/fn-solve" --network rve-omega.net --output t2.sol --G 720 --label B
  "$BIN/fn-summarize" --output sum.tsv s.sol s2.sol t.sol t2.sol
  "$BIN/fn-stats" --input sum.tsv --output stats.txt --columns poisson,J --test poisson --pair-by network
  # (its input's SHA-256 is that of a table with run times: masked)
  "$BIN/fn-report" mask stats.txt --output stats.masked
  grep -v '^time_' s.sol >s.notime
  # the summary without its time_ columns
  "$BIN/fn-report" mask sum.tsv --output sum.notime
  cd - >/dev/null
done
status=0
for f in p.pts raw.net rve.net rve-omega.net s.fib s.notime sum.notime stats.masked; do
  if cmp -s "$W/a/$f" "$W/b/$f"; then echo "identical: $f"; else echo "FAIL: $f differs"; status=1; fi
done
# A different seed gives a different network.
"$BIN/fn-generate" --seed 12 --density 40 --points "$W/q.pts" --output "$W/raw12.net"
if cmp -s "$W/q.pts" "$W/a/p.pts"; then echo "FAIL: seeds 11 and 12 gave the same points"; status=1; fi
[ $status -eq 0 ] && echo "determinism: 9 passed, 0 failed"
exit $status
