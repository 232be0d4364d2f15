# make bench: time and peak memory per solve against fibres per RVE, log-log, with the fitted
# power law for NoAg and HiAg. Input: scaling = lines "fibres time_s peak_MiB group".
load 'figures/common.gp'
set logscale xy
set key top left opaque box
set fit quiet logfile "/dev/null"
f0(x) = a0 + b0 * x
f2(x) = a2 + b2 * x
fit f0(x) scaling using (log($1)):(strcol(4) eq "NoAg" ? log($2) : NaN) via a0, b0
fit f2(x) scaling using (log($1)):(strcol(4) eq "HiAg" ? log($2) : NaN) via a2, b2
do for [t = 1:2] {
  if (t == 1) { set terminal pngcairo size 1200,480 font "Sans,11" } else { set terminal svg size 1200,480 font "Sans,11" dynamic }
  set output out.(t == 1 ? '.png' : '.svg')
  set multiplot layout 1,2 title "Scaling of one solve (this machine)" font ",13"
  set title "(a) wall time"
  set xlabel "fibres per RVE"
  set ylabel "time per solve [s]"
  plot scaling using 1:(strcol(4) eq "NoAg" ? $2 : NaN) with points pt 7 ps 1.5 lc rgb "#7f7f7f" title "NoAg", \
       exp(a0) * x ** b0 with lines lc rgb "#7f7f7f" title sprintf("NoAg fit: n^{%.2f}", b0), \
       scaling using 1:(strcol(4) eq "HiAg" ? $2 : NaN) with points pt 5 ps 1.5 lc rgb "#1f4e9c" title "HiAg", \
       exp(a2) * x ** b2 with lines lc rgb "#1f4e9c" title sprintf("HiAg fit: n^{%.2f}", b2)
  set title "(b) peak memory"
  set ylabel "peak resident memory [MiB]"
  plot scaling using 1:(strcol(4) eq "NoAg" ? $3 : NaN) with linespoints pt 7 ps 1.5 lc rgb "#7f7f7f" title "NoAg", \
       scaling using 1:(strcol(4) eq "HiAg" ? $3 : NaN) with linespoints pt 5 ps 1.5 lc rgb "#1f4e9c" title "HiAg"
  unset multiplot
  unset output
}
