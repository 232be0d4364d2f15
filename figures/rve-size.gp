# make rve-size: (a) the RVE Poisson's ratio of the three groups against the fibre count (mean ±
# 95% CI over the networks; log scale), with the NoAg fits a + b n^(-1/3) (limit, dashed) and
# a + b ln n (drift, solid); (b) the matrix's share of sigma_11 in LoAg and HiAg against the fibre
# count, with the paper's values; (c) the calibration redone at larger sizes: the NoAg Poisson's
# ratio against the prestretch, a curve per size, with the target ~3; (d) the matrix shares along
# the same prestretches.
# Inputs: grid = fn-stats --grid seed_density,G_Pa (fibres, poisson, nfm_share, ...); fits =
# fn-report size-fit (block curves); cal = fn-stats --grid G_Pa,seed_density,prestretch and
# densities = its seed densities (a word list); G_lo,
# G_hi = the LoAg and HiAg moduli; nu = the target Poisson's ratio; paper_fibres = the paper's
# fibre count; lo, hi = the paper's shares [%]; bc = the boundary ("affine boundary" or "periodic RVE").
load 'figures/common.gp'
at(G, c) = column("G_Pa") == G ? column(c) : NaN
curve(g, v, m) = strcol("group") eq g && strcol("variable") eq v && strcol("model") eq m ? column("value") : NaN
cal_at(G, d, c) = column("G_Pa") == G && column("seed_density") == d ? column(c) : NaN
eval span(grid, "mean_fibres"); f_lo = LO; f_hi = HI
eval span(cal, "prestretch"); p_lo = LO; p_hi = HI
eval span(cal, "mean_nfm_share"); share_hi = 100 * HI
array shade[4] = ["#b0b0b0", "#6f9fd8", "#1f4e9c", "#000000"]
do for [t = 1:2] {
  eval terminal(t, 1400, 1000, 12)
  set multiplot layout 2,2 title ("Is about 700 fibres enough? The groups against the RVE size, and the calibration redone at larger sizes (".bc.")") font ",13"
  set logscale x
  set xrange [0.7 * f_lo:1.4 * f_hi]
  set xlabel "fibres per network"
  set key right center font ",10"
  set title "(a) RVE Poisson's ratio"
  set ylabel "Poisson's ratio (mean ± 95% CI)"
  set yrange [0:*]
  set arrow 1 from paper_fibres, graph 0 to paper_fibres, graph 1 nohead dt 3 lc rgb "#7f7f7f"
  plot grid using (at(0, "mean_fibres")):(at(0, "mean_poisson")):(at(0, "ci95_half_poisson")) with yerrorbars pt 7 lc rgb group_rgb(0) title g0, \
       grid using (at(G_lo, "mean_fibres")):(at(G_lo, "mean_poisson")):(at(G_lo, "ci95_half_poisson")) with yerrorbars pt 7 lc rgb group_rgb(1) title g1, \
       grid using (at(G_hi, "mean_fibres")):(at(G_hi, "mean_poisson")):(at(G_hi, "ci95_half_poisson")) with yerrorbars pt 7 lc rgb group_rgb(2) title g2, \
       fits index "block curves" using "fibres":(curve(g0, "poisson", "limit")) with lines dt 2 lw 2 lc rgb group_rgb(0) title (g0.": a + b n^{-1/3}"), \
       fits index "block curves" using "fibres":(curve(g0, "poisson", "log")) with lines lw 2 lc rgb group_rgb(0) title (g0.": a + b ln n"), \
       nu with lines dt 3 lw 2 lc rgb "#7f7f7f" title sprintf((g0." target ~%g"), nu)
  set title "(b) the matrix's share of {/Symbol s}_{11}"
  set ylabel "share [%] (mean ± 95% CI)"
  plot grid using (at(G_lo, "mean_fibres")):(100 * at(G_lo, "mean_nfm_share")):(100 * at(G_lo, "ci95_half_nfm_share")) with yerrorbars pt 7 lc rgb group_rgb(1) title g1, \
       grid using (at(G_hi, "mean_fibres")):(100 * at(G_hi, "mean_nfm_share")):(100 * at(G_hi, "ci95_half_nfm_share")) with yerrorbars pt 7 lc rgb group_rgb(2) title g2, \
       lo with lines dt 2 lc rgb group_rgb(1) title sprintf("paper %.1f %%", lo), \
       hi with lines dt 2 lc rgb group_rgb(2) title sprintf("paper %.1f %%", hi)
  unset arrow 1
  unset logscale x
  set xrange [p_lo - 0.05 * (p_hi - p_lo):p_hi + 0.05 * (p_hi - p_lo)]
  set xlabel "prestretch p"
  set title ("(c) the calibration at other sizes: ".g0." Poisson's ratio")
  set ylabel (g0." Poisson's ratio (mean ± 95% CI)")
  plot for [k = 1:words(densities)] cal using "prestretch":(cal_at(0, word(densities, k) + 0, "mean_poisson")):(cal_at(0, word(densities, k) + 0, "ci95_half_poisson")) \
         with yerrorlines pt 7 lw 2 lc rgb shade[(k - 1) % 4 + 1] title sprintf("seed density %s", word(densities, k)), \
       nu with lines dt 3 lw 2 lc rgb "#7f7f7f" title sprintf("target ~%g", nu)
  set title "(d) the calibration at other sizes: the matrix's share of {/Symbol s}_{11}"
  set ylabel "share [%] (mean)"
  set key top right
  set yrange [0:1.4 * share_hi]
  plot for [k = 1:words(densities)] cal using "prestretch":(100 * cal_at(G_lo, word(densities, k) + 0, "mean_nfm_share")) \
         with linespoints pt 7 lw 2 dt 2 lc rgb shade[(k - 1) % 4 + 1] title sprintf((g1.", density %s"), word(densities, k)), \
       for [k = 1:words(densities)] cal using "prestretch":(100 * cal_at(G_hi, word(densities, k) + 0, "mean_nfm_share")) \
         with linespoints pt 5 lw 2 lc rgb shade[(k - 1) % 4 + 1] title sprintf((g2.", density %s"), word(densities, k)), \
       lo with lines dt 3 lc rgb group_rgb(1) title sprintf("paper %.1f %%", lo), \
       hi with lines dt 3 lc rgb group_rgb(2) title sprintf("paper %.1f %%", hi)
  unset multiplot
}
