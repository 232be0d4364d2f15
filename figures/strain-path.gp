# The strain path: sigma_11^tot, sigma_11^col, sigma_11^nfm and Poisson's ratio against the applied
# strain lambda_1 - 1, per group, mean +- 95% CI over the networks, each step started from the
# previous equilibrium (make strain-path); below, between the steps, the tangent stiffness of
# sigma_11^tot and the incremental Poisson's ratio, at each interval's midpoint.
# Input: grid = fn-stats --grid G_Pa,lambda1 --columns poisson,sigma_tot_11_Pa,sigma_col_11_Pa,
# sigma_nfm_11_Pa,mean_fibre_stretch; inc = fn-stats --grid G_Pa,lambda_to of fn-report
# path-increments; groups, groups_G = the groups and their G (common.gp).
load 'figures/common.gp'
set xlabel "applied strain {/Symbol l}_1 - 1"
eval span(grid, "lambda1")
set xrange [0:1.1 * (HI - 1)]
set key top left
name(i) = word(groups, i + 1)
group_G(i) = real(word(groups_G, i + 1))
at(i, c) = column("G_Pa") == group_G(i) ? column(c) : NaN
array panels[6] = ["sigma_tot_11_Pa", "sigma_col_11_Pa", "sigma_nfm_11_Pa", "poisson", "tangent_tot_Pa", "poisson_incremental"]
array titles[6] = ["(a) total stress {/Symbol s}_{11}^{tot} [Pa]", "(b) network stress {/Symbol s}_{11}^{col} [Pa]", \
                   "(c) matrix stress {/Symbol s}_{11}^{nfm} [Pa]", "(d) RVE Poisson's ratio", \
                   "(e) tangent stiffness d{/Symbol s}_{11}^{tot} / d{/Symbol l}_1 between steps [Pa]", "(f) incremental Poisson's ratio between steps"]
# An interval's midpoint strain.
mid(i) = 0.5 * (at(i, "lambda_to") + at(i, "mean_lambda_from")) - 1
do for [t = 1:2] {
  eval terminal(t, 1400, 1400, 12)
  set multiplot layout 3,2 title "The experiment's four steps, solved quasi-statically (mean ± 95% CI over the networks)" font ",13"
  do for [p = 1:6] {
    set title titles[p]
    c = panels[p]
    if (p <= 4) {
      plot for [i = 0:words(groups) - 1] grid using (at(i, "lambda1") - 1):(at(i, "mean_".c)):(at(i, "ci95_half_".c)) with yerrorlines lw 2 pt 7 \
           lc rgb group_rgb(group_index(name(i))) title name(i)
    } else {
      plot for [i = 0:words(groups) - 1] inc using (mid(i)):(at(i, "mean_".c)):(at(i, "ci95_half_".c)) with yerrorlines lw 2 pt 7 \
           lc rgb group_rgb(group_index(name(i))) title name(i)
    }
  }
  unset multiplot
}
