# make sensitivity: for each input scanned one at a time (E_f, B, prestretch p, seed density), the
# LoAg and HiAg matrix shares of sigma_11 (left axis, with the paper's values dashed) and the NoAg
# RVE Poisson's ratio (right axis, the paper's ~3 dotted); means over the networks.
# Inputs: e, b, p, d = fn-stats --grid PARAM,G_Pa --columns poisson,nfm_share,sigma_col_11_Pa;
# lo, hi, nu = the paper's shares [%] and NoAg Poisson's ratio.
load 'figures/common.gp'
# The rows of one group, in the scan's order, as one connected curve (the grid file breaks its
# blocks at every scanned value).
rows(f, G) = sprintf("< awk '!/^#/ && NF && $2 == %d' '%s'", G, f)
set ytics nomirror
set y2tics
set ylabel "matrix share of {/Symbol s}_{11} [%]"
set y2label "NoAg Poisson's ratio"
set yrange [0:*]
set y2range [0:*]
set key below horizontal maxrows 2 font ",10"
do for [t = 1:2] {
  if (t == 1) { set terminal pngcairo size 1400,1000 font "Sans,12" } else { set terminal svg size 1400,1000 font "Sans,12" dynamic }
  set output out.(t == 1 ? '.png' : '.svg')
  set multiplot layout 2,2 title "Which single input reconciles the paper's shares (mean over the networks)" font ",13"
  array files[4] = [e, b, p, d]
  array labels[4] = ["(a) fibre modulus E_f [MPa]", "(b) fibre nonlinearity B", "(c) prestretch p", "(d) seed density [per RVE volume]"]
  array scales[4] = [1e-6, 1, 1, 1]
  do for [k = 1:4] {
    set xlabel labels[k]
    f = files[k]
    s = scales[k]
    plot rows(f, 110) using ($1 * s):($7 * 100) with linespoints lw 2 pt 7 lc rgb sprintf("#%06x", group_colour(1)) title "LoAg share", \
         rows(f, 720) using ($1 * s):($7 * 100) with linespoints lw 2 pt 7 lc rgb sprintf("#%06x", group_colour(2)) title "HiAg share", \
         rows(f, 0) using ($1 * s):4 axes x1y2 with linespoints lw 2 pt 5 lc rgb sprintf("#%06x", group_colour(0)) title "NoAg Poisson's ratio", \
         lo with lines dt 2 lc rgb sprintf("#%06x", group_colour(1)) title sprintf("paper %.1f %%", lo), \
         hi with lines dt 2 lc rgb sprintf("#%06x", group_colour(2)) title sprintf("paper %.1f %%", hi), \
         nu axes x1y2 with lines dt 3 lw 2 lc rgb "#7f7f7f" title "paper ~3"
  }
  unset multiplot
}
