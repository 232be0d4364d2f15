#!/bin/bash
# stability-table.sh LIST: the stability grid's case records (the files LIST names, separated
# by white space) as one table, a row per case.
set -eu
list=$1
echo "# fibnet stability 1"
echo "# columns = network B lambda1 G_Pa nu_m status iterations load_steps halvings residual time_solve_s lambda_min poisson sigma_tot_11_Pa reason"
for f in $(cat "$list"); do
  stem=$(basename "$f" .case)
  awk -v stem="$stem" '
    BEGIN { n = split(stem, p, "_"); for (i = 1; i <= n; i++) { k = substr(p[i], 1, 1); v[k] = substr(p[i], 2); if (p[i] ~ /^nu/) nu = substr(p[i], 3) } }
    /^#/ { next }
    $1 == "reason" { $1 = ""; reason = substr($0, 2); next }
    { r[$1] = $2 }
    END { printf "s%s %s %s %s %s %s %s %s %s %s %s %s %s %s %s\n", v["s"], v["B"], v["L"], v["G"], nu,
      r["status"], d(r["iterations"]), d(r["load_steps"]), d(r["halvings"]), d(r["residual"]), d(r["time_solve_s"]),
      d(r["lambda_min"]), d(r["poisson"]), d(r["sigma_tot_11_Pa"]), reason }
    function d(x) { return x == "" ? "-" : x }' "$f"
done
echo "# end"
