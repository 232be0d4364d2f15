#!/bin/bash
# minima-table.sh MINIMA_TSV GROUPS_STATS: the certified NoAg minima that each network reaches
# from its several starts (make minima), as two Markdown tables: per network, every start with
# its energy (natural units), Poisson's ratio, sigma_11^tot and mean fibre stretch; then per
# network the spread among its minima (distinct: energies apart by more than 1e-9 relative),
# which start found the lowest energy and how far above it the one-step solve is, beside the
# between-network 95 % CI half-width of the NoAg group (GROUPS_STATS, block 0).
set -eu
awk '
  FNR == 1 { file++ }
  file == 1 && /^# columns = / { for (i = 4; i <= NF; i++) c[$i] = i - 3; next }
  file == 2 && !/^#/ && $2 == "NoAg" && NF >= 8 { ci[$1] = $8; next }
  /^#/ || !NF || file == 2 { next }
  { run = $(c["run"]); net = "s" $(c["seed"])
    start = run ~ /_k[0-9]+$/ ? sprintf("%s load steps", substr(run, match(run, /_k[0-9]+$/) + 2)) : \
            run ~ /_L1\.1$/ ? "strain path" : run ~ /_r[0-9]+$/ ? "perturbed, seed " substr(run, match(run, /_r[0-9]+$/) + 2) : \
            run ~ /_cont$/ ? "continuation in G" : "one step (the tables)"
    k = ++n[net]; if (k == 1) nets[++nn] = net
    S[net, k] = start; E[net, k] = $(c["energy"]); P[net, k] = $(c["poisson"]); T[net, k] = $(c["sigma_tot_11_Pa"]); L[net, k] = $(c["mean_fibre_stretch"])
    if ($(c["stable"]) != 1) bad = 1 }
  END {
    print "| network | start | energy | Poisson'"'"'s ratio | σ11 tot [Pa] | mean fibre stretch |"
    print "|---|---|---|---|---|---|"
    for (i = 1; i <= nn; i++) { net = nets[i]
      for (k = 1; k <= n[net]; k++) printf "| %s | %s | %.10f | %.4f | %.2f | %.5f |\n", net, S[net, k], E[net, k], P[net, k], T[net, k], L[net, k] }
    print ""
    print "| network | distinct minima | Poisson'"'"'s ratio range | σ11 tot range [Pa] | mean stretch range | lowest energy from | one step above it |"
    print "|---|---|---|---|---|---|---|"
    for (i = 1; i <= nn; i++) { net = nets[i]; lo = 1
      for (k = 2; k <= n[net]; k++) if (E[net, k] < E[net, lo] - 1e-9 * abs(E[net, lo])) lo = k
      d = 0; for (k = 1; k <= n[net]; k++) { new = 1; for (j = 1; j < k; j++) if (abs(E[net, k] - E[net, j]) <= 1e-9 * abs(E[net, j])) new = 0; d += new }
      pr = range(P, net); tr = range(T, net); lr = range(L, net); pm = pm > pr ? pm : pr; tm = tm > tr ? tm : tr; lm = lm > lr ? lm : lr
      one = 0; for (k = 1; k <= n[net]; k++) if (S[net, k] ~ /^one step/) one = k
      printf "| %s | %d of %d starts | %.4f | %.2f | %.5f | %s | %.2g %% |\n", net, d, n[net], pr, tr, lr, S[net, lo], 100 * (E[net, one] - E[net, lo]) / E[net, lo] }
    printf "| largest spread | | %.4f | %.2f | %.5f | between networks, 95 %% CI: ± %.4f, ± %.1f Pa, ± %.5f | |\n", pm, tm, lm, ci["poisson"], ci["sigma_tot_11_Pa"], ci["mean_fibre_stretch"]
    if (bad) { print "minima-table: an unstable state in the table" > "/dev/stderr"; exit 1 } }
  function abs(x) { return x < 0 ? -x : x }
  function range(A, net,   k, a, b) { a = b = A[net, 1]; for (k = 2; k <= n[net]; k++) { if (A[net, k] < a) a = A[net, k]; if (A[net, k] > b) b = A[net, k] } return b - a }
' "$1" "$2"
