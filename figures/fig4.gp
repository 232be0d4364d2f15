# Fig. 4: the network of one seed, undeformed (top row) and at lambda_1 = 1.1 in each group, in 3D
# and projected on the 1-2 and 1-3 planes, each fibre coloured by its stretch lambda_f.
# Input: f1, f2, f3 = fn-solve --fibres output of the three groups for that network; seed.
load 'figures/common.gp'
files = f1." ".f2." ".f3
names = groups
# The colour range: symmetric about 1, as wide as the largest departure in the three groups.
d = 0
do for [i = 1:3] {
  stats word(files, i) using (abs(column("stretch") - 1)) nooutput
  d = STATS_max > d ? STATS_max : d
}
set cbrange [1 - d:1 + d]
m = 0
do for [c in "xa ya za"] {
  do for [i = 1:3] {
    eval span(word(files, i), c)
    m = abs(LO) > m ? abs(LO) : abs(HI) > m ? abs(HI) : m
  }
}
m = 1.05 * m
set xrange [-m:m]; set yrange [-m:m]; set zrange [-m:m]
set view 65, 30, 1, 1
set xyplane 0
set view equal xyz
unset colorbox
set xtics 0.5; set ytics 0.5; set ztics 0.5
set size ratio -1
ref3 = '"Xa":"Ya":"Za":(column("Xb") - column("Xa")):(column("Yb") - column("Ya")):(column("Zb") - column("Za"))'
cur3 = '"xa":"ya":"za":(column("xb") - column("xa")):(column("yb") - column("ya")):(column("zb") - column("za")):"stretch"'
do for [t = 1:2] {
  eval terminal(t, 1350, 1750, 11)
  set multiplot layout 4,3 margins 0.05, 0.98, 0.07, 0.95 spacing 0.07, 0.06 title sprintf("Fig. 4. Network %s: undeformed (top) and at {/Symbol l}_1 = 1.1; colour = fibre stretch {/Symbol l}_f from %.3f (blue) through 1 (grey) to %.3f (red)", seed, 1 - d, 1 + d) font ",12"
  set title "undeformed, 3D"
  splot f1 using @ref3 with vectors nohead lc rgb "#808080"
  set title "undeformed, 1-2 plane"
  set xlabel "x_1"; set ylabel "x_2"
  plot f1 using "Xa":"Ya":(column("Xb") - column("Xa")):(column("Yb") - column("Ya")) with vectors nohead lc rgb "#808080"
  set title "undeformed, 1-3 plane"
  set ylabel "x_3"
  plot f1 using "Xa":"Za":(column("Xb") - column("Xa")):(column("Zb") - column("Za")) with vectors nohead lc rgb "#808080"
  do for [i = 1:3] {
    f = word(files, i)
    set xlabel ""; set ylabel ""
    set title word(names, i).", 3D"
    if (i == 3) { set colorbox horizontal user origin 0.35, 0.015 size 0.3, 0.01; set cblabel "{/Symbol l}_f" }
    splot f using @cur3 with vectors nohead lc palette
    unset colorbox
    set title word(names, i).", 1-2 plane"
    set xlabel "x_1"; set ylabel "x_2"
    plot f using "xa":"ya":(column("xb") - column("xa")):(column("yb") - column("ya")):"stretch" with vectors nohead lc palette
    set title word(names, i).", 1-3 plane"
    set ylabel "x_3"
    plot f using "xa":"za":(column("xb") - column("xa")):(column("zb") - column("za")):"stretch" with vectors nohead lc palette
  }
  unset multiplot
  unset output
}
