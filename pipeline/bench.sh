#!/bin/bash
# make bench: the benchmark tables (README, "Speed"). Prints them and writes OUT/bench/bench.txt.
#  1. per-solve wall time of the paper's group runs (BENCH_REPS repetitions each): median, min,
#     max per group, Newton iterations, and the share of time in assembly and factorisation;
#     the same solves with the baseline linear solver (Jacobi-PCG), and the ratio;
#  2. the whole paper reproduction from clean with make -j2 (tools built);
#  3. scaling: ~1e3, 1e4, 1e5 fibres, NoAg and HiAg: time and peak memory per solve, the fitted
#     exponent of time against fibres; the baseline where it finishes within BENCH_PCG_LIMIT s.
# Usage: bench.sh OUT (run by make bench, which builds the tools and networks first).
set -eu
OUT=$1 BIN=build/bin
R=${BENCH_REPS:-5} PCG_LIMIT=${BENCH_PCG_LIMIT:-120} LIMIT=${BENCH_LIMIT:-1200}
W=$OUT/bench
rm -rf "$W/solves" && mkdir -p "$W/solves"
FLAGS=$(make -s print-solve-flags)
NET=$(make -s print-net)
SEEDS=$(make -s print-seeds)
# The index of the column named $2 in the table $1's header row (tab-separated, README "File formats").
col() { awk -F'\t' -v n="$2" '!/^#/ { for (i = 1; i <= NF; i++) if ($i == n) { print i; exit } print "no column " n > "/dev/stderr"; exit 1 }' "$1"; }
exec > >(tee "$W/bench.txt.tmp")

echo "# fibnet bench 1"
echo "# machine = $(nproc) cores, $(awk '/MemTotal/ { printf "%.0f GiB", $2 / 1048576 }' /proc/meminfo), $(lscpu | awk -F: '/Model name/ { gsub(/^ +/, "", $2); print $2; exit }')"
echo "# date = $(date -u +%Y-%m-%dT%H:%M:%SZ)"
echo "# version = $($BIN/fn-solve --version)"
echo

# ---- 1. the paper's group runs ---------------------------------------------------------------
for solver in ldlt pcg; do
  for rep in $(seq 1 "$R"); do
    for g in NoAg:0 LoAg:110 HiAg:720; do
      for s in $SEEDS; do
        $BIN/fn-solve --network "$OUT/rve/s${s}_$NET.net" $FLAGS --G "${g#*:}" --nu-m 0.1 --label "${g%:*}" \
          --linear-solver "$solver" --output "$W/solves/${solver}_r${rep}_s${s}_${g%:*}.sol"
      done
    done
  done
  $BIN/fn-summarize --output "$W/$solver.tsv" "$W"/solves/"${solver}"_r*.sol
done
summary() {  # TABLE: per group median/min/max time, median iterations, assembly and factorisation shares
  local t=$1
  awk -F'\t' -v cl="$(col "$t" label)" -v ct="$(col "$t" time_solve_s)" -v ca="$(col "$t" time_assembly_s)" \
      -v cf="$(col "$t" time_factorisation_s)" -v ci="$(col "$t" iterations)" -v cn="$(col "$t" fibres)" '
    function med(a, n,   i, j, x) { for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (a[j] < a[i]) { x = a[i]; a[i] = a[j]; a[j] = x }
      return n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2 }
    !/^#/ && h++ { g = $cl; n[g]++; T[g, n[g]] = $ct; I[g, n[g]] = $ci; A[g] += $ca; F[g] += $cf; S[g] += $ct; N[g] += $cn }
    END { for (k = 1; k <= 3; k++) { g = k == 1 ? "NoAg" : k == 2 ? "LoAg" : "HiAg"; m = n[g]
      for (i = 1; i <= m; i++) { t[i] = T[g, i]; it[i] = I[g, i] }
      mn = t[1]; mx = t[1]; for (i = 1; i <= m; i++) { if (t[i] < mn) mn = t[i]; if (t[i] > mx) mx = t[i] }
      printf "%-5s %5d %6.0f %9.2f %9.2f %9.2f %6g %7.0f%% %7.0f%% %7.0f%%\n", g, m, N[g] / m, 1e3 * med(t, m), 1e3 * mn, 1e3 * mx,
        med(it, m), 100 * A[g] / S[g], 100 * F[g] / S[g], 100 * (S[g] - A[g] - F[g]) / S[g] } }' "$t"
}
echo "## 1. per-solve wall time, the paper's networks ($R repetitions of the 15 group runs)"
echo
echo "### sparse LDL^T (ours)"
echo "group  runs fibres median_ms    min_ms    max_ms  iters assembly factorise    rest"
summary "$W/ldlt.tsv"
echo
echo "### baseline: Jacobi-preconditioned CG for each Newton step (fn-solve --linear-solver pcg)"
echo "group  runs fibres median_ms    min_ms    max_ms  iters assembly   cg-solve    rest"
summary "$W/pcg.tsv"
echo
paste <(summary "$W/ldlt.tsv") <(summary "$W/pcg.tsv") | awk '{ printf "ratio pcg / ldlt, %s median: %.1f\n", $1, $14 / $4 }'
echo

# ---- 2. the whole paper from clean ------------------------------------------------------------
rm -rf "$W/paper"
start=$(date +%s.%N)
make -s -j2 OUT="$W/paper" FIG="$W/paper/figures" all >/dev/null 2>"$W/paper.log"
end=$(date +%s.%N)
solves=$(find "$W/paper/sol" "$W/paper/fib" -name '*.sol' | wc -l)
echo "## 2. the whole paper from clean, make -j2 (tools built): $(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.1f", b - a }') s for $solves solves, every figure and table"
echo

# ---- 3. scaling -----------------------------------------------------------------------------
echo "## 3. scaling (network 1, prestretch $(make -s print-prestretch)): time and peak memory per solve"
echo "density fibres   dofs group    time_s  iters  peak_MiB  pcg_time_s"
printf '# fibnet scaling 2\nfibres\ttime_s\tpeak_MiB\tgroup\n' >"$W/scaling.txt"
for d in ${BENCH_DENSITIES:-170 1700 17000}; do
  rve=$OUT/rve/s1_d${d}_p$(make -s print-prestretch).net
  for g in NoAg:0 HiAg:720; do
    sol=$W/solves/scale_d${d}_${g%:*}.sol
    mem=$( { /usr/bin/time -f "%M" timeout "$LIMIT" $BIN/fn-solve --network "$rve" $FLAGS --G "${g#*:}" --nu-m 0.1 --output "$sol" >/dev/null; } 2>&1 | tail -n 1)
    if [ ! -f "$sol" ]; then
      printf "%7s %6s %6s %-5s %9s\n" "$d" "$(grep '^# fibre_count' "$rve" | awk '{ print $4 }')" - "${g%:*}" ">$LIMIT (not finished)"
      continue
    fi
    fib=$(awk '$1 == "fibres" { print $2 }' "$sol") dofs=$(awk '$1 == "dofs" { print $2 }' "$sol")
    t=$(awk '$1 == "time_solve_s" { print $2 }' "$sol") it=$(awk '$1 == "iterations" { print $2 }' "$sol")
    pt=-
    if [ "$d" -le "${BENCH_PCG_MAX_DENSITY:-1700}" ]; then
      if timeout "$PCG_LIMIT" $BIN/fn-solve --network "$rve" $FLAGS --G "${g#*:}" --nu-m 0.1 --linear-solver pcg --output "$sol.pcg" 2>/dev/null; then
        pt=$(awk '$1 == "time_solve_s" { printf "%.3f", $2 }' "$sol.pcg"); else pt=">$PCG_LIMIT"; fi
    fi
    printf "%7s %6s %6s %-5s %9.3f %6s %9.0f %11s\n" "$d" "$fib" "$dofs" "${g%:*}" "$t" "$it" "$((mem / 1024))" "$pt"
    printf '%s\t%s\t%s\t%s\n' "$fib" "$t" "$((mem / 1024))" "${g%:*}" >>"$W/scaling.txt"
  done
done
for g in NoAg HiAg; do
  awk -F'\t' -v g="$g" '$4 == g { x = log($1); y = log($2); n++; sx += x; sy += y; sxx += x * x; sxy += x * y }
    END { b = (n * sxy - sx * sy) / (n * sxx - sx * sx); printf "fitted exponent, %s: time ~ fibres^%.2f\n", g, b }' "$W/scaling.txt"
done
echo '# end' >>"$W/scaling.txt"
exec >&- 2>&-
