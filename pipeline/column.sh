#!/bin/sh
# column.sh FILE NAME: the 1-based index of column NAME in a fibnet table ("# columns = ..."),
# for gnuplot's "using". Fails if there is no such column.
awk -v name="$2" '/^# columns = / { for (i = 4; i <= NF; i++) if ($i == name) { print i - 3; found = 1; exit } }
  END { if (!found) { print "column.sh: " FILENAME ": no column " name > "/dev/stderr"; exit 1 } }' "$1"
