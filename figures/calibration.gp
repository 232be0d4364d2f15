# make calibrate: NoAg RVE Poisson's ratio and fibre count against prestretch, one line per
# seed density (mean +- 95% CI over the networks); the chosen point circled.
# Input: grid = fn-stats --grid seed_density,prestretch --columns fibres,poisson,...; density,
# prestretch = the values in data/calibration.txt; densities = the grid's densities; fibres, nu
# = the paper's fibres per network and NoAg Poisson's ratio (data/paper.txt).
load 'figures/common.gp'
set key opaque box
set xlabel "prestretch p"
line(i, c) = column("seed_density") == word(densities, i) + 0 ? column(c) : NaN
chosen(c) = column("seed_density") == density && column("prestretch") == prestretch ? column(c) : NaN
do for [t = 1:2] {
  eval terminal(t, 1300, 500, 12)
  set multiplot layout 1,2 title ("Calibration: seed density (seed points per RVE volume) and prestretch, ".g0) font ",13"
  set key bottom right
  set title sprintf(("(a) ".g0." RVE Poisson's ratio (experiment ≈ %g)"), nu)
  set ylabel "{/Symbol n}_{RVE}"
  plot nu with lines dt 2 lc rgb "black" title sprintf("%g", nu), \
       for [i = 1:words(densities)] grid using (line(i, "prestretch")):"mean_poisson":"ci95_half_poisson" with yerrorlines lw 2 pt 7 title "density ".word(densities, i), \
       grid using (chosen("prestretch")):"mean_poisson" with points pt 6 ps 3 lw 2 lc rgb "black" title sprintf("chosen: %g, p = %g", density, prestretch)
  set key top right
  set title sprintf("(b) fibres per RVE (paper ≈ %g)", fibres)
  set ylabel "fibres"
  plot fibres with lines dt 2 lc rgb "black" title sprintf("%g", fibres), \
       for [i = 1:words(densities)] grid using (line(i, "prestretch")):"mean_fibres":"ci95_half_fibres" with yerrorlines lw 2 pt 7 title "density ".word(densities, i), \
       grid using (chosen("prestretch")):"mean_fibres" with points pt 6 ps 3 lw 2 lc rgb "black" title "chosen"
  unset multiplot
  unset output
}
