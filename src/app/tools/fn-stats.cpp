// fn-stats: a summary table -> per-group mean, SD and 95% CI; one-way ANOVA with Bonferroni-
// corrected post hoc t-tests (the paper's method); and the paired alternative, since the same
// networks appear in every group (doc/model.md 7).
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <cstdio>

#include "cli.hpp"
#include "error.hpp"
#include "design.hpp"
#include "stats.hpp"
#include "table.hpp"

using namespace fibnet;

namespace {
// A statistic the data cannot define is written "-" (gnuplot skips it), with the reason in a
// '# undefined:' line just above.
std::string num(double x, bool defined) { return defined ? fmt(x) : "-"; }
void why_undefined(TableWriter& out, bool defined, const std::string& what, const std::string& why) {
  if (!defined) out.comment("undefined: " + what + ": " + why);
}
const char* const kOneValue = "one value has no spread (n - 1 = 0 degrees of freedom)";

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
// The tool's options.
struct Args {
  std::string input, output, group_by, pair_by, test, columns;
  std::optional<std::string> correlate, grid;
};

// The grid mode: rows grouped by the values of two or more numeric columns, in numeric order
// (a blank line where the first changes, so that gnuplot sees one block per first value).
void write_grid(const Table& t, const Args& a, Header h) {
  const auto keys = csv(*a.grid);
  if (keys.size() < 2) throw InputError("--grid: give two or more columns, A,B[,C...]");
  const auto columns = csv(a.columns);
  std::vector<std::vector<double>> values;
  for (const auto& c : columns) values.push_back(t.numbers(c));
  const auto cells = grid_cells(t, keys);
  h.add("cells", std::to_string(cells.size()));
  TableWriter out(a.output, h);
  std::vector<std::string> cols = keys;
  cols.push_back("n");
  for (const auto& c : columns)
    for (const char* s : {"mean_", "sd_", "ci95_half_"}) cols.push_back(s + c);
  out.block("", "", cols);
  double last = std::numeric_limits<double>::quiet_NaN();
  for (const auto& [key, rows] : cells) {
    if (!std::isnan(last) && key.front() != last) out.gap();
    last = key.front();
    std::vector<std::string> row;
    for (double k : key) row.push_back(fmt(k));
    row.push_back(std::to_string(rows.size()));
    for (const auto& v : values) {
      std::vector<double> x;
      for (size_t r : rows) x.push_back(v[r]);
      const Describe d = describe(x);
      row.insert(row.end(), {fmt(d.mean), num(d.sd, d.spread_defined()), num(d.ci_half, d.spread_defined())});
    }
    why_undefined(out, rows.size() > 1, "sd_ and ci95_half_ of this cell", kOneValue);
    out.row(row);
  }
  out.commit();
}

// The blocks of the group statistics, one function each (the paper's Statistical Analysis,
// doc/model.md 7): per-group description, the ANOVAs of the test column, the post hoc t-tests,
// and Pearson's r.
void write_describe(TableWriter& out, const Design& d, const std::vector<std::string>& columns) {
  out.block("describe", "per-group statistics (95% CI: Student t, n - 1 dof)",
            {"variable", "group", "n", "mean", "sd", "ci95_low", "ci95_high", "ci95_half"});
  for (const auto& column : columns) {
    const auto g = d.by_group(column);
    for (size_t i = 0; i < d.groups.size(); ++i) {
      const Describe x = describe(g[i]);
      const bool s = x.spread_defined();
      why_undefined(out, s, "sd and CI of " + column + " in " + d.groups[i], kOneValue);
      out.row({column, d.groups[i], std::to_string(x.n), fmt(x.mean), num(x.sd, s), num(x.mean - x.ci_half, s), num(x.mean + x.ci_half, s), num(x.ci_half, s)});
    }
  }
}

void write_anova(TableWriter& out, const Design& d, const std::string& test, const std::string& pair_by,
                 const std::vector<std::vector<double>>& paired) {
  out.block("anova", "ANOVA of " + test + " across groups (oneway: the paper's; repeated: paired by " + pair_by + ")",
            {"test", "variable", "F", "df1", "df2", "p"});
  if (d.groups.size() < 2) {  // (one group: nothing to compare; a row that says so)
    why_undefined(out, false, "oneway " + test, "one group (" + d.groups.front() + "): an ANOVA compares two or more");
    out.row({"oneway", test, "-", "-", "-", "-"});
    return;
  }
  const FTest a = anova_oneway(d.by_group(test));
  why_undefined(out, a.defined, "oneway " + test, a.why);
  out.row({"oneway", test, num(a.F, a.defined), fmt(a.df1), fmt(a.df2), num(a.p, a.defined)});
  if (paired.empty()) return;
  const FTest rm = anova_repeated(paired);
  why_undefined(out, rm.defined, "repeated " + test, rm.why);
  out.row({"repeated", test, num(rm.F, rm.defined), fmt(rm.df1), fmt(rm.df2), num(rm.p, rm.defined)});
}

void write_posthoc(TableWriter& out, const Design& d, const std::string& test, const std::vector<std::vector<double>>& paired) {
  const auto& groups = d.groups;
  const int m = static_cast<int>(groups.size() * (groups.size() - 1) / 2);
  out.block("posthoc", "post hoc t-tests of " + test + ", two-sided; p_bonferroni = min(1, p x " + std::to_string(m) + " pairs)",
            {"test", "variable", "group_a", "group_b", "diff", "t", "df", "p", "p_bonferroni"});
  const auto g = d.by_group(test);
  auto row = [&](const char* kind, size_t i, size_t j, const TTest& r) {
    why_undefined(out, r.defined, std::string(kind) + " " + groups[i] + " " + groups[j], r.why);
    out.row({kind, test, groups[i], groups[j], fmt(r.diff), num(r.t, r.defined), fmt(r.df), num(r.p, r.defined), num(bonferroni(r.p, m), r.defined)});
  };
  for (size_t i = 0; i < groups.size(); ++i)
    for (size_t j = i + 1; j < groups.size(); ++j) {
      row("two_sample", i, j, ttest_two_sample(g[j], g[i]));
      if (!paired.empty()) row("paired", i, j, ttest_paired(paired[j], paired[i]));
    }
}

void write_pearson(TableWriter& out, const Table& t, const std::string& spec) {
  const auto xy = csv(spec);
  if (xy.size() != 2) throw InputError("--correlate: give two columns, X,Y");
  const auto x = t.numbers(xy[0]), y = t.numbers(xy[1]);
  const Correlation c = pearson(x, y);
  out.block("pearson", "Pearson correlation over all " + std::to_string(x.size()) + " rows; p from t = r sqrt((n-2)/(1-r^2)), n-2 dof",
            {"test", "x", "y", "n", "r", "p"});
  why_undefined(out, c.defined, "pearson " + xy[0] + " " + xy[1], c.why);
  out.row({"pearson", xy[0], xy[1], std::to_string(x.size()), num(c.r, c.defined), num(c.p, c.defined)});
}

}  // namespace

int main(int argc, char** argv) {
  Tool tool("fn-stats", "--input TABLE --output STATS [options]",
            "Groups the rows of a summary table by one column and pairs them across groups by\n"
            "another. Writes the blocks 'describe' (per-group statistics of the chosen columns),\n"
            "'anova' (one-way and repeated-measures ANOVA of the test column), 'posthoc' (the t-tests,\n"
            "two-sample and paired, Bonferroni-corrected over all pairs of groups) and, with\n"
            "--correlate, 'pearson'.");
  Args a;
  tool.options.add_options()
      ("input,i", po::value(&a.input)->required(), "summary table (fn-summarize)")
      ("output,o", po::value(&a.output)->required(), "output: the statistics")
      ("group-by", po::value(&a.group_by)->default_value("label"), "column that names the group")
      ("pair-by", po::value(&a.pair_by)->default_value("network"), "column that names the subject, or 'none'")
      ("test", po::value(&a.test)->default_value("mean_fibre_stretch"), "column compared across groups")
      ("columns", po::value(&a.columns)->default_value(
          "poisson,J,sigma_col_11_Pa,sigma_nfm_11_Pa,sigma_tot_11_Pa,nfm_share,mean_fibre_stretch"),
          "comma-separated columns to describe per group")
      ("correlate", optional_value(&a.correlate), "X,Y: also Pearson's r of two columns over all rows")
      ("grid", optional_value(&a.grid), "A,B[,C...]: instead, a table over the grid of two or more numeric columns "
          "(a row per (A, B) with n and mean, SD, CI half-width of each column; a blank line after each A, for gnuplot)");
  tool.examples = {"fn-stats --input runs.tsv --pair-by none --columns poisson,nfm_share --output stats.txt"};
  return tool.main(argc, argv, [&](const po::variables_map& vm) {
    tool.check_files({{"input", a.input}}, {{"output", a.output}});
    const Table t = read_table(a.input);
    if (t.rows.empty()) throw InputError(t.source + ": the table has no rows");
    if (a.grid) return write_grid(t, a, tool.header("stats", vm));
    const bool pairing = a.pair_by != "none";
    const Design d(t, a.group_by, pairing ? a.pair_by : a.group_by);
    const std::string& test = a.test;
    const auto paired = pairing && d.groups.size() > 1 && d.subjects.size() > 1 ? d.paired(test) : std::vector<std::vector<double>>{};
    Header h = tool.header("stats", vm);
    h.add("groups", std::to_string(d.groups.size()));
    h.add("subjects", std::to_string(d.subjects.size()));
    TableWriter out(a.output, h);
    write_describe(out, d, csv(a.columns));
    write_anova(out, d, test, pairing ? t.columns[d.pcol] : "none", paired);
    write_posthoc(out, d, test, paired);
    if (d.groups.size() < 2)
      std::fprintf(stderr, "fn-stats: one group (%s): its ANOVA and post hoc tests need two or more, and are left undefined\n", d.groups.front().c_str());
    if (a.correlate) write_pearson(out, t, *a.correlate);
    out.commit();
  });
}
