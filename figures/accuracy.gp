# make accuracy: (a) work-precision of the solver tolerance: largest error against a tight
# reference (tol 5e-12) over the 15 group runs, against the median solve time; (b) network
# size: between-network SD and 95% CI half-width of Poisson's ratio and sigma_11^tot against the
# time per solve (NoAg, HiAg); (c) load steps: cost of 1, 2, 4, 8 steps (same answer).
# Inputs: tol, steps = fn-report accuracy tables; size = fn-stats --grid seed_density,G_Pa of
# fibres, poisson, sigma_tot_11_Pa, time_solve_s, iterations.
load 'figures/common.gp'
set logscale xy
set format y "10^{%T}"
set key opaque box
positive(c) = column(c) > 0 ? column(c) : NaN
solve_time(noag) = (column("G_Pa") == 0) == noag ? column("mean_time_solve_s") : NaN
rel(v) = column("ci95_half_".v) / column("mean_".v)
eval span(steps, "setting"); steps_lo = LO; steps_hi = HI
do for [t = 1:2] {
  eval terminal(t, 1500, 480, 11)
  set multiplot layout 1,3 title "Accuracy against run time (this machine)" font ",13"
  # The solve time hardly changes with the tolerance (Newton's last steps are quadratic), so the
  # work is shown as Newton iterations, each point labelled with its tolerance.
  unset logscale x
  set title "(a) solver tolerance: error vs work"
  set xlabel "median Newton iterations (labels: tolerance)"
  set ylabel "largest error over the 15 runs"
  set key top right
  set xrange [*:*]
  plot tol using "median_iterations":(positive("max_rel_err_sigma_tot11")) with points pt 7 ps 1.5 title "{/Symbol s}_{11}^{tot} (relative)", \
       tol using "median_iterations":(positive("max_abs_err_poisson")) with points pt 5 ps 1.2 title "{/Symbol n}_{RVE} (absolute)", \
       tol using "median_iterations":(positive("max_abs_err_mean_stretch")) with points pt 9 ps 1.2 title "mean {/Symbol l}_f (absolute)", \
       tol using "median_iterations":(positive("max_rel_err_sigma_tot11")):(strcol("setting")) with labels offset 3,0 font ",8" notitle
  set logscale x
  set title "(b) network size: spread between networks vs time per solve"
  set xlabel "mean solve time [s]"
  set ylabel "95% CI half-width / mean"
  set key top right
  plot size using (solve_time(1)):(rel("poisson")) with points pt 7 ps 1.3 title ("{/Symbol n}, ".g0), \
       size using (solve_time(1)):(rel("sigma_tot_11_Pa")) with points pt 5 ps 1.3 title ("{/Symbol s}_{11}, ".g0), \
       size using (solve_time(0)):(rel("poisson")) with points pt 6 ps 1.3 title ("{/Symbol n}, ".g2), \
       size using (solve_time(0)):(rel("sigma_tot_11_Pa")) with points pt 4 ps 1.3 title ("{/Symbol s}_{11}, ".g2), \
       size using (solve_time(1)):(rel("poisson")):(sprintf("%.0f", column("mean_fibres"))) with labels offset 0,1 font ",8" notitle
  unset logscale y
  set format y "%g"
  set logscale x 2
  set title "(c) load steps: total time of the 15 group solves"
  set xrange [0.8 * steps_lo:1.25 * steps_hi]
  set xlabel "load steps"
  set ylabel "total solve time [s]"
  set yrange [0:*]
  unset key
  plot steps using "setting":"total_time_s" with linespoints pt 7 lw 2
  unset multiplot
  unset output
}
