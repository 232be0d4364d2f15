#!/bin/bash
# verify.sh SCRATCH: make verify. The whole study (make all: every solve, table and figure of
# the paper) regenerated from raw seeds into SCRATCH, then compared with what the repository
# holds (pipeline/verify-compare.sh). The studies' own figures and tables (make accuracy,
# stability, bench ...) are not part of make all and are not regenerated here.
set -eu
S=$1
rm -rf "$S"
mkdir -p "$S"
echo "verify: make all into $S (tools built; every solve from its seed)"
make -s -j"${JOBS:-2}" OUT="$S/out" FIG="$S/figures" all >"$S/make.log" 2>&1 || { tail -n 20 "$S/make.log"; exit 1; }
exec pipeline/verify-compare.sh "$S"
