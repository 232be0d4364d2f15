#!/bin/bash
# collapse-evidence.sh STABILITY_TSV RVE_DIR NET OUT BIN -- fn-solve ARGS...: every case of the
# stability grid that collapsed (G = 0) solved again with a weak matrix, G = 100, 10, 1 Pa, where
# an equilibrium exists (J -> 0 costs infinite energy); fn-report collapse then gives, per case,
# the smaller lateral stretch at each G and the exponent k of lambda_lat ~ G^k into the table
# OUT, and the solves fn-solve refused (their status) as such. A lateral stretch that falls with G towards 0 is the evidence that without the matrix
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
    # A solve may be refused (exit 1: its lateral stretch below what the tolerance resolves, say):
    # recorded with fn-solve's status, not taken as a stretch.
    run=${s}_B${B}_L${L}_G$G
    "$@" --network "$rves/${s}_$net.net" --B "$B" --lambda1 "$L" --G "$G" --output "$W/$run.sol" --outcome "$W/$run.out" 2>/dev/null ||
      printf '%s\t%s\t%s\n' "$run" "$G" "$(awk '$1 == "status" { print $2 }' "$W/$run.out")" >>"$W/refused.rows"
  done
done
if ! compgen -G "$W/*.out" >/dev/null; then  # no case collapsed: an empty table
  printf '# fibnet collapse 2\ncase\n# end\n' >"$out.tmp.$$" && mv "$out.tmp.$$" "$out"
  exit 0
fi
{ printf '# fibnet summary 2\nrun\tG_Pa\tstatus\n'; cat "$W/refused.rows" 2>/dev/null || true; echo '# end'; } >"$W/refused.tsv"
if compgen -G "$W/*.sol" >/dev/null; then "$bin/fn-summarize" --output "$W/runs.tsv" "$W"/*.sol
else printf '# fibnet summary 2\nrun\tG_Pa\tlambda2\tlambda3\n# end\n' >"$W/runs.tsv"; fi
"$bin/fn-report" collapse "$W/runs.tsv" "$W/refused.tsv" --output "$out"
