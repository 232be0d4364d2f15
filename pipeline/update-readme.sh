#!/bin/bash
# update-readme.sh README TABLES: replace each block between "<!-- begin NAME -->" and
# "<!-- end NAME -->" in the README by the file TABLES/NAME.md; a block whose file does not
# exist (its study not run here) is left as it is.
set -eu
readme=$1 dir=$2
tmp=$readme.tmp.$$
awk -v dir="$dir" '
  /^<!-- begin [a-z0-9-]+ -->$/ { print; name = $3; f = dir "/" name ".md"
    if ((getline line < f) > 0) { skip = 1; print line; while ((getline line < f) > 0) print line; close(f) }
    next }
  /^<!-- end [a-z0-9-]+ -->$/ { skip = 0 }
  !skip { print }' "$readme" >"$tmp"
mv "$tmp" "$readme"
