// The paper's claims (claims.hpp): each verdict follows from its threshold in the paper's values
// and from every point of the range it is about; calibration targets and inputs are not counted
// as reproductions; a stress claim is judged under both readings of Eq. 2; a claim without its
// data says so.
#include <gtest/gtest.h>

#include <cmath>

#include "bootstrap.hpp"
#include "claims.hpp"
#include "report_fixtures.hpp"

using namespace fibnet;
using fixtures::design;
using fixtures::grid_text;
using fixtures::stats_text;

namespace {

const Claim& find(const std::vector<Claim>& claims, const std::string& name, int nth = 0) {
  for (const auto& c : claims)
    if (c.claim == name && nth-- == 0) return c;
  throw std::runtime_error("no claim " + name);
}

const std::vector<double> kG = {1, 10, 110, 330, 720, 1310}, kNu = {0, 0.1, 0.2, 0.3, 0.4};

Evidence sweep_only(const std::string& grid) { return Evidence{std::nullopt, std::nullopt, parse_table("grid", grid, "stats"), std::nullopt, design()}; }

const char* kPaper =
    "fibres_per_network = 700\nclaim.fibres.rel_tol = 0.3\nnetworks_per_group = 5\nrve_side_um = 20\nrve_volume_um3 = 8000\nclaim.side.rel_tol = 0.2\n"
    "noag_poisson = 3\nclaim.noag_poisson.abs_tol = 0.3\nnfm_share_loag_pct = 3.8\nnfm_share_hiag_pct = 18.6\nclaim.nfm_share.rel_tol = 0.25\n"
    "insensitive_G_Pa = 300\nclaim.insensitive.ratio = 0.25\nclaim.nfm_negative.G_max_Pa = 110\nclaim.nfm_negative.nu_min = 0.1\n"
    "claim.nfm_negative.nu_max = 0.4\n";

}  // namespace

TEST(Claims, HoldsFailsOrHasNoData) {
  const Values paper = parse_values("paper.txt", kPaper);
  // LoAg share 7.5 % against 3.8 % +- 25 %: fails. HiAg has no nfm_share row: no data. The
  // sweep is absent: its claims have no data.
  const Tables st = parse_tables("stats", stats_text({{"poisson", "NoAg", 3.1, 0.3}, {"poisson_log", "NoAg", 3.9, 0.4}, {"poisson_green", "NoAg", 2.5, 0.2},
                                                      {"nfm_share", "LoAg", 0.075, 0.002}, {"sigma_col_11_Pa", "LoAg", 280, 5},
                                                      {"sigma_nfm_11_Pa", "LoAg", 22.7, 0.1}}),
                                 "stats");
  const auto claims = compare(paper, Evidence{std::nullopt, st, std::nullopt, std::nullopt, design()});
  EXPECT_EQ(find(claims, "NFM share of sigma_11, LoAg").verdict, Verdict::fails);
  EXPECT_EQ(find(claims, "NFM share of sigma_11, LoAg").ours, "7.5 ± 0.2 %");
  const Claim& hi = find(claims, "NFM share of sigma_11, HiAg");
  EXPECT_EQ(hi.verdict, Verdict::missing);
  EXPECT_NE(hi.ours.find("no statistics of 'nfm_share' in group 'HiAg'"), std::string::npos) << hi.ours;
  EXPECT_EQ(find(claims, "Poisson's ratio vs mean fibre stretch").verdict, Verdict::missing);
  EXPECT_EQ(find(claims, "fibres per network").verdict, Verdict::missing);  // no group runs
  EXPECT_NE(claims_markdown(claims).find("| NFM share of sigma_11, HiAg | 18.6 % | no data: "), std::string::npos);
  // Without its threshold, a claim has no data rather than a guessed verdict.
  const auto none = compare(parse_values("p", "nfm_share_loag_pct = 3.8\n"), Evidence{std::nullopt, st, std::nullopt, std::nullopt, design()});
  EXPECT_EQ(find(none, "NFM share of sigma_11, LoAg").verdict, Verdict::missing);
}

TEST(Claims, CalibrationTargetsAndInputsAreNotReproductions) {
  const Values paper = parse_values("paper.txt", kPaper);
  const Tables st = parse_tables("stats", stats_text({{"poisson", "NoAg", 3.1, 0.3}, {"poisson_log", "NoAg", 3.9, 0.4}, {"poisson_green", "NoAg", 2.5, 0.2}}), "stats");
  auto runs = [](double fibres, double side) {
    std::string s = "# fibnet summary 2\nrun\tlabel\tfibres\tside_um\n";
    for (int k = 0; k < 5; ++k) s += "r" + std::to_string(k) + "\tNoAg\t" + fmt(fibres) + "\t" + fmt(side) + "\n";
    return parse_table("runs", s + "# end\n");
  };
  const auto ok = compare(paper, Evidence{runs(735, 21), st, std::nullopt, std::nullopt, design()});
  EXPECT_EQ(find(ok, "fibres per network").verdict, Verdict::calibrated);
  EXPECT_EQ(find(ok, "NoAg RVE Poisson's ratio").verdict, Verdict::calibrated);
  EXPECT_EQ(find(ok, "networks per group").verdict, Verdict::input);
  EXPECT_EQ(find(ok, "RVE side / volume").verdict, Verdict::implied);  // computed from the calibrated network's fibre length
  // A target the calibration missed, or an input the study does not have, is a failure.
  const auto off = compare(paper, Evidence{runs(2000, 40), st, std::nullopt, std::nullopt, design()});
  EXPECT_EQ(find(off, "fibres per network").verdict, Verdict::fails);
  EXPECT_EQ(find(off, "RVE side / volume").verdict, Verdict::fails);
  const auto strict = compare(parse_values("p", "noag_poisson = 3\nclaim.noag_poisson.abs_tol = 0.05\n"), Evidence{std::nullopt, st, std::nullopt, std::nullopt, design()});
  EXPECT_EQ(find(strict, "NoAg RVE Poisson's ratio").verdict, Verdict::fails);
  // The count keeps them apart from the reproductions.
  const std::string md = claims_markdown(ok);
  EXPECT_NE(md.find("1 input, 2 calibration targets and 1 row by construction agree without testing the model; 1 row compares what is "
                    "not the model's (run time). Of the 15 reproductions"),
            std::string::npos)
      << md;
}

// "Insensitive above G ~ 300 Pa" is about every G above it: a grid whose spread over nu_m is small
// at the first G above the threshold and large at a later one fails; small at all of them holds.
TEST(Claims, InsensitivityIsJudgedAtEveryGAboveTheThreshold) {
  const Values paper = parse_values("paper.txt", kPaper);
  auto grid = [](double spread_at_1310) {
    return grid_text(kG, kNu, {"mean_poisson", "mean_mean_fibre_stretch"}, [=](double G, double nu, const std::string& c) {
      const double width = G == 1 ? 2.0 : G == 10 ? 1.5 : G == 110 ? 0.4 : G == 330 ? 0.04 : G == 720 ? 0.1 : spread_at_1310;
      const double x = width * nu / 0.4;  // spread over nu_m: `width`
      return c == "mean_poisson" ? 1 - x : 1.05 + 0.01 * x;
    });
  };
  const auto spread_at_1310 = compare(paper, sweep_only(grid(1.0)));
  const Claim& fails = find(spread_at_1310, "Poisson's ratio, fibre stretch vs nu_m");
  EXPECT_EQ(fails.verdict, Verdict::fails);
  EXPECT_NE(fails.ours.find("at G = 1, 10, 110, 330, 720, 1310 Pa: nu 1.00, 0.75, 0.20, 0.02, 0.05, 0.50"), std::string::npos) << fails.ours;
  EXPECT_EQ(find(compare(paper, sweep_only(grid(0.2))), "Poisson's ratio, fibre stretch vs nu_m").verdict, Verdict::holds);
  // The first G above the threshold alone (what was judged before) would have held.
  const std::vector<double> first = {1, 10, 110, 330};
  const std::string g330 = grid_text(first, kNu, {"mean_poisson", "mean_mean_fibre_stretch"}, [](double G, double nu, const std::string& c) {
    const double x = (G == 330 ? 0.04 : 2.0) * nu / 0.4;
    return c == "mean_poisson" ? 1 - x : 1.05 + 0.01 * x;
  });
  EXPECT_EQ(find(compare(paper, sweep_only(g330)), "Poisson's ratio, fibre stretch vs nu_m").verdict, Verdict::holds);
}

// sigma^col per current volume can fall with G while the same force sums per reference volume
// rise (J grows with G): the two readings of Eq. 2 give two verdicts.
TEST(Claims, AStressClaimFlipsWithTheReadingOfEq2) {
  const Values paper = parse_values("paper.txt", kPaper);
  const std::string g = grid_text(kG, kNu, {"mean_J", "mean_sigma_col_11_Pa", "mean_sigma_tot_11_Pa", "mean_sigmaV0_col_11_Pa", "mean_sigmaV0_tot_11_Pa"},
                                  [](double G, double, const std::string& c) {
                                    const double J = 0.5 + 0.5 * std::log10(G + 1) / std::log10(1311.0), cauchy = 300 - std::log(G);
                                    if (c == "mean_J") return J;
                                    return c.find("V0") != std::string::npos ? J * cauchy : cauchy;
                                  });
  const auto claims = compare(paper, sweep_only(g));
  EXPECT_EQ(find(claims, "sigma^col, sigma^tot vs G (sweep), per current volume").verdict, Verdict::fails);  // at no nu_m
  EXPECT_EQ(find(claims, "sigma^col, sigma^tot vs G (sweep), per reference volume (alternative)").verdict, Verdict::holds);
  EXPECT_EQ(find(claims, "sigma^col, sigma^tot vs G (sweep), per reference volume (alternative)").kind, Kind::alternative);
  EXPECT_NE(claims_markdown(claims).find("with the stresses per reference volume instead, 1 of 2 hold"), std::string::npos);
  EXPECT_NE(find(claims, "sigma^col, sigma^tot vs G (sweep), per current volume").ours.find("at 0 of 5 nu_m values"), std::string::npos);
}

// Fig. 8's mechanism: pressurised means p > 0 everywhere there is a matrix; a negative sigma_11^nfm
// must lie where p > 0.
TEST(Claims, PressurisationEverywhereAndWhereTheMatrixPullsBack) {
  const Values paper = parse_values("paper.txt", kPaper);
  auto evidence = [](double p_at_high_G) {
    const std::string g = grid_text(kG, kNu, {"mean_J", "mean_pressure_nfm_Pa", "mean_pressure_vol_nfm_Pa", "mean_sigma_nfm_11_Pa",
                                              "mean_sigma_nfm_22_Pa", "mean_sigma_nfm_33_Pa"},
                                    [=](double G, double nu, const std::string& c) {
                                      if (c == "mean_J") return G < 300 ? 0.9 : 1.04;
                                      if (c == "mean_pressure_nfm_Pa" || c == "mean_pressure_vol_nfm_Pa") return G < 300 ? 5.0 : p_at_high_G;
                                      if (c == "mean_sigma_nfm_11_Pa") return G <= 10 && nu >= 0.2 ? -1.0 : 10.0;
                                      return -3.0;
                                    });
    const Tables st = parse_tables("stats", stats_text({{"pressure_nfm_Pa", "LoAg", 5, 0.1}, {"pressure_nfm_Pa", "HiAg", p_at_high_G, 0.1},
                                                        {"pressure_vol_nfm_Pa", "LoAg", 2, 0.1}, {"pressure_vol_nfm_Pa", "HiAg", p_at_high_G, 0.1},
                                                        {"sigma_nfm_22_Pa", "LoAg", -3, 0.1}, {"sigma_nfm_33_Pa", "LoAg", -3, 0.1},
                                                        {"sigma_nfm_22_Pa", "HiAg", -3, 0.1}, {"sigma_nfm_33_Pa", "HiAg", -3, 0.1},
                                                        {"J", "HiAg", 1.04, 0.001}}),
                                   "stats");
    return Evidence{std::nullopt, st, parse_table("grid", g, "stats"), std::nullopt, design()};
  };
  const auto tensile = compare(paper, evidence(-30));
  // Pressurised at LoAg and at G < 300 Pa, not above: in part, the part named.
  EXPECT_EQ(find(tensile, "the matrix is pressurised").verdict, Verdict::partly);
  EXPECT_NE(find(tensile, "the matrix is pressurised").ours.find("both positive in LoAg and in 15 cells"), std::string::npos)
      << find(tensile, "the matrix is pressurised").ours;
  EXPECT_NE(find(tensile, "the matrix is pressurised").ours.find("p > 0 in 15 of 30 cells (at G <= 110 Pa), p_vol > 0 in 15 (at G <= 110 Pa)"), std::string::npos)
      << find(tensile, "the matrix is pressurised").ours;
  // Compressive everywhere, which Eq. 3 decides from the measured stretches: by construction.
  EXPECT_EQ(find(tensile, "the matrix's lateral stress").verdict, Verdict::implied);
  // Every negative sigma_11^nfm has compressive lateral stresses too: p > 0 follows.
  EXPECT_EQ(find(tensile, "negative sigma_11^nfm and pressure").verdict, Verdict::implied);
  EXPECT_EQ(find(compare(paper, evidence(2)), "the matrix is pressurised").verdict, Verdict::holds);
}

// The fibres turn less towards the load as the lateral compaction falls: in the groups (in order
// of G) and over every cell of the sweep in order of its Poisson's ratio. Where the affine motion
// at the same stretches gives the same order, the row follows from the lateral stretches (by
// construction); where it does not, the network's order is a finding (holds); a group out of
// order, or two cells of the sweep with the same turn, is a failure.
TEST(Claims, ReorientationFallsWithTheLateralCompactionEverywhere) {
  const Values paper = parse_values("paper.txt", kPaper);
  using Turns = std::vector<double>;
  auto evidence = [](Turns net, Turns affine, double flat_above, bool affine_in_order) {
    const std::string g = grid_text(kG, kNu, {"mean_poisson", "mean_omega_reference_11", "mean_omega_deformed_11", "mean_omega_affine_11"},
                                    [=](double G, double nu, const std::string& c) {
                                      const double p = 3 - std::sqrt(G) / 20 - nu;  // distinct at every cell
                                      if (c == "mean_poisson") return p;
                                      if (c == "mean_omega_reference_11") return 0.68;
                                      if (c == "mean_omega_deformed_11") return 0.70 + 0.02 * std::min(p, flat_above);
                                      return affine_in_order ? 0.70 + 0.03 * p : 0.75;
                                    });
    std::vector<std::tuple<std::string, std::string, double, double>> rows;
    const std::vector<std::string> groups = {"NoAg", "LoAg", "HiAg"};
    for (size_t k = 0; k < 3; ++k) {
      rows.emplace_back("omega_reference_11", groups[k], 0.68, 0.02);
      rows.emplace_back("omega_deformed_11", groups[k], 0.68 + net[k], 0.02);
      rows.emplace_back("omega_affine_11", groups[k], 0.68 + affine[k], 0.02);
    }
    return Evidence{std::nullopt, parse_tables("stats", stats_text(rows), "stats"), parse_table("grid", g, "stats"), std::nullopt, design()};
  };
  const Turns net = {0.10, 0.06, 0.04}, affine = {0.13, 0.06, 0.04};
  const auto both = compare(paper, evidence(net, affine, 10, true)), own = compare(paper, evidence(net, affine, 10, false)),
             group = compare(paper, evidence({0.10, 0.06, 0.07}, affine, 10, true)), flat = compare(paper, evidence(net, affine, 2.5, true));
  const std::string name = "fibre reorientation vs G";
  EXPECT_EQ(find(both, name).verdict, Verdict::implied);
  EXPECT_NE(find(both, name).ours.find("dOmega_11 = 0.100, 0.060, 0.040 (NoAg, LoAg, HiAg); over the sweep rising with Poisson's ratio at 30 of 30 cells"),
            std::string::npos)
      << find(both, name).ours;
  EXPECT_NE(find(both, name).note.find("The affine motion at the same stretches gives 0.130, 0.060, 0.040, in the same order over the sweep"),
            std::string::npos)
      << find(both, name).note;
  EXPECT_NE(find(both, name).note.find("the network's own part, -0.030, +0.000, +0.000"), std::string::npos) << find(both, name).note;
  EXPECT_EQ(find(own, name).verdict, Verdict::holds);
  EXPECT_EQ(find(group, name).verdict, Verdict::fails);
  EXPECT_EQ(find(flat, name).verdict, Verdict::fails);
  EXPECT_EQ(find(flat, name).ours.find("at 30 of 30 cells"), std::string::npos) << find(flat, name).ours;
}

TEST(Claims, TheNegativeMatrixStressMustStayAtLowG) {
  const Values paper = parse_values("paper.txt", kPaper);
  auto grid = [](double G_negative_up_to) {
    return sweep_only(grid_text(kG, kNu, {"mean_sigma_nfm_11_Pa"}, [=](double G, double nu, const std::string&) {
      return G <= G_negative_up_to && nu >= 0.2 ? -1.0 : 1.0;
    }));
  };
  EXPECT_EQ(find(compare(paper, grid(10)), "sigma_11^nfm over (G, nu_m)").verdict, Verdict::holds);
  EXPECT_EQ(find(compare(paper, grid(720)), "sigma_11^nfm over (G, nu_m)").verdict, Verdict::fails);    // also at high G
  EXPECT_EQ(find(compare(paper, grid(1e9)), "sigma_11^nfm over (G, nu_m)").verdict, Verdict::fails);    // ... and no zero contour
  EXPECT_EQ(find(compare(paper, grid(0)), "sigma_11^nfm over (G, nu_m)").verdict, Verdict::fails);      // nowhere negative
}

// "Minimal impact of nu_m at high G", for every stress, at every G from the threshold up, per current
// volume and (the alternative) per reference volume, each from its own columns.
TEST(Claims, StressesAgainstNuMAtEveryHighG) {
  const Values paper = parse_values("paper.txt", kPaper);
  const std::vector<std::string> columns = {"mean_sigma_nfm_11_Pa", "mean_sigma_col_11_Pa", "mean_sigma_tot_11_Pa",
                                            "mean_sigmaV0_nfm_11_Pa", "mean_sigmaV0_col_11_Pa", "mean_sigmaV0_tot_11_Pa"};
  auto grid = [&](double cauchy_at_1310, double v0_at_1310) {
    return sweep_only(grid_text(kG, kNu, columns, [=](double G, double nu, const std::string& c) {
      const bool v0 = c.find("V0") != std::string::npos;
      const double width = G == 1 ? 40 : G < 300 ? 20 : G == 1310 ? (v0 ? v0_at_1310 : cauchy_at_1310) : 1;
      return 100 + width * nu / 0.4;
    }));
  };
  const auto good = compare(paper, grid(2, 50));
  EXPECT_EQ(find(good, "stresses vs nu_m, per current volume").verdict, Verdict::holds);
  EXPECT_EQ(find(good, "stresses vs nu_m, per reference volume (alternative)").verdict, Verdict::fails);
  // Small at the first G above the threshold, large at the last: fails.
  const auto bad = compare(paper, grid(50, 2));
  EXPECT_EQ(find(bad, "stresses vs nu_m, per current volume").verdict, Verdict::fails);
  EXPECT_NE(find(bad, "stresses vs nu_m, per current volume").note.find("Fails for sigma^nfm (1.25)"), std::string::npos)
      << find(bad, "stresses vs nu_m, per current volume").note;
  EXPECT_EQ(find(bad, "stresses vs nu_m, per reference volume (alternative)").verdict, Verdict::holds);
}

TEST(Claims, TheMatrixLateralStressMustBeCompressiveInEveryCell) {
  const Values paper = parse_values("paper.txt", kPaper);
  auto evidence = [](double lateral_at_one_cell) {
    const std::string g = grid_text(kG, kNu, {"mean_sigma_nfm_22_Pa", "mean_sigma_nfm_33_Pa"}, [=](double G, double nu, const std::string&) {
      return G == 1310 && nu == 0.4 ? lateral_at_one_cell : -3.0;
    });
    const Tables st = parse_tables("stats", stats_text({{"sigma_nfm_22_Pa", "LoAg", -3, 0.1}, {"sigma_nfm_33_Pa", "LoAg", -3, 0.1},
                                                        {"sigma_nfm_22_Pa", "HiAg", -3, 0.1}, {"sigma_nfm_33_Pa", "HiAg", -3, 0.1}}),
                                   "stats");
    return Evidence{std::nullopt, st, parse_table("grid", g, "stats"), std::nullopt, design()};
  };
  EXPECT_EQ(find(compare(paper, evidence(-1)), "the matrix's lateral stress").verdict, Verdict::implied);  // (Eq. 3 at the stretches)
  EXPECT_EQ(find(compare(paper, evidence(0.5)), "the matrix's lateral stress").verdict, Verdict::partly);  // one cell of the sweep
}

// A negative sigma_11^nfm where p <= 0 fails; where the lateral stresses are not compressive the
// coincidence is a real test (holds); where they are, it follows (by construction).
TEST(Claims, NegativeMatrixStressAndPressure) {
  const Values paper = parse_values("paper.txt", kPaper);
  auto evidence = [](double p, double lateral) {
    return sweep_only(grid_text(kG, kNu, {"mean_sigma_nfm_11_Pa", "mean_pressure_nfm_Pa", "mean_sigma_nfm_22_Pa", "mean_sigma_nfm_33_Pa"},
                                [=](double G, double nu, const std::string& c) {
                                  const bool negative = G <= 10 && nu >= 0.2;
                                  if (c == "mean_sigma_nfm_11_Pa") return negative ? -1.0 : 5.0;
                                  if (c == "mean_pressure_nfm_Pa") return negative ? p : -1.0;
                                  return negative ? lateral : -2.0;
                                }));
  };
  EXPECT_EQ(find(compare(paper, evidence(-0.1, -2)), "negative sigma_11^nfm and pressure").verdict, Verdict::fails);
  EXPECT_EQ(find(compare(paper, evidence(0.3, 0.2)), "negative sigma_11^nfm and pressure").verdict, Verdict::holds);
  EXPECT_EQ(find(compare(paper, evidence(0.3, -2)), "negative sigma_11^nfm and pressure").verdict, Verdict::implied);
}

TEST(Claims, TrendsInNuMAtEveryG) {
  const Values paper = parse_values("paper.txt", kPaper);
  auto grid = [](double G_rising) {
    return sweep_only(grid_text(kG, kNu, {"mean_poisson", "mean_mean_fibre_stretch", "mean_lambda1"}, [=](double G, double nu, const std::string& c) {
      if (c == "mean_lambda1") return 1.1;
      const double sign = G == G_rising ? -1 : 1;
      return c == "mean_poisson" ? 1 - sign * nu : 1.05 + sign * 0.01 * nu;
    }));
  };
  EXPECT_EQ(find(compare(paper, grid(-1)), "Poisson's ratio, fibre stretch vs nu_m", 1).verdict, Verdict::holds);
  // One G against it: the claim holds in part, at the others, and the row names them.
  const auto against_at_720 = compare(paper, grid(720));
  const Claim& one = find(against_at_720, "Poisson's ratio, fibre stretch vs nu_m", 1);
  EXPECT_EQ(one.verdict, Verdict::partly);
  EXPECT_NE(one.ours.find("both at G = 1, 10, 110, 330, 1310 Pa"), std::string::npos) << one.ours;
  // Against it at every G: fails.
  auto against = sweep_only(grid_text(kG, kNu, {"mean_poisson", "mean_mean_fibre_stretch", "mean_lambda1"}, [](double, double nu, const std::string& c) {
    return c == "mean_lambda1" ? 1.1 : c == "mean_poisson" ? 1 + nu : 1.05 - 0.01 * nu;
  }));
  EXPECT_EQ(find(compare(paper, against), "Poisson's ratio, fibre stretch vs nu_m", 1).verdict, Verdict::fails);
}

// Fig. 4: fewer compressed (blue) and unstretched (grey) fibres as the matrix grows. Holds where
// both of the groups' fractions fall with G; by construction where the affine motion's fall too;
// partly where one falls only; fails where neither does.
TEST(Claims, FewerCompressedAndUnstretchedFibresWithTheMatrix) {
  const Values paper = parse_values("paper.txt", kPaper);
  auto evidence = [](std::vector<double> network, std::vector<double> affine, std::vector<double> grey = {0.05, 0.02, 0.01},
                     std::vector<double> affine_grey = {0.04, 0.02, 0.01}) {
    std::vector<std::tuple<std::string, std::string, double, double>> rows;
    const char* g[3] = {"NoAg", "LoAg", "HiAg"};
    for (int k = 0; k < 3; ++k) {
      rows.emplace_back("compression_fraction", g[k], network[k], 0.01), rows.emplace_back("affine_compression_fraction", g[k], affine[k], 0.01);
      rows.emplace_back("unstretched_fraction", g[k], grey[k], 0.01), rows.emplace_back("affine_unstretched_fraction", g[k], affine_grey[k], 0.01);
    }
    return Evidence{std::nullopt, parse_tables("stats", stats_text(rows), "stats"), std::nullopt, std::nullopt, design()};
  };
  const std::string name = "compressed fibres vs G (groups)";
  const auto claims = compare(paper, evidence({0.217, 0.030, 0.006}, {0.3, 0.05, 0.01}));
  const Claim& implied = find(claims, name);
  EXPECT_EQ(implied.verdict, Verdict::implied);
  EXPECT_EQ(implied.ours, "fraction of fibres in compression 0.217, 0.030, 0.006; unstretched (grey) 0.050, 0.020, 0.010");
  EXPECT_EQ(find(compare(paper, evidence({0.217, 0.030, 0.006}, {0.05, 0.3, 0.01})), name).verdict, Verdict::holds);
  const Claim own = find(compare(paper, evidence({0.217, 0.030, 0.006}, {0.3, 0.05, 0.01}, {0.05, 0.02, 0.01}, {0.01, 0.02, 0.04})), name);
  EXPECT_EQ(own.verdict, Verdict::holds);
  EXPECT_NE(own.note.find("the grey fibres' fall is the network's own"), std::string::npos) << own.note;
  const Claim partly = find(compare(paper, evidence({0.217, 0.030, 0.006}, {0.3, 0.05, 0.01}, {0.01, 0.02, 0.03})), name);
  EXPECT_EQ(partly.verdict, Verdict::partly);
  EXPECT_NE(partly.note.find("the compressed fall, the grey do not"), std::string::npos) << partly.note;
  EXPECT_EQ(find(compare(paper, evidence({0.217, 0.030, 0.040}, {0.3, 0.05, 0.01}, {0.01, 0.02, 0.03})), name).verdict, Verdict::fails);
}

TEST(Claims, StrongInverseCorrelation) {
  const Values paper = parse_values("paper.txt", std::string(kPaper) + "claim.correlation.r_max = -0.7\n");
  auto stats = [](double r) {
    return Evidence{std::nullopt, std::nullopt, std::nullopt,
                    parse_tables("s", "# fibnet stats 2\n# block pearson: r\nx\ty\tn\tr\tp\npoisson\tmean_fibre_stretch\t330\t" + fmt(r) + "\t1e-9\n# end\n", "stats"), design()};
  };
  EXPECT_EQ(find(compare(paper, stats(-0.9)), "Poisson's ratio vs mean fibre stretch").verdict, Verdict::holds);
  EXPECT_EQ(find(compare(paper, stats(-0.5)), "Poisson's ratio vs mean fibre stretch").verdict, Verdict::fails);
}

// ---- one rule for "by construction", and the verdicts over the networks (issue 30) ----------

// The groups' mean fibre stretch rises with G; where the affine motion at the measured stretches
// rises too, the order follows from the lateral stretches: by construction. Likewise Poisson's
// ratio against the mean fibre stretch, where the affine stretch correlates as strongly.
TEST(Claims, WhatTheAffineMotionGivesIsByConstruction) {
  const Values paper = parse_values("paper.txt", std::string(kPaper) + "fibre_stretch_p = 0.001\nclaim.correlation.r_max = -0.7\n");
  auto evidence = [](std::vector<double> affine) {
    return Evidence{std::nullopt,
                    parse_tables("stats", stats_text({{"mean_fibre_stretch", "NoAg", 1.025, 0.002}, {"mean_fibre_stretch", "LoAg", 1.047, 0.001},
                                                      {"mean_fibre_stretch", "HiAg", 1.058, 0.001}, {"affine_mean_fibre_stretch", "NoAg", affine[0], 0.002},
                                                      {"affine_mean_fibre_stretch", "LoAg", affine[1], 0.001},
                                                      {"affine_mean_fibre_stretch", "HiAg", affine[2], 0.001}}),
                                 "stats"),
                    std::nullopt, std::nullopt, design()};
  };
  const std::string name = "mean fibre stretch vs G (groups)";
  const auto affine_in_order = compare(paper, evidence({0.948, 1.029, 1.049}));
  const Claim& same = find(affine_in_order, name);
  EXPECT_EQ(same.verdict, Verdict::implied);
  EXPECT_NE(same.note.find("the affine motion at the measured stretches gives the same order (0.9480, 1.0290, 1.0490)"), std::string::npos) << same.note;
  EXPECT_EQ(find(compare(paper, evidence({1.03, 1.01, 1.05})), name).verdict, Verdict::holds);  // the network's own order
  // The correlation: the sweep's runs, with the affine stretch beside the network's.
  auto runs = [](double affine_slope) {
    std::string s = "# fibnet summary 2\nrun\tnetwork\tpoisson\tmean_fibre_stretch\taffine_mean_fibre_stretch\n";
    for (int k = 0; k < 20; ++k) {
      const double nu = 0.3 + 0.15 * k;
      s += "r" + std::to_string(k) + "\tn" + std::to_string(k % 5) + "\t" + fmt(nu) + "\t" + fmt(1.06 - 0.01 * nu) + "\t" +
           fmt(1.0 + affine_slope * nu + 0.01 * std::sin(7.0 * k)) + "\n";
    }
    return parse_table("runs", s + "# end\n");
  };
  const Tables pearson = parse_tables("s", "# fibnet stats 2\n# block pearson: r\nx\ty\tn\tr\tp\npoisson\tmean_fibre_stretch\t20\t-0.99\t1e-9\n# end\n", "stats");
  Evidence kinematic{std::nullopt, std::nullopt, std::nullopt, pearson, design(), runs(-0.03)};
  EXPECT_EQ(find(compare(paper, kinematic), "Poisson's ratio vs mean fibre stretch").verdict, Verdict::implied);
  Evidence own{std::nullopt, std::nullopt, std::nullopt, pearson, design(), runs(0.0)};  // the affine stretch flat: no correlation
  EXPECT_EQ(find(compare(paper, own), "Poisson's ratio vs mean fibre stretch").verdict, Verdict::holds);
}

// A verdict over the networks: LoAg's share judged again on resamples of the five networks. Far
// from the threshold it holds in every draw; with networks on both sides of it, in some only:
// undecided, with the share of draws and the statistic's interval.
TEST(Claims, AVerdictTheNetworksDoNotDecideIsUndecided) {
  const Values paper = parse_values("paper.txt", kPaper);
  auto evidence = [](std::vector<double> shares) {
    std::string s = "# fibnet summary 2\nrun\tlabel\tnetwork\tnfm_share\tsigma_col_11_Pa\tsigma_nfm_11_Pa\n";
    std::vector<double> x;
    for (size_t k = 0; k < shares.size(); ++k) {
      s += "r" + std::to_string(k) + "\tLoAg\tn" + std::to_string(k) + "\t" + fmt(shares[k]) + "\t280\t22.7\n";
      x.push_back(shares[k]);
    }
    double m = 0;
    for (double v : x) m += v / x.size();
    return Evidence{parse_table("runs", s + "# end\n"),
                    parse_tables("stats", stats_text({{"nfm_share", "LoAg", m, 0.01}, {"sigma_col_11_Pa", "LoAg", 280, 5}, {"sigma_nfm_11_Pa", "LoAg", 22.7, 0.1}}),
                                 "stats"),
                    std::nullopt, std::nullopt, design()};
  };
  Resampling rs;
  rs.draws = 400;
  const std::string name = "NFM share of sigma_11, LoAg";
  // 3.8 % +- 25 %: [2.85, 4.75] holds. Every network inside: yes in every draw.
  const auto all_inside = compare(paper, evidence({0.036, 0.038, 0.039, 0.037, 0.040}), &rs);
  const Claim& clear = find(all_inside, name);
  EXPECT_EQ(clear.verdict, Verdict::holds);
  EXPECT_NE(clear.support.find("yes in 100 % of 400 resamples of the 5 networks"), std::string::npos) << clear.support;
  // The mean inside (4.6 %), two networks far out: the draws with more of them fail.
  const auto two_out = compare(paper, evidence({0.040, 0.041, 0.042, 0.056, 0.051}), &rs);
  const Claim& split = find(two_out, name);
  EXPECT_EQ(split.verdict, Verdict::undecided);
  EXPECT_NE(split.support.find("yes at the networks, and in "), std::string::npos) << split.support;
  EXPECT_NE(split.ours.find("the share, % 4.6, 95 % interval over the networks "), std::string::npos) << split.ours;
  // The count says so.
  EXPECT_NE(claims_count(compare(paper, evidence({0.040, 0.041, 0.042, 0.056, 0.051}), &rs)).find("1 is undecided over the networks"), std::string::npos);
  // The same draws, run after run.
  EXPECT_EQ(find(compare(paper, evidence({0.040, 0.041, 0.042, 0.056, 0.051}), &rs), name).support, split.support);
}

// The brief table keeps each value's first clause (a "; " inside parentheses is not a clause's
// end) and drops the notes; the headline lists only the reproductions that fail or hold in part.
TEST(Claims, TheBriefFormsKeepTheFirstClause) {
  const Values paper = parse_values("paper.txt", kPaper);
  const Tables st = parse_tables("stats", stats_text({{"poisson", "NoAg", 3.1, 0.3}, {"poisson_log", "NoAg", 3.9, 0.4}, {"poisson_green", "NoAg", 2.5, 0.2},
                                                      {"nfm_share", "LoAg", 0.075, 0.002}, {"sigma_col_11_Pa", "LoAg", 280, 5},
                                                      {"sigma_nfm_11_Pa", "LoAg", 22.7, 0.1}}),
                                 "stats");
  auto claims = compare(paper, Evidence{std::nullopt, st, std::nullopt, std::nullopt, design()});
  for (auto& c : claims)
    if (c.claim == "NFM share of sigma_11, LoAg") c.ours += "; the second clause";
  const std::string brief = claims_brief_markdown(claims);
  EXPECT_NE(brief.find("| NoAg RVE Poisson's ratio | ~3 | 3.10 ± 0.30 (engineering strain; logarithmic 3.90, Green 2.50) |"), std::string::npos) << brief;
  EXPECT_NE(brief.find("| NFM share of sigma_11, LoAg | 3.8 % | 7.5 ± 0.2 % | no |"), std::string::npos) << brief;
  EXPECT_EQ(brief.find("the second clause"), std::string::npos);
  EXPECT_EQ(brief.find(find(claims, "NFM share of sigma_11, LoAg").note), std::string::npos);  // no notes
  const std::string head = claims_headline(claims);
  EXPECT_NE(head.find("- **NFM share of sigma_11, LoAg** (no): paper 3.8 %; here 7.5 ± 0.2 %\n"), std::string::npos) << head;
  EXPECT_EQ(head.find("NoAg RVE Poisson's ratio"), std::string::npos) << head;  // a calibration target
  EXPECT_EQ(head.find("HiAg"), std::string::npos) << head;                     // no data is not a difference
}
