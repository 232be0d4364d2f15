# Fig. 6: sigma_11^nfm, sigma_11^col and sigma_11^tot (mean over the networks) over the matrix
# parameters (G, nu_m): full range (left) and the low-G zoom G <= zoom (right); the
# sigma^nfm = 0 contour dashed.
# Input: grid = fn-stats --grid G_Pa,nu_m output with columns
#   1 G 2 nu_m 3 n, then mean/sd/ci of sigma_nfm_11 (4), sigma_col_11 (7), sigma_tot_11 (10), ...
load 'figures/common.gp'
# The zero contour of sigma^nfm, traced once into a datablock.
set contour base
set cntrparam levels discrete 0
unset surface
set table $zero
splot grid using 1:2:4 with lines
unset table
unset contour
set surface
set view map
set pm3d map interpolate 4,4
set palette defined (0 "#2c7bb6", 0.5 "#ffffbf", 1 "#d7191c")
s0 = 0.05
stats grid using (abs($4)) nooutput
big = STATS_max
set xlabel "G [Pa]"
set ylabel "{/Symbol n}_m"
set yrange [0:0.49]
set key bottom right opaque box
name(k) = k == 1 ? "{/Symbol s}_{11}^{nfm}" : k == 2 ? "{/Symbol s}_{11}^{col}" : "{/Symbol s}_{11}^{tot}"
do for [t = 1:2] {
  if (t == 1) { set terminal pngcairo size 1300,1500 font "Sans,11" } else { set terminal svg size 1300,1500 font "Sans,11" dynamic }
  set output out.(t == 1 ? '.png' : '.svg')
  set multiplot layout 3,2 title "Fig. 6. Stresses [Pa] over the matrix parameters (mean over the networks); dashed: {/Symbol s}_{11}^{nfm} = 0" font ",12"
  do for [k = 1:3] {
    c = 1 + 3 * k
    do for [z = 0:1] {
      set xrange [1:(z == 0 ? 1310 : zoom)]
      set title sprintf("(%s) %s, %s", k == 1 ? "a" : k == 2 ? "b" : "c", name(k), z == 0 ? "full range" : sprintf("G <= %g Pa", zoom))
      if (k == 1) {
        # sigma^nfm spans a fraction of a Pa below zero to hundreds above: a symmetric-log
        # colour scale, asinh(sigma / s0), keeps both signs visible; white is zero.
        set palette defined (-1 "#2c7bb6", 0 "#ffffff", 1 "#d7191c")
        m = asinh(big / s0)
        set cbrange [-m:m]
        set cbtics ("-100" -asinh(100 / s0), "-10" -asinh(10 / s0), "-1" -asinh(1 / s0), "-0.1" -asinh(0.1 / s0), \
                    "0" 0, "0.1" asinh(0.1 / s0), "1" asinh(1 / s0), "10" asinh(10 / s0), "100" asinh(100 / s0))
        set cblabel "Pa (asinh scale)"
        splot grid using 1:2:(asinh(column(c) / s0)) with pm3d, \
              $zero using 1:2:(0) with lines dt 2 lw 2 lc rgb "black" title "{/Symbol s}^{nfm} = 0"
        set cbtics autofreq
        unset cblabel
        set palette defined (0 "#2c7bb6", 0.5 "#ffffbf", 1 "#d7191c")
      } else {
        set cbrange [*:*]
        splot grid using 1:2:(column(c)) with pm3d
      }
    }
  }
  unset multiplot
  unset output
}
