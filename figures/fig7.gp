# Fig. 7: (a) RVE Poisson's ratio and (b) mean fibre stretch (means over the networks) over
# (G, nu_m), full range and the low-G zoom; (c) Poisson's ratio against mean fibre stretch for
# every run of the sweep, with Pearson's r.
# Input: grid (as Fig. 6; mean Poisson's ratio column 13, mean fibre stretch 16); runs = the
# sweep's summary with columns cnu (Poisson's ratio) and cfs (mean fibre stretch); r.
load 'figures/common.gp'
set view map
set pm3d map interpolate 4,4
set palette defined (0 "#440154", 0.5 "#21908d", 1 "#fde725")
set xlabel "G [Pa]"
set ylabel "{/Symbol n}_m"
set yrange [0:0.49]
do for [t = 1:2] {
  if (t == 1) { set terminal pngcairo size 1300,1500 font "Sans,11" } else { set terminal svg size 1300,1500 font "Sans,11" dynamic }
  set output out.(t == 1 ? '.png' : '.svg')
  set multiplot layout 3,2 title "Fig. 7" font ",13"
  do for [k = 1:2] {
    c = k == 1 ? 13 : 16
    do for [z = 0:1] {
      set xrange [1:(z == 0 ? 1310 : zoom)]
      set title sprintf("(%s) %s, %s", k == 1 ? "a" : "b", k == 1 ? "RVE Poisson's ratio" : "mean fibre stretch", z == 0 ? "full range" : sprintf("G <= %g Pa", zoom))
      set cbrange [*:*]
      splot grid using 1:2:(column(c)) with pm3d
    }
  }
  set origin 0.25, 0.0
  set size 0.5, 0.333
  set title sprintf("(c) every run of the sweep: Pearson r = %.3f", r)
  set xlabel "mean fibre stretch {/Symbol l}_f"
  set ylabel "RVE Poisson's ratio"
  set autoscale xy
  set yrange [*:*]
  set xrange [*:*]
  plot runs using (column(cfs)):(column(cnu)) with points pt 7 ps 0.6 lc rgb "#1f4e9c"
  unset multiplot
  unset output
}
