#!/bin/bash
# collapse-evidence.sh STABILITY_TSV RVE_DIR NET -- fn-solve ARGS...: for every case of the
# stability grid that collapsed (G = 0), the same case with a weak matrix, G = 100, 10, 1 Pa,
# where an equilibrium exists (J -> 0 costs infinite energy): its smaller lateral stretch and
# the exponent k of lambda_lat ~ G^k. A lateral stretch that falls with G towards 0 is the
# evidence that without the matrix the sides close. One row per collapsed case.
set -eu
table=$1 rves=$2 net=$3
shift 4
echo "# fibnet collapse 1"
echo "# columns = network B lambda1 lat_G100 lat_G10 lat_G1 exponent"
awk '!/^#/ && $6 == "collapsed" { print $1, $2, $3 }' "$table" | while read -r s B L; do
  row="$s $B $L"
  for G in 100 10 1; do
    sol=$(mktemp)
    "$@" --network "$rves/${s}_$net.net" --B "$B" --lambda1 "$L" --G "$G" --output "$sol" 2>/dev/null
    row="$row $(awk '$1 == "lambda2" { a = $2 } $1 == "lambda3" { b = $2 } END { print (a < b ? a : b) }' "$sol")"
    rm -f "$sol"
  done
  echo "$row" | awk '{ printf "%s %s %s %.4g %.4g %.4g %.3f\n", $1, $2, $3, $4, $5, $6, log($4 / $6) / log(100) }'
done
echo "# end"
