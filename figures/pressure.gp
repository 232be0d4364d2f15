# Fig. 8's mechanism, measured: the matrix's mean stress p = -tr(sigma^nfm) / 3 (p > 0: the matrix is
# pressurised) and the network's mean lateral stress (sigma^col_22 + sigma^col_33) / 2, which the
# matrix's lateral stress balances on the free faces, over the matrix parameters (G, nu_m), mean
# over the networks; full range (left) and G <= zoom (right). Solid: the zero contour of the map;
# dashed: sigma_11^nfm = 0, Fig. 6a's contour.
# Input: grid = fn-stats --grid G_Pa,nu_m output with mean_pressure_nfm_Pa,
# mean_sigma_col_lateral_Pa and mean_sigma_nfm_11_Pa.
load 'figures/common.gp'
eval span(grid, "G_Pa"); G0 = LO; G1 = HI
eval span(grid, "nu_m"); nu0 = LO; nu1 = HI
set view map
set pm3d map interpolate 4,4
set xlabel "G [Pa]"
set ylabel "{/Symbol n}_m"
set yrange [nu0:nu1]
set key bottom right opaque box
set contour base
set cntrparam levels discrete 0
set cntrlabel onecolor
# Both maps span a few Pa to hundreds, of either sign: a symmetric-log colour scale, asinh(x / s0);
# white is zero.
s0 = 0.05
set palette defined (-1 "#2c7bb6", 0 "#ffffff", 1 "#d7191c")
set cblabel "Pa (asinh scale)"
set cbtics ("-100" -asinh(100 / s0), "-10" -asinh(10 / s0), "-1" -asinh(1 / s0), "-0.1" -asinh(0.1 / s0), \
            "0" 0, "0.1" asinh(0.1 / s0), "1" asinh(1 / s0), "10" asinh(10 / s0), "100" asinh(100 / s0))
array names[2] = ["matrix pressure p = -tr {/Symbol s}^{nfm} / 3", "network lateral stress ({/Symbol s}_{22}^{col} + {/Symbol s}_{33}^{col}) / 2"]
array columns[2] = ["mean_pressure_nfm_Pa", "mean_sigma_col_lateral_Pa"]
do for [t = 1:2] {
  eval terminal(t, 1300, 1000, 11)
  set multiplot layout 2,2 title "The matrix's pressure and the network's lateral stress [Pa] (mean over the networks); solid: zero; dashed: {/Symbol s}_{11}^{nfm} = 0" font ",12"
  do for [k = 1:2] {
    c = columns[k]
    stats [*:*][*:*] grid using (abs(column(c))) nooutput
    m = asinh(STATS_max / s0)
    set cbrange [-m:m]
    do for [z = 0:1] {
      set xrange [G0:zoom_hi(z)]
      set title sprintf("(%s) %s, %s", k == 1 ? "a" : "b", names[k], zoom_title(z))
      splot grid using "G_Pa":"nu_m":(asinh(column(c) / s0)) with pm3d nocontours, \
            grid using "G_Pa":"nu_m":c nosurface with lines lw 2 lc rgb "black" title "zero", \
            grid using "G_Pa":"nu_m":"mean_sigma_nfm_11_Pa" nosurface with lines dt 2 lw 2 lc rgb "#555555" title "{/Symbol s}_{11}^{nfm} = 0"
    }
  }
  unset multiplot
  unset output
}
