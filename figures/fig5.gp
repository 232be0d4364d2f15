# Fig. 5: (a) fibre-stretch frequency distributions per group (all fibres of the n networks);
# (b) mean fibre stretch per group, mean +- 95% CI, with the significance of the Bonferroni-
# corrected post hoc t-tests (*** p < 0.001, ** p < 0.01, * p < 0.05).
# Input: fibs1, fibs2, fibs3 = lists of per-fibre files (fn-solve --fibres) of the three groups,
# in order of G (groups); stats = fn-stats output of the groups (blocks describe and posthoc).
load 'figures/common.gp'
# (a) is a histogram of every fibre of a group's n networks, in bins of w, counted here.
w = 0.005
array n[3]
lo = 1; hi = 1
do for [i = 1:3] {
  n[i] = 0
  eval "list = fibs".i
  do for [f in list] {
    stats f using "stretch" nooutput
    n[i] = n[i] + STATS_records
    lo = STATS_min < lo ? STATS_min : lo
    hi = STATS_max > hi ? STATS_max : hi
  }
}
b0 = floor(lo / w)
nb = floor(hi / w) - b0 + 1
array h[3 * nb]
do for [k = 1:3 * nb] { h[k] = 0 }
do for [i = 1:3] {
  eval "list = fibs".i
  do for [f in list] {
    stats f using (k = (i - 1) * nb + floor(column("stretch") / w) - b0 + 1, h[k] = h[k] + 1) nooutput
  }
}
centre(j) = (b0 + j - 0.5) * w
# The corrected p of a pair of groups (block posthoc, two-sample tests).
# (undefined, '-', where the networks are too few for a test: NaN, drawn as '-')
p(a, b) = sprintf("undefine STATS_*; stats stats index 'block posthoc' using (strcol('test') eq 'two_sample' && strcol('group_a') eq '%s' && strcol('group_b') eq '%s' ? column('p_bonferroni') : NaN) nooutput; P = exists('STATS_max') ? STATS_max : NaN", a, b)
eval p(word(groups, 1), word(groups, 2)); p01 = P
eval p(word(groups, 1), word(groups, 3)); p02 = P
eval p(word(groups, 2), word(groups, 3)); p12 = P
# The means' range with their intervals (one network a group: the means alone, their CI '-').
stats stats index "block describe" using (where("variable", "mean_fibre_stretch", "mean")) nooutput
top = STATS_max; bottom = STATS_min
undefine STATS_*
stats stats index "block describe" using (where("variable", "mean_fibre_stretch", "ci95_high")) nooutput
if (exists("STATS_max")) { top = STATS_max }
undefine STATS_*
stats stats index "block describe" using (where("variable", "mean_fibre_stretch", "ci95_low")) nooutput
if (exists("STATS_min")) { bottom = STATS_min }
span = top > bottom ? top - bottom : 0.01
do for [t = 1:2] {
  eval terminal(t, 1300, 500, 12)
  set multiplot layout 1,2 title "Fig. 5" font ",13"
  set title "(a) fibre-stretch distribution (bins of ".sprintf("%g", w).")"
  set xlabel "fibre stretch {/Symbol l}_f"
  set ylabel "frequency"
  set key top right
  set xrange [lo - w:hi + w]
  set yrange [0:*]
  plot for [i = 1:3] [j = 1:nb:1] '+' using (centre(j)):(h[(i - 1) * nb + j] / (1.0 * n[i])) with lines lw 2 lc rgb group_rgb(i - 1) \
       title word(groups, i)
  unset key
  set title "(b) mean fibre stretch"
  set xlabel ""
  set ylabel "mean {/Symbol l}_f"
  @group_xtics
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
  plot stats index "block describe" using (group_index(strcol("group"))):(where("variable", "mean_fibre_stretch", "mean")):(_h = where("variable", "mean_fibre_stretch", "ci95_half"), _h == _h ? _h : 0):(group_colour(group_index(strcol("group")))) \
       with yerrorbars pt 7 ps 1.5 lw 2 lc rgb variable
  unset arrow; unset label
  unset multiplot
  unset output
}
