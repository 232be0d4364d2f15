#!/bin/bash
# example.sh OUT OUTPUT: the README's worked example, the tools by hand on one network (seed 1,
# the calibrated density and prestretch of data/calibration.txt, the groups of data/groups.txt):
# generate -> prestretch -> solve (each group) -> summarize -> stats, and a look at what each
# wrote. Writes OUTPUT, a Markdown code block of the commands, each line as a user types it from
# the repository's root ("$ ..."), and what each prints, run as written in a clean shell (files in
# OUT/example/; in the block, out/example/). make readme puts it in the README (block "example");
# tests/pipeline/example.sh runs the README's block itself, as text, and checks it.
set -eu
OUT=$1 OUTPUT=$2
value() { build/bin/fn-report fields data/calibration.txt --fields "$1" --output -; }
density=$(value seed_density) p=$(value prestretch)
E=out/example
# The commands, as the README shows them.
commands=(
  'export PATH="$PWD/build/bin:$PATH"'
  "mkdir -p $E"
  "fn-generate --seed 1 --density $density --points $E/s1.pts --output $E/s1-raw.net"
  "fn-prestretch --config data/model.txt --input $E/s1-raw.net --stretch $p --output $E/s1.net"
  "grep -E '^# (fibres|side_um) = ' $E/s1.net"
)
sols=
while read -r name G nu _; do
  commands+=("fn-solve --config data/model.txt --network $E/s1.net --G $G --nu-m $nu --label $name --output $E/$name.sol")
  commands+=("grep -E '^(poisson|sigma_tot_11_Pa|nfm_share|mean_fibre_stretch|stable) ' $E/$name.sol")
  sols="$sols $E/$name.sol"
done < <(build/bin/fn-report fields data/groups.txt --fields label,G_Pa,nu_m --output -)
commands+=("fn-summarize --output $E/runs.tsv$sols")
commands+=("fn-stats --input $E/runs.tsv --pair-by none --columns poisson,nfm_share --output $E/stats.txt")
# (the describe block: one network a group, so its SD and CI are '-', undefined)
commands+=("sed -n '/^# block describe/,/^\$/p' $E/stats.txt | grep -v '^# undefined' | cut -f 1-5")
# Run as written, in a clean shell, in a scratch root whose build/ and data/ are the repository's
# and whose out/ is OUT.
root=$(pwd) scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
ln -s "$root/build" "$scratch/build" && ln -s "$root/data" "$scratch/data" && mkdir -p "$OUT" && ln -s "$(cd "$OUT" && pwd)" "$scratch/out"
rm -rf "$OUT/example"
{
  echo '```'
  script=
  for c in "${commands[@]}"; do script+="printf '%s\\n' $(printf '%q' "\$ $c"); $c"$'\n'; done
  (cd "$scratch" && env -i HOME="$scratch" PATH=/usr/bin:/bin bash -e -c "$script")
  echo '```'
} >"$OUTPUT.tmp.$$"
mv "$OUTPUT.tmp.$$" "$OUTPUT"
