#!/bin/bash
# verify.sh SCRATCH: make verify. The whole study (make all: every solve, table and figure of
# the paper) regenerated from raw seeds into SCRATCH, then compared with what the repository
# holds: each figure of make all (PNG and SVG, byte for byte) with figures/, and each table of
# make all with its block in README.md (the comparison's run-time row, a measurement, left out).
# Prints every difference; exit 1 if there is one. The studies' own figures and tables (make
# accuracy, stability, bench ...) are not part of make all and are not regenerated here.
set -eu
S=$1
rm -rf "$S"
mkdir -p "$S"
echo "verify: make all into $S (tools built; every solve from its seed)"
make -s -j"${JOBS:-2}" OUT="$S/out" FIG="$S/figures" all >"$S/make.log" 2>&1 || { tail -n 20 "$S/make.log"; exit 1; }
status=0 n=0
for f in "$S"/figures/*.png "$S"/figures/*.svg; do
  n=$((n + 1))
  name=figures/${f##*/}
  if [ ! -f "$name" ]; then echo "verify: $name: not in the repository"; status=1
  elif ! cmp -s "$f" "$name"; then echo "verify: $name differs from what make all gives ($f)"; status=1; fi
done
# A README block, "<!-- begin NAME -->" to "<!-- end NAME -->", as its file would be.
block() { awk -v b="<!-- begin $1 -->" -v e="<!-- end $1 -->" '$0 == e { on = 0 } on { print } $0 == b { on = 1 }' README.md; }
norun() { grep -v '^| run time per simulation |' || true; }
for t in groups pressure stats sweep comparison; do
  n=$((n + 1))
  if ! diff <(block "$t" | norun) <(norun <"$S/out/tables/$t.md") >"$S/$t.diff"; then
    echo "verify: README.md, table $t, differs from what make all gives (< README, > $S/out/tables/$t.md):"
    head -n 12 "$S/$t.diff"
    status=1
  fi
done
[ $status -eq 0 ] && echo "verify: $n figures and tables identical to what make all gives"
exit $status
