#include "minima.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>

#include "error.hpp"
#include "markdown.hpp"
#include "paper_tables.hpp"
#include "run_key.hpp"
#include "values.hpp"

namespace fibnet {

namespace {

// A start, from its run's name: its kind and, for a perturbation, the amplitude.
struct Start {
  std::string kind;  // "one step", "2 load steps", "strain path", "perturbed", "continuation in G"
  double amplitude = 0;
};
Start start_of(const RunKey& key) {
  if (key.has("cont")) return {"continuation in G"};
  if (key.has("L")) return {"strain path"};
  if (const auto k = key.value("k")) return {*k + " load steps"};
  if (const auto a = key.number("a")) return {"perturbed", *a};
  // The same periodic cell described otherwise (geometry/cell.hpp; fn-prestretch's seeds).
  const bool moved = key.has("T"), renumbered = key.has("N");
  if (moved || renumbered) return {moved && renumbered ? "translated, renumbered cell" : moved ? "translated cell" : "renumbered cell"};
  return {"one step"};
}

// Row r's run, from its name (run_key.hpp), errors naming the table and line.
RunKey key_of(const Table& t, size_t r) {
  return run_key(t.source + ":" + std::to_string(t.row_line.empty() ? 0 : t.row_line[r]), decode_token(t.at(r, "run")));
}

struct Run {
  Start start;
  double E, nu, sigma, stretch;
};

bool same(double a, double b) { return std::abs(a - b) <= 1e-9 * std::abs(b); }

using Minima = std::vector<std::pair<const Run*, std::vector<std::pair<std::string, int>>>>;
// Per kind of start other than the one step (a perturbation per amplitude), in the order first
// met: starts, in the one-step minimum, in another, of those lower in energy, in none (refused).
using Basins = std::vector<std::pair<std::string, std::array<int, 5>>>;
std::array<int, 5>& basin(Basins& basins, const std::string& name) {
  auto b = std::find_if(basins.begin(), basins.end(), [&](const auto& y) { return y.first == name; });
  return (b == basins.end() ? basins.insert(basins.end(), {name, {0, 0, 0, 0, 0}}) : b)->second;
}
std::string basin_name(const Start& s) { return s.kind == "perturbed" ? strf("perturbed by %g", s.amplitude) : s.kind; }
// The table's order: the load paths, the perturbations by amplitude, the cells, the continuation.
std::pair<int, double> basin_rank(const std::string& name) {
  static const std::vector<std::string> order = {"2 load steps", "4 load steps", "strain path", "perturbed", "translated cell", "renumbered cell",
                                                 "translated, renumbered cell", "continuation in G"};
  for (size_t i = 0; i < order.size(); ++i)
    if (name.rfind(order[i], 0) == 0) return {static_cast<int>(i), i == 3 ? std::stod(name.substr(13)) : 0.0};
  return {static_cast<int>(order.size()), 0.0};  // (k load steps of another k: last, in the order met)
}

// The distinct minima of one network's runs, lowest energy first, with the starts (by kind, in
// the order of the runs) that reached each; every other start counted against the one-step
// minimum, per kind (a perturbation per amplitude).
Minima distinct_minima(const std::vector<Run>& v, const Run& one, Basins& basins) {
  Minima minima;
  for (const auto& x : v) {
    auto it = std::find_if(minima.begin(), minima.end(), [&](const auto& y) { return same(x.E, y.first->E); });
    if (it == minima.end()) it = minima.insert(minima.end(), {&x, {}});
    auto& kinds = it->second;
    auto k = std::find_if(kinds.begin(), kinds.end(), [&](const auto& y) { return y.first == x.start.kind; });
    if (k == kinds.end()) k = kinds.insert(kinds.end(), {x.start.kind, 0});
    ++k->second;
    if (&x == &one) continue;
    auto& a = basin(basins, basin_name(x.start));
    ++a[0], same(x.E, one.E) ? ++a[1] : ++a[2];
    a[3] += x.E < one.E && !same(x.E, one.E);
  }
  std::sort(minima.begin(), minima.end(), [](const auto& a, const auto& b) { return a.first->E < b.first->E; });
  return minima;
}

}  // namespace

std::string minima_markdown(const Table& m, const Tables& gs, const Table& refused) {
  std::vector<std::string> nets;
  std::map<std::string, std::vector<Run>> by;
  // The starts that ended in no minimum, per network: their statuses, and per kind, their count.
  std::map<std::string, std::map<std::string, int>> none;
  Basins basins;
  for (size_t r = 0; r < refused.rows.size(); ++r) {
    const RunKey run = key_of(refused, r);
    const std::string seed = run.value("s").value_or("");
    if (seed.empty() || seed.find_first_not_of("0123456789") != std::string::npos)
      throw InputError(refused.source + ": run '" + run.name() + "' is not named s<seed>_...");
    const Start start = start_of(run);
    if (start.kind == "one step") throw InputError(refused.source + ": run '" + run.name() + "': the one-step start (the tables' run) found no minimum");
    ++none["s" + seed][refused.at(r, "status")];
    auto& b = basin(basins, basin_name(start));
    ++b[0], ++b[4];
  }
  for (size_t r = 0; r < m.rows.size(); ++r) {
    if (m.number(r, "stable") != 1) throw InputError(m.source + ":" + std::to_string(m.row_line[r]) + ": an unstable state among the minima");
    const std::string net = "s" + m.at(r, "seed");
    if (!by.count(net)) nets.push_back(net);
    by[net].push_back({start_of(key_of(m, r)), m.number(r, "energy"), m.number(r, "poisson"), m.number(r, "sigma_tot_11_Pa"),
                       m.number(r, "mean_fibre_stretch")});
  }
  Markdown found, spread, basin;
  found.header = {"network", "minimum", "energy", "Poisson's ratio", "σ11 tot [Pa]", "mean fibre stretch", "reached from"};
  spread.header = {"network", "distinct minima", "Poisson's ratio range", "σ11 tot range [Pa]", "mean stretch range", "lowest energy from",
                   "one step above it"};
  basin.header = {"start (a perturbation: of each node's shortest fibre)", "starts", "in the one-step minimum", "in another", "of them lower in energy",
                  "in none (fn-solve refused it)"};
  for (const auto& [net, statuses] : none)
    if (!by.count(net)) throw InputError(refused.source + ": network " + net + " has starts that found no minimum and no solved start");
  double pm_ = 0, tm = 0, lm = 0;
  std::array<double, 3> pooled{0, 0, 0};
  double pooled_dof = 0;
  for (const auto& net : nets) {
    const auto& v = by[net];
    auto one = std::find_if(v.begin(), v.end(), [](const Run& x) { return x.start.kind == "one step"; });
    if (one == v.end()) throw InputError(m.source + ": network " + net + " has no one-step start");
    const auto minima = distinct_minima(v, *one, basins);
    int k = 0;
    for (const auto& [x, starts] : minima) {
      std::string from;
      for (const auto& [kind, n] : starts) from += (from.empty() ? "" : ", ") + kind + (n > 1 ? strf(" (%d)", n) : "");
      found.rows.push_back({net, std::to_string(++k), strf("%.10f", x->E), strf("%.4f", x->nu), strf("%.2f", x->sigma), strf("%.5f", x->stretch), from});
    }
    auto range = [&](double Run::*f) {
      double a = v[0].*f, b = a;
      for (const auto& x : v) a = std::min(a, x.*f), b = std::max(b, x.*f);
      return b - a;
    };
    // The variance over the network's solved starts, pooled over the networks below.
    auto variance = [&](double Run::*f) {
      double m = 0, q = 0;
      for (const auto& x : v) m += x.*f;
      m /= v.size();
      for (const auto& x : v) q += (x.*f - m) * (x.*f - m);
      return v.size() > 1 ? q / (v.size() - 1) : 0.0;
    };
    // (pooled: sum (n_i - 1) s_i^2 / sum (n_i - 1), a network of one solved start adding nothing)
    const double dof = v.size() - 1.0;
    pooled[0] += dof * variance(&Run::nu), pooled[1] += dof * variance(&Run::sigma), pooled[2] += dof * variance(&Run::stretch), pooled_dof += dof;
    const double pr = range(&Run::nu), tr = range(&Run::sigma), lr = range(&Run::stretch);
    pm_ = std::max(pm_, pr), tm = std::max(tm, tr), lm = std::max(lm, lr);
    const Run* lo = minima.front().first;
    std::string lowest;
    for (const auto& [kind, n] : minima.front().second) lowest += (lowest.empty() ? "" : ", ") + kind;
    std::string failed;
    int n_failed = 0;
    if (auto it = none.find(net); it != none.end())
      for (const auto& [status, n] : it->second) failed += (failed.empty() ? "" : ", ") + strf("%d ", n) + status, n_failed += n;
    spread.rows.push_back({net, strf("%zu, from %zu starts", minima.size(), v.size() + n_failed) + (failed.empty() ? "" : " (" + failed + ": none)"), strf("%.4f", pr), strf("%.2f", tr), strf("%.5f", lr), lowest,
                           lo->E != 0 ? strf("%.2g %%", 100 * (one->E - lo->E) / lo->E) : "-"});
  }
  spread.rows.push_back({"largest spread", "", strf("%.4f", pm_), strf("%.2f", tm), strf("%.5f", lm),
                         strf("between networks, 95 %% CI: ± %.4f, ± %.1f Pa, ± %.5f", group_stat(gs, "poisson", "NoAg", "ci95_half"),
                              group_stat(gs, "sigma_tot_11_Pa", "NoAg", "ci95_half"), group_stat(gs, "mean_fibre_stretch", "NoAg", "ci95_half")),
                         ""});
  // Each network's reported answer is one of its minima (the one-step start's), so the spread
  // between networks already holds the spread within one once; the share says how much of it.
  const char* var[3] = {"poisson", "sigma_tot_11_Pa", "mean_fibre_stretch"};
  std::array<double, 3> within, between;
  for (int k = 0; k < 3; ++k) within[k] = pooled_dof > 0 ? std::sqrt(pooled[k] / pooled_dof) : 0.0, between[k] = group_stat(gs, var[k], "NoAg", "sd");
  auto share = [&](int k) { return between[k] > 0 ? strf("%.0f %%", 100 * within[k] * within[k] / (between[k] * between[k])) : std::string("-"); };
  spread.rows.push_back({"SD within a network (pooled over the starts)", "", strf("%.4f", within[0]), strf("%.2f", within[1]), strf("%.5f", within[2]),
                         strf("between networks, SD: %.4f, %.1f Pa, %.5f; the variance within, of it: %s, %s, %s", between[0], between[1], between[2],
                              share(0).c_str(), share(1).c_str(), share(2).c_str()),
                         ""});
  std::stable_sort(basins.begin(), basins.end(), [](const auto& a, const auto& b) { return basin_rank(a.first) < basin_rank(b.first); });
  for (const auto& [name, n] : basins)
    basin.rows.push_back({name, std::to_string(n[0]), std::to_string(n[1]), std::to_string(n[2]), std::to_string(n[3]), std::to_string(n[4])});
  // What the tables say, in a sentence that the docs' prose can stand on.
  int starts = 0, left = 0, failed = 0;
  for (const auto& [name, n] : basins) starts += n[0], left += n[2], failed += n[4];
  const double h_nu = group_stat(gs, "poisson", "NoAg", "ci95_half"), h_s = group_stat(gs, "sigma_tot_11_Pa", "NoAg", "ci95_half");
  const std::string summary =
      strf("Of the %d starts other than the one step, %d ended in another minimum than the one-step solve's and %d in none. ", starts, left, failed) +
      strf("The largest range within a network is %.4f in Poisson's ratio and %.2f Pa in σ11 tot, %.2f and %.2f of the between-network 95 %% "
           "half-widths; pooled over the starts, the variance within a network is %s and %s of the variance between networks.\n",
           pm_, tm, h_nu > 0 ? pm_ / h_nu : 0.0, h_s > 0 ? tm / h_s : 0.0, share(0).c_str(), share(1).c_str());
  return found.str() + "\n" + spread.str() + (basin.rows.empty() ? "" : "\n" + basin.str()) + "\n" + summary;
}

}  // namespace fibnet
