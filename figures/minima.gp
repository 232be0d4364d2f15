# make minima: each NoAg network's certified minima from its several starts (Poisson's ratio and
# sigma_11^tot), beside the group's mean and 95% CI over the networks (the tables' one-step runs).
# Inputs: runs = out/tables/minima[-periodic].tsv (fn-summarize); stats = [periodic-]groups-stats.txt
# (block describe); boundary = its name, for the title.
load 'figures/common.gp'
eval span(runs, "seed")
set xrange [LO - 0.5:HI + 0.5]
set xtics 1
set xlabel "network"
array vars[2] = ["poisson", "sigma_tot_11_Pa"]
array labels[2] = ["RVE Poisson's ratio", "{/Symbol s}_{11}^{tot} [Pa]"]
do for [t = 1:2] {
  eval terminal(t, 1400, 550, 12)
  set multiplot layout 1,2 title (g0." (".boundary."): the minima each network reaches from several starts, against the spread between networks") font ",13"
  do for [k = 1:2] {
    eval describe(stats, vars[k], g0, "mean"); m = VALUE
    eval describe(stats, vars[k], g0, "ci95_half"); h = VALUE
    set ylabel labels[k]
    set yrange [m - 1.6 * h : m + 1.6 * h]
    plot m - h with filledcurves y1 = m + h fc rgb "#e8e8e8" title "group mean ± 95% CI", \
         m with lines lc rgb "#7f7f7f" notitle, \
         runs using "seed":(column(vars[k])) with points pt 7 ps 1.2 lc rgb group_rgb(0) title "minima found"
  }
  unset multiplot
}
