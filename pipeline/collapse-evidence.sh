#!/bin/bash
# collapse-evidence.sh STABILITY_TSV RVE_DIR NET OUT BIN -- fn-solve ARGS...: every case of the
# stability grid that collapsed (G = 0) solved again with a weak matrix, G = 100, 10, 1 Pa, where
# an equilibrium exists (J -> 0 costs infinite energy); fn-report collapse then gives, per case,
# the smaller lateral stretch at each G and the exponent k of lambda_lat ~ G^k into the table
# OUT, and the solves fn-solve refused (their status) as such. A lateral stretch that falls with
# G towards 0 is the evidence that without the matrix the sides close.
set -eu
table=$1 rves=$2 net=$3 out=$4 bin=$5
shift 6
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
# (the cases: network, B, lambda_1, status, the table's columns as fn-report reads them)
cases=$("$bin/fn-report" fields "$table" --fields network,B,lambda1,status --output -)
runs=()
while read -r s B L status; do
  [ "$status" = collapsed ] || continue
  for G in 100 10 1; do
    # A solve may be refused (exit 1: its lateral stretch below what the tolerance resolves, say):
    # its outcome is the run's record, with fn-solve's status, not taken as a stretch.
    # The run's name sets B, lambda1 and G (fn-solve --run; src/io/run_key.cpp).
    run=${s}_B${B}_L${L}_G$G
    if "$@" --network "$rves/${s}_$net.net" --run "$run" --output "$W/$run.sol" --outcome "$W/$run.out" </dev/null 2>/dev/null
    then runs+=("$W/$run.sol"); else runs+=("$W/$run.out"); fi
  done
done <<<"$cases"
"$bin/fn-report" collapse ${runs[@]+"${runs[@]}"} --output "$out"
