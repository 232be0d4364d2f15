# Fig. 4: one representative network, undeformed and at lambda_1 = 1.1 in each group, in 3D
# and projected on the 1-2 and 1-3 planes; fibres coloured by stretch on one colour scale.
# Input: f1, f2, f3 = fn-solve --fibres files of the network in NoAg, LoAg, HiAg (columns:
# id a b Xa Ya Za Xb Yb Zb xa ya za xb yb zb stretch force_N); seed = its seed.
load 'figures/common.gp'
stats f1 using (abs($16 - 1)) nooutput
d = STATS_max
stats f2 using (abs($16 - 1)) nooutput
d = STATS_max > d ? STATS_max : d
stats f3 using (abs($16 - 1)) nooutput
d = STATS_max > d ? STATS_max : d
set cbrange [1 - d:1 + d]
set xrange [-0.6:0.6]; set yrange [-0.6:0.6]; set zrange [-0.6:0.6]
set view 65, 30, 1, 1
set xyplane 0
set view equal xyz
unset colorbox
set xtics 0.5; set ytics 0.5; set ztics 0.5
set size ratio -1
files = f1." ".f2." ".f3
names = "NoAg LoAg HiAg"
do for [t = 1:2] {
  if (t == 1) { set terminal pngcairo size 1350,1750 font "Sans,11" } else { set terminal svg size 1350,1750 font "Sans,11" dynamic }
  set output out.(t == 1 ? '.png' : '.svg')
  set multiplot layout 4,3 margins 0.05, 0.98, 0.07, 0.95 spacing 0.07, 0.06 title sprintf("Fig. 4. Network %s: undeformed (top) and at {/Symbol l}_1 = 1.1; colour = fibre stretch {/Symbol l}_f from %.3f (blue) through 1 (grey) to %.3f (red)", seed, 1 - d, 1 + d) font ",12"
  set title "undeformed, 3D"
  splot f1 using 4:5:6:($7-$4):($8-$5):($9-$6) with vectors nohead lc rgb "#808080"
  set title "undeformed, 1-2 plane"
  set xlabel "x_1"; set ylabel "x_2"
  plot f1 using 4:5:($7-$4):($8-$5) with vectors nohead lc rgb "#808080"
  set title "undeformed, 1-3 plane"
  set ylabel "x_3"
  plot f1 using 4:6:($7-$4):($9-$6) with vectors nohead lc rgb "#808080"
  do for [i = 1:3] {
    f = word(files, i)
    set xlabel ""; set ylabel ""
    set title word(names, i).", 3D"
    if (i == 3) { set colorbox horizontal user origin 0.35, 0.015 size 0.3, 0.01; set cblabel "{/Symbol l}_f" }
    splot f using 10:11:12:($13-$10):($14-$11):($15-$12):16 with vectors nohead lc palette
    unset colorbox
    set title word(names, i).", 1-2 plane"
    set xlabel "x_1"; set ylabel "x_2"
    plot f using 10:11:($13-$10):($14-$11):16 with vectors nohead lc palette
    set title word(names, i).", 1-3 plane"
    set ylabel "x_3"
    plot f using 10:12:($13-$10):($15-$12):16 with vectors nohead lc palette
  }
  unset multiplot
  unset output
}
