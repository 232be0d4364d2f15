# The network against the affine motion (doc/model.md 6): (a) the fibre-stretch distribution of
# each group (all fibres of its n networks; solid) and the distribution the affine motion at the
# same RVE stretches would give (dashed); over the matrix parameters (G, nu_m), mean over the
# networks, G on a log scale: (b) the turn towards the load, Omega_11 after the load less before it
# (Omega weighted by rest length both times, so that it changes only as the fibres turn), and
# (c) the non-affinity, the mean distance of the interior nodes from their affine positions in
# mean rest lengths.
# Input: fibs1, fibs2, fibs3 = lists of per-fibre files (fn-solve --fibres: stretch,
# affine_stretch) of the three groups, in order of G (groups); grid = fn-stats --grid G_Pa,nu_m
# output with mean_omega_deformed_11, mean_omega_reference_11 and mean_non_affinity.
load 'figures/common.gp'
# (a) histograms in bins of w, counted here; h[] holds the network's (s = 1) and the affine (s = 2)
# counts of each group i in bin j at ((s - 1) * 3 + i - 1) * nb + j.
w = 0.005
array col[2] = ["stretch", "affine_stretch"]
array n[3]
lo = 1; hi = 1
do for [i = 1:3] {
  n[i] = 0
  eval "list = fibs".i
  do for [f in list] {
    do for [s = 1:2] {
      stats f using (column(col[s])) nooutput
      lo = STATS_min < lo ? STATS_min : lo
      hi = STATS_max > hi ? STATS_max : hi
    }
    n[i] = n[i] + STATS_records
  }
}
b0 = floor(lo / w)
nb = floor(hi / w) - b0 + 1
array h[6 * nb]
do for [k = 1:6 * nb] { h[k] = 0 }
do for [i = 1:3] {
  eval "list = fibs".i
  do for [f in list] {
    do for [s = 1:2] {
      stats f using (k = ((s - 1) * 3 + i - 1) * nb + floor(column(col[s]) / w) - b0 + 1, h[k] = h[k] + 1) nooutput
    }
  }
}
centre(j) = (b0 + j - 0.5) * w
eval span(grid, "G_Pa"); G0 = LO; G1 = HI
eval span(grid, "nu_m"); nu0 = LO; nu1 = HI
do for [t = 1:2] {
  eval terminal(t, 1600, 500, 11)
  set multiplot layout 1,3 title "The network against the affine motion, and its reorientation" font ",13"
  set title "(a) fibre stretch: network (solid), affine (dashed)"
  set xlabel "fibre stretch {/Symbol l}_f"
  set ylabel "fraction of fibres per bin"
  set key top left
  set xrange [lo - w:hi + w]
  set yrange [0:*]
  plot for [i = 1:3] [j = 1:nb:1] '+' using (centre(j)):(h[(i - 1) * nb + j] / (1.0 * n[i])) with lines lw 2 lc rgb group_rgb(i - 1) \
         title word(groups, i), \
       for [i = 1:3] [j = 1:nb:1] '+' using (centre(j)):(h[(3 + i - 1) * nb + j] / (1.0 * n[i])) with lines dt 2 lw 2 lc rgb group_rgb(i - 1) \
         title word(groups, i)." affine"
  unset key
  set view map
  set pm3d map interpolate 4,4
  set palette defined (0 "#ffffff", 1 "#1f4e9c")
  set xlabel "G [Pa] (log scale)"
  set ylabel "{/Symbol n}_m"
  set logscale x
  set xrange [G0:G1]
  set yrange [nu0:nu1]
  set title "(b) turn towards the load: {/Symbol W}_{11} after - before"
  splot grid using "G_Pa":"nu_m":(column("mean_omega_deformed_11") - column("mean_omega_reference_11")) with pm3d
  set title "(c) non-affinity: mean |x - F X| of interior nodes / mean l_0"
  splot grid using "G_Pa":"nu_m":"mean_non_affinity" with pm3d
  unset view; unset pm3d; unset logscale x
  set palette defined (0 "#1f3fbf", 0.5 "#b0b0b0", 1 "#d01010")
  unset multiplot
  unset output
}
