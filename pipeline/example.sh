#!/bin/bash
# example.sh OUT OUTPUT: the README's worked example, the tools by hand on one network (seed 1,
# the calibrated density and prestretch of data/calibration.txt, the groups of data/groups.txt):
# generate -> prestretch -> solve (each group) -> summarize -> stats. Runs each command from the
# repository's root with its files in OUT/example/, and writes OUTPUT, a Markdown code block of
# the commands and what they print or write (a few fields of each file). make readme puts it in
# the README (block "example"); tests/pipeline/example.sh runs it and checks it.
set -eu
OUT=$1 OUTPUT=$2
BIN=build/bin
E=$OUT/example
value() { awk -v k="$1" '$1 == k && $2 == "=" { print $3 }' data/calibration.txt; }
density=$(value seed_density) p=$(value prestretch)
rm -rf "$E" && mkdir -p "$E"
run() { echo "\$ $*"; PATH="$BIN:$PATH" "$@"; }
# The fields of a file of 'key value' lines, in the order given.
fields() { local f=$1; shift; for k in "$@"; do awk -v k="$k" '$1 == k { printf "  %-19s %s\n", $1, $2 }' "$f"; done; }
{
  echo '```'
  run fn-generate --seed 1 --density "$density" --points "$E/s1.pts" --output "$E/s1-raw.net"
  run fn-prestretch --config data/model.txt --input "$E/s1-raw.net" --stretch "$p" --output "$E/s1.net"
  echo "$(grep -E '^# (fibres|side_um) = ' "$E/s1.net" | sed 's/^# /  /')"
  sols=()
  while read -r name G nu _; do
    run fn-solve --config data/model.txt --network "$E/s1.net" --G "$G" --nu-m "$nu" --label "$name" --output "$E/$name.sol"
    fields "$E/$name.sol" poisson sigma_tot_11_Pa nfm_share mean_fibre_stretch stable
    sols+=("$E/$name.sol")
  done < <(awk '!/^#/ && NF' data/groups.txt)
  run fn-summarize --output "$E/runs.tsv" "${sols[@]}"
  run fn-stats --input "$E/runs.tsv" --pair-by none --columns poisson,nfm_share --output "$E/stats.txt"
  # The describe block's first columns (one network a group: its SD and CI are '-', undefined).
  awk -F'\t' '/^# block describe/ { on = 1; next } on && /^$/ { exit } on && !/^#/ { printf "  %-10s %-6s %-3s %-22s %s\n", $1, $2, $3, $4, $5 }' "$E/stats.txt"
  echo '```'
} >"$OUTPUT.tmp.$$"
mv "$OUTPUT.tmp.$$" "$OUTPUT"
