# make minima: each NoAg network's certified minima from its eight starts (Poisson's ratio and
# sigma_11^tot), beside the group's mean and 95% CI over the networks (the tables' one-step runs).
# Inputs: runs = out/tables/minima.tsv, with cseed, cnu, csig its columns of seed, poisson and
# sigma_tot_11_Pa; stats = groups-stats.txt (block 0: variable group n mean sd lo hi half).
load 'figures/common.gp'
set xrange [0.5:5.5]
set xtics 1
set xlabel "network"
stat(v, col) = real(system(sprintf("awk '$1 == \"%s\" && $2 == \"NoAg\" { print $%d; exit }' '%s'", v, col, stats)))
do for [t = 1:2] {
  if (t == 1) { set terminal pngcairo size 1400,550 font "Sans,12" } else { set terminal svg size 1400,550 font "Sans,12" dynamic }
  set output out.(t == 1 ? '.png' : '.svg')
  set multiplot layout 1,2 title "NoAg: the minima each network reaches from eight starts, against the spread between networks" font ",13"
  array vars[2] = ["poisson", "sigma_tot_11_Pa"]
  array cols[2] = [cnu, csig]
  array labels[2] = ["RVE Poisson's ratio", "{/Symbol s}_{11}^{tot} [Pa]"]
  do for [k = 1:2] {
    m = stat(vars[k], 4); h = stat(vars[k], 8)
    set ylabel labels[k]
    set yrange [m - 1.6 * h : m + 1.6 * h]
    plot m - h with filledcurves y1 = m + h fc rgb "#e8e8e8" title "group mean ± 95% CI", \
         m with lines lc rgb "#7f7f7f" notitle, \
         runs using (column(cseed)):(column(cols[k])) with points pt 7 ps 1.2 lc rgb sprintf("#%06x", group_colour(0)) title "minima found"
  }
  unset multiplot
}
