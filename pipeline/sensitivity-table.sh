#!/bin/bash
# sensitivity-table.sh PAPER GRID_E GRID_B GRID_P GRID_D: make sensitivity's scans as Markdown.
# Each grid is fn-stats --grid PARAM,G_Pa --columns poisson,nfm_share,sigma_col_11_Pa (columns:
# value G n, then mean sd ci95_half of each). Per value: the NoAg Poisson's ratio and the LoAg
# and HiAg matrix shares of sigma_11 (mean over the networks), their distance from the paper's
# values, and whether both shares are within 1 point with the NoAg Poisson's ratio within 0.35
# of the paper's (the between-network CI); then, per parameter, where each share crosses the
# paper's value (linear interpolation between the scanned values).
set -eu
paper=$1
shift
names=("E_f [MPa]" "B" "prestretch p" "seed density")
scale=(1e-6 1 1 1)
i=0
for grid in "$@"; do
  awk -v name="${names[$i]}" -v scale="${scale[$i]}" '
    FNR == NR { if ($1 == "nfm_share_loag_pct") lo = $2; if ($1 == "nfm_share_hiag_pct") hi = $2; if ($1 == "noag_poisson") nu = $2; next }
    /^#/ || !NF { next }
    { v = $1; if (!(v in seen)) { seen[v] = 1; order[++n] = v }
      if ($2 == 0) P[v] = $4; else if ($2 == 110) L[v] = 100 * $7; else if ($2 == 720) H[v] = 100 * $7 }
    END {
      printf "**%s** (paper: NoAg Poisson'"'"'s ratio ~%s, shares %s %% and %s %%)\n\n", name, nu, lo, hi
      print "| " name " | NoAg Poisson'"'"'s ratio | LoAg share [%] | HiAg share [%] | largest share miss [points] | reconciles |"
      print "|---|---|---|---|---|---|"
      for (k = 1; k <= n; k++) { v = order[k]; d = max(abs(L[v] - lo), abs(H[v] - hi))
        ok = d <= 1 && abs(P[v] - nu) <= 0.35 ? "yes" : "no"
        printf "| %g | %.3f | %.2f | %.2f | %.2f | %s |\n", v * scale, P[v], L[v], H[v], d, ok }
      printf "\nLoAg share reaches %s %% at %s; HiAg reaches %s %% at %s; NoAg Poisson'"'"'s ratio reaches %s at %s.\n\n", \
        lo, cross(L, lo), hi, cross(H, hi), nu, cross(P, nu) }
    function abs(x) { return x < 0 ? -x : x }
    function max(a, b) { return a > b ? a : b }
    function cross(A, t,   k, a, b, out) { out = ""
      for (k = 1; k < n; k++) { a = order[k]; b = order[k + 1]
        if ((A[a] - t) * (A[b] - t) <= 0 && A[a] != A[b]) out = out (out == "" ? "" : ", ") sprintf("%.3g", scale * (a + (t - A[a]) * (b - a) / (A[b] - A[a]))) }
      return out == "" ? "no scanned value" : out }' "$paper" "$grid"
  i=$((i + 1))
done
