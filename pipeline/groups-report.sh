#!/bin/bash
# Prints the 15 group runs as the issue's table asks: fibres, stretches, Poisson's ratio,
# sigma_11 (col, nfm, tot), mean fibre stretch, iterations, time. Usage: groups-report.sh TABLE
set -eu
awk '
/^# columns = / { for (i = 4; i <= NF; i++) c[$i] = i - 3; next }
/^#/ { next }
{ printf "%-26s %-5s %5d %8.5f %8.5f %7.4f %9.3f %8.3f %9.3f %8.5f %4d %7.2f\n", $1, $(c["label"]), $(c["fibres"]),
    $(c["lambda2"]), $(c["lambda3"]), $(c["poisson"]), $(c["sigma_col_11_Pa"]), $(c["sigma_nfm_11_Pa"]),
    $(c["sigma_tot_11_Pa"]), $(c["mean_fibre_stretch"]), $(c["iterations"]), 1000 * $(c["time_solve_s"]) }
BEGIN { printf "%-26s %-5s %5s %8s %8s %7s %9s %8s %9s %8s %4s %7s\n", "run", "group", "fib", "lambda2", "lambda3",
    "nu", "s11col", "s11nfm", "s11tot", "lam_f", "it", "ms" }' "$1"
