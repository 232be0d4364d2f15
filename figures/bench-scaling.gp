# make bench: time and peak memory per solve against fibres per RVE, log-log, with the fitted
# power law for NoAg and HiAg. Input: scaling = pipeline/bench.sh's table (fibres time_s peak_MiB group).
load 'figures/common.gp'
set logscale xy
set key top left opaque box
set fit quiet logfile "/dev/null"
f0(x) = a0 + b0 * x
f2(x) = a2 + b2 * x
fit f0(x) scaling using (log(column("fibres"))):(strcol("group") eq g0 ? log(column("time_s")) : NaN) via a0, b0
fit f2(x) scaling using (log(column("fibres"))):(strcol("group") eq g2 ? log(column("time_s")) : NaN) via a2, b2
do for [t = 1:2] {
  eval terminal(t, 1200, 480, 11)
  set multiplot layout 1,2 title "Scaling of one solve (this machine)" font ",13"
  set title "(a) wall time"
  set xlabel "fibres per RVE"
  set ylabel "time per solve [s]"
  plot scaling using "fibres":(where("group", g0, "time_s")) with points pt 7 ps 1.5 lc rgb group_rgb(0) title g0, \
       exp(a0) * x ** b0 with lines lc rgb group_rgb(0) title sprintf((g0." fit: n^{%.2f}"), b0), \
       scaling using "fibres":(where("group", g2, "time_s")) with points pt 5 ps 1.5 lc rgb group_rgb(2) title g2, \
       exp(a2) * x ** b2 with lines lc rgb group_rgb(2) title sprintf((g2." fit: n^{%.2f}"), b2)
  set title "(b) peak memory"
  set ylabel "peak resident memory [MiB]"
  plot scaling using "fibres":(where("group", g0, "peak_MiB")) with linespoints pt 7 ps 1.5 lc rgb group_rgb(0) title g0, \
       scaling using "fibres":(where("group", g2, "peak_MiB")) with linespoints pt 5 ps 1.5 lc rgb group_rgb(2) title g2
  unset multiplot
  unset output
}
