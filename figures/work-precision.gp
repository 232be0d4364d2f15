# make bench: work-precision on measured seconds. For each solver tolerance, the largest error
# over the paper's group runs (sigma_11^tot relative, Poisson's ratio absolute) against the
# solves at tol 5e-12, and the median solve time (the runs' median, median over the bench's
# repetitions, bars from the smallest to the largest repetition): cold starts (the 15 runs, as
# the paper's tables) and warm starts (LoAg, HiAg from the nu_m = 0.05 neighbour's equilibrium).
# Input: wp = fn-report work-precision (OUT/bench/work-precision.txt).
load 'figures/common.gp'
set logscale xy
set format y "10^{%T}"
set key top right opaque box font ",10"
eval span(wp, "min_time_s"); t_lo = 1e3 * LO
eval span(wp, "max_time_s"); t_hi = 1e3 * HI
set xrange [0.8 * t_lo:2.5 * t_hi]
set xtics (1, 2, 3, 5, 7, 10, 15, 20, 30, 50, 70, 100, 200, 500)
positive(c) = column(c) > 0 ? column(c) : NaN
only(m, c) = strcol("method") eq m ? positive(c) : NaN
ms(c) = 1e3 * column(c)
do for [t = 1:2] {
  eval terminal(t, 900, 600, 12)
  set title "Work-precision of the solver on the paper's networks (this machine)" font ",13"
  set xlabel "median solve time per run [ms] (bars: smallest to largest repetition)"
  set ylabel "largest error over the runs"
  plot wp using (ms("median_time_s")):(only("cold", "max_rel_err_sigma_tot11")):(ms("min_time_s")):(ms("max_time_s")) with xerrorbars pt 7 ps 1.3 lc rgb "#1f4e9c" title "cold, {/Symbol s}_{11}^{tot} (relative)", \
       wp using (ms("median_time_s")):(only("cold", "max_abs_err_poisson")):(ms("min_time_s")):(ms("max_time_s")) with xerrorbars pt 5 ps 1.1 lc rgb "#4c9ed9" title "cold, {/Symbol n}_{RVE} (absolute)", \
       wp using (ms("median_time_s")):(only("warm", "max_rel_err_sigma_tot11")):(ms("min_time_s")):(ms("max_time_s")) with xerrorbars pt 6 ps 1.3 lc rgb "#d01010" title "warm, {/Symbol s}_{11}^{tot} (relative)", \
       wp using (ms("median_time_s")):(only("warm", "max_abs_err_poisson")):(ms("min_time_s")):(ms("max_time_s")) with xerrorbars pt 4 ps 1.1 lc rgb "#e07070" title "warm, {/Symbol n}_{RVE} (absolute)", \
       wp using (ms("median_time_s")):(only("cold", "max_rel_err_sigma_tot11")):(strcol("tolerance")) with labels offset 0,1 font ",8" notitle, \
       wp using (ms("median_time_s")):(only("warm", "max_rel_err_sigma_tot11")):(strcol("tolerance")) with labels offset 0,-1 font ",8" tc rgb "#d01010" notitle
  unset output
}
