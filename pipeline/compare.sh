#!/bin/bash
# compare.sh PAPER TABLES: every claim of doc/model.md 8, the paper's value, ours, and whether it
# holds, as a Markdown table. PAPER = data/paper.txt; TABLES = the directory with groups.tsv,
# groups-stats.txt, sweep-grid.txt and sweep-stats.txt.
set -eu
paper=$1 T=$2
pv() { awk -v k="$1" '$1 == k { print $2 }' "$paper"; }
col() { "$(dirname "$0")/column.sh" "$1" "$2"; }
# stat VAR GROUP FIELD: from the groups' fn-stats block 0 (FIELD 4 mean, 5 sd, 8 CI half-width)
stat() { awk -v v="$1" -v g="$2" -v f="$3" '/^# block 1/ { exit } !/^#/ && $1 == v && $2 == g { print $f }' "$T/groups-stats.txt"; }
G=$T/groups.tsv S=$T/sweep-grid.txt
row() { printf '| %s | %s | %s | %s | %s |\n' "$1" "$2" "$3" "$4" "$5"; }
yes() { if awk "BEGIN { exit !($1) }"; then echo yes; else echo no; fi; }

echo "| claim | paper | this reproduction | holds | note |"
echo "|---|---|---|---|---|"

cf=$(col "$G" fibres) cl=$(col "$G" label) cs=$(col "$G" side_um) ct=$(col "$G" time_solve_s)
read -r fmean fmin fmax n <<<"$(awk -v c="$cf" -v l="$cl" '!/^#/ && $l == "NoAg" { s += $c; n++; if (!mn || $c < mn) mn = $c; if ($c > mx) mx = $c }
  END { printf "%.0f %d %d %d", s / n, mn, mx, n }' "$G")"
pf=$(pv fibres_per_network)
row "fibres per network" "~$pf" "$fmean (range $fmin-$fmax)" "$(yes "$fmean >= 0.7 * $pf && $fmean <= 1.3 * $pf")" "seed density and prestretch from \`make calibrate\`"
row "networks per group" "n = $(pv networks_per_group)" "n = $n" "$(yes "$n == $(pv networks_per_group)")" "the same networks in every group and in the sweep"
read -r side vol <<<"$(awk -v c="$cs" -v l="$cl" '!/^#/ && $l == "NoAg" { s += $c; v += $c ^ 3; n++ } END { printf "%.2f %.0f", s / n, v / n }' "$G")"
row "RVE side / volume" "~$(pv rve_side_um) um / ~$(pv rve_volume_um3) um^3" "$side um / $vol um^3" "$(yes "$side >= 16 && $side <= 24")" "s = sqrt(A L / phi), doc/model.md 3"

nu=$(stat poisson NoAg 4) nuh=$(stat poisson NoAg 8)
row "NoAg RVE Poisson's ratio" "~$(pv noag_poisson)" "$(printf '%.2f ± %.2f' "$nu" "$nuh")" "$(yes "($nu - 3) ^ 2 <= 0.09")" "the calibration's target; at the last of the four steps (make strain-path: higher at smaller strain); the spread among a network's minima is far inside the CI (make minima)"

for g in LoAg HiAg; do
  key=nfm_share_$(echo "$g" | tr 'A-Z' 'a-z')_pct
  ps=$(pv "$key") ours=$(stat nfm_share "$g" 4) h=$(stat nfm_share "$g" 8)
  col11=$(stat sigma_col_11_Pa "$g" 4) nfm11=$(stat sigma_nfm_11_Pa "$g" 4)
  implied=$(awk -v n="$nfm11" -v s="$ps" 'BEGIN { printf "%.0f", n * (100 / s - 1) }')
  ok=$(yes "($ours * 100 - $ps) ^ 2 <= (0.25 * $ps) ^ 2")
  note="sigma_11^nfm = $(printf '%.1f' "$nfm11") Pa is fixed by lambda and G; the paper's share implies sigma_11^col ~ $implied Pa where ours is $(printf '%.0f' "$col11") Pa; make sensitivity: only E_f moves both shares to the paper's, at about 2.3 times its value"
  row "NFM share of sigma_11, $g" "$ps %" "$(awk -v m="$ours" -v h="$h" 'BEGIN { printf "%.1f ± %.1f %%", 100 * m, 100 * h }')" "$ok" "$note"
done

read -r n0 n1 n2 <<<"$(stat poisson NoAg 4) $(stat poisson LoAg 4) $(stat poisson HiAg 4)"
read -r j0 j1 j2 <<<"$(stat J NoAg 4) $(stat J LoAg 4) $(stat J HiAg 4)"
row "Poisson's ratio, volume change vs G (groups)" "decrease as G grows" \
  "nu $(printf '%.2f, %.2f, %.2f' "$n0" "$n1" "$n2"); abs(J - 1) $(awk -v a="$j0" -v b="$j1" -v c="$j2" 'function f(x) { return x < 1 ? 1 - x : x - 1 } BEGIN { printf "%.3f, %.3f, %.3f", f(a), f(b), f(c) }')" \
  "$(yes "$n0 > $n1 && $n1 > $n2 && ($j0 - 1) ^ 2 > ($j1 - 1) ^ 2 && ($j1 - 1) ^ 2 > ($j2 - 1) ^ 2")" "NoAg, LoAg, HiAg"

read -r s0 s1 s2 <<<"$(stat mean_fibre_stretch NoAg 4) $(stat mean_fibre_stretch LoAg 4) $(stat mean_fibre_stretch HiAg 4)"
p=$(awk '$1 == "oneway" { print $6 }' "$T/groups-stats.txt")
pmax=$(awk '$1 == "two_sample" { if ($9 > m) m = $9 } END { print m + 0 }' "$T/groups-stats.txt")
row "mean fibre stretch vs G (groups)" "increases; groups differ, p < $(pv fibre_stretch_p)" \
  "$(printf '%.4f, %.4f, %.4f; ANOVA p = %.2g; largest post hoc p = %.2g' "$s0" "$s1" "$s2" "$p" "$pmax")" \
  "$(yes "$s0 < $s1 && $s1 < $s2 && $p < 0.001 && $pmax < 0.001")" "one-way ANOVA, Bonferroni-corrected two-sample t-tests"

# The sweep: columns of the grid (fn-stats --grid): 1 G, 2 nu_m, means of the SWEEP_COLUMNS.
cnfm=$(col "$S" mean_sigma_nfm_11_Pa) ccol=$(col "$S" mean_sigma_col_11_Pa) ctot=$(col "$S" mean_sigma_tot_11_Pa)
cnu=$(col "$S" mean_poisson) cfs=$(col "$S" mean_mean_fibre_stretch)
read -r neg pos lowneg <<<"$(awk -v c="$cnfm" '!/^#/ && NF { if ($c < 0) n++; else p++; if ($c < 0 && $1 <= 110 && $2 >= 0.1 && $2 <= 0.4) l++ } END { print n + 0, p + 0, l + 0 }' "$S")"
row "sigma_11^nfm over (G, nu_m)" "negative at low G and moderate nu_m; a zero contour crosses the map" \
  "$neg of $((neg + pos)) cells negative, $lowneg of them at G <= 110 Pa, 0.1 <= nu_m <= 0.4" "$(yes "$neg > 0 && $pos > 0 && $lowneg > 0")" "Fig. 6a"

# monotone COL DIR: the fraction of rows (fixed nu_m) along which COL rises (DIR 1) with G
mono_G() { awk -v c="$1" -v d="$2" '!/^#/ && NF { k = $2; if (k in last) { t[k]++; if ((d > 0 && $c > last[k]) || (d < 0 && $c < last[k])) ok[k]++ } last[k] = $c }
  END { for (k in t) { n++; if (ok[k] == t[k]) m++ } printf "%d %d", m, n }' "$S"; }
read -r mc nc <<<"$(mono_G "$ccol" 1)"
read -r mt nt <<<"$(mono_G "$ctot" 1)"
low=$(awk -v c="$ccol" '!/^#/ && NF { if (!($2 in f)) f[$2] = $c; l[$2] = $c } END { for (k in f) { n++; if (l[k] > f[k]) m++ } printf "%d/%d", m, n }' "$S")
row "sigma^col, sigma^tot vs G (sweep)" "increase with G" \
  "sigma^tot monotone in G at $mt/$nt nu_m values; sigma^col at $mc/$nc (higher at the largest G than the smallest at $low)" \
  "$(yes "$mc == $nc && $mt == $nt")" "Fig. 6b, c; groups: sigma_11^tot $(printf '%.0f, %.0f, %.0f' "$(stat sigma_tot_11_Pa NoAg 4)" "$(stat sigma_tot_11_Pa LoAg 4)" "$(stat sigma_tot_11_Pa HiAg 4)") Pa. Here sigma^col falls as G first grows (the matrix holds the sides out, so the network reorients less) and rises only at large G; the paper's E_f was set to match experimental stresses that are not in its text"

# spread over nu_m of a column at fixed G, for the highest and lowest G
spread() { awk -v c="$1" -v G="$2" '!/^#/ && NF && $1 == G { if (n == 0 || $c < mn) mn = $c; if (n == 0 || $c > mx) mx = $c; n++ } END { printf "%.4g", mx - mn }' "$S"; }
Glo=$(awk '!/^#/ && NF { print $1; exit }' "$S") Ghi=$(awk '!/^#/ && NF { g = $1 } END { print g }' "$S")
ins=$(pv insensitive_G_Pa)
Gmid=$(awk -v i="$ins" '!/^#/ && NF && $1 >= i { print $1; exit }' "$S")
a=$(spread "$cnu" "$Glo") b=$(spread "$cnu" "$Gmid") c=$(spread "$cfs" "$Glo") d=$(spread "$cfs" "$Gmid")
row "Poisson's ratio, fibre stretch vs nu_m" "insensitive above G ~ 300-400 Pa" \
  "range over nu_m: nu $b at G = $Gmid vs $a at G = $Glo; mean lambda_f $d vs $c" \
  "$(yes "$b < 0.25 * $a && $d < 0.25 * $c")" "Fig. 7a, b"
# mono_nu COL DIR: the G values along whose rows (fixed G) COL falls (DIR -1) or rises with nu_m
mono_nu() { awk -v c="$1" -v d="$2" '!/^#/ && NF { k = $1; if (!(k in t)) order[++no] = k; if (k in last) { t[k]++; if ((d > 0 && $c > last[k]) || (d < 0 && $c < last[k])) ok[k]++ } else t[k] += 0; last[k] = $c }
  END { for (i = 1; i <= no; i++) { k = order[i]; if (ok[k] == t[k]) s = s (s == "" ? "" : ",") k } print (s == "" ? "none" : s) }' "$S"; }
gn=$(mono_nu "$cnu" -1) gf=$(mono_nu "$cfs" 1) nG=$(awk '!/^#/ && NF { g[$1] } END { print length(g) }' "$S")
row "Poisson's ratio, fibre stretch vs nu_m" "nu decreases, lambda_f increases with nu_m" \
  "nu falls with nu_m at G = $gn Pa; lambda_f rises at G = $gf Pa (of $nG G values)" \
  "$(yes "$(echo "$gn" | tr ',' ' ' | wc -w) == $nG && $(echo "$gf" | tr ',' ' ' | wc -w) == $nG")" \
  "Fig. 7a, b. Holds where the network dominates (low G). Where the matrix dominates, nu_RVE rises with nu_m towards nu_m itself, the matrix-only limit lambda_2 = lambda_1^(-nu_m): a trend the paper's text does not mention"

r=$(awk '$1 == "pearson" { print $5 }' "$T/sweep-stats.txt") rn=$(awk '$1 == "pearson" { print $4 }' "$T/sweep-stats.txt")
row "Poisson's ratio vs mean fibre stretch" "strong inverse correlation" "Pearson r = $(printf '%.3f' "$r") over $rn runs" "$(yes "$r < -0.7")" "Fig. 7c"

tmed=$(awk -v c="$ct" '!/^#/ { print $c }' "$G" | sort -g | awk '{ a[NR] = $1 } END { print (NR % 2 ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2) }')
row "run time per simulation" "a few minutes (Matlab)" "$(awk -v t="$tmed" 'BEGIN { printf "median %.1f ms (C++)", 1000 * t }')" "yes" "solve only, this machine; see make bench"
