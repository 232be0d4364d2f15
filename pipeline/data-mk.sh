#!/bin/bash
# data-mk.sh: what the Makefile needs from data/, as one makefile of ':=' definitions (included
# as $(BUILD)/data.mk, remade when a data file changes): the calibration (data.<name>), the
# seeds, the groups (their names, group_G.<name>, group_nu.<name>, and label.<G>.<nu_m> the
# name of a group's (G, nu_m)), the sweep's values, the paper's values (paper.<name>) and its
# readings (data.readings, and reading.<name> := E_f B radius side G_LoAg G_HiAg).
# The model parameters are not here: the tools read them from data/model.txt (--config).
set -eu
echo "# made by pipeline/data-mk.sh from data/*.txt; do not edit"
awk '
  function out(k, v) { printf "%s := %s\n", k, v }
  /^[ \t]*#/ || NF == 0 { next }
  { sub(/[ \t]*#.*/, "") }
  FILENAME ~ /calibration.txt$/ { out("data." $1, $2); next }
  FILENAME ~ /seeds.txt$/ { seeds = seeds (seeds == "" ? "" : " ") $1; next }
  FILENAME ~ /groups.txt$/ { groups = groups (groups == "" ? "" : " ") $1
    out("group_G." $1, $2); out("group_nu." $1, $3); out("label." $2 "." $3, $1); next }
  FILENAME ~ /sweep.txt$/ { k = $1; $1 = ""; sub(/^ +/, ""); out("data.sweep_" k, $0); next }
  FILENAME ~ /paper.txt$/ { out("paper." $1, $2); next }
  FILENAME ~ /readings.txt$/ { readings = readings (readings == "" ? "" : " ") $1
    out("reading." $1, $2 " " $3 " " $4 " " $5 " " $6 " " $7); next }
  END { out("data.seeds", seeds); out("data.groups", groups); out("data.readings", readings) }
' data/calibration.txt data/seeds.txt data/groups.txt data/sweep.txt data/paper.txt data/readings.txt
