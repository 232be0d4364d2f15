# Fig. 1b, as generated: one RVE network of the study (reference configuration), its fibres
# and its boundary nodes (on the faces, moving with them), in 3D and on the 1-2 plane.
# Input: net = an RVE network file (block 0: id x y z face; block 1: id a b), fib = the
# per-fibre file of a solve of it (columns 4-9 hold the reference end points).
load 'figures/common.gp'
set xrange [-0.55:0.55]; set yrange [-0.55:0.55]; set zrange [-0.55:0.55]
set view 65, 30, 1, 1
set xyplane 0
set view equal xyz
set size ratio -1
set xtics 0.5; set ytics 0.5; set ztics 0.5
do for [t = 1:2] {
  if (t == 1) { set terminal pngcairo size 1200,560 font "Sans,11" } else { set terminal svg size 1200,560 font "Sans,11" dynamic }
  set output out.(t == 1 ? '.png' : '.svg')
  set multiplot layout 1,2 title "Fig. 1b (generated). A Voronoi RVE network: fibres (grey) and boundary nodes (red)" font ",12"
  set title "3D"
  splot fib using 4:5:6:($7-$4):($8-$5):($9-$6) with vectors nohead lc rgb "#606060", \
        net index 0 using 2:3:($5 > 0 ? $4 : NaN) with points pt 7 ps 0.5 lc rgb "#d01010"
  set title "1-2 plane (projection)"
  set xlabel "x_1"; set ylabel "x_2"
  plot fib using 4:5:($7-$4):($8-$5) with vectors nohead lc rgb "#606060", \
       net index 0 using 2:($5 > 0 ? $3 : NaN) with points pt 7 ps 0.5 lc rgb "#d01010"
  unset multiplot
  unset output
}
