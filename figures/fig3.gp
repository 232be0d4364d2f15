# Fig. 3: (a) RVE Poisson's ratio and (b) sigma_11^tot per group, mean +- 95% CI (n networks);
# (c) the share of sigma_11 carried by collagen and by the matrix.
# Input: stats = fn-stats output for the groups (block describe).
load 'figures/common.gp'
@group_xtics
set xtics nomirror
set xrange [-0.6:words(groups) - 0.4]
set boxwidth 0.6
# (macros, expanded where the loop below is read)
g = 'group_index(strcol("group"))'
share = 'where("variable", "nfm_share", "mean") * 100'
do for [t = 1:2] {
  eval terminal(t, 1500, 500, 12)
  set multiplot layout 1,3 title "Fig. 3 (model). Experimental values: not in the paper's text, so not shown." font ",13"
  set title "(a) RVE Poisson's ratio"
  set ylabel "{/Symbol n}_{RVE}"
  set yrange [0:*]
  plot stats index "block describe" using (@g):(where("variable", "poisson", "mean")):(where("variable", "poisson", "ci95_half")):(group_colour(@g)) \
       with boxerrorbars lc rgb variable
  set title "(b) total stress {/Symbol s}_{11}^{tot}"
  set ylabel "{/Symbol s}_{11} [Pa]"
  plot stats index "block describe" using (@g):(where("variable", "sigma_tot_11_Pa", "mean")):(where("variable", "sigma_tot_11_Pa", "ci95_half")):(group_colour(@g)) \
       with boxerrorbars lc rgb variable
  set title "(c) share of {/Symbol s}_{11}^{tot}"
  set ylabel "share [%]"
  # (the key above the bars' 100 %, not over them)
  set yrange [0:122]
  set ytics 0, 20, 100
  set key top center horizontal opaque box samplen 1.5 width -1
  plot stats index "block describe" using (@g):(strcol("variable") eq "nfm_share" ? 100 : NaN) with boxes lc rgb "#c8a064" title "collagen (COL)", \
       '' index "block describe" using (@g):(@share):(where("variable", "nfm_share", "ci95_half") * 100) with boxerrorbars lc rgb "#3c8c3c" title "matrix (NFM)", \
       '' index "block describe" using (@g):(@share + 6):(sprintf("%.1f%%", @share)) with labels
  unset key
  unset multiplot
  unset output
}
