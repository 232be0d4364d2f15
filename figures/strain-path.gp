# The strain path: sigma_11^tot, sigma_11^col, sigma_11^nfm and Poisson's ratio against the applied
# strain lambda_1 - 1, per group, mean +- 95% CI over the networks, each step started from the
# previous equilibrium (make strain-path).
# Input: grid = fn-stats --grid G_Pa,lambda1 --columns poisson,sigma_tot_11_Pa,sigma_col_11_Pa,
# sigma_nfm_11_Pa,mean_fibre_stretch; groups = "NAME=G ..." (data/groups.txt).
load 'figures/common.gp'
set xlabel "applied strain {/Symbol l}_1 - 1"
eval span(grid, "lambda1")
set xrange [0:1.1 * (HI - 1)]
set key top left
name(i) = (w = word(groups, i + 1), w[1:strstrt(w, "=") - 1])
group_G(i) = (w = word(groups, i + 1), real(w[strstrt(w, "=") + 1:]))
at(i, c) = column("G_Pa") == group_G(i) ? column(c) : NaN
array panels[4] = ["sigma_tot_11_Pa", "sigma_col_11_Pa", "sigma_nfm_11_Pa", "poisson"]
array titles[4] = ["(a) total stress {/Symbol s}_{11}^{tot} [Pa]", "(b) network stress {/Symbol s}_{11}^{col} [Pa]", \
                   "(c) matrix stress {/Symbol s}_{11}^{nfm} [Pa]", "(d) RVE Poisson's ratio"]
do for [t = 1:2] {
  eval terminal(t, 1400, 1000, 12)
  set multiplot layout 2,2 title "The experiment's four steps, solved quasi-statically (mean ± 95% CI over the networks)" font ",13"
  do for [p = 1:4] {
    set title titles[p]
    c = panels[p]
    plot for [i = 0:words(groups) - 1] grid using (at(i, "lambda1") - 1):(at(i, "mean_".c)):(at(i, "ci95_half_".c)) with yerrorlines lw 2 pt 7 \
         lc rgb group_rgb(group_index(name(i))) title name(i)
  }
  unset multiplot
}
