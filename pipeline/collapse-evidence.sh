#!/bin/bash
# collapse-evidence.sh STABILITY_TSV RVE_DIR NET -- fn-solve ARGS...: for every case of the
# stability grid that collapsed (G = 0), the same case with a weak matrix, G = 100, 10, 1 Pa,
# where an equilibrium exists (J -> 0 costs infinite energy): its smaller lateral stretch and
# the exponent k of lambda_lat ~ G^k. A lateral stretch that falls with G towards 0 is the
# evidence that without the matrix the sides close. One row per collapsed case.
set -eu
table=$1 rves=$2 net=$3
shift 4
printf '# fibnet collapse 2\nnetwork\tB\tlambda1\tlat_G100\tlat_G10\tlat_G1\texponent\n'
awk -F'\t' '/^#/ { next } !h++ { for (i = 1; i <= NF; i++) c[$i] = i; next }
  $c["status"] == "collapsed" { print $c["network"], $c["B"], $c["lambda1"] }' "$table" | while read -r s B L; do
  row="$s $B $L"
  for G in 100 10 1; do
    sol=$(mktemp)
    "$@" --network "$rves/${s}_$net.net" --B "$B" --lambda1 "$L" --G "$G" --output "$sol" 2>/dev/null
    row="$row $(awk '$1 == "lambda2" { a = $2 } $1 == "lambda3" { b = $2 } END { print (a < b ? a : b) }' "$sol")"
    rm -f "$sol"
  done
  echo "$row" | awk '{ printf "%s\t%s\t%s\t%.4g\t%.4g\t%.4g\t%.3f\n", $1, $2, $3, $4, $5, $6, log($4 / $6) / log(100) }'
done
echo "# end"
