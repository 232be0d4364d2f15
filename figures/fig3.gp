# Fig. 3: (a) RVE Poisson's ratio and (b) sigma_11^tot per group, mean +- 95% CI (n networks);
# (c) the share of sigma_11 carried by collagen and by the matrix.
# Input: stats = fn-stats output for the groups (block 0: variable group n mean sd lo hi half).
load 'figures/common.gp'
set xtics ("NoAg" 0, "LoAg" 1, "HiAg" 2) nomirror
set xrange [-0.6:2.6]
set boxwidth 0.6
sel(v, col) = strcol(1) eq v ? column(col) : NaN
do for [t = 1:2] {
  if (t == 1) { set terminal pngcairo size 1500,500 font "Sans,12" } else { set terminal svg size 1500,500 font "Sans,12" dynamic }
  set output out.(t == 1 ? '.png' : '.svg')
  set multiplot layout 1,3 title "Fig. 3 (model). Experimental values: not in the paper's text, so not shown." font ",13"
  set title "(a) RVE Poisson's ratio"
  set ylabel "{/Symbol n}_{RVE}"
  set yrange [0:*]
  plot stats index 0 using (group_index(strcol(2))):(sel("poisson", 4)):(sel("poisson", 8)):(group_colour(group_index(strcol(2)))) \
       with boxerrorbars lc rgb variable
  set title "(b) total stress {/Symbol s}_{11}^{tot}"
  set ylabel "{/Symbol s}_{11} [Pa]"
  plot stats index 0 using (group_index(strcol(2))):(sel("sigma_tot_11_Pa", 4)):(sel("sigma_tot_11_Pa", 8)):(group_colour(group_index(strcol(2)))) \
       with boxerrorbars lc rgb variable
  set title "(c) share of {/Symbol s}_{11}^{tot}"
  set ylabel "share [%]"
  set yrange [0:105]
  set key top right opaque box
  plot stats index 0 using (group_index(strcol(2))):(strcol(1) eq "nfm_share" ? 100 : NaN) with boxes lc rgb "#c8a064" title "collagen (COL)", \
       '' index 0 using (group_index(strcol(2))):(sel("nfm_share", 4) * 100):(sel("nfm_share", 8) * 100) with boxerrorbars lc rgb "#3c8c3c" title "matrix (NFM)", \
       '' index 0 using (group_index(strcol(2))):(sel("nfm_share", 4) * 100 + 6):(sprintf("%.1f%%", sel("nfm_share", 4) * 100)) with labels
  unset key
  unset multiplot
  unset output
}
