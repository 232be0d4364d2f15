# Fig. 6: sigma_11^nfm, sigma_11^col and sigma_11^tot (mean over the networks) over the matrix
# parameters (G, nu_m): full range (left) and the low-G zoom G <= zoom (right); the
# sigma^nfm = 0 contour dashed.
# Input: grid = fn-stats --grid G_Pa,nu_m output (mean_<column> of each SWEEP_COLUMNS column);
# stress = 'sigma_' (per current volume, Cauchy: the figure the study shows) or 'sigmaV0_' (the
# same force sums per reference volume: the other reading of Eq. 2, doc/model.md 6).
load 'figures/common.gp'
if (!exists("stress")) stress = "sigma_"
reading = stress eq "sigma_" ? "per current volume (Cauchy)" : "per reference volume (J {/Symbol s})"
eval span(grid, "G_Pa"); G0 = LO; G1 = HI
eval span(grid, "nu_m"); nu0 = LO; nu1 = HI
set view map
set pm3d map interpolate 4,4
set palette defined (0 "#2c7bb6", 0.5 "#ffffbf", 1 "#d7191c")
s0 = 0.05
stats grid using (abs(column("mean_".stress."nfm_11_Pa"))) nooutput
big = STATS_max
set xlabel "G [Pa]"
set ylabel "{/Symbol n}_m"
set yrange [nu0:nu1]
set key bottom right opaque box
array names[3] = ["{/Symbol s}_{11}^{nfm}", "{/Symbol s}_{11}^{col}", "{/Symbol s}_{11}^{tot}"]
array columns[3] = ["mean_".stress."nfm_11_Pa", "mean_".stress."col_11_Pa", "mean_".stress."tot_11_Pa"]
do for [t = 1:2] {
  eval terminal(t, 1300, 1500, 11)
  set multiplot layout 3,2 title "Fig. 6. Stresses [Pa] ".(stress eq "sigma_" ? "" : reading." ")."over the matrix parameters (mean over the networks); dashed: {/Symbol s}_{11}^{nfm} = 0" font ",12"
  do for [k = 1:3] {
    c = columns[k]
    do for [z = 0:1] {
      set xrange [G0:zoom_hi(z)]
      set title sprintf("(%s) %s, %s", k == 1 ? "a" : k == 2 ? "b" : "c", names[k], zoom_title(z))
      if (k == 1) {
        # sigma^nfm spans a fraction of a Pa below zero to hundreds above: a symmetric-log
        # colour scale, asinh(sigma / s0), keeps both signs visible; white is zero.
        set palette defined (-1 "#2c7bb6", 0 "#ffffff", 1 "#d7191c")
        m = asinh(big / s0)
        set cbrange [-m:m]
        set cbtics ("-100" -asinh(100 / s0), "-10" -asinh(10 / s0), "-1" -asinh(1 / s0), "-0.1" -asinh(0.1 / s0), \
                    "0" 0, "0.1" asinh(0.1 / s0), "1" asinh(1 / s0), "10" asinh(10 / s0), "100" asinh(100 / s0))
        set cblabel "Pa (asinh scale)"
        # the zero contour of sigma^nfm, on the same map
        set contour base
        set cntrparam levels discrete 0
        set cntrlabel onecolor
        splot grid using "G_Pa":"nu_m":(asinh(column(c) / s0)) with pm3d nocontours, \
              grid using "G_Pa":"nu_m":"mean_".stress."nfm_11_Pa" nosurface with lines dt 2 lw 2 lc rgb "black" title "{/Symbol s}^{nfm} = 0"
        unset contour
        set cbtics autofreq
        unset cblabel
        set palette defined (0 "#2c7bb6", 0.5 "#ffffbf", 1 "#d7191c")
      } else {
        set cbrange [*:*]
        splot grid using "G_Pa":"nu_m":(column(c)) with pm3d
      }
    }
  }
  unset multiplot
  unset output
}
