// Shared test inputs of the reports: the tables fn-stats writes, as text, from a few rows.
#pragma once
#include <algorithm>
#include <functional>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "textio.hpp"
#include "values.hpp"

namespace fibnet::fixtures {

// The study's groups, as the pipeline reads them (data/groups.txt).
inline const std::vector<Group>& design() {
  static const std::vector<Group> groups = read_groups(FIBNET_DATA_DIR "/groups.txt");
  return groups;
}

// A group-statistics file as fn-stats writes it (blocks describe, anova, posthoc), from rows of
// (variable, group, mean, ci95_half); columns in the order given by `order`.
inline std::string stats_text(const std::vector<std::tuple<std::string, std::string, double, double>>& rows, bool reversed = false) {
  std::vector<std::string> cols = {"variable", "group", "n", "mean", "sd", "ci95_low", "ci95_high", "ci95_half"};
  if (reversed) std::reverse(cols.begin(), cols.end());
  std::string s = "# fibnet stats 2\n# tool = test\n# block describe: per group\n";
  for (size_t i = 0; i < cols.size(); ++i) s += (i ? "\t" : "") + cols[i];
  s += "\n";
  for (const auto& [v, g, m, h] : rows) {
    std::map<std::string, std::string> val = {{"variable", v}, {"group", g}, {"n", "5"}, {"mean", fmt(m)}, {"sd", "0.1"},
                                              {"ci95_low", fmt(m - h)}, {"ci95_high", fmt(m + h)}, {"ci95_half", fmt(h)}};
    for (size_t i = 0; i < cols.size(); ++i) s += (i ? "\t" : "") + val[cols[i]];
    s += "\n";
  }
  s += "\n\n# block anova: x\ntest\tvariable\tF\tdf1\tdf2\tp\noneway\tmean_fibre_stretch\t900\t2\t12\t1e-13\n";
  s += "\n\n# block posthoc: y\ntest\tvariable\tgroup_a\tgroup_b\tdiff\tt\tdf\tp\tp_bonferroni\n";
  s += "two_sample\tmean_fibre_stretch\tNoAg\tLoAg\t0.02\t20\t8\t1e-8\t3e-8\n";
  return s + "# end\n";
}

// A sweep grid as fn-stats --grid G_Pa,nu_m writes it: a row per (G, nu_m), with the columns
// `columns` (each "mean_<variable>") valued by cell(G, nu_m, column).
inline std::string grid_text(const std::vector<double>& G, const std::vector<double>& nu, const std::vector<std::string>& columns,
                             const std::function<double(double, double, const std::string&)>& cell) {
  std::string s = "# fibnet stats 2\n# tool = test\nG_Pa\tnu_m\tn";
  for (const auto& c : columns) s += "\t" + c;
  s += "\n";
  for (double g : G)
    for (double n : nu) {
      s += fmt(g) + "\t" + fmt(n) + "\t5";
      for (const auto& c : columns) s += "\t" + fmt(cell(g, n, c));
      s += "\n";
    }
  return s + "# end\n";
}

}  // namespace fibnet::fixtures
