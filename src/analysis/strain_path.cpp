#include "strain_path.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "error.hpp"
#include "markdown.hpp"
#include "paper_tables.hpp"
#include "values.hpp"

namespace fibnet {

namespace {
std::string name_of(const std::map<double, std::string>& names, double G) {
  auto it = names.find(G);
  return it == names.end() ? strf("G = %g", G) : it->second;
}
}  // namespace

Table path_increments(const Table& path) {
  // The steps of each network and matrix, in order of lambda_1.
  struct Step {
    double l1, lat, tot, col, nfm;
  };
  std::map<std::tuple<std::string, double, double>, std::vector<Step>> runs;
  std::map<std::tuple<std::string, double, double>, std::string> seed;
  for (size_t r = 0; r < path.rows.size(); ++r) {
    const auto key = std::make_tuple(path.at(r, "network"), path.number(r, "G_Pa"), path.number(r, "nu_m"));
    runs[key].push_back({path.number(r, "lambda1"), 0.5 * (path.number(r, "lambda2") + path.number(r, "lambda3")), path.number(r, "sigma_tot_11_Pa"),
                         path.number(r, "sigma_col_11_Pa"), path.number(r, "sigma_nfm_11_Pa")});
    seed[key] = path.at(r, "seed");
  }
  Table t;
  t.columns = {"network", "seed", "G_Pa", "nu_m", "lambda_from", "lambda_to", "tangent_tot_Pa", "tangent_col_Pa", "tangent_nfm_Pa", "poisson_incremental"};
  for (auto& [key, steps] : runs) {
    std::sort(steps.begin(), steps.end(), [](const Step& a, const Step& b) { return a.l1 < b.l1; });
    Step prev{1, 1, 0, 0, 0};  // the stress-free reference
    for (const Step& s : steps) {
      const double d = s.l1 - prev.l1;
      if (!(d > 0)) throw InputError(path.source + ": two steps of " + std::get<0>(key) + " at lambda_1 = " + fmt(s.l1));
      t.rows.push_back({std::get<0>(key), seed[key], fmt(std::get<1>(key)), fmt(std::get<2>(key)), fmt(prev.l1), fmt(s.l1), fmt((s.tot - prev.tot) / d),
                        fmt((s.col - prev.col) / d), fmt((s.nfm - prev.nfm) / d), fmt(-(s.lat - prev.lat) / d)});
      prev = s;
    }
  }
  return t;
}

std::string increments_markdown(const Table& g, const std::map<double, std::string>& names) {
  Markdown md;
  md.header = {"group", "interval of λ1", "n", "tangent σ11 tot [Pa]", "tangent σ11 col [Pa]", "tangent σ11 nfm [Pa]", "incremental Poisson's ratio"};
  std::map<double, std::vector<size_t>> by_G;
  std::vector<double> order;
  for (size_t r = 0; r < g.rows.size(); ++r) {
    const double G = g.number(r, "G_Pa");
    if (!by_G.count(G)) order.push_back(G);
    by_G[G].push_back(r);
  }
  std::string lines;
  for (double G : order) {
    const auto& rows = by_G[G];
    double from = 1;
    for (size_t r : rows) {
      const double to = g.number(r, "lambda_to");
      md.rows.push_back({name_of(names, G), strf("%.4g-%.4g", from, to), g.at(r, "n"), pm(g.number(r, "mean_tangent_tot_Pa"), g.number(r, "ci95_half_tangent_tot_Pa"), "%.0f"),
                         pm(g.number(r, "mean_tangent_col_Pa"), g.number(r, "ci95_half_tangent_col_Pa"), "%.0f"),
                         pm(g.number(r, "mean_tangent_nfm_Pa"), g.number(r, "ci95_half_tangent_nfm_Pa"), "%.0f"),
                         pm(g.number(r, "mean_poisson_incremental"), g.number(r, "ci95_half_poisson_incremental"), "%.3f")});
      from = to;
    }
    const size_t a = rows.front(), b = rows.back();
    auto ratio = [&](const char* c) {
      const double x = g.number(a, c);
      return x != 0 ? strf("%.2f", g.number(b, c) / x) : std::string("-");
    };
    lines += strf("%s: the last interval's tangent stiffness is %s times the first's (network %s, matrix %s); the incremental "
                  "Poisson's ratio goes from %.3f to %.3f.\n",
                  name_of(names, G).c_str(), ratio("mean_tangent_tot_Pa").c_str(), ratio("mean_tangent_col_Pa").c_str(),
                  ratio("mean_tangent_nfm_Pa").c_str(), g.number(a, "mean_poisson_incremental"), g.number(b, "mean_poisson_incremental"));
  }
  return md.str() + "\n" + lines;
}

Table path_vs_one_step(const Table& path, const Table& one, double lambda1) {
  std::map<std::pair<std::string, double>, size_t> one_at;
  for (size_t r = 0; r < one.rows.size(); ++r) one_at[{one.at(r, "network"), one.number(r, "G_Pa")}] = r;
  Table t;
  t.columns = {"network", "group", "poisson_path", "poisson_one_step", "d_poisson", "sigma_tot_11_path_Pa", "sigma_tot_11_one_step_Pa",
               "d_sigma_rel", "mean_stretch_path", "mean_stretch_one_step", "energy_path", "energy_one_step", "d_energy_rel"};
  for (size_t r = 0; r < path.rows.size(); ++r) {
    if (std::abs(path.number(r, "lambda1") - lambda1) > 1e-12) continue;
    auto it = one_at.find({path.at(r, "network"), path.number(r, "G_Pa")});
    if (it == one_at.end()) throw InputError(one.source + ": no one-step solve of " + path.at(r, "network") + " at G = " + path.at(r, "G_Pa"));
    const size_t q = it->second;
    auto v = [&](const Table& x, size_t i, const char* k) { return x.number(i, k); };
    auto rel = [](double a, double b) { return b != 0 ? strf("%.3g", (a - b) / b) : std::string("-"); };
    t.rows.push_back({"s" + path.at(r, "seed"), path.at(r, "label"), strf("%.6g", v(path, r, "poisson")), strf("%.6g", v(one, q, "poisson")),
                      strf("%.3g", v(path, r, "poisson") - v(one, q, "poisson")), strf("%.6g", v(path, r, "sigma_tot_11_Pa")),
                      strf("%.6g", v(one, q, "sigma_tot_11_Pa")),
                      rel(v(path, r, "sigma_tot_11_Pa"), v(one, q, "sigma_tot_11_Pa")),
                      strf("%.6g", v(path, r, "mean_fibre_stretch")), strf("%.6g", v(one, q, "mean_fibre_stretch")),
                      strf("%.10g", v(path, r, "energy")), strf("%.10g", v(one, q, "energy")),
                      rel(v(path, r, "energy"), v(one, q, "energy"))});
  }
  return t;
}

std::string path_markdown(const Table& grid, const std::map<double, std::string>& group_names) {
  Markdown md;
  md.header = {"group", "λ1", "n", "Poisson's ratio", "σ11 tot [Pa]", "σ11 col [Pa]", "σ11 nfm [Pa]", "mean fibre stretch"};
  for (size_t r = 0; r < grid.rows.size(); ++r) {
    const double G = grid.number(r, "G_Pa");
    std::vector<std::string> row{name_of(group_names, G), strf("%.4g", grid.number(r, "lambda1")), grid.at(r, "n")};
    for (auto [v, f] : std::vector<std::pair<std::string, const char*>>{{"poisson", "%.4f"}, {"sigma_tot_11_Pa", "%.1f"}, {"sigma_col_11_Pa", "%.1f"},
                                                                        {"sigma_nfm_11_Pa", "%.1f"}, {"mean_fibre_stretch", "%.4f"}})
      row.push_back(pm(grid.number(r, "mean_" + v), grid.number(r, "ci95_half_" + v), f));
    md.rows.push_back(row);
  }
  return md.str();
}

}  // namespace fibnet
