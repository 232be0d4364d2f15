#!/bin/bash
# path-vs-one-step.sh PATH_TSV GROUPS_TSV: each group network's final state on the strain path
# (lambda_1 = 1.1, reached in four quasi-static steps) against its one-step solve: Poisson's
# ratio, sigma_11^tot, mean fibre stretch and energy (natural units), and their differences.
# Columns are found by name in each summary's '# columns' line.
set -eu
awk '
  FNR == 1 { file++ }
  /^# columns = / { for (i = 4; i <= NF; i++) c[file, $i] = i - 3; next }
  /^#/ || !NF { next }
  { key = $(c[file, "network"]) " " $(c[file, "G_Pa"]) }
  file == 1 && $(c[1, "lambda1"]) + 0 != 1.1 { next }
  { for (k in want) v[file, key, k] = $(c[file, k]); label[key] = $(c[file, "label"]); if (file == 1) order[++n] = key }
  BEGIN { want["poisson"]; want["sigma_tot_11_Pa"]; want["mean_fibre_stretch"]; want["energy"]; want["seed"]
    print "# fibnet path-vs-one-step 1"
    print "# columns = network group poisson_path poisson_one_step d_poisson sigma_tot_11_path_Pa sigma_tot_11_one_step_Pa d_sigma_rel mean_stretch_path mean_stretch_one_step energy_path energy_one_step d_energy_rel" }
  END {
    for (i = 1; i <= n; i++) { k = order[i]
      if (!((2, k, "poisson") in v)) { print "path-vs-one-step: no one-step solve for " k > "/dev/stderr"; exit 2 }
      printf "s%s %s %.6g %.6g %.3g %.6g %.6g %.3g %.6g %.6g %.10g %.10g %.3g\n", v[1, k, "seed"], label[k],
        v[1, k, "poisson"], v[2, k, "poisson"], v[1, k, "poisson"] - v[2, k, "poisson"],
        v[1, k, "sigma_tot_11_Pa"], v[2, k, "sigma_tot_11_Pa"], (v[1, k, "sigma_tot_11_Pa"] - v[2, k, "sigma_tot_11_Pa"]) / v[2, k, "sigma_tot_11_Pa"],
        v[1, k, "mean_fibre_stretch"], v[2, k, "mean_fibre_stretch"], v[1, k, "energy"], v[2, k, "energy"],
        (v[1, k, "energy"] - v[2, k, "energy"]) / v[2, k, "energy"] }
    print "# end" }' "$1" "$2"
