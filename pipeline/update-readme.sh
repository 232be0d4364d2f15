#!/bin/bash
# update-readme.sh TABLES FILE...: in each FILE (README.md, doc/*.md), replace each block between
# "<!-- begin NAME -->" and "<!-- end NAME -->" by the file TABLES/NAME.md; a block whose file does
# not exist (its study not run here) is left as it is. A FILE is rewritten only if it changed.
set -eu
dir=$1
shift
for f in "$@"; do
  tmp=$f.tmp.$$
  awk -v dir="$dir" '
    /^<!-- begin [a-z0-9-]+ -->$/ { print; name = $3; t = dir "/" name ".md"
      if ((getline line < t) > 0) { skip = 1; print line; while ((getline line < t) > 0) print line; close(t) }
      next }
    /^<!-- end [a-z0-9-]+ -->$/ { skip = 0 }
    !skip { print }' "$f" >"$tmp"
  if cmp -s "$tmp" "$f"; then rm "$tmp"; else mv "$tmp" "$f"; fi
done
