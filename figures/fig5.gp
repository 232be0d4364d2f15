# Fig. 5: (a) fibre-stretch frequency distributions per group (all fibres of the n networks);
# (b) mean fibre stretch per group, mean +- 95% CI, with the significance of the Bonferroni-
# corrected post hoc t-tests (fn-stats; *** p < 0.001, ** p < 0.01, * p < 0.05).
# Input: noag, loag, hiag = lists of per-fibre files; stats = fn-stats output; p01, p02, p12 =
# corrected p of NoAg-LoAg, NoAg-HiAg, LoAg-HiAg.
load 'figures/common.gp'
w = 0.005
bin(x) = w * floor(x / w) + w / 2
stats '< cat '.noag using 16 nooutput
n0 = STATS_records
stats '< cat '.loag using 16 nooutput
n1 = STATS_records
stats '< cat '.hiag using 16 nooutput
n2 = STATS_records
sel(v, col) = strcol(1) eq v ? column(col) : NaN
stats stats index 0 using (strcol(1) eq "mean_fibre_stretch" ? $7 : NaN) nooutput
top = STATS_max
stats stats index 0 using (strcol(1) eq "mean_fibre_stretch" ? $6 : NaN) nooutput
bottom = STATS_min
span = top - bottom
do for [t = 1:2] {
  if (t == 1) { set terminal pngcairo size 1300,500 font "Sans,12" } else { set terminal svg size 1300,500 font "Sans,12" dynamic }
  set output out.(t == 1 ? '.png' : '.svg')
  set multiplot layout 1,2 title "Fig. 5" font ",13"
  set title "(a) fibre-stretch distribution (bins of ".sprintf("%g", w).")"
  set xlabel "fibre stretch {/Symbol l}_f"
  set ylabel "frequency"
  set key top right
  set xrange [0.85:1.25]
  set yrange [0:*]
  plot '< cat '.noag using (bin($16)):(1.0 / n0) smooth frequency with lines lw 2 lc rgb "#7f7f7f" title "NoAg", \
       '< cat '.loag using (bin($16)):(1.0 / n1) smooth frequency with lines lw 2 lc rgb "#4c9ed9" title "LoAg", \
       '< cat '.hiag using (bin($16)):(1.0 / n2) smooth frequency with lines lw 2 lc rgb "#1f4e9c" title "HiAg"
  unset key
  set title "(b) mean fibre stretch"
  set xlabel ""
  set ylabel "mean {/Symbol l}_f"
  set xtics ("NoAg" 0, "LoAg" 1, "HiAg" 2)
  set xrange [-0.6:2.6]
  set yrange [bottom - 0.3 * span:top + 0.6 * span]
  set boxwidth 0.6
  unset arrow; unset label
  y1 = top + 0.12 * span; y2 = top + 0.27 * span; y3 = top + 0.42 * span
  set arrow 1 from 0, y1 to 1, y1 nohead
  set label 1 stars(p01) at 0.5, y1 + 0.03 * span center
  set arrow 2 from 1, y2 to 2, y2 nohead
  set label 2 stars(p12) at 1.5, y2 + 0.03 * span center
  set arrow 3 from 0, y3 to 2, y3 nohead
  set label 3 stars(p02) at 1, y3 + 0.03 * span center
  plot stats index 0 using (group_index(strcol(2))):(sel("mean_fibre_stretch", 4)):(sel("mean_fibre_stretch", 8)):(group_colour(group_index(strcol(2)))) \
       with yerrorbars pt 7 ps 1.5 lw 2 lc rgb variable
  unset arrow; unset label
  unset multiplot
  unset output
}
