# make accuracy: (a) work-precision of the solver tolerance: largest error against a tight
# reference (tol 5e-12) over the 15 group runs, against the median solve time; (b) network
# size: between-network SD and 95% CI half-width of Poisson's ratio and sigma_11^tot against the
# time per solve (NoAg, HiAg); (c) load steps: cost of 1, 2, 4, 8 steps (same answer).
# Inputs: tol, steps = pipeline/accuracy-table.sh outputs (columns: setting runs err_sigma
# err_nu err_stretch median_it median_steps median_time total_time); size = fn-stats --grid
# seed_density,G_Pa (columns: 1 density 2 G 3 n, then mean/sd/ci of fibres 4, poisson 7,
# sigma_tot_11 10, time 13, iterations 16).
load 'figures/common.gp'
set logscale xy
set format y "10^{%T}"
set key opaque box
do for [t = 1:2] {
  if (t == 1) { set terminal pngcairo size 1500,480 font "Sans,11" } else { set terminal svg size 1500,480 font "Sans,11" dynamic }
  set output out.(t == 1 ? '.png' : '.svg')
  set multiplot layout 1,3 title "Accuracy against run time (this machine)" font ",13"
  # The solve time hardly changes with the tolerance (Newton's last steps are quadratic), so the
  # work is shown as Newton iterations, each point labelled with its tolerance.
  unset logscale x
  set title "(a) solver tolerance: error vs work"
  set xlabel "median Newton iterations (labels: tolerance)"
  set ylabel "largest error over the 15 runs"
  set key top right
  set xrange [*:*]
  plot tol using 6:($3 > 0 ? $3 : NaN) with points pt 7 ps 1.5 title "{/Symbol s}_{11}^{tot} (relative)", \
       tol using 6:($4 > 0 ? $4 : NaN) with points pt 5 ps 1.2 title "{/Symbol n}_{RVE} (absolute)", \
       tol using 6:($5 > 0 ? $5 : NaN) with points pt 9 ps 1.2 title "mean {/Symbol l}_f (absolute)", \
       tol using 6:($3 > 0 ? $3 : NaN):1 with labels offset 3,0 font ",8" notitle
  set logscale x
  set title "(b) network size: spread between networks vs time per solve"
  set xlabel "mean solve time [s]"
  set ylabel "95% CI half-width / mean"
  set key top right
  plot size using ($2 == 0 ? $13 : NaN):($9 / $7) with points pt 7 ps 1.3 title "{/Symbol n}, NoAg", \
       size using ($2 == 0 ? $13 : NaN):($12 / $10) with points pt 5 ps 1.3 title "{/Symbol s}_{11}, NoAg", \
       size using ($2 > 0 ? $13 : NaN):($9 / $7) with points pt 6 ps 1.3 title "{/Symbol n}, HiAg", \
       size using ($2 > 0 ? $13 : NaN):($12 / $10) with points pt 4 ps 1.3 title "{/Symbol s}_{11}, HiAg", \
       size using ($2 == 0 ? $13 : NaN):($9 / $7):(sprintf("%.0f", $4)) with labels offset 0,1 font ",8" notitle
  unset logscale y
  set format y "%g"
  set logscale x 2
  set title "(c) load steps: total time of the 15 group solves"
  set xrange [0.8:5]
  set xlabel "load steps"
  set ylabel "total solve time [s]"
  set yrange [0:*]
  unset key
  plot steps using 1:9 with linespoints pt 7 lw 2
  unset multiplot
  unset output
}
