#include "paper_tables.hpp"

#include <algorithm>
#include <cmath>

#include "error.hpp"

namespace fibnet {


// ---- statistics files ----------------------------------------------------------------------------
double group_stat(const Tables& stats, const std::string& variable, const std::string& group, const std::string& field) {
  const Table& d = stats.block("describe");
  for (size_t r = 0; r < d.rows.size(); ++r)
    if (d.at(r, "variable") == variable && d.at(r, "group") == group) return d.number(r, field);
  throw InputError(stats.source + ": no statistics of '" + variable + "' in group '" + group + "'");
}


std::vector<std::string> stat_groups(const Tables& stats) {
  const Table& d = stats.block("describe");
  std::vector<std::string> g;
  for (size_t r = 0; r < d.rows.size(); ++r)
    if (std::find(g.begin(), g.end(), d.at(r, "group")) == g.end()) g.push_back(d.at(r, "group"));
  return g;
}


std::string describe_markdown(const Tables& stats, const std::vector<Described>& columns) {
  Markdown md;
  md.header = {"group", "n"};
  for (const auto& c : columns) md.header.push_back(c.header);
  for (const auto& g : stat_groups(stats)) {
    std::vector<std::string> row{g, strf("%.0f", group_stat(stats, columns.front().variable, g, "n"))};
    for (const auto& c : columns) {
      const std::string& v = c.variable;
      const char* f = v.size() > 3 && v.compare(v.size() - 3, 3, "_Pa") == 0 ? "%.1f" : "%.4f";
      row.push_back(pm(group_stat(stats, v, g, "mean"), group_stat(stats, v, g, "ci95_half"), f));
    }
    md.rows.push_back(row);
  }
  return md.str();
}


std::string groups_markdown(const Tables& stats) {
  return describe_markdown(stats, {{"poisson", "Poisson's ratio"}, {"sigma_col_11_Pa", "σ11 col [Pa]"}, {"sigma_nfm_11_Pa", "σ11 nfm [Pa]"},
                                   {"sigma_tot_11_Pa", "σ11 tot [Pa]"}, {"nfm_share", "NFM share"}, {"mean_fibre_stretch", "mean fibre stretch"},
                                   {"J", "J"}});
}


std::string pressure_markdown(const Tables& stats) {
  return describe_markdown(stats, {{"pressure_nfm_Pa", "matrix pressure p [Pa]"}, {"sigma_nfm_11_Pa", "σ11 nfm [Pa]"},
                                   {"sigma_nfm_22_Pa", "σ22 nfm [Pa]"}, {"sigma_nfm_33_Pa", "σ33 nfm [Pa]"},
                                   {"sigma_col_lateral_Pa", "network lateral σ col [Pa]"}, {"J", "J"}});
}


std::string kinematics_markdown(const Tables& stats) {
  // Beneath the table, what it shows about the affine motion, counted over the groups.
  const auto groups = stat_groups(stats);
  int above = 0, fewer = 0;
  for (const auto& g : groups) {
    auto mean = [&](const char* v) { return group_stat(stats, v, g, "mean"); };
    above += mean("mean_fibre_stretch") > mean("affine_mean_fibre_stretch");
    fewer += mean("compression_fraction") < mean("affine_compression_fraction");
  }
  const int n = static_cast<int>(groups.size());
  return describe_markdown(stats, {{"mean_fibre_stretch", "mean fibre stretch"}, {"mean_fibre_stretch_weighted", "length-weighted"},
                                   {"affine_mean_fibre_stretch", "affine"}, {"compression_fraction", "fibres in compression"},
                                   {"affine_compression_fraction", "affine: in compression"}, {"non_affinity", "non-affinity"},
                                   {"omega_reference_11", "Ω11 before"}, {"omega_deformed_11", "Ω11 after"},
                                   {"omega_affine_11", "Ω11 after, affine"}}) +
         strf("\nThe network's mean fibre stretch is above the affine motion's in %d of %d groups, and fewer of its fibres are in "
              "compression than the affine motion would compress in %d of %d.\n",
              above, n, fewer, n);
}


std::string tests_markdown(const Tables& stats) {
  Markdown md;
  md.header = {"test", "on", "statistic", "p (Bonferroni-corrected for the t-tests)"};
  const Table& a = stats.block("anova");
  for (size_t r = 0; r < a.rows.size(); ++r)
    md.rows.push_back({a.at(r, "test") == "oneway" ? "one-way ANOVA (paper)" : "repeated-measures ANOVA (paired)", a.at(r, "variable"),
                       "F(" + a.at(r, "df1") + ", " + a.at(r, "df2") + ") = " + (a.at(r, "F") == "-" ? "-" : strf("%.4g", a.number(r, "F"))),
                       a.at(r, "p") == "-" ? "-" : strf("%.3g", a.number(r, "p"))});
  const Table& t = stats.block("posthoc");
  for (size_t r = 0; r < t.rows.size(); ++r)
    md.rows.push_back({t.at(r, "test") == "two_sample" ? "two-sample t-test (paper)" : "paired t-test", t.at(r, "group_b") + " vs " + t.at(r, "group_a"),
                       "t(" + t.at(r, "df") + ") = " + (t.at(r, "t") == "-" ? "-" : strf("%.4g", t.number(r, "t"))) + strf(", diff = %.5f", t.number(r, "diff")),
                       t.at(r, "p_bonferroni") == "-" ? "-" : strf("%.3g", t.number(r, "p_bonferroni"))});
  return md.str();
}


std::string sweep_markdown(const Table& grid) {
  Markdown md;
  md.header = {"G [Pa]", "ν_m", "n", "σ11 nfm [Pa]", "σ11 col [Pa]", "σ11 tot [Pa]", "Poisson's ratio", "mean fibre stretch", "J"};
  for (size_t r = 0; r < grid.rows.size(); ++r) {
    std::vector<std::string> row{strf("%g", grid.number(r, "G_Pa")), strf("%g", grid.number(r, "nu_m")), grid.at(r, "n")};
    for (const char* v : {"sigma_nfm_11_Pa", "sigma_col_11_Pa", "sigma_tot_11_Pa", "poisson", "mean_fibre_stretch", "J"})
      row.push_back(strf("%.4g", grid.number(r, std::string("mean_") + v)) + " ± " + strf("%.2g", grid.number(r, std::string("sd_") + v)));
    md.rows.push_back(row);
  }
  return md.str();
}


// ---- key numbers -------------------------------------------------------------------------------
std::string key_numbers(const Tables& gs, const Table& grid, const Tables& ss) {
  std::string out;
  const Table& d = gs.block("describe");
  for (size_t r = 0; r < d.rows.size(); ++r) out += "group." + d.at(r, "group") + "." + d.at(r, "variable") + " " + d.at(r, "mean") + "\n";
  for (size_t r = 0; r < grid.rows.size(); ++r)
    for (const auto& c : grid.columns)
      if (c.rfind("mean_", 0) == 0)
        out += strf("sweep.G%g.nu%g.", grid.number(r, "G_Pa"), grid.number(r, "nu_m")) + c.substr(5) + " " + grid.at(r, c) + "\n";
  const Table& p = ss.block("pearson");
  out += "sweep.pearson_r " + p.at(0, "r") + "\n";
  return out;
}

}  // namespace fibnet
