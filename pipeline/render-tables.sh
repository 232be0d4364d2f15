#!/bin/bash
# render-tables.sh KIND FILE: a fibnet statistics file as a Markdown table for the README.
#   groups FILE   per group: mean +- 95% CI half-width of each variable (fn-stats block 0)
#   stats FILE    the ANOVA and the post hoc tests (fn-stats blocks 1 and 2)
#   sweep FILE    the (G, nu_m) grid: mean and SD over the networks (fn-stats --grid)
set -eu
kind=$1 file=$2
case $kind in
groups)
  awk '
  /^# block 0/ { b = 0 } /^# block 1/ { b = 1 }
  !/^#/ && NF && b == 0 { v[$1, $2] = sprintf(fmt($1), $4, $8); if (!($2 in seen)) { seen[$2] = 1; g[++ng] = $2 }; n[$2] = $3 }
  function fmt(var) { return var == "nfm_share" ? "%.4f ± %.4f" : var ~ /Pa$/ ? "%.1f ± %.1f" : "%.4f ± %.4f" }
  END {
    print "| group | n | Poisson'"'"'s ratio | σ11 col [Pa] | σ11 nfm [Pa] | σ11 tot [Pa] | NFM share | mean fibre stretch | J |"
    print "|---|---|---|---|---|---|---|---|---|"
    for (i = 1; i <= ng; i++) { k = g[i]
      printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", k, n[k], v["poisson", k], v["sigma_col_11_Pa", k],
        v["sigma_nfm_11_Pa", k], v["sigma_tot_11_Pa", k], v["nfm_share", k], v["mean_fibre_stretch", k], v["J", k] }
  }' "$file" ;;
stats)
  awk '
  /^# block 1/ { b = 1 } /^# block 2/ { b = 2 } /^# block 3/ { b = 3 }
  !/^#/ && NF && b == 1 { a[++na] = sprintf("| %s ANOVA | %s | F(%g, %g) = %.4g | %.3g |", $1 == "oneway" ? "one-way (paper)" : "repeated-measures (paired)", $2, $4, $5, $3, $6) }
  !/^#/ && NF && b == 2 { t[++nt] = sprintf("| %s t-test | %s vs %s | t(%g) = %.4g, diff = %.5f | %.3g |", $1 == "two_sample" ? "two-sample (paper)" : "paired", $4, $3, $7, $6, $5, $9) }
  END {
    print "| test | on | statistic | p (Bonferroni x3 for t-tests) |"
    print "|---|---|---|---|"
    for (i = 1; i <= na; i++) print a[i]
    for (i = 1; i <= nt; i++) print t[i]
  }' "$file" ;;
sweep)
  awk '
  /^# columns = / { for (i = 4; i <= NF; i++) c[$i] = i - 3 }
  function ms(name) { return sprintf("%.4g ± %.2g", $(c["mean_" name]), $(c["sd_" name])) }
  !/^#/ && NF {
    if (!h++) { print "| G [Pa] | ν_m | n | σ11 nfm [Pa] | σ11 col [Pa] | σ11 tot [Pa] | Poisson'"'"'s ratio | mean fibre stretch | J |"; print "|---|---|---|---|---|---|---|---|---|" }
    printf "| %g | %g | %d | %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, ms("sigma_nfm_11_Pa"), ms("sigma_col_11_Pa"),
      ms("sigma_tot_11_Pa"), ms("poisson"), ms("mean_fibre_stretch"), ms("J") }' "$file" ;;
stability)
  # counts; the undetermined cases by where they lie; the others that did not converge, and the
  # hardest converged case, in full
  awk '
  !/^#/ { n++; st[$6]++
    if ($6 == "undetermined") { u[$3 " and G = " $4 " Pa"]++ }
    else if ($6 != "converged") { f[++nf] = $0 }
    else { it = $7 + 0; if (it > maxit) maxit = it; t = $11 + 0; if (t > maxt) { maxt = t; slow = $0 } } }
  END {
    printf "%d cases: ", n; for (k in st) printf "%d %s; ", st[k], k; printf "most iterations %d; slowest %.3f s.\n\n", maxit, maxt
    for (k in u) printf "Undetermined: %d cases at lambda_1 = %s (every network and B).\n\n", u[k], k
    print "| network | B | λ1 | G [Pa] | ν_m | status | iterations | load steps | halvings | residual | time [s] | λ_min | reason |"
    print "|---|---|---|---|---|---|---|---|---|---|---|---|---|"
    for (i = 1; i <= nf; i++) row(f[i])
    if (slow != "") row(slow)
  }
  function row(line,   a, r, i) { split(line, a, " "); r = ""; for (i = 15; i <= length(a); i++) r = r (i > 15 ? " " : "") a[i]
    printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8], a[9], a[10], a[11], a[12], r }' "$file" ;;
path)
  # fn-stats --grid G_Pa,lambda1 of poisson, sigma_tot_11_Pa, sigma_col_11_Pa, sigma_nfm_11_Pa,
  # mean_fibre_stretch: a row per group and step, mean +- 95% CI half-width
  awk '
  /^# columns = / { for (i = 4; i <= NF; i++) c[$i] = i - 3 }
  function mc(name, f) { return sprintf(f " ± " f, $(c["mean_" name]), $(c["ci95_half_" name])) }
  !/^#/ && NF {
    if (!h++) { print "| group | λ1 | n | Poisson'"'"'s ratio | σ11 tot [Pa] | σ11 col [Pa] | σ11 nfm [Pa] | mean fibre stretch |"; print "|---|---|---|---|---|---|---|---|" }
    g = $1 == 0 ? "NoAg" : $1 == 110 ? "LoAg" : $1 == 720 ? "HiAg" : "G = " $1
    printf "| %s | %.4g | %d | %s | %s | %s | %s | %s |\n", g, $2, $3, mc("poisson", "%.4f"), mc("sigma_tot_11_Pa", "%.1f"),
      mc("sigma_col_11_Pa", "%.1f"), mc("sigma_nfm_11_Pa", "%.1f"), mc("mean_fibre_stretch", "%.4f") }' "$file" ;;
table)
  # any fibnet table: its "# columns" as the header, its rows as they are
  awk '/^# columns = / { n = NF - 3; h = "|"; r = "|"; for (i = 4; i <= NF; i++) { h = h " " $i " |"; r = r "---|" } print h; print r; next }
    !/^#/ && NF { s = "|"; for (i = 1; i <= NF; i++) s = s " " $i " |"; print s }' "$file" ;;
size)
  # fn-stats --grid seed_density,G_Pa of fibres, poisson, sigma_tot_11_Pa, time_solve_s, iterations
  awk 'BEGIN { print "| seed density | group | n | fibres | Poisson'"'"'s ratio (mean, SD, 95% CI half-width) | σ11 tot [Pa] (mean, SD, CI) | time per solve [s] | iterations |"; print "|---|---|---|---|---|---|---|---|" }
    !/^#/ && NF { printf "| %s | %s | %d | %.0f | %.3f, %.3f, %.3f | %.1f, %.1f, %.1f | %.3f | %.0f |\n", $1, $2 == 0 ? "NoAg" : "HiAg", $3, $4, $7, $8, $9, $10, $11, $12, $13, $16 }' "$file" ;;
text)
  echo '```'
  grep -v '^# fibnet' "$file"
  echo '```' ;;
*) echo "render-tables.sh: unknown kind '$kind'" >&2; exit 2 ;;
esac
