#!/bin/bash
# accuracy-table.sh KIND SUMMARY REF: errors of runs that differ only in one solver setting,
# against the runs with setting REF, grouped by the setting (the stem's last field:
# "..._t1e-6" for KIND tolerance, "..._k4" for KIND load-steps). Per setting: the largest
# relative error of sigma_11^tot, the largest absolute errors of Poisson's ratio and of the mean
# fibre stretch, the median iterations and load steps, and the median and total solve time.
set -eu
kind=$1 table=$2 ref=$3
col() { "$(dirname "$0")/column.sh" "$table" "$1"; }
cs=$(col sigma_tot_11_Pa) cn=$(col poisson) cf=$(col mean_fibre_stretch) ci=$(col iterations) ck=$(col load_steps) ct=$(col time_solve_s)
echo "# fibnet accuracy 1"
echo "# $kind: errors against the runs at $ref, over $(grep -vc '^#' "$table") runs"
echo "# columns = setting runs max_rel_err_sigma_tot11 max_abs_err_poisson max_abs_err_mean_stretch median_iterations median_load_steps median_time_s total_time_s"
awk -v ref="$ref" -v cs="$cs" -v cn="$cn" -v cf="$cf" -v ci="$ci" -v ck="$ck" -v ct="$ct" '
  !/^#/ { n = split($1, p, "_"); set = substr(p[n], 2); base = p[1]; for (i = 2; i < n; i++) base = base "_" p[i]
          S[base, set] = $cs; N[base, set] = $cn; F[base, set] = $cf; I[base, set] = $ci; K[base, set] = $ck; T[base, set] = $ct
          if (!(set in seen)) { seen[set] = 1; order[++ns] = set }; bases[base] = 1 }
  function med(a, m,   i, j, t) { for (i = 1; i <= m; i++) for (j = i + 1; j <= m; j++) if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }
    return m % 2 ? a[(m + 1) / 2] : (a[m / 2] + a[m / 2 + 1]) / 2 }
  END { for (k = 1; k <= ns; k++) { set = order[k]; es = en = ef = tt = 0; m = 0
      for (b in bases) { if (!((b, set) in S) || !((b, ref) in S)) continue; m++
        d = (S[b, set] - S[b, ref]) / S[b, ref]; if (d < 0) d = -d; if (d > es) es = d
        d = N[b, set] - N[b, ref]; if (d < 0) d = -d; if (d > en) en = d
        d = F[b, set] - F[b, ref]; if (d < 0) d = -d; if (d > ef) ef = d
        it[m] = I[b, set]; ks[m] = K[b, set]; ti[m] = T[b, set]; tt += T[b, set] }
      printf "%s %d %.3e %.3e %.3e %g %g %.5f %.4f\n", set, m, es, en, ef, med(it, m), med(ks, m), med(ti, m), tt } }' "$table"
echo "# end"
