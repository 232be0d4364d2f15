#!/bin/bash
# The README's worked example (block "example", made by pipeline/example.sh) runs as pasted: its
# "$ " lines, taken from the README as text, run one after another in a clean shell (env -i) from
# a root that has the repository's build/ and data/ and an empty out/, as a user's fresh clone
# after make all has them; what they print is the block's other lines, every number to the last
# digit. A change in any tool's answer or output, or a command that no longer runs as written,
# fails here until make readme.
# Usage: example.sh REPO_ROOT
set -eu
ROOT=$1
cd "$ROOT"
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
awk '$0 == "<!-- end example -->" { on = 0 } on { print } $0 == "<!-- begin example -->" { on = 1 }' README.md >"$W/readme.md"
[ -s "$W/readme.md" ] || { echo "FAIL: no block 'example' in README.md"; exit 1; }
mkdir -p "$W/root/out" && ln -s "$ROOT/build" "$W/root/build" && ln -s "$ROOT/data" "$W/root/data"
# The block as a script: each "$ " line echoed as the README shows it, then run as written.
script=
while IFS= read -r line; do
  case "$line" in '$ '*) c=${line#\$ }; script+="printf '%s\\n' $(printf '%q' "$line"); $c"$'\n' ;; esac
done <"$W/readme.md"
[ -n "$script" ] || { echo "FAIL: the README's example has no commands"; exit 1; }
{ echo '```'; (cd "$W/root" && env -i HOME="$W/root" PATH=/usr/bin:/bin bash -e -c "$script") 2>&1; echo '```'; } >"$W/made.md" ||
  { echo "FAIL: the README's example did not run as pasted:"; tail -n 5 "$W/made.md"; exit 1; }
if ! diff "$W/readme.md" "$W/made.md" >"$W/diff.txt"; then
  echo "FAIL: the README's example, run as pasted, prints otherwise (make readme):"; head -n 20 "$W/diff.txt"; exit 1
fi
echo "example: the README's worked example, $(grep -c '^\$ ' "$W/readme.md") commands, runs as pasted and prints what it shows; 1 passed, 0 failed"
