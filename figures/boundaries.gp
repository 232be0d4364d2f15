# make rve-size BC=periodic: is it the boundary? The RVE-size series under the paper's affine
# boundary (filled points) and on periodic RVEs (open points) on the same axes: (a) Poisson's
# ratio of the three groups against the fibre count (mean ± 95% CI over the networks; log scale);
# (b) the matrix's share of sigma_11 in the matrix groups.
# Inputs: affine, periodic = fn-stats --grid seed_density,G_Pa of each series (fibres, poisson,
# nfm_share); paper_fibres = the paper's fibre count; groups, groups_G (common.gp).
load 'figures/common.gp'
at(G, c) = column("G_Pa") == G ? column(c) : NaN
eval span(affine, "mean_fibres"); f_lo = LO; f_hi = HI
eval span(periodic, "mean_fibres"); f_lo = (LO < f_lo ? LO : f_lo); f_hi = (HI > f_hi ? HI : f_hi)
Gk(k) = word(groups_G, k) + 0
do for [t = 1:2] {
  eval terminal(t, 1400, 560, 12)
  set multiplot layout 1,2 title "Is it the boundary? The groups against the RVE size, affine boundary (filled) and periodic RVE (open)" font ",13"
  set logscale x
  set xrange [0.7 * f_lo:1.4 * f_hi]
  set xlabel "fibres per network"
  set key top right font ",10"
  set arrow 1 from paper_fibres, graph 0 to paper_fibres, graph 1 nohead dt 3 lc rgb "#7f7f7f"
  set title "(a) RVE Poisson's ratio"
  set ylabel "Poisson's ratio (mean ± 95% CI)"
  set yrange [0:*]
  plot for [k = 1:words(groups)] affine using (at(Gk(k), "mean_fibres")):(at(Gk(k), "mean_poisson")):(at(Gk(k), "ci95_half_poisson")) \
         with yerrorlines pt 7 lw 2 lc rgb group_rgb(k - 1) title (word(groups, k)." affine"), \
       for [k = 1:words(groups)] periodic using (at(Gk(k), "mean_fibres")):(at(Gk(k), "mean_poisson")):(at(Gk(k), "ci95_half_poisson")) \
         with yerrorlines pt 6 lw 2 dt 2 lc rgb group_rgb(k - 1) title (word(groups, k)." periodic")
  set title "(b) the matrix's share of {/Symbol s}_{11}"
  set ylabel "share [%] (mean ± 95% CI)"
  set key center right
  plot for [k = 2:words(groups)] affine using (at(Gk(k), "mean_fibres")):(100 * at(Gk(k), "mean_nfm_share")):(100 * at(Gk(k), "ci95_half_nfm_share")) \
         with yerrorlines pt 7 lw 2 lc rgb group_rgb(k - 1) title (word(groups, k)." affine"), \
       for [k = 2:words(groups)] periodic using (at(Gk(k), "mean_fibres")):(100 * at(Gk(k), "mean_nfm_share")):(100 * at(Gk(k), "ci95_half_nfm_share")) \
         with yerrorlines pt 6 lw 2 dt 2 lc rgb group_rgb(k - 1) title (word(groups, k)." periodic")
  unset multiplot
}
