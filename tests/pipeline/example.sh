#!/bin/bash
# The README's worked example (block "example", made by pipeline/example.sh) is what the tools
# print now: rerun into a scratch OUT, it equals the README's block but for that directory, every
# number to the last digit. A change in any tool's answer or output fails here until make readme.
# Usage: example.sh REPO_ROOT
set -eu
ROOT=$1
cd "$ROOT"
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
pipeline/example.sh "$W/out" "$W/example.md"
awk '$0 == "<!-- end example -->" { on = 0 } on { print } $0 == "<!-- begin example -->" { on = 1 }' README.md >"$W/readme.md"
[ -s "$W/readme.md" ] || { echo "FAIL: no block 'example' in README.md"; exit 1; }
sed "s|$W/out/|out/|g" "$W/example.md" >"$W/made.md"
if ! diff "$W/readme.md" "$W/made.md" >"$W/diff.txt"; then
  echo "FAIL: the README's example differs from what the tools print now (make readme):"; head -n 20 "$W/diff.txt"; exit 1
fi
echo "example: the README's worked example, $(grep -c '^\$ ' "$W/made.md") commands, is what the tools print; 1 passed, 0 failed"
