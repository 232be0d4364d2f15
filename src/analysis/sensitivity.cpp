#include "sensitivity.hpp"

#include <algorithm>
#include <cmath>

#include "error.hpp"

namespace fibnet {

std::vector<Reading> read_readings(const std::string& path) {
  const DataTable d = read_data_table(path, reading_columns());
  std::vector<Reading> out;
  for (size_t r = 0; r < d.rows.size(); ++r)
    out.push_back({d.at(r, "name"), d.number(r, "E_f_Pa"), d.number(r, "B"), d.number(r, "fibre_radius_nm"), d.number(r, "side_um"),
                   d.number(r, "G_LoAg_Pa"), d.number(r, "G_HiAg_Pa")});
  return out;
}

namespace {

// The row of a grid whose key columns have the given values, or an error naming them.
size_t cell(const Table& g, const std::vector<std::pair<std::string, double>>& key) {
  for (size_t r = 0; r < g.rows.size(); ++r) {
    bool all = true;
    for (const auto& [c, v] : key) all &= g.number(r, c) == v;
    if (all) return r;
  }
  std::string k;
  for (const auto& [c, v] : key) k += (k.empty() ? "" : ", ") + c + " = " + fmt(v);
  throw InputError(g.source + ": no cell with " + k);
}

// The distinct values of a column, in the grid's order.
std::vector<double> values_of(const Table& g, const std::string& column) {
  std::vector<double> v;
  for (size_t r = 0; r < g.rows.size(); ++r)
    if (std::find(v.begin(), v.end(), g.number(r, column)) == v.end()) v.push_back(g.number(r, column));
  return v;
}

double group_G_of(const std::map<std::string, double>& group_G, const char* g) {
  auto it = group_G.find(g);
  if (it == group_G.end()) throw InputError(std::string("no group ") + g + " (data/groups.txt)");
  return it->second;
}

// Where y(x) crosses `target`, linear between neighbouring points (x in the given order).
std::vector<double> crossings(const std::vector<double>& x, const std::vector<double>& y, double target) {
  std::vector<double> out;
  for (size_t k = 0; k + 1 < x.size(); ++k)
    if ((y[k] - target) * (y[k + 1] - target) <= 0 && y[k] != y[k + 1]) out.push_back(x[k] + (target - y[k]) * (x[k + 1] - x[k]) / (y[k + 1] - y[k]));
  return out;
}
std::string list(const std::vector<double>& x, const char* f) {
  if (x.empty()) return "no scanned value";
  std::string s;
  for (double v : x) s += (s.empty() ? "" : ", ") + strf(f, v);
  return s;
}

struct Targets {
  double lo, hi, nu, share_tol, nu_tol;
  explicit Targets(const Values& p)
      : lo(p.get("nfm_share_loag_pct")), hi(p.get("nfm_share_hiag_pct")), nu(p.get("noag_poisson")),
        share_tol(p.get("sensitivity.share_points")), nu_tol(p.get("claim.noag_poisson.abs_tol")) {}
  double miss(double L, double H) const { return std::max(std::abs(L - lo), std::abs(H - hi)); }
};

}  // namespace

std::string gamma_scan_markdown(const Values& paper, const Reading& as_read, const Table& g) {
  const Targets T(paper);
  const double ref = g.number(cell(g, {{"G_Pa", as_read.G_lo}, {"E_f_Pa", as_read.E_f}}), "mean_G_star");
  Markdown md;
  md.header = {"G* / G* as read", "E_f [MPa]", "LoAg share [%]", "HiAg share [%]", "largest share miss [points]", "reconciles",
               "LoAg ν", "HiAg ν", "LoAg J", "HiAg J", "σ11 tot LoAg, HiAg [Pa] (E_f carries it)", "(G carries it)"};
  std::vector<double> factor, L, H;
  for (double E : values_of(g, "E_f_Pa")) {
    const size_t lo = cell(g, {{"G_Pa", as_read.G_lo}, {"E_f_Pa", E}}), hi = cell(g, {{"G_Pa", as_read.G_hi}, {"E_f_Pa", E}});
    const double k = g.number(lo, "mean_G_star") / ref, l = 100 * g.number(lo, "mean_nfm_share"), h = 100 * g.number(hi, "mean_nfm_share");
    const double sl = g.number(lo, "mean_sigma_tot_11_Pa"), sh = g.number(hi, "mean_sigma_tot_11_Pa");
    factor.push_back(k), L.push_back(l), H.push_back(h);
    md.rows.push_back({strf("%.3f", k), strf("%g", E * 1e-6), strf("%.2f", l), strf("%.2f", h), strf("%.2f", T.miss(l, h)),
                       T.miss(l, h) <= T.share_tol ? "yes" : "no", strf("%.3f", g.number(lo, "mean_poisson")), strf("%.3f", g.number(hi, "mean_poisson")),
                       strf("%.4f", g.number(lo, "mean_J")), strf("%.4f", g.number(hi, "mean_J")), strf("%.0f, %.0f", sl, sh),
                       strf("%.0f, %.0f", sl * k, sh * k)});
  }
  return md.str() + strf("\nLoAg's share is the paper's %g %% at G* x %s; HiAg's %g %% at G* x %s. The NoAg group has G = 0 at every G*: it is "
                         "not in this scan.\n",
                         T.lo, list(crossings(factor, L, T.lo), "%.3f").c_str(), T.hi, list(crossings(factor, H, T.hi), "%.3f").c_str());
}

std::string scan_markdown(const Values& paper, const std::map<std::string, double>& group_G, const std::string& column, const Table& g) {
  const Targets T(paper);
  const double G_lo = group_G_of(group_G, "LoAg"), G_hi = group_G_of(group_G, "HiAg");
  const std::string name = column == "seed_density" ? "seed density" : column == "prestretch" ? "prestretch p" : column;
  Markdown md;
  md.header = {name, "NoAg ν", "LoAg share [%]", "HiAg share [%]", "largest share miss [points]", "reconciles"};
  const std::vector<double> values = values_of(g, column);
  std::vector<double> P, L, H;
  for (double v : values) {
    P.push_back(g.number(cell(g, {{"G_Pa", 0}, {column, v}}), "mean_poisson"));
    L.push_back(100 * g.number(cell(g, {{"G_Pa", G_lo}, {column, v}}), "mean_nfm_share"));
    H.push_back(100 * g.number(cell(g, {{"G_Pa", G_hi}, {column, v}}), "mean_nfm_share"));
    const double d = T.miss(L.back(), H.back());
    md.rows.push_back({strf("%g", v), strf("%.3f", P.back()), strf("%.2f", L.back()), strf("%.2f", H.back()), strf("%.2f", d),
                       d <= T.share_tol && std::abs(P.back() - T.nu) <= T.nu_tol ? "yes" : "no"});
  }
  return strf("**%s**\n\n", name.c_str()) + md.str() +
         strf("\nLoAg share reaches %g %% at %s; HiAg reaches %g %% at %s; NoAg Poisson's ratio reaches %g at %s.\n\n", T.lo,
              list(crossings(values, L, T.lo), "%.3g").c_str(), T.hi, list(crossings(values, H, T.hi), "%.3g").c_str(), T.nu,
              list(crossings(values, P, T.nu), "%.3g").c_str());
}

std::string readings_markdown(const Values& paper, const std::vector<Reading>& readings, const Table& g) {
  const Targets T(paper);
  const Reading& as_read = readings.front();
  auto row_of = [&](const Reading& r, double G) {
    return cell(g, {{"E_f_Pa", r.E_f}, {"B", r.B}, {"fibre_radius_nm", r.radius_nm}, {"side_given_um", r.side_um}, {"G_Pa", G}});
  };
  const double ref = g.number(row_of(as_read, as_read.G_lo), "mean_G_star");
  Markdown md;
  md.header = {"reading", "E_f [MPa], B, r [nm], s [um], G LoAg, HiAg [Pa]", "G* / G* as read", "NoAg ν", "LoAg share [%]", "HiAg share [%]", "reconciles",
               "LoAg ν", "HiAg ν", "LoAg J", "HiAg J", "σ11 tot NoAg, LoAg, HiAg [Pa]"};
  md.rows.push_back({"the paper's text", "as read", "-", strf("~%g", T.nu), strf("%g", T.lo), strf("%g", T.hi), "-", "-", "-", "-", "-", "-"});
  for (const Reading& r : readings) {
    const size_t no = row_of(r, 0), lo = row_of(r, r.G_lo), hi = row_of(r, r.G_hi);
    const double nu = g.number(no, "mean_poisson"), l = 100 * g.number(lo, "mean_nfm_share"), h = 100 * g.number(hi, "mean_nfm_share");
    md.rows.push_back({r.name, strf("%g, %g, %g, %s, %g, %.4g", r.E_f * 1e-6, r.B, r.radius_nm, r.side_um > 0 ? strf("%g", r.side_um).c_str() : "from phi",
                            r.G_lo, r.G_hi), strf("%.3f", g.number(lo, "mean_G_star") / ref),
                       strf("%.3f", nu), strf("%.2f", l), strf("%.2f", h),
                       T.miss(l, h) <= T.share_tol && std::abs(nu - T.nu) <= T.nu_tol ? "yes" : "no", strf("%.3f", g.number(lo, "mean_poisson")),
                       strf("%.3f", g.number(hi, "mean_poisson")), strf("%.4f", g.number(lo, "mean_J")), strf("%.4f", g.number(hi, "mean_J")),
                       strf("%.0f, %.0f, %.0f", g.number(no, "mean_sigma_tot_11_Pa"), g.number(lo, "mean_sigma_tot_11_Pa"), g.number(hi, "mean_sigma_tot_11_Pa"))});
  }
  return md.str() + strf("\n\"Reconciles\": both shares within %g percentage point(s) of the paper's and the NoAg Poisson's ratio within "
                         "%g of ~%g (data/paper.txt). The paper's text gives no Poisson's ratio, J or stress of the matrix groups.\n",
                         T.share_tol, T.nu_tol, T.nu);
}

std::string strain_measures_markdown(const Values& paper, const std::map<std::string, double>& group_G, const Table& g) {
  const Targets T(paper);
  const double G_lo = group_G_of(group_G, "LoAg"), G_hi = group_G_of(group_G, "HiAg");
  const std::vector<double> p = values_of(g, "prestretch");
  if (p.size() < 2) throw InputError(g.source + ": the prestretch scan needs two prestretches or more");
  std::vector<double> L, H;
  for (double v : p) {
    L.push_back(100 * g.number(cell(g, {{"G_Pa", G_lo}, {"prestretch", v}}), "mean_nfm_share"));
    H.push_back(100 * g.number(cell(g, {{"G_Pa", G_hi}, {"prestretch", v}}), "mean_nfm_share"));
  }
  Markdown md;
  std::string ps;
  for (double v : p) ps += (ps.empty() ? "" : ", ") + strf("%g", v);
  md.header = {"strain measure", "NoAg ν at p = " + ps, strf("p at which NoAg ν = %g", T.nu), "LoAg share there [%]", "HiAg share there [%]"};
  const std::pair<const char*, const char*> measures[] = {
      {"engineering, l - 1 (the study's)", "mean_poisson"}, {"logarithmic, ln l", "mean_poisson_log"}, {"Green, (l^2 - 1) / 2", "mean_poisson_green"}};
  for (const auto& [name, column] : measures) {
    std::vector<double> nu;
    std::string at;
    for (double v : p) {
      nu.push_back(g.number(cell(g, {{"G_Pa", 0}, {"prestretch", v}}), column));
      at += (at.empty() ? "" : ", ") + strf("%.2f", nu.back());
    }
    const auto c = crossings(p, nu, T.nu);
    if (c.empty()) {
      md.rows.push_back({name, at, strf("not reached in %g-%g", p.front(), p.back()), "-", "-"});
      continue;
    }
    // The shares at the crossing, linear between the scanned prestretches around it.
    size_t k = 0;
    while (k + 2 < p.size() && p[k + 1] < c.front()) ++k;
    const double w = (c.front() - p[k]) / (p[k + 1] - p[k]);
    md.rows.push_back({name, at, list(c, "%.2f"), strf("%.1f", L[k] + w * (L[k + 1] - L[k])), strf("%.1f", H[k] + w * (H[k + 1] - H[k]))});
  }
  return md.str() + "\nFrom the prestretch scan at the calibrated seed density, linear between the scanned prestretches (make calibrate's "
                    "rule, which varies the seed density too, gives its own cell in each measure).\n";
}

}  // namespace fibnet
