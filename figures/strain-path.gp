# The strain path: sigma_11^tot, sigma_11^col, sigma_11^nfm and Poisson's ratio against the applied
# strain lambda_1 - 1, per group, mean +- 95% CI over the networks, each step started from the
# previous equilibrium (make strain-path).
# Input: grid = fn-stats --grid G_Pa,lambda1 --columns poisson,sigma_tot_11_Pa,sigma_col_11_Pa,
# sigma_nfm_11_Pa,mean_fibre_stretch (columns: G lambda1 n, then mean sd ci95_half of each).
load 'figures/common.gp'
set xlabel "applied strain {/Symbol l}_1 - 1"
set xrange [0:0.11]
set xtics 0.025
set key top left
group_G(i) = i == 0 ? 0 : i == 1 ? 110 : 720
name(i) = i == 0 ? "NoAg" : i == 1 ? "LoAg" : "HiAg"
at(i, col) = column(1) == group_G(i) ? column(col) : NaN
do for [t = 1:2] {
  if (t == 1) { set terminal pngcairo size 1400,1000 font "Sans,12" } else { set terminal svg size 1400,1000 font "Sans,12" dynamic }
  set output out.(t == 1 ? '.png' : '.svg')
  set multiplot layout 2,2 title "The experiment's four steps, solved quasi-statically (mean ± 95% CI over the networks)" font ",13"
  array panels[4] = [7, 10, 13, 4]
  array titles[4] = ["(a) total stress {/Symbol s}_{11}^{tot} [Pa]", "(b) network stress {/Symbol s}_{11}^{col} [Pa]", \
                     "(c) matrix stress {/Symbol s}_{11}^{nfm} [Pa]", "(d) RVE Poisson's ratio"]
  do for [p = 1:4] {
    set title titles[p]
    c = panels[p]
    plot for [i = 0:2] grid using (at(i, 2) - 1):(at(i, c)):(at(i, c + 2)) with yerrorlines lw 2 pt 7 \
         lc rgb sprintf("#%06x", group_colour(i)) title name(i)
  }
  unset multiplot
}
