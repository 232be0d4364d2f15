# Fig. 1b: an RVE network, 3D and projected on the 1-2 plane: fibres grey, boundary nodes red.
# Input: fib = fn-solve --fibres output (reference coordinates Xa..Zb, the end nodes' faces).
load 'figures/common.gp'
eval span(fib, "Xa")
m = 1.1 * (abs(LO) > abs(HI) ? abs(LO) : abs(HI))
set xrange [-m:m]; set yrange [-m:m]; set zrange [-m:m]
set view 65, 30, 1, 1
set xyplane 0
set view equal xyz
set size ratio -1
set xtics 0.5; set ytics 0.5; set ztics 0.5
boundary(c, face) = column(face) > 0 ? column(c) : NaN
do for [t = 1:2] {
  eval terminal(t, 1200, 560, 11)
  set multiplot layout 1,2 title "Fig. 1b (generated). A Voronoi RVE network: fibres (grey) and boundary nodes (red)" font ",12"
  set title "3D"
  splot fib using "Xa":"Ya":"Za":(column("Xb") - column("Xa")):(column("Yb") - column("Ya")):(column("Zb") - column("Za")) with vectors nohead lc rgb "#606060", \
        fib using "Xa":"Ya":(boundary("Za", "face_a")) with points pt 7 ps 0.5 lc rgb "#d01010", \
        fib using "Xb":"Yb":(boundary("Zb", "face_b")) with points pt 7 ps 0.5 lc rgb "#d01010"
  set title "1-2 plane (projection)"
  set xlabel "x_1"; set ylabel "x_2"
  plot fib using "Xa":"Ya":(column("Xb") - column("Xa")):(column("Yb") - column("Ya")) with vectors nohead lc rgb "#606060", \
       fib using "Xa":(boundary("Ya", "face_a")) with points pt 7 ps 0.5 lc rgb "#d01010", \
       fib using "Xb":(boundary("Yb", "face_b")) with points pt 7 ps 0.5 lc rgb "#d01010"
  unset multiplot
  unset output
}
