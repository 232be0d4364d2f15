#!/bin/bash
# key-numbers.sh TABLES: the numbers a reproduction is judged by, one "key value" per line:
# per-group means (groups-stats.txt), per-cell sweep means (sweep-grid.txt) and Pearson's r.
set -eu
T=$1
awk '/^# block 1/ { exit } !/^#/ && NF { printf "group.%s.%s %s\n", $2, $1, $4 }' "$T/groups-stats.txt"
awk '/^# columns = / { for (i = 4; i <= NF; i++) name[i - 3] = $i; next }
  !/^#/ && NF { for (i = 4; i <= NF; i++) if (name[i] ~ /^mean_/) printf "sweep.G%g.nu%g.%s %s\n", $1, $2, substr(name[i], 6), $i }' "$T/sweep-grid.txt"
awk '$1 == "pearson" { printf "sweep.pearson_r %s\n", $5 }' "$T/sweep-stats.txt"
