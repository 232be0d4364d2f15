# make sensitivity: for each input scanned one at a time (G* = G s^2 / (E_f A), scanned by E_f; B;
# prestretch p; seed density), the LoAg and HiAg matrix shares of sigma_11 (left axis, with the
# paper's values dashed) and the NoAg RVE Poisson's ratio (right axis, the paper's ~3 dotted; not
# in panel (a): G = 0 whatever G*); means over the networks.
# Inputs: e, b, p, d = fn-stats --grid G_Pa,PARAM --columns poisson,nfm_share,...; lo, hi, nu = the
# paper's shares [%] and NoAg Poisson's ratio; E_ref = the E_f as read (G* / G* as read = E_ref /
# E_f); G_lo, G_hi = the LoAg and HiAg matrix moduli; params = the four parameters' column names.
load 'figures/common.gp'
set ytics nomirror
set y2tics
set ylabel "matrix share of {/Symbol s}_{11} [%]"
set y2label (g0." Poisson's ratio")
set yrange [0:*]
set y2range [0:*]
set key below horizontal maxrows 2 font ",10"
# The grid's blocks are the values of G (fn-stats --grid G_Pa,PARAM): a group's rows are one
# block, one curve in the scanned parameter.
at(G, c) = column("G_Pa") == G ? column(c) : NaN
array files[4] = [e, b, p, d]
array labels[4] = ["(a) matrix-to-network stiffness G* / G* as read (by E_f)", "(b) fibre nonlinearity B", "(c) prestretch p", "(d) seed density [per RVE volume]"]
# x of each panel: G* / G* as read = E_ref / E_f in (a), the scanned value elsewhere
xof(panel, name) = panel == 1 ? E_ref / column(name) : column(name)
do for [t = 1:2] {
  eval terminal(t, 1400, 1000, 12)
  set multiplot layout 2,2 title "What each input does to the matrix's shares (mean over the networks)" font ",13"
  do for [k = 1:4] {
    set xlabel labels[k]
    f = files[k]
    xname = word(params, k)
    plot f using (xof(k, xname)):(at(G_lo, "mean_nfm_share") * 100) with linespoints lw 2 pt 7 lc rgb group_rgb(1) title (g1." share"), \
         f using (xof(k, xname)):(at(G_hi, "mean_nfm_share") * 100) with linespoints lw 2 pt 7 lc rgb group_rgb(2) title (g2." share"), \
         f using (xof(k, xname)):(k == 1 ? NaN : at(0, "mean_poisson")) axes x1y2 with linespoints lw 2 pt 5 lc rgb group_rgb(0) title (g0." Poisson's ratio"), \
         lo with lines dt 2 lc rgb group_rgb(1) title sprintf("paper %.1f %%", lo), \
         hi with lines dt 2 lc rgb group_rgb(2) title sprintf("paper %.1f %%", hi), \
         nu axes x1y2 with lines dt 3 lw 2 lc rgb "#7f7f7f" title sprintf("paper ~%g", nu)
  }
  unset multiplot
}
