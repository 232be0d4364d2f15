// The table format (table.hpp) and fn-report's computations (report.hpp, claims.hpp): columns
// are found by name, so a reordered table gives the same report; each claim's verdict follows
// from its threshold in the paper values, and a claim without its data says so.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "claims.hpp"
#include "error.hpp"
#include "calibration.hpp"
#include "markdown.hpp"
#include "minima.hpp"
#include "paper_tables.hpp"
#include "performance.hpp"
#include "rve_size.hpp"
#include "stability.hpp"
#include "values.hpp"
#include "verify.hpp"
#include "table.hpp"
#include "report_fixtures.hpp"

using namespace fibnet;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string temp(const std::string& name) { return (std::filesystem::temp_directory_path() / ("fibnet_test_report_" + name)).string(); }

const char* kPaper =
    "noag_poisson = 3\nclaim.noag_poisson.abs_tol = 0.3\n"
    "nfm_share_loag_pct = 3.8\nnfm_share_hiag_pct = 18.6\nclaim.nfm_share.rel_tol = 0.25\n";

}  // namespace

TEST(TableFormat, WrittenBlocksReadBackByName) {
  const std::string path = temp("blocks.tsv");
  Header h;
  h.kind = "stats";
  h.tool = "test";
  h.add("param.x", "a b");
  TableWriter w(path, h);
  w.block("first", "the first block", {"a", "b"});
  w.row({"1", "2"});
  w.gap();  // a scan break, not a new block
  w.row({"3", "4"});
  w.block("second", "", {"c"});
  w.comment("undefined: why");
  w.row({"-"});
  w.commit();
  const std::string text = slurp(path);
  EXPECT_EQ(text.rfind("# fibnet stats 2\n", 0), 0u);
  EXPECT_NE(text.find("a\tb\n1\t2\n\n3\t4\n\n\n# block second: \nc\n"), std::string::npos) << text;
  const Tables t = read_tables(path, "stats");
  ASSERT_EQ(t.blocks.size(), 2u);
  EXPECT_EQ(t.block("first").numbers("b"), (std::vector<double>{2, 4}));
  EXPECT_EQ(t.block("first").title, "the first block");
  EXPECT_EQ(t.block("second").at(0, "c"), "-");
  EXPECT_EQ(t.header.front(), (std::pair<std::string, std::string>{"tool", "test 1.0.0"}));
  EXPECT_THROW(t.block("third"), InputError);
  EXPECT_THROW(t.block("first").column("z"), InputError);
  EXPECT_THROW(read_table(path, "stats"), InputError);  // two blocks where one table is expected
  // What is read writes back as it was (write_tables), blocks and rows in order.
  const std::string again = temp("blocks2.tsv");
  write_tables(again, t, h);
  const Tables u = read_tables(again, "stats");
  ASSERT_EQ(u.blocks.size(), 2u);
  EXPECT_EQ(u.block("first").rows, t.block("first").rows);
  EXPECT_EQ(u.block("second").columns, t.block("second").columns);
  std::remove(path.c_str());
  std::remove(again.c_str());
}

TEST(TableFormat, MalformedTablesAreRefusedWithTheirLine) {
  auto refused = [](const std::string& body, const std::string& what) {
    try {
      parse_table("t.tsv", "# fibnet summary 2\n" + body);
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << "accepted: " << body;
  };
  refused("a\tb\n1\t2\t3\n# end\n", "t.tsv:3: row has 3 values");
  refused("a\tb\tc\n1\t\t3\n# end\n", "t.tsv:3: empty field 2");
  refused("a\tb\n1\t\n# end\n", "t.tsv:3: row has 1 values");  // (a trailing blank, a tab too, is dropped)
  refused("a\ta\n1\t2\n# end\n", "column 'a' named twice");
  refused("a\tb\n1 x\t2\n# end\n", "holds white space");
  refused("a\tb\n1\t2\n", "truncated");
  refused("# end\n", "no header row");
  EXPECT_THROW(parse_table("t.tsv", "# fibnet summary 1\n# columns = a b\n1 2\n# end\n"), InputError);  // the old format
  EXPECT_THROW(parse_table("t.tsv", "a\tb\n1\t2\n# end\n"), InputError);                                // no format line
  const Table t = parse_table("t.tsv", "# fibnet summary 2\na\tb\n1\tinf\n# end\n");
  EXPECT_THROW(t.numbers("b"), InputError);
}

TEST(Report, ReorderedColumnsGiveTheSameReport) {
  const std::vector<std::tuple<std::string, std::string, double, double>> rows = {
      {"poisson", "NoAg", 3.1, 0.3}, {"poisson_log", "NoAg", 3.9, 0.4}, {"poisson_green", "NoAg", 2.5, 0.2},
      {"poisson", "LoAg", 0.8, 0.02}, {"mean_fibre_stretch", "NoAg", 1.02, 0.001}};
  const Tables a = parse_tables("s", fixtures::stats_text(rows), "stats"), b = parse_tables("s", fixtures::stats_text(rows, true), "stats");
  EXPECT_EQ(group_stat(a, "poisson", "LoAg", "ci95_half"), 0.02);
  EXPECT_EQ(group_stat(b, "poisson", "LoAg", "ci95_half"), 0.02);
  EXPECT_EQ(tests_markdown(a), tests_markdown(b));
  const std::string md = claims_markdown(compare(parse_values("p", kPaper), Evidence{std::nullopt, a, std::nullopt, std::nullopt, fixtures::design()}));
  EXPECT_NE(md.find("| NoAg RVE Poisson's ratio | ~3 | 3.10 ± 0.30 (engineering strain; logarithmic 3.90, Green 2.50) | calibrated |"), std::string::npos) << md;
  EXPECT_EQ(md, claims_markdown(compare(parse_values("p", kPaper), Evidence{std::nullopt, b, std::nullopt, std::nullopt, fixtures::design()})));
}

TEST(Report, AccuracyAgainstTheReferenceSetting) {
  const Table s = parse_table("acc.tsv",
                              "# fibnet summary 2\nrun\tsigma_tot_11_Pa\tpoisson\tmean_fibre_stretch\titerations\tload_steps\ttime_solve_s\n"
                              "s1_G0_t1e-4\t101\t0.5\t1.01\t5\t1\t0.1\ns1_G0_t1e-9\t100\t0.6\t1.03\t9\t1\t0.2\n"
                              "s2_G0_t1e-4\t200\t1.0\t1.00\t7\t1\t0.3\ns2_G0_t1e-9\t200\t1.0\t1.00\t11\t1\t0.4\n# end\n");
  const Table t = accuracy_table(s, "1e-9");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.at(0, "setting"), "1e-4");
  EXPECT_DOUBLE_EQ(t.number(0, "max_rel_err_sigma_tot11"), 0.01);
  EXPECT_DOUBLE_EQ(t.number(0, "max_abs_err_poisson"), 0.1);
  EXPECT_DOUBLE_EQ(t.number(0, "median_iterations"), 6);
  EXPECT_DOUBLE_EQ(t.number(1, "max_rel_err_sigma_tot11"), 0);
  EXPECT_THROW(accuracy_table(s, "1e-3"), InputError);  // no reference runs
  // A run whose name is no run's key (run_key.hpp) is refused with the table's line.
  const Table bad = parse_table("bad.tsv", "# fibnet summary 2\nrun\tsigma_tot_11_Pa\tpoisson\tmean_fibre_stretch\titerations\tload_steps\ttime_solve_s\n"
                                           "a_t1e-4\t101\t0.5\t1.01\t5\t1\t0.1\n# end\n");
  try {
    accuracy_table(bad, "1e-9");
    ADD_FAILURE() << "a run named a_t1e-4 accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "bad.tsv:3: run 'a_t1e-4': 'a' is no field of a run (fn-solve --help lists them)");
  }
}

TEST(Report, MaskHidesTimesAndTheToolVersionOnly) {
  const std::string path = temp("mask.tsv");
  std::ofstream(path) << "# fibnet summary 2\n# tool = fn-summarize 1.0.0\n# build = git abc\n# param.B = 3.8\n# param.output = x\n"
                         "# input_sha256.inputs = 00ff (2 files)\nrun\ttime_solve_s\tpoisson\na\t0.25\t3\n# end\n";
  EXPECT_EQ(masked(path), "# fibnet summary 2\n# tool = *\n# build = *\n# param.B = 3.8\n# param.output = *\n# input_sha256.inputs = *\n"
                          "run\ttime_solve_s\tpoisson\na\t*\t3\n# end\n");
  std::ofstream(path) << "# fibnet solution 1\npoisson 3\ntime_solve_s 0.25\n";
  EXPECT_EQ(masked(path), "# fibnet solution 1\npoisson 3\ntime_solve_s *\n");
  std::remove(path.c_str());
}

TEST(Report, KeyNumbersByName) {
  const Tables gs = parse_tables("g", fixtures::stats_text({{"poisson", "NoAg", 3.1, 0.3}}), "stats");
  const Table grid = parse_table("grid", "# fibnet stats 2\nnu_m\tG_Pa\tn\tmean_poisson\tsd_poisson\n0.1\t110\t5\t0.8\t0.01\n# end\n", "stats");
  const Tables ss = parse_tables("s", "# fibnet stats 2\n# block pearson: r\ntest\tx\ty\tn\tr\tp\npearson\ta\tb\t9\t-0.99\t1e-9\n# end\n", "stats");
  EXPECT_EQ(key_numbers(gs, grid, ss), "group.NoAg.poisson 3.1000000000000001\nsweep.G110.nu0.1.poisson 0.8\nsweep.pearson_r -0.99\n");
}

TEST(Report, ScalingFitsTheExponentOfAnExactPowerLaw) {
  const Table t = parse_table("scaling", "# fibnet scaling 2\nfibres\ttime_s\tpeak_MiB\tgroup\n100\t0.001\t9\tNoAg\n1000\t0.0316227766\t9\tNoAg\n"
                                         "10000\t1\t9\tNoAg\n100\t2\t9\tHiAg\n# end\n", "scaling");
  EXPECT_EQ(scaling_fits(t), "fitted exponent, NoAg: time ~ fibres^1.50\nfitted exponent, HiAg: - (fewer than two sizes)\n");
}

TEST(Report, CollapseExponentBetweenTheLargestAndSmallestModulus) {
  // lambda_lat = 0.01 G^0.4: k = 0.4 whatever the order of the runs.
  std::string text = "# fibnet summary 2\nrun\tG_Pa\tlambda2\tlambda3\n";
  for (double G : {1.0, 100.0, 10.0}) text += "s1_B30_L1.5_G" + fmt(G) + "\t" + fmt(G) + "\t" + fmt(0.01 * std::pow(G, 0.4)) + "\t1\n";
  const Table none = parse_table("refused", "# fibnet summary 2\nrun\tG_Pa\tstatus\n# end\n");
  const Table t = collapse_table(parse_table("runs", text + "# end\n"), none);
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.columns, (std::vector<std::string>{"case", "lat_G100", "lat_G10", "lat_G1", "exponent", "refused"}));
  EXPECT_EQ(t.at(0, "case"), "s1_B30_L1.5");
  EXPECT_EQ(t.at(0, "exponent"), "0.400");
  EXPECT_EQ(t.at(0, "refused"), "none");
}

// A solve that fn-solve refused (its lateral stretch unresolved) is '-' at its G and named; the
// exponent needs both ends; a case refused at every G is still a row.
TEST(Report, CollapseKeepsTheRefusedSolvesAsRefused) {
  const std::string runs = "# fibnet summary 2\nrun\tG_Pa\tlambda2\tlambda3\ns1_B10_L2_G100\t100\t0.02\t0.03\ns1_B10_L2_G1\t1\t" +
                           fmt(0.02 * std::pow(0.01, 0.4)) + "\t0.004\ns1_B30_L2_G10\t10\t0.001\t0.001\n# end\n";
  const std::string refused = "# fibnet summary 2\nrun\tG_Pa\tstatus\ns1_B10_L2_G10\t10\tunresolved\ns1_B30_L2_G100\t100\tunresolved\n"
                              "s1_B30_L2_G1\t1\tunresolved\ns2_B30_L2_G100\t100\tunresolved\ns2_B30_L2_G10\t10\tunresolved\ns2_B30_L2_G1\t1\tunresolved\n# end\n";
  const Table t = collapse_table(parse_table("runs", runs), parse_table("refused", refused));
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.at(0, "lat_G10"), "-");
  EXPECT_EQ(t.at(0, "exponent"), "0.400");  // between G = 100 and 1, where both were solved
  EXPECT_EQ(t.at(0, "refused"), "G10:unresolved");
  EXPECT_EQ(t.at(1, "exponent"), "-");
  EXPECT_EQ(t.at(2, "case"), "s2_B30_L2");  // (in order of case)
  EXPECT_EQ(t.at(2, "refused"), "G100:unresolved,G10:unresolved,G1:unresolved");
  EXPECT_THROW(collapse_table(parse_table("runs", runs), parse_table("refused", "# fibnet summary 2\nrun\tG_Pa\tstatus\n# end\n")), InputError);
}

// make minima: the starts' kinds from their runs' names (the cells' T and N included), minima the
// same within 1e-9 of energy, the starts that found none counted per kind with their status, and
// a refused one-step start (the tables' run) an error.
TEST(Report, MinimaCountsEveryStartAndTheOnesThatFoundNone) {
  const std::string head = "# fibnet summary 2\nrun\tseed\tstable\tenergy\tpoisson\tsigma_tot_11_Pa\tmean_fibre_stretch\n";
  const std::string rows = "s1_d1_G0_nu0.1\t1\t1\t2\t3.0\t300\t1.02\n"
                           "s1_d1_T1_G0_nu0.1\t1\t1\t2.0000000001\t3.0\t300\t1.02\n"     // the one-step minimum
                           "s1_d1_N1_G0_nu0.1\t1\t1\t1.9\t3.2\t310\t1.03\n"             // a lower one
                           "s1_d1_T1_N1_G0_nu0.1\t1\t1\t2.1\t2.9\t290\t1.01\n"          // a higher one
                           "s1_d1_G0_nu0.1_a0.5_r1\t1\t1\t2\t3.0\t300\t1.02\n"
                           "s2_d1_G0_nu0.1\t2\t1\t3\t3.5\t320\t1.04\n";
  const Tables gs = parse_tables("gs", fixtures::stats_text({{"poisson", "NoAg", 3.2, 0.3}, {"sigma_tot_11_Pa", "NoAg", 310, 12},
                                                              {"mean_fibre_stretch", "NoAg", 1.03, 0.01}}), "stats");
  const Table refused = parse_table("refused", "# fibnet summary 2\nrun\tstatus\ns1_d1_G0_nu0.1_k4\tmax_iterations\n"
                                               "s2_d1_G0_nu0.1_k4\tmax_iterations\ns2_d1_T1_G0_nu0.1\tundetermined\n# end\n");
  const std::string md = minima_markdown(parse_table("m", head + rows + "# end\n"), gs, refused);
  EXPECT_NE(md.find("| s1 | 3, from 6 starts (1 max_iterations: none) | 0.3000 | 20.00 | 0.02000 | renumbered cell | 5.3 % |"), std::string::npos) << md;
  EXPECT_NE(md.find("| s2 | 1, from 3 starts (1 max_iterations, 1 undetermined: none) |"), std::string::npos) << md;
  // Pooled over the networks' solved starts, sum (n_i - 1) s_i^2 / sum (n_i - 1): s1's variances
  // (0.012, 50, 5e-5) over 4 degrees of freedom, s2's single solved start none.
  EXPECT_NE(md.find("| SD within a network (pooled over the starts) |  | 0.1095 | 7.07 | 0.00707 | between networks, SD: 0.1000, 0.1 Pa, 0.10000; "
                    "the variance within, of it: 120 %"), std::string::npos) << md;
  EXPECT_NE(md.find("| translated cell | 2 | 1 | 0 | 0 | 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("Of the 7 starts other than the one step, 2 ended in another minimum than the one-step solve's and 3 in none. The largest range "
                    "within a network is 0.3000 in Poisson's ratio and 20.00 Pa in σ11 tot, 1.00 and 1.67 of the between-network 95 % half-widths"),
            std::string::npos) << md;
  EXPECT_NE(md.find("| renumbered cell | 1 | 0 | 1 | 1 | 0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| translated, renumbered cell | 1 | 0 | 1 | 0 | 0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| perturbed by 0.5 | 1 | 1 | 0 | 0 | 0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 4 load steps | 2 | 0 | 0 | 0 | 2 |"), std::string::npos) << md;
  const Table one = parse_table("refused", "# fibnet summary 2\nrun\tstatus\ns1_d1_G0_nu0.1\tmax_iterations\n# end\n");
  EXPECT_THROW(minima_markdown(parse_table("m", head + rows + "# end\n"), gs, one), InputError);
  const Table stranger = parse_table("refused", "# fibnet summary 2\nrun\tstatus\ns3_d1_G0_nu0.1_k2\tmax_iterations\n# end\n");
  EXPECT_THROW(minima_markdown(parse_table("m", head + rows + "# end\n"), gs, stranger), InputError);
  // A start whose name is no run's (run_key.hpp) is refused with the table's line.
  const Table unnamed = parse_table("refused", "# fibnet summary 2\nrun\tstatus\ns1_d1_G0_nu0.1_q4\tmax_iterations\n# end\n");
  try {
    minima_markdown(parse_table("m", head + rows + "# end\n"), gs, unnamed);
    ADD_FAILURE() << "a start named s1_d1_G0_nu0.1_q4 accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "refused:3: run 's1_d1_G0_nu0.1_q4': 'q4' is no field of a run (fn-solve --help lists them)");
  }
  const Table amplitude = parse_table("refused", "# fibnet summary 2\nrun\tstatus\ns1_d1_G0_nu0.1_ax_r1\tmax_iterations\n# end\n");
  try {
    minima_markdown(parse_table("m", head + rows + "# end\n"), gs, amplitude);
    ADD_FAILURE() << "a perturbation amplitude 'x' accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("refused:3: run 's1_d1_G0_nu0.1_ax_r1': the field a ('x') ", 0), 0u) << e.what();
  }
}

// A size grid (fn-stats --grid seed_density,G_Pa) whose means follow y = a + b n^(-1/3) exactly.
std::string size_grid(double a, double b, double sd) {
  std::string s = "# fibnet stats 2\nseed_density\tG_Pa\tn\tmean_fibres\tmean_poisson\tsd_poisson\tci95_half_poisson\n";
  for (double n : {125.0, 1000.0, 8000.0, 64000.0})
    s += fmt(n / 6) + "\t0\t5\t" + fmt(n) + "\t" + fmt(a + b / std::cbrt(n)) + "\t" + fmt(sd) + "\t" + fmt(sd * 1.24) + "\n";
  return s + "# end\n";
}

TEST(Report, SizeFitRecoversAnExactLimitAndJudgesTheLastChange) {
  const std::map<double, std::string> names = {{0, "NoAg"}};
  const Tables t = size_fit_tables(parse_table("g", size_grid(4, -10, 0.05), "stats"), names, 1000.0 / 6);
  const Table& f = t.block("fits");
  ASSERT_EQ(f.rows.size(), 2u);  // poisson: limit and log (the grid has no other variable)
  EXPECT_EQ(f.at(0, "model"), "limit");
  EXPECT_NEAR(f.number(0, "a"), 4, 1e-12);
  EXPECT_NEAR(f.number(0, "b"), -10, 1e-11);
  EXPECT_NEAR(f.number(0, "chi2_dof"), 0, 1e-12);
  EXPECT_GT(f.number(1, "chi2_dof"), 1);  // a log-law does not fit a power law exactly
  // The last change, 10 (1/20 - 1/40) = 0.25, against hypot(0.062, 0.062) = 0.088: not converged.
  EXPECT_NEAR(f.number(0, "change_last"), 0.25, 1e-12);
  EXPECT_EQ(f.at(0, "converged"), "no");
  const Table& c = t.block("curves");
  EXPECT_NEAR(c.number(0, "value"), 4 - 10 / 5.0, 1e-12);  // at the smallest size, n = 125
  // A small spread: converged when the change is within it.
  const Tables u = size_fit_tables(parse_table("g", size_grid(4, -10, 1), "stats"), names, 1000.0 / 6);
  EXPECT_EQ(u.block("fits").at(0, "converged"), "yes");
  EXPECT_NE(size_fit_markdown(u).find("| NoAg | poisson | 4 | 4.000 ± "), std::string::npos);
  // No spread to weight by, or too few sizes: refused.
  EXPECT_THROW(size_fit_tables(parse_table("g", size_grid(4, -10, 0), "stats"), names, 1000.0 / 6), InputError);
  // The calibrated size against the limit: at n = 1000, 4 - 10/10 = 3, a - 1 over the half-width 0.062.
  EXPECT_NEAR(f.number(0, "mean_ref") - f.number(0, "a"), -1, 1e-11);
  EXPECT_NE(size_fit_markdown(t).find(strf("| %.1f (at 1000 fibres) |", -1 / (0.05 * 1.24))), std::string::npos) << size_fit_markdown(t);
  // A drift in ln n that the limit form cannot follow within the spread: the distance to its
  // limit is not given.
  std::string drift = "# fibnet stats 2\nseed_density\tG_Pa\tn\tmean_fibres\tmean_poisson\tsd_poisson\tci95_half_poisson\n";
  for (double n : {125.0, 1000.0, 8000.0, 64000.0, 512000.0})
    drift += fmt(n / 6) + "\t0\t5\t" + fmt(n) + "\t" + fmt(3 + 0.15 * std::log(n) + (n == 8000.0 ? 0.05 : 0)) + "\t0.01\t0.0124\n";
  const std::string md = size_fit_markdown(size_fit_tables(parse_table("g", drift + "# end\n", "stats"), names, 1000.0 / 6));
  EXPECT_NE(md.find("| no | – |"), std::string::npos) << md;
  // A calibrated density that is not among the sizes: refused.
  EXPECT_THROW(size_fit_tables(parse_table("g", size_grid(4, -10, 0.05), "stats"), names, 120), InputError);
}

TEST(Report, SizeCalibrationInterpolatesThePrestretchOfTheTarget) {
  // NoAg nu 2 at p = 1.5, 4 at p = 2.5: 3 at p = 2; the share 20 -> 10 % gives 15 % there.
  const Table g = parse_table("cal",
                              "# fibnet stats 2\nG_Pa\tseed_density\tprestretch\tn\tmean_fibres\tmean_poisson\tci95_half_poisson\tmean_nfm_share\tci95_half_nfm_share\n"
                              "0\t400\t1.5\t5\t3000\t2\t0.1\t0\t0\n0\t400\t2.5\t5\t2000\t4\t0.1\t0\t0\n"
                              "720\t400\t1.5\t5\t3000\t0.3\t0.01\t0.2\t0.01\n720\t400\t2.5\t5\t2000\t0.3\t0.01\t0.1\t0.01\n# end\n",
                              "stats");
  const std::string md = size_calibration_markdown(g, {{0, "NoAg"}, {720, "HiAg"}}, 3);
  EXPECT_NE(md.find("NoAg Poisson's ratio 3 at prestretch 2 (2500 fibres); HiAg share 15.0 %"), std::string::npos) << md;
  EXPECT_NE(size_calibration_markdown(g, {{0, "NoAg"}, {720, "HiAg"}}, 5).find("does not reach 5"), std::string::npos);
}

TEST(Report, WorkPrecisionTakesTheMedianTimeOverRepetitions) {
  auto rep = [](double t) {
    return parse_table("rep", "# fibnet summary 2\nrun\tsigma_tot_11_Pa\tpoisson\tmean_fibre_stretch\titerations\tload_steps\ttime_solve_s\n"
                              "a_c1e-4\t101\t0.5\t1.01\t5\t1\t" + fmt(t) + "\na_w1e-4\t100.5\t0.6\t1.03\t2\t1\t" + fmt(t / 4) +
                              "\na_c1e-9\t100\t0.6\t1.03\t9\t1\t0.2\n# end\n");
  };
  const Table t = work_precision_table({rep(0.1), rep(0.3), rep(0.2)}, "c1e-9");
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.at(0, "method"), "cold");
  EXPECT_EQ(t.at(1, "method"), "warm");
  EXPECT_EQ(t.at(1, "tolerance"), "1e-4");
  EXPECT_DOUBLE_EQ(t.number(0, "max_rel_err_sigma_tot11"), 0.01);
  EXPECT_DOUBLE_EQ(t.number(0, "median_time_s"), 0.2);
  EXPECT_DOUBLE_EQ(t.number(0, "min_time_s"), 0.1);
  EXPECT_DOUBLE_EQ(t.number(0, "max_time_s"), 0.3);
  EXPECT_DOUBLE_EQ(t.number(1, "median_time_s"), 0.05);
  // Repetitions that disagree in their answers are not repetitions.
  Table other = rep(0.1);
  other.rows[0][1] = "102";
  EXPECT_THROW(work_precision_table({rep(0.1), other}, "c1e-9"), InputError);
}

// A cell is one cell: text from a file (a failure's reason) cannot add a column or a row.
TEST(Report, MarkdownCellsCannotForgeColumnsOrRows) {
  fibnet::Markdown md;
  md.header = {"case", "reason"};
  md.rows = {{"G 1e10", "no descent | forged |\n| row | x |"}};
  const std::string s = md.str();
  EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), 3) << s;
  EXPECT_NE(s.find("no descent \\| forged \\| \\| row \\| x \\|"), std::string::npos) << s;
}

// A value that rounds to zero from below is printed as zero; a negative number, a range and a
// hyphenated word keep their '-'.
TEST(Report, MarkdownPrintsNoNegativeZero) {
  fibnet::Markdown md;
  md.header = {"a", "b", "c", "d"};
  md.rows = {{"-0.0 ± 0.0", "-0", "-0.01, -0.000e+00", "1-0.0, one-step, x -0.5, -0.0e-3"}};
  const std::string s = md.str();
  EXPECT_NE(s.find("| 0.0 ± 0.0 | 0 | -0.01, -0.000e+00 | 1-0.0, one-step, x -0.5, -0.0e-3 |"), std::string::npos) << s;
}

// The kinematics table: a column per measure and, beneath it, the counts over the groups of a
// network stretched beyond the affine motion and compressing fewer fibres than it would.
TEST(Report, KinematicsCountsTheGroupsAgainstTheAffineMotion) {
  std::vector<std::tuple<std::string, std::string, double, double>> rows;
  for (const auto& [g, net, affine, comp, acomp] : std::vector<std::tuple<std::string, double, double, double, double>>{
           {"NoAg", 1.02, 0.95, 0.2, 0.5}, {"LoAg", 1.04, 1.05, 0.03, 0.3}}) {
    for (const auto& [v, m] : std::vector<std::pair<std::string, double>>{{"mean_fibre_stretch", net}, {"mean_fibre_stretch_weighted", net},
                                                                          {"affine_mean_fibre_stretch", affine}, {"compression_fraction", comp},
                                                                          {"affine_compression_fraction", acomp}, {"non_affinity", 0.1},
                                                                          {"omega_reference_11", 0.68}, {"omega_deformed_11", 0.75},
                                                                          {"omega_affine_11", 0.77}})
      rows.emplace_back(v, g, m, 0.01);
  }
  const std::string md = kinematics_markdown(parse_tables("s", fixtures::stats_text(rows), "stats"));
  EXPECT_NE(md.find("| NoAg | 5 | 1.0200 ± 0.0100 | 1.0200 ± 0.0100 | 0.9500 ± 0.0100 |"), std::string::npos) << md;
  EXPECT_NE(md.find("above the affine motion's in 1 of 2 groups, and fewer of its fibres are in compression than the affine motion would "
                    "compress in 2 of 2."),
            std::string::npos)
      << md;
}
