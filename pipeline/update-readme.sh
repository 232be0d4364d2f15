#!/bin/bash
# update-readme.sh README TABLES: replace each block between "<!-- begin NAME -->" and
# "<!-- end NAME -->" in the README by the file TABLES/NAME.md.
set -eu
readme=$1 dir=$2
tmp=$readme.tmp.$$
awk -v dir="$dir" '
  /^<!-- begin [a-z0-9-]+ -->$/ { print; name = $3; f = dir "/" name ".md"
    while ((getline line < f) > 0) print line; close(f); skip = 1; next }
  /^<!-- end [a-z0-9-]+ -->$/ { skip = 0 }
  !skip { print }' "$readme" >"$tmp"
mv "$tmp" "$readme"
