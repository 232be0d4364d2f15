#!/bin/bash
# collapse-evidence.sh STABILITY_TSV RVE_DIR NET OUT BIN -- fn-solve ARGS...: every case of the
# stability grid that collapsed (G = 0) solved again with a weak matrix, G = 100, 10, 1 Pa, where
# an equilibrium exists (J -> 0 costs infinite energy); fn-report collapse then gives, per case,
# the smaller lateral stretch at each G and the exponent k of lambda_lat ~ G^k into the table
# OUT. A lateral stretch that falls with G towards 0 is the evidence that without the matrix
# the sides close.
set -eu
table=$1 rves=$2 net=$3 out=$4 bin=$5
shift 6
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
# (the collapsed cases: network, B, lambda_1, by column name)
awk -F'\t' '/^#/ { next } !h++ { for (i = 1; i <= NF; i++) c[$i] = i; next }
  $c["status"] == "collapsed" { print $c["network"], $c["B"], $c["lambda1"] }' "$table" | while read -r s B L; do
  for G in 100 10 1; do
    "$@" --network "$rves/${s}_$net.net" --B "$B" --lambda1 "$L" --G "$G" --output "$W/${s}_B${B}_L${L}_G$G.sol" 2>/dev/null
  done
done
if ! compgen -G "$W/*.sol" >/dev/null; then  # no case collapsed: an empty table
  printf '# fibnet collapse 2\ncase\n# end\n' >"$out.tmp.$$" && mv "$out.tmp.$$" "$out"
  exit 0
fi
"$bin/fn-summarize" --output "$W/runs.tsv" "$W"/*.sol
"$bin/fn-report" collapse "$W/runs.tsv" --output "$out"
