# make calibrate: NoAg RVE Poisson's ratio and fibre count against prestretch, one line per
# seed density (mean +- 95% CI over the networks); the chosen point circled.
# Input: grid = fn-stats --grid seed_density,prestretch with columns 1 density 2 p 3 n, then
# mean/sd/ci of fibres (4), poisson (7), side_um (10), omega_11 (13); density, prestretch = the
# values in data/calibration.txt; densities = the grid's densities, space-separated.
load 'figures/common.gp'
set key opaque box
set xlabel "prestretch p"
do for [t = 1:2] {
  if (t == 1) { set terminal pngcairo size 1300,500 font "Sans,12" } else { set terminal svg size 1300,500 font "Sans,12" dynamic }
  set output out.(t == 1 ? '.png' : '.svg')
  set multiplot layout 1,2 title "Calibration: seed density (seed points per RVE volume) and prestretch, NoAg" font ",13"
  set key bottom right
  set title "(a) NoAg RVE Poisson's ratio (experiment ≈ 3)"
  set ylabel "{/Symbol n}_{RVE}"
  plot 3 with lines dt 2 lc rgb "black" title "3", \
       for [i = 1:words(densities)] grid using ($1 == word(densities, i) + 0 ? $2 : NaN):7:9 with yerrorlines lw 2 pt 7 title "density ".word(densities, i), \
       grid using ($1 == density && $2 == prestretch ? $2 : NaN):7 with points pt 6 ps 3 lw 2 lc rgb "black" title sprintf("chosen: %g, p = %g", density, prestretch)
  set key top right
  set title "(b) fibres per RVE (paper ≈ 700)"
  set ylabel "fibres"
  plot 700 with lines dt 2 lc rgb "black" title "700", \
       for [i = 1:words(densities)] grid using ($1 == word(densities, i) + 0 ? $2 : NaN):4:6 with yerrorlines lw 2 pt 7 title "density ".word(densities, i), \
       grid using ($1 == density && $2 == prestretch ? $2 : NaN):4 with points pt 6 ps 3 lw 2 lc rgb "black" title "chosen"
  unset multiplot
  unset output
}
