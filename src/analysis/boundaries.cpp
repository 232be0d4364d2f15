#include "boundaries.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <tuple>

#include "error.hpp"
#include "markdown.hpp"
#include "paper_tables.hpp"

namespace fibnet {

std::string boundaries_markdown(const Tables& affine, const Tables& periodic, const Settings& names) {
  const std::vector<Described> vars = {{"poisson", "Poisson's ratio"},
                                       {"J", "J"},
                                       {"sigma_tot_11_Pa", "σ11 tot [Pa]"},
                                       {"nfm_share", "NFM share"},
                                       {"mean_fibre_stretch", "mean fibre stretch"},
                                       {"mean_fibre_stretch_weighted", "length-weighted fibre stretch"},
                                       {"non_affinity", "non-affinity"},
                                       {"omega_deformed_11", "Ω11 after"},
                                       {"interior_degree", "mean interior degree"}};
  Markdown md;
  md.header = {"group", "variable", names.first + " (mean ± 95% CI)", names.second + " (mean ± 95% CI)", names.second + " − " + names.first, "in standard errors"};
  for (const auto& g : stat_groups(affine)) {
    const auto pg = stat_groups(periodic);
    if (std::find(pg.begin(), pg.end(), g) == pg.end()) throw InputError(periodic.source + ": no group '" + g + "' (the " + names.first + "'s file has it)");
    for (const auto& v : vars) {
      const bool pa = v.variable.size() > 3 && v.variable.compare(v.variable.size() - 3, 3, "_Pa") == 0;
      const char* f = pa ? "%.1f" : "%.4f";
      auto stat = [&](const Tables& t, const char* field) { return group_stat(t, v.variable, g, field); };
      const double ma = stat(affine, "mean"), mp = stat(periodic, "mean");
      const double se = std::hypot(stat(affine, "sd") / std::sqrt(stat(affine, "n")), stat(periodic, "sd") / std::sqrt(stat(periodic, "n")));
      md.rows.push_back({g, v.header, pm(ma, stat(affine, "ci95_half"), f), pm(mp, stat(periodic, "ci95_half"), f), strf(f, mp - ma),
                         se > 0 ? strf("%.1f", (mp - ma) / se) : std::string("–")});
    }
  }
  return md.str();
}

std::string boundary_claims_markdown(const std::vector<Claim>& affine, const std::vector<Claim>& periodic, const Settings& names) {
  if (affine.size() != periodic.size()) throw InputError("the two settings give different claims");
  Markdown md;
  md.header = {"claim", "paper", names.first + names.first_note, "holds", names.second, "holds"};
  std::vector<std::string> differ;
  for (size_t i = 0; i < affine.size(); ++i) {
    const Claim &a = affine[i], &p = periodic[i];
    if (a.claim != p.claim) throw InputError("the two settings' claims are not in the same order");
    md.rows.push_back({a.claim, a.paper, a.ours, verdict_name(a.verdict), p.ours, verdict_name(p.verdict)});
    if (a.verdict != p.verdict) differ.push_back(a.claim + " (" + verdict_name(a.verdict) + " → " + verdict_name(p.verdict) + ")");
  }
  auto capital = [](std::string n) { return n.empty() ? n : static_cast<char>(std::toupper(static_cast<unsigned char>(n[0]))) + n.substr(1); };
  std::string s = md.str() + "\n" + capital(names.first) + ": " + claims_count(affine) + "\n\n" + capital(names.second) + ": " + claims_count(periodic) + "\n\n";
  if (differ.empty()) return s + "No verdict differs between the two.\n";
  s += strf("%zu verdict%s differ%s: ", differ.size(), differ.size() == 1 ? "" : "s", differ.size() == 1 ? "s" : "");
  for (size_t i = 0; i < differ.size(); ++i) s += (i ? "; " : "") + differ[i];
  return s + ".\n";
}

std::string alignment_markdown(const std::vector<NetworkRecord>& networks) {
  std::set<std::pair<double, double>> cells;
  for (const auto& n : networks) cells.insert({n.density, n.prestretch});
  struct Summary {
    int n = 0;
    double fibres = 0, m11 = 0, s11 = 0, m22 = 0, s22 = 0;
  };
  auto summarise = [&](double d, double p, bool periodic) {
    Summary s;
    std::vector<double> o11, o22;
    for (const auto& n : networks)
      if (n.density == d && n.prestretch == p && n.periodic == periodic) ++s.n, s.fibres += n.fibres, o11.push_back(n.omega11), o22.push_back(n.omega22);
    if (s.n == 0) return s;
    s.fibres /= s.n;
    auto mean_sd = [](const std::vector<double>& x, double& m, double& sd) {
      m = 0;
      for (double v : x) m += v / static_cast<double>(x.size());
      double ss = 0;
      for (double v : x) ss += (v - m) * (v - m);
      sd = x.size() > 1 ? std::sqrt(ss / static_cast<double>(x.size() - 1)) : NAN;
    };
    mean_sd(o11, s.m11, s.s11);
    mean_sd(o22, s.m22, s.s22);
    return s;
  };
  Markdown md;
  md.header = {"seed density", "prestretch", "clipped: n, fibres", "clipped Ω11 (mean ± SD)", "periodic: n, fibres", "periodic Ω11 (mean ± SD)",
               "difference in the clipped SD", "in standard errors", "Ω22: clipped, periodic"};
  int within = 0, compared = 0;
  double worst = 0;
  std::string worst_at;
  for (const auto& [d, p] : cells) {
    const Summary c = summarise(d, p, false), q = summarise(d, p, true);
    if (c.n < 2 || q.n < 2) throw InputError(strf("alignment: at seed density %g, prestretch %g: %d clipped and %d periodic networks (need 2 of each)", d, p, c.n, q.n));
    const double in_sd = (q.m11 - c.m11) / c.s11, se = std::hypot(c.s11 / std::sqrt(c.n), q.s11 / std::sqrt(q.n));
    ++compared, within += std::abs(in_sd) <= 1;
    if (std::abs(in_sd) > std::abs(worst)) worst = in_sd, worst_at = strf("seed density %g, prestretch %g", d, p);
    md.rows.push_back({strf("%g", d), strf("%g", p), strf("%d, %.0f", c.n, c.fibres), strf("%.4f ± %.4f", c.m11, c.s11), strf("%d, %.0f", q.n, q.fibres),
                       strf("%.4f ± %.4f", q.m11, q.s11), strf("%.2f", in_sd), strf("%.2f", (q.m11 - c.m11) / se), strf("%.4f, %.4f", c.m22, q.m22)});
  }
  return md.str() + strf("\nThe periodic networks' Ω11 is within one network-to-network SD of the clipped networks' at %d of %d (seed density, "
                         "prestretch) pairs; the largest difference is %.2f SD (at %s).\n",
                         within, compared, worst, worst_at.c_str());
}

namespace {
// The size-fit row of (group, variable, model).
size_t fit_row(const Tables& fits, const std::string& group, const std::string& variable, const std::string& model) {
  const Table& f = fits.block("fits");
  for (size_t r = 0; r < f.rows.size(); ++r)
    if (f.at(r, "group") == group && f.at(r, "variable") == variable && f.at(r, "model") == model) return r;
  throw InputError(fits.source + ": no fit of " + group + " " + variable + " (" + model + ")");
}
// The grid row of group G at its largest size (fibre count), and at the size nearest n fibres.
size_t largest(const Table& g, double G) {
  size_t best = g.rows.size();
  for (size_t r = 0; r < g.rows.size(); ++r)
    if (g.number(r, "G_Pa") == G && (best == g.rows.size() || g.number(r, "mean_fibres") > g.number(best, "mean_fibres"))) best = r;
  if (best == g.rows.size()) throw InputError(g.source + strf(": no rows at G = %g Pa", G));
  return best;
}
}  // namespace

std::string boundary_answer_markdown(const Table& ag, const Tables& af, const Table& pg, const Tables& pf, const std::map<double, std::string>& names) {
  std::string s;
  for (const auto& [G, name] : names) {
    const size_t ra = largest(ag, G), rp = largest(pg, G);
    const size_t fa = fit_row(af, name, "poisson", "log"), fp = fit_row(pf, name, "poisson", "log");
    const Table &A = af.block("fits"), &P = pf.block("fits");
    auto value = [](const Table& g, size_t r) {
      return strf("%.3f ± %.3f at %.0f fibres", g.number(r, "mean_poisson"), g.number(r, "ci95_half_poisson"), g.number(r, "mean_fibres"));
    };
    auto change = [](const Table& f, size_t r) {
      return strf("%s (change between its two largest sizes %+.3f ± %.3f)", f.at(r, "converged") == "yes" ? "converged" : "not converged",
                  f.number(r, "change_last"), f.number(r, "ci95_change_last"));
    };
    const bool ca = A.at(fa, "converged") == "yes", cp = P.at(fp, "converged") == "yes";
    s += strf("**%s.** Poisson's ratio, affine boundary: %s, %s; drift %.3f ± %.3f per e-fold of n. Periodic: %s, %s; drift %.3f ± %.3f per e-fold. ",
              name.c_str(), value(ag, ra).c_str(), change(A, fa).c_str(), A.number(fa, "b"), A.number(fa, "se_b"), value(pg, rp).c_str(),
              change(P, fp).c_str(), P.number(fp, "b"), P.number(fp, "se_b"));
    const double diff = pg.number(rp, "mean_poisson") - ag.number(ra, "mean_poisson");
    const double ci = std::hypot(pg.number(rp, "ci95_half_poisson"), ag.number(ra, "ci95_half_poisson"));
    // ("converged": the change between the two largest sizes within its 95% half-width.)
    if (!ca && cp) s += "The change with size appears under the affine boundary only.";
    else if (!ca && !cp) s += "Under both boundaries the ratio still changes between the two largest sizes.";
    else if (ca && cp) s += "Under both boundaries the change between the two largest sizes is within its half-width.";
    else s += "The ratio still changes between the two largest sizes on periodic RVEs only.";
    s += strf(" At each series' largest size (%.0f and %.0f fibres) periodic − affine = %+.3f ± %.3f (%s).", pg.number(rp, "mean_fibres"),
              ag.number(ra, "mean_fibres"), diff, ci, std::abs(diff) <= ci ? "within the 95% half-width" : "outside the 95% half-width");
    const double db = P.number(fp, "b") - A.number(fa, "b"), se = std::hypot(P.number(fp, "se_b"), A.number(fa, "se_b"));
    s += strf(" Drift, periodic − affine: %+.3f ± %.3f per e-fold (%.1f standard errors).", db, se, se > 0 ? db / se : 0.0);
    // At each seed density both series have: which is larger, and by more than the CIs.
    int sizes = 0, above = 0, apart = 0;
    for (size_t r = 0; r < ag.rows.size(); ++r) {
      if (ag.number(r, "G_Pa") != G) continue;
      for (size_t q = 0; q < pg.rows.size(); ++q)
        if (pg.number(q, "G_Pa") == G && pg.number(q, "seed_density") == ag.number(r, "seed_density")) {
          const double d = pg.number(q, "mean_poisson") - ag.number(r, "mean_poisson");
          ++sizes, above += d > 0, apart += std::abs(d) > std::hypot(pg.number(q, "ci95_half_poisson"), ag.number(r, "ci95_half_poisson"));
        }
    }
    s += strf(" At the %d seed densities both series have, the periodic ratio is the larger at %d, and differs by more than the 95%% half-width at %d.\n\n",
              sizes, above, apart);
  }
  return s;
}

}  // namespace fibnet
