#include "minima.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>
#include <utility>

#include "error.hpp"
#include "markdown.hpp"
#include "paper_tables.hpp"
#include "values.hpp"

namespace fibnet {

namespace {

// A start, from its run's name: its kind and, for a perturbation, the amplitude.
struct Start {
  std::string kind;  // "one step", "2 load steps", "strain path", "perturbed", "continuation in G"
  double amplitude = 0;
};
Start start_of(const std::string& run) {
  std::vector<std::string> f;
  for (size_t a = 0, b; a <= run.size(); a = b + 1) f.push_back(run.substr(a, (b = std::min(run.find('_', a), run.size())) - a));
  auto field = [&](char c) -> std::string {
    for (const auto& x : f)
      if (x.size() > 1 && x[0] == c && (std::isdigit(static_cast<unsigned char>(x[1])) || x[1] == '.')) return x.substr(1);
    return "";
  };
  if (f.back() == "cont") return {"continuation in G"};
  if (!field('L').empty()) return {"strain path"};
  if (!field('k').empty()) return {field('k') + " load steps"};
  if (const std::string a = field('a'); !a.empty()) {
    char* end = nullptr;
    const double v = std::strtod(a.c_str(), &end);
    if (*end != '\0' || !std::isfinite(v)) throw InputError("run " + run + ": the perturbation amplitude '" + a + "' is not a number");
    return {"perturbed", v};
  }
  return {"one step"};
}

struct Run {
  Start start;
  double E, nu, sigma, stretch;
};

bool same(double a, double b) { return std::abs(a - b) <= 1e-9 * std::abs(b); }

using Minima = std::vector<std::pair<const Run*, std::vector<std::pair<std::string, int>>>>;
using Basins = std::map<double, std::array<int, 4>>;  // per amplitude: starts, in the one-step minimum, in another, lower

// The distinct minima of one network's runs, lowest energy first, with the starts (by kind, in
// the order of the runs) that reached each; the perturbed starts counted per amplitude against
// the one-step minimum.
Minima distinct_minima(const std::vector<Run>& v, const Run& one, Basins& by_amplitude) {
  Minima minima;
  for (const auto& x : v) {
    auto it = std::find_if(minima.begin(), minima.end(), [&](const auto& y) { return same(x.E, y.first->E); });
    if (it == minima.end()) it = minima.insert(minima.end(), {&x, {}});
    auto& kinds = it->second;
    auto k = std::find_if(kinds.begin(), kinds.end(), [&](const auto& y) { return y.first == x.start.kind; });
    if (k == kinds.end()) k = kinds.insert(kinds.end(), {x.start.kind, 0});
    ++k->second;
    if (x.start.kind == "perturbed") {
      auto& a = by_amplitude[x.start.amplitude];
      ++a[0], same(x.E, one.E) ? ++a[1] : ++a[2];
      a[3] += x.E < one.E && !same(x.E, one.E);
    }
  }
  std::sort(minima.begin(), minima.end(), [](const auto& a, const auto& b) { return a.first->E < b.first->E; });
  return minima;
}

}  // namespace

std::string minima_markdown(const Table& m, const Tables& gs) {
  std::vector<std::string> nets;
  std::map<std::string, std::vector<Run>> by;
  for (size_t r = 0; r < m.rows.size(); ++r) {
    if (m.number(r, "stable") != 1) throw InputError(m.source + ":" + std::to_string(m.row_line[r]) + ": an unstable state among the minima");
    const std::string net = "s" + m.at(r, "seed");
    if (!by.count(net)) nets.push_back(net);
    by[net].push_back({start_of(decode_token(m.at(r, "run"))), m.number(r, "energy"), m.number(r, "poisson"), m.number(r, "sigma_tot_11_Pa"),
                       m.number(r, "mean_fibre_stretch")});
  }
  Markdown found, spread, basin;
  found.header = {"network", "minimum", "energy", "Poisson's ratio", "σ11 tot [Pa]", "mean fibre stretch", "reached from"};
  spread.header = {"network", "distinct minima", "Poisson's ratio range", "σ11 tot range [Pa]", "mean stretch range", "lowest energy from",
                   "one step above it"};
  basin.header = {"perturbation (of each node's shortest fibre)", "starts", "in the one-step minimum", "in another", "of them lower in energy"};
  Basins by_amplitude;
  double pm_ = 0, tm = 0, lm = 0;
  for (const auto& net : nets) {
    const auto& v = by[net];
    auto one = std::find_if(v.begin(), v.end(), [](const Run& x) { return x.start.kind == "one step"; });
    if (one == v.end()) throw InputError(m.source + ": network " + net + " has no one-step start");
    const auto minima = distinct_minima(v, *one, by_amplitude);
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
    const double pr = range(&Run::nu), tr = range(&Run::sigma), lr = range(&Run::stretch);
    pm_ = std::max(pm_, pr), tm = std::max(tm, tr), lm = std::max(lm, lr);
    const Run* lo = minima.front().first;
    std::string lowest;
    for (const auto& [kind, n] : minima.front().second) lowest += (lowest.empty() ? "" : ", ") + kind;
    spread.rows.push_back({net, strf("%zu, from %zu starts", minima.size(), v.size()), strf("%.4f", pr), strf("%.2f", tr), strf("%.5f", lr), lowest,
                           lo->E != 0 ? strf("%.2g %%", 100 * (one->E - lo->E) / lo->E) : "-"});
  }
  spread.rows.push_back({"largest spread", "", strf("%.4f", pm_), strf("%.2f", tm), strf("%.5f", lm),
                         strf("between networks, 95 %% CI: ± %.4f, ± %.1f Pa, ± %.5f", group_stat(gs, "poisson", "NoAg", "ci95_half"),
                              group_stat(gs, "sigma_tot_11_Pa", "NoAg", "ci95_half"), group_stat(gs, "mean_fibre_stretch", "NoAg", "ci95_half")),
                         ""});
  for (const auto& [a, n] : by_amplitude)
    basin.rows.push_back({strf("%g", a), std::to_string(n[0]), std::to_string(n[1]), std::to_string(n[2]), std::to_string(n[3])});
  return found.str() + "\n" + spread.str() + (basin.rows.empty() ? "" : "\n" + basin.str());
}

}  // namespace fibnet
