// fn-stats: a summary table -> per-group mean, SD and 95% CI; one-way ANOVA with Bonferroni-
// corrected post hoc t-tests (the paper's method); and the paired alternative, since the same
// networks appear in every group (doc/model.md 7).
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "cli.hpp"
#include "error.hpp"
#include "stats.hpp"
#include "table.hpp"

using namespace fibnet;

namespace {
// A statistic the data cannot define is written "-" (gnuplot skips it), with the reason in a
// '# undefined:' line just above.
std::string num(double x, bool defined) { return defined ? fmt(x) : "-"; }
void why_undefined(AtomicFile& out, bool defined, const std::string& what, const std::string& why) {
  if (!defined) out.printf("# undefined: %s: %s\n", what.c_str(), why.c_str());
}

std::vector<std::string> csv(const std::string& s) {
  std::vector<std::string> out;
  size_t a = 0;
  while (a <= s.size()) {
    size_t b = s.find(',', a);
    if (b == std::string::npos) b = s.size();
    if (b > a) out.push_back(s.substr(a, b - a));
    a = b + 1;
  }
  return out;
}
// The grid mode: rows grouped by the values of two numeric columns, in numeric order.
void write_grid(const Table& t, const po::variables_map& vm, Header h) {
  const auto ab = csv(vm["grid"].as<std::string>());
  if (ab.size() != 2) throw InputError("--grid: give two columns, A,B");
  const auto A = t.numbers(ab[0]), B = t.numbers(ab[1]);
  const auto columns = csv(vm["columns"].as<std::string>());
  std::vector<std::vector<double>> values;
  for (const auto& c : columns) values.push_back(t.numbers(c));
  std::map<std::pair<double, double>, std::vector<size_t>> cells;
  for (size_t r = 0; r < t.rows.size(); ++r) cells[{A[r], B[r]}].push_back(r);
  h.add("cells", std::to_string(cells.size()));
  AtomicFile out(vm["output"].as<std::string>());
  h.write(out);
  std::string cols = ab[0] + " " + ab[1] + " n";
  for (const auto& c : columns) cols += " mean_" + c + " sd_" + c + " ci95_half_" + c;
  out.printf("# columns = %s\n", cols.c_str());
  double last = std::numeric_limits<double>::quiet_NaN();
  for (const auto& [key, rows] : cells) {
    if (!std::isnan(last) && key.first != last) out.printf("\n");
    last = key.first;
    out.printf("%s %s %zu", fmt(key.first).c_str(), fmt(key.second).c_str(), rows.size());
    for (const auto& v : values) {
      std::vector<double> x;
      for (size_t r : rows) x.push_back(v[r]);
      const Describe d = describe(x);
      out.printf(" %s %s %s", fmt(d.mean).c_str(), fmt(d.sd).c_str(), fmt(d.ci_half).c_str());
    }
    out.printf("\n");
  }
  out.printf("# end\n");
  out.commit();
}

}  // namespace

int main(int argc, char** argv) {
  Tool tool("fn-stats", "--input TABLE --output STATS [options]",
            "Groups the rows of a summary table by one column and pairs them across groups by\n"
            "another. Writes three blocks: per-group statistics of the chosen columns; the one-way\n"
            "and repeated-measures ANOVA of the test column; and the post hoc t-tests, two-sample\n"
            "and paired, with Bonferroni correction over all pairs of groups.");
  tool.options.add_options()
      ("input,i", po::value<std::string>()->required(), "summary table (fn-summarize)")
      ("output,o", po::value<std::string>()->required(), "output: the statistics")
      ("group-by", po::value<std::string>()->default_value("label"), "column that names the group")
      ("pair-by", po::value<std::string>()->default_value("network"), "column that names the subject, or 'none'")
      ("test", po::value<std::string>()->default_value("mean_fibre_stretch"), "column compared across groups")
      ("columns", po::value<std::string>()->default_value(
          "poisson,J,sigma_col_11_Pa,sigma_nfm_11_Pa,sigma_tot_11_Pa,nfm_share,mean_fibre_stretch"),
          "comma-separated columns to describe per group")
      ("correlate", po::value<std::string>(), "X,Y: also Pearson's r of two columns over all rows")
      ("grid", po::value<std::string>(), "A,B: instead, a table over the grid of two numeric columns "
          "(a row per (A, B) with n and mean, SD, CI half-width of each column; a blank line after each A, for gnuplot)");
  return tool.main(argc, argv, [&](const po::variables_map& vm) {
    check_run_files({{"input", vm["input"].as<std::string>()}}, {{"output", vm["output"].as<std::string>()}});
    const Table t = read_table(vm["input"].as<std::string>());
    if (t.rows.empty()) throw InputError(t.source + ": the table has no rows");
    if (vm.count("grid")) return write_grid(t, vm, tool.header("stats", vm));
    const int gcol = t.column(vm["group-by"].as<std::string>());
    const bool pairing = vm["pair-by"].as<std::string>() != "none";
    const int pcol = pairing ? t.column(vm["pair-by"].as<std::string>()) : gcol;
    // Groups in order of first appearance; subjects likewise.
    std::vector<std::string> groups, subjects;
    for (const auto& row : t.rows) {
      if (std::find(groups.begin(), groups.end(), row[gcol]) == groups.end()) groups.push_back(row[gcol]);
      if (std::find(subjects.begin(), subjects.end(), row[pcol]) == subjects.end()) subjects.push_back(row[pcol]);
    }
    auto by_group = [&](const std::string& column) {
      const auto x = t.numbers(column);
      std::vector<std::vector<double>> g(groups.size());
      for (size_t r = 0; r < t.rows.size(); ++r)
        g[std::find(groups.begin(), groups.end(), t.rows[r][gcol]) - groups.begin()].push_back(x[r]);
      return g;
    };
    // Paired values: [group][subject], requiring each subject once in each group.
    auto paired = [&](const std::string& column) {
      const auto x = t.numbers(column);
      std::vector<std::vector<double>> g(groups.size(), std::vector<double>(subjects.size()));
      std::vector<std::vector<int>> count(groups.size(), std::vector<int>(subjects.size(), 0));
      for (size_t r = 0; r < t.rows.size(); ++r) {
        size_t gi = std::find(groups.begin(), groups.end(), t.rows[r][gcol]) - groups.begin();
        size_t si = std::find(subjects.begin(), subjects.end(), t.rows[r][pcol]) - subjects.begin();
        g[gi][si] = x[r];
        ++count[gi][si];
      }
      for (size_t gi = 0; gi < groups.size(); ++gi)
        for (size_t si = 0; si < subjects.size(); ++si)
          if (count[gi][si] != 1)
            throw InputError(t.source + ": subject '" + subjects[si] + "' appears " + std::to_string(count[gi][si]) + " times in group '" + groups[gi] + "'; pairing needs exactly once");
      return g;
    };

    Header h = tool.header("stats", vm);
    h.add("groups", std::to_string(groups.size()));
    h.add("subjects", std::to_string(subjects.size()));
    AtomicFile out(vm["output"].as<std::string>());
    h.write(out);
    out.printf("# block 0: per-group statistics (95%% CI: Student t, n - 1 dof)\n");
    out.printf("# columns = variable group n mean sd ci95_low ci95_high ci95_half\n");
    for (const auto& column : csv(vm["columns"].as<std::string>())) {
      const auto g = by_group(column);
      for (size_t i = 0; i < groups.size(); ++i) {
        const Describe d = describe(g[i]);
        out.printf("%s %s %d %s %s %s %s %s\n", column.c_str(), groups[i].c_str(), d.n, fmt(d.mean).c_str(),
                   fmt(d.sd).c_str(), fmt(d.mean - d.ci_half).c_str(), fmt(d.mean + d.ci_half).c_str(), fmt(d.ci_half).c_str());
      }
    }
    const std::string test = vm["test"].as<std::string>();
    out.printf("\n\n# block 1: ANOVA of %s across groups (oneway: the paper's; repeated: paired by %s)\n", test.c_str(), pairing ? t.columns[pcol].c_str() : "none");
    out.printf("# columns = test variable F df1 df2 p\n");
    const FTest a = anova_oneway(by_group(test));
    why_undefined(out, a.defined, "oneway " + test, a.why);
    out.printf("oneway %s %s %s %s %s\n", test.c_str(), num(a.F, a.defined).c_str(), fmt(a.df1).c_str(), fmt(a.df2).c_str(), num(a.p, a.defined).c_str());
    const auto pg = pairing && groups.size() > 1 && subjects.size() > 1 ? paired(test) : std::vector<std::vector<double>>{};
    if (!pg.empty()) {
      const FTest rm = anova_repeated(pg);
      why_undefined(out, rm.defined, "repeated " + test, rm.why);
      out.printf("repeated %s %s %s %s %s\n", test.c_str(), num(rm.F, rm.defined).c_str(), fmt(rm.df1).c_str(), fmt(rm.df2).c_str(), num(rm.p, rm.defined).c_str());
    }
    out.printf("\n\n# block 2: post hoc t-tests of %s, two-sided; p_bonferroni = min(1, p x %zu pairs)\n", test.c_str(), groups.size() * (groups.size() - 1) / 2);
    out.printf("# columns = test variable group_a group_b diff t df p p_bonferroni\n");
    const int m = static_cast<int>(groups.size() * (groups.size() - 1) / 2);
    const auto g = by_group(test);
    for (size_t i = 0; i < groups.size(); ++i)
      for (size_t j = i + 1; j < groups.size(); ++j) {
        const TTest r = ttest_two_sample(g[j], g[i]);
        why_undefined(out, r.defined, "two_sample " + groups[i] + " " + groups[j], r.why);
        out.printf("two_sample %s %s %s %s %s %s %s %s\n", test.c_str(), groups[i].c_str(), groups[j].c_str(), fmt(r.diff).c_str(),
                   num(r.t, r.defined).c_str(), fmt(r.df).c_str(), num(r.p, r.defined).c_str(), num(bonferroni(r.p, m), r.defined).c_str());
        if (pg.empty()) continue;
        const TTest s = ttest_paired(pg[j], pg[i]);
        why_undefined(out, s.defined, "paired " + groups[i] + " " + groups[j], s.why);
        out.printf("paired %s %s %s %s %s %s %s %s\n", test.c_str(), groups[i].c_str(), groups[j].c_str(), fmt(s.diff).c_str(),
                   num(s.t, s.defined).c_str(), fmt(s.df).c_str(), num(s.p, s.defined).c_str(), num(bonferroni(s.p, m), s.defined).c_str());
      }
    if (vm.count("correlate")) {
      const auto xy = csv(vm["correlate"].as<std::string>());
      if (xy.size() != 2) throw InputError("--correlate: give two columns, X,Y");
      const auto x = t.numbers(xy[0]), y = t.numbers(xy[1]);
      const Correlation c = pearson(x, y);
      out.printf("\n\n# block 3: Pearson correlation over all %zu rows; p from t = r sqrt((n-2)/(1-r^2)), n-2 dof\n", x.size());
      out.printf("# columns = test x y n r p\n");
      why_undefined(out, c.defined, "pearson " + xy[0] + " " + xy[1], c.why);
      out.printf("pearson %s %s %zu %s %s\n", xy[0].c_str(), xy[1].c_str(), x.size(), num(c.r, c.defined).c_str(), num(c.p, c.defined).c_str());
    }
    out.printf("# end\n");
    out.commit();
  });
}
