# Fig. 7: (a) RVE Poisson's ratio and (b) mean fibre stretch (means over the networks) over
# (G, nu_m), full range and the low-G zoom; (c) Poisson's ratio against mean fibre stretch for
# every run of the sweep, with Pearson's r.
# Input: grid (as Fig. 6); runs = the sweep's summary (fn-summarize); sstats = the sweep's
# fn-stats output (block pearson).
load 'figures/common.gp'
eval span(grid, "G_Pa"); G0 = LO; G1 = HI
eval span(grid, "nu_m"); nu0 = LO; nu1 = HI
stats sstats index "block pearson" using "r" nooutput
r = STATS_max
set view map
set pm3d map interpolate 4,4
set palette defined (0 "#440154", 0.5 "#21908d", 1 "#fde725")
set xlabel "G [Pa]"
set ylabel "{/Symbol n}_m"
array columns[2] = ["mean_poisson", "mean_mean_fibre_stretch"]
do for [t = 1:2] {
  eval terminal(t, 1300, 1500, 11)
  set multiplot layout 3,2 title "Fig. 7" font ",13"
  set yrange [nu0:nu1]
  do for [k = 1:2] {
    do for [z = 0:1] {
      set xrange [G0:zoom_hi(z)]
      set title sprintf("(%s) %s, %s", k == 1 ? "a" : "b", k == 1 ? "RVE Poisson's ratio" : "mean fibre stretch", zoom_title(z))
      set cbrange [*:*]
      splot grid using "G_Pa":"nu_m":(column(columns[k])) with pm3d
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
  plot runs using "mean_fibre_stretch":"poisson" with points pt 7 ps 0.6 lc rgb "#1f4e9c"
  unset multiplot
  unset output
}
