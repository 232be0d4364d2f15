// The readers of every file kind the tools take, as the fuzzer and the corpus replay drive them.
// On any input each must return or throw InputError (bad input, exit 2); anything else (a crash,
// another exception, a sanitizer report) is a bug.
//   points    fn-generate's seed points          solution  fn-solve's result (fn-summarize)
//   state     fn-solve --state, read by --initial
//   network   fn-prestretch's / fn-solve's input  summary   fn-summarize's table (fn-stats)
//   stats     fn-stats' input as fn-stats uses it: every column as numbers, grouped by the
//             column 'label' (or the first), then the statistics of each group and between groups
//   report    fn-report's inputs: a table file of blocks (fn-stats' output) rendered by each
//             report that takes one, and the claims judged on it
#pragma once
#include <algorithm>
#include <ostream>
#include <string>
#include <vector>

#include "error.hpp"
#include "network_io.hpp"
#include "points.hpp"
#include "network.hpp"
#include "seeds.hpp"
#include "solution.hpp"
#include "state.hpp"
#include "design.hpp"
#include "stats.hpp"
#include "claims.hpp"
#include "calibration.hpp"
#include "markdown.hpp"
#include "paper_tables.hpp"
#include "performance.hpp"
#include "rve_size.hpp"
#include "stability.hpp"
#include "values.hpp"
#include "config.hpp"
#include "minima.hpp"
#include "sensitivity.hpp"
#include "strain_path.hpp"
#include "table.hpp"

namespace fibnet::fuzz {

inline void points(const std::string& name, const std::string& text) { parse_points(name, text); }

inline void network(const std::string& name, const std::string& text) { validate_rve(parse_network(name, text)); }

inline void solution(const std::string& name, const std::string& text) { parse_solution(name, text); }

inline void state(const std::string& name, const std::string& text) { parse_state(name, text); }

inline void summary(const std::string& name, const std::string& text) { parse_table(name, text); }

// fn-stats' design, as fn-stats uses it: grouped by label (or the first column) and paired by
// network (or the group column), every other column described and tested, and the grid's cells.
inline void stats(const std::string& name, const std::string& text) {
  const Table t = parse_table(name, text);
  if (t.columns.size() < 2 || t.rows.empty()) return;
  const std::string group_by = t.has("label") ? "label" : t.columns[0];
  const Design d(t, group_by, t.has("network") ? "network" : group_by);
  for (const auto& column : t.columns) {
    if (column == group_by) continue;
    try {
      const auto g = d.by_group(column);
      for (const auto& v : g) describe(v);
      anova_oneway(g);
      for (size_t i = 0; i + 1 < g.size(); ++i) ttest_two_sample(g[i], g[i + 1]);
      if (g.size() > 1 && d.subjects.size() > 1) {
        const auto p = d.paired(column);
        anova_repeated(p);
        ttest_paired(p[0], p[1]);
      }
      pearson(t.numbers(column), t.numbers(column));
    } catch (const InputError&) {  // a column that is not numeric, a subject not once in each group
    }
  }
  try {
    grid_cells(t, {t.columns[0], t.columns[1]});
  } catch (const InputError&) {
  }
}

inline void report(const std::string& name, const std::string& text) {
  const Tables t = parse_tables(name, text, "stats");
  auto quietly = [](auto&& f) {
    try {
      f();
    } catch (const InputError&) {  // a report that needs what the file lacks refuses it
    }
  };
  quietly([&] { groups_markdown(t); });
  quietly([&] { pressure_markdown(t); });
  quietly([&] { tests_markdown(t); });
  quietly([&] { table_markdown(t); });
  for (const auto& b : t.blocks) {
    quietly([&] { sweep_markdown(b); });
    quietly([&] { size_markdown(b, {{0, "NoAg"}}); });
    quietly([&] { path_markdown(b, {{0, "NoAg"}}); });
    quietly([&] { stability_markdown(b); });
    quietly([&] { accuracy_table(b, "1"); });
    quietly([&] { minima_markdown(b, t, b); });
    quietly([&] { path_increments(b); });
    quietly([&] { increments_markdown(b, {{0, "NoAg"}}); });
    const Values p = parse_values("paper", "noag_poisson = 3\nnfm_share_loag_pct = 3.8\nnfm_share_hiag_pct = 18.6\nsensitivity.share_points = 1\n"
                                           "claim.noag_poisson.abs_tol = 0.3\n");
    quietly([&] { gamma_scan_markdown(p, Reading{"as-read", 6.5e6, 3.8, 35, 0, 110, 720}, b); });
    quietly([&] { scan_markdown(p, {{"NoAg", 0}, {"LoAg", 110}, {"HiAg", 720}}, "B", b); });
    quietly([&] { readings_markdown(p, {Reading{"as-read", 6.5e6, 3.8, 35, 0, 110, 720}}, b); });
    quietly([&] { strain_measures_markdown(p, {{"NoAg", 0}, {"LoAg", 110}, {"HiAg", 720}}, b); });
  }
  Evidence e;
  static const std::vector<Group> design = read_groups(FIBNET_DATA_DIR "/groups.txt");
  e.design = design;
  e.group_stats = t;
  e.sweep_stats = t;
  if (!t.blocks.empty()) e.sweep_grid = t.blocks.front(), e.groups = t.blocks.front();
  const Values paper = parse_values("paper", "noag_poisson = 3\nclaim.noag_poisson.abs_tol = 0.3\n");
  compare(paper, e);  // never throws: what is missing is a verdict
}

// A configuration file (config.hpp) as every reader of one takes it: its entries as numbers
// (the tools' --config), as the reports' values, and as the Makefile's definitions.
inline void config(const std::string& name, const std::string& text) {
  const Config c = parse_config(name, text);
  for (const auto& e : c.entries) {
    try {
      c.number(e);
    } catch (const InputError&) {  // a list of words is a value too, only not a number
    }
  }
  parse_values(name, text);
}

struct Reader {
  const char* name;
  void (*read)(const std::string&, const std::string&);
};
inline void PrintTo(const Reader& r, std::ostream* os) { *os << r.name; }  // (gtest prints a parameter so)
inline const std::vector<Reader>& readers() {
  static const std::vector<Reader> all{{"points", points}, {"network", network}, {"solution", solution}, {"state", state},
                                       {"summary", summary}, {"stats", stats}, {"report", report}, {"config", config}};
  return all;
}

}  // namespace fibnet::fuzz
