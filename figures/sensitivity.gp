# make sensitivity: for each input scanned one at a time (E_f, B, prestretch p, seed density), the
# LoAg and HiAg matrix shares of sigma_11 (left axis, with the paper's values dashed) and the NoAg
# RVE Poisson's ratio (right axis, the paper's ~3 dotted); means over the networks.
# Inputs: e, b, p, d = fn-stats --grid PARAM,G_Pa --columns poisson,nfm_share,sigma_col_11_Pa (the
# scanned parameter is the first column); lo, hi, nu = the paper's shares [%] and NoAg Poisson's
# ratio; G_lo, G_hi = the LoAg and HiAg matrix moduli; params = the four parameters' column names.
load 'figures/common.gp'
set ytics nomirror
set y2tics
set ylabel "matrix share of {/Symbol s}_{11} [%]"
set y2label "NoAg Poisson's ratio"
set yrange [0:*]
set y2range [0:*]
set key below horizontal maxrows 2 font ",10"
# The grid's blocks are the values of G (fn-stats --grid G_Pa,PARAM): a group's rows are one
# block, one curve in the scanned parameter.
at(G, c) = column("G_Pa") == G ? column(c) : NaN
array files[4] = [e, b, p, d]
array labels[4] = ["(a) fibre modulus E_f [MPa]", "(b) fibre nonlinearity B", "(c) prestretch p", "(d) seed density [per RVE volume]"]
array scales[4] = [1e-6, 1, 1, 1]
do for [t = 1:2] {
  eval terminal(t, 1400, 1000, 12)
  set multiplot layout 2,2 title "Which single input reconciles the paper's shares (mean over the networks)" font ",13"
  do for [k = 1:4] {
    set xlabel labels[k]
    f = files[k]
    s = scales[k]
    x = word(params, k)
    plot f using (column(x) * s):(at(G_lo, "mean_nfm_share") * 100) with linespoints lw 2 pt 7 lc rgb group_rgb(1) title "LoAg share", \
         f using (column(x) * s):(at(G_hi, "mean_nfm_share") * 100) with linespoints lw 2 pt 7 lc rgb group_rgb(2) title "HiAg share", \
         f using (column(x) * s):(at(0, "mean_poisson")) axes x1y2 with linespoints lw 2 pt 5 lc rgb group_rgb(0) title "NoAg Poisson's ratio", \
         lo with lines dt 2 lc rgb group_rgb(1) title sprintf("paper %.1f %%", lo), \
         hi with lines dt 2 lc rgb group_rgb(2) title sprintf("paper %.1f %%", hi), \
         nu axes x1y2 with lines dt 3 lw 2 lc rgb "#7f7f7f" title sprintf("paper ~%g", nu)
  }
  unset multiplot
}
