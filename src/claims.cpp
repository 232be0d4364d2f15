#include "claims.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "error.hpp"

namespace fibnet {

const char* verdict_name(Verdict v) { return v == Verdict::holds ? "yes" : v == Verdict::fails ? "no" : "no data"; }

namespace {

template <class T>
const T& need(const std::optional<T>& x, const char* what) {
  if (!x) throw InputError(std::string("no ") + what);
  return *x;
}

Verdict verdict(bool ok) { return ok ? Verdict::holds : Verdict::fails; }

// The sweep grid as cells (G, nu_m) -> row, in the grid's order.
struct Grid {
  const Table& t;
  std::vector<double> G, nu;  // distinct, ascending
  explicit Grid(const Table& g) : t(g) {
    if (t.rows.empty()) throw InputError(t.source + ": the grid has no rows");
    for (size_t r = 0; r < t.rows.size(); ++r) {
      G.push_back(t.number(r, "G_Pa"));
      nu.push_back(t.number(r, "nu_m"));
    }
    for (auto* v : {&G, &nu}) {
      std::sort(v->begin(), v->end());
      v->erase(std::unique(v->begin(), v->end()), v->end());
    }
  }
  // Column c along a line of fixed G (by nu_m) or fixed nu_m (by G), in ascending order.
  std::vector<double> at_G(double g, const std::string& c) const { return line([&](size_t r) { return t.number(r, "G_Pa") == g; }, c); }
  std::vector<double> at_nu(double n, const std::string& c) const { return line([&](size_t r) { return t.number(r, "nu_m") == n; }, c); }
  std::vector<double> line(const std::function<bool(size_t)>& keep, const std::string& c) const {
    std::vector<double> out;
    for (size_t r = 0; r < t.rows.size(); ++r)
      if (keep(r)) out.push_back(t.number(r, c));
    return out;
  }
};

bool monotone(const std::vector<double>& x, int direction) {
  for (size_t i = 1; i < x.size(); ++i)
    if (direction > 0 ? !(x[i] > x[i - 1]) : !(x[i] < x[i - 1])) return false;
  return true;
}
double spread(const std::vector<double>& x) { return *std::max_element(x.begin(), x.end()) - *std::min_element(x.begin(), x.end()); }
std::string join(const std::vector<double>& x) {
  std::string s;
  for (double v : x) s += (s.empty() ? "" : ",") + strf("%g", v);
  return s.empty() ? "none" : s;
}

}  // namespace

std::vector<Claim> compare(const Values& P, const Evidence& e) {
  std::vector<Claim> out;
  // Each claim is evaluated on its own: what it lacks makes it "no data", not the report wrong.
  auto claim = [&](std::string name, std::string paper_text, const std::function<void(Claim&)>& judge) {
    Claim c;
    c.claim = std::move(name);
    c.paper = std::move(paper_text);
    try {
      judge(c);
    } catch (const InputError& x) {
      c.verdict = Verdict::missing;
      c.ours = std::string("no data: ") + x.what();
    }
    out.push_back(c);
  };
  auto text = [&](const std::string& k, const char* f) {
    try {
      return strf(f, P.get(k));
    } catch (const InputError&) {
      return std::string("?");
    }
  };
  auto stat = [&](const std::string& v, const std::string& g, const char* field = "mean") {
    return group_stat(need(e.group_stats, "group statistics"), v, g, field);
  };
  // The NoAg rows of the group runs.
  auto noag = [&](const std::string& column) {
    const Table& t = need(e.groups, "group runs");
    std::vector<double> x;
    for (size_t r = 0; r < t.rows.size(); ++r)
      if (t.at(r, "label") == "NoAg") x.push_back(t.number(r, column));
    if (x.empty()) throw InputError(t.source + ": no NoAg run");
    return x;
  };
  auto mean = [](const std::vector<double>& x) {
    double s = 0;
    for (double v : x) s += v;
    return s / x.size();
  };

  claim("fibres per network", "~" + text("fibres_per_network", "%g"), [&](Claim& c) {
    const auto f = noag("fibres");
    const double m = mean(f), target = P.get("fibres_per_network"), tol = P.get("claim.fibres.rel_tol");
    c.ours = strf("%.0f (range %.0f-%.0f)", m, *std::min_element(f.begin(), f.end()), *std::max_element(f.begin(), f.end()));
    c.verdict = verdict(std::abs(m - target) <= tol * target);
    c.note = "seed density and prestretch from `make calibrate`";
  });
  claim("networks per group", "n = " + text("networks_per_group", "%g"), [&](Claim& c) {
    const size_t n = noag("fibres").size();
    c.ours = strf("n = %zu", n);
    c.verdict = verdict(n == static_cast<size_t>(P.get("networks_per_group")));
    c.note = "the same networks in every group and in the sweep";
  });
  claim("RVE side / volume", "~" + text("rve_side_um", "%g") + " um / ~" + text("rve_volume_um3", "%g") + " um^3", [&](Claim& c) {
    const auto s = noag("side_um");
    std::vector<double> v;
    for (double x : s) v.push_back(x * x * x);
    c.ours = strf("%.2f um / %.0f um^3", mean(s), mean(v));
    c.verdict = verdict(std::abs(mean(s) - P.get("rve_side_um")) <= P.get("claim.side.rel_tol") * P.get("rve_side_um"));
    c.note = "s = sqrt(A L / phi), doc/model.md 3";
  });
  claim("NoAg RVE Poisson's ratio", "~" + text("noag_poisson", "%g"), [&](Claim& c) {
    const double nu = stat("poisson", "NoAg"), h = stat("poisson", "NoAg", "ci95_half");
    c.ours = strf("%.2f ± %.2f", nu, h);
    c.verdict = verdict(std::abs(nu - P.get("noag_poisson")) <= P.get("claim.noag_poisson.abs_tol"));
    c.note = "the calibration's target; at the last of the four steps (make strain-path: higher at smaller strain); the spread among a "
             "network's minima is far inside the CI (make minima); it grows with the RVE's size, so ~3 holds at ~700 fibres only (make rve-size)";
  });
  for (const char* g : {"LoAg", "HiAg"}) {
    const std::string key = std::string("nfm_share_") + (g[0] == 'L' ? "loag" : "hiag") + "_pct";
    claim(std::string("NFM share of sigma_11, ") + g, text(key, "%g") + " %", [&](Claim& c) {
      const double ps = P.get(key), ours = stat("nfm_share", g), h = stat("nfm_share", g, "ci95_half");
      const double col = stat("sigma_col_11_Pa", g), nfm = stat("sigma_nfm_11_Pa", g);
      c.ours = strf("%.1f ± %.1f %%", 100 * ours, 100 * h);
      c.verdict = verdict(std::abs(100 * ours - ps) <= P.get("claim.nfm_share.rel_tol") * ps);
      c.note = strf("sigma_11^nfm = %.1f Pa is fixed by lambda and G; the paper's share implies sigma_11^col ~ %.0f Pa where ours is %.0f Pa; "
                    "make sensitivity: of the inputs scanned, only E_f moves both shares to the paper's; make rve-size: the share has "
                    "converged at ~700 fibres, and recalibrated at larger RVEs it rises",
                    nfm, nfm * (100 / ps - 1), col);
    });
  }
  claim("Poisson's ratio, volume change vs G (groups)", "decrease as G grows", [&](Claim& c) {
    std::vector<double> nu, j;
    for (const char* g : {"NoAg", "LoAg", "HiAg"}) nu.push_back(stat("poisson", g)), j.push_back(std::abs(stat("J", g) - 1));
    c.ours = strf("nu %.2f, %.2f, %.2f; abs(J - 1) %.3f, %.3f, %.3f", nu[0], nu[1], nu[2], j[0], j[1], j[2]);
    c.verdict = verdict(monotone(nu, -1) && monotone(j, -1));
    c.note = "NoAg, LoAg, HiAg";
  });
  claim("mean fibre stretch vs G (groups)", "increases; groups differ, p < " + text("fibre_stretch_p", "%g"), [&](Claim& c) {
    std::vector<double> s;
    for (const char* g : {"NoAg", "LoAg", "HiAg"}) s.push_back(stat("mean_fibre_stretch", g));
    const Tables& st = need(e.group_stats, "group statistics");
    const Table& a = st.block("anova");
    double p = NAN, pmax = 0;
    for (size_t r = 0; r < a.rows.size(); ++r)
      if (a.at(r, "test") == "oneway") p = a.number(r, "p");
    const Table& t = st.block("posthoc");
    for (size_t r = 0; r < t.rows.size(); ++r)
      if (t.at(r, "test") == "two_sample") pmax = std::max(pmax, t.number(r, "p_bonferroni"));
    if (std::isnan(p)) throw InputError(st.source + ": no one-way ANOVA");
    const double alpha = P.get("fibre_stretch_p");
    c.ours = strf("%.4f, %.4f, %.4f; ANOVA p = %.2g; largest post hoc p = %.2g", s[0], s[1], s[2], p, pmax);
    c.verdict = verdict(monotone(s, 1) && p < alpha && pmax < alpha);
    c.note = "one-way ANOVA, Bonferroni-corrected two-sample t-tests";
  });
  claim("sigma_11^nfm over (G, nu_m)", "negative at low G and moderate nu_m; a zero contour crosses the map", [&](Claim& c) {
    const Table& g = need(e.sweep_grid, "sweep grid");
    if (g.rows.empty()) throw InputError(g.source + ": the grid has no rows");
    const double Gmax = P.get("claim.nfm_negative.G_max_Pa"), lo = P.get("claim.nfm_negative.nu_min"), hi = P.get("claim.nfm_negative.nu_max");
    int neg = 0, pos = 0, low = 0;
    for (size_t r = 0; r < g.rows.size(); ++r) {
      const double s = g.number(r, "mean_sigma_nfm_11_Pa"), G = g.number(r, "G_Pa"), nu = g.number(r, "nu_m");
      (s < 0 ? neg : pos)++;
      low += s < 0 && G <= Gmax && nu >= lo && nu <= hi;
    }
    c.ours = strf("%d of %d cells negative, %d of them at G <= %g Pa, %g <= nu_m <= %g", neg, neg + pos, low, Gmax, lo, hi);
    c.verdict = verdict(neg > 0 && pos > 0 && low > 0);
    c.note = "Fig. 6a";
  });
  claim("sigma^col, sigma^tot vs G (sweep)", "increase with G", [&](Claim& c) {
    const Grid g(need(e.sweep_grid, "sweep grid"));
    int mc = 0, mt = 0, up = 0;
    for (double nu : g.nu) {
      const auto col = g.at_nu(nu, "mean_sigma_col_11_Pa");
      mc += monotone(col, 1);
      mt += monotone(g.at_nu(nu, "mean_sigma_tot_11_Pa"), 1);
      up += col.back() > col.front();
    }
    const int n = static_cast<int>(g.nu.size());
    c.ours = strf("sigma^tot monotone in G at %d/%d nu_m values; sigma^col at %d/%d (higher at the largest G than the smallest at %d/%d)", mt, n, mc, n, up, n);
    c.verdict = verdict(mc == n && mt == n);
    try {
      c.note = strf("Fig. 6b, c; groups: sigma_11^tot %.0f, %.0f, %.0f Pa. ", stat("sigma_tot_11_Pa", "NoAg"), stat("sigma_tot_11_Pa", "LoAg"), stat("sigma_tot_11_Pa", "HiAg"));
    } catch (const InputError&) {
      c.note = "Fig. 6b, c. ";
    }
    c.note += "Here sigma^col falls as G first grows (the matrix holds the sides out, so the network reorients less) and rises only at large G; "
              "the paper's E_f was set to match experimental stresses that are not in its text";
  });
  claim("Poisson's ratio, fibre stretch vs nu_m", "insensitive above G ~ 300-400 Pa", [&](Claim& c) {
    const Grid g(need(e.sweep_grid, "sweep grid"));
    const double ins = P.get("insensitive_G_Pa"), ratio = P.get("claim.insensitive.ratio");
    auto mid = std::find_if(g.G.begin(), g.G.end(), [&](double G) { return G >= ins; });
    if (mid == g.G.end()) throw InputError("the sweep has no G >= " + fmt(ins) + " Pa");
    const double lo = g.G.front(), Gm = *mid;
    const double a = spread(g.at_G(lo, "mean_poisson")), b = spread(g.at_G(Gm, "mean_poisson"));
    const double cf = spread(g.at_G(lo, "mean_mean_fibre_stretch")), d = spread(g.at_G(Gm, "mean_mean_fibre_stretch"));
    c.ours = strf("range over nu_m: nu %.4g at G = %g vs %.4g at G = %g; mean lambda_f %.4g vs %.4g", b, Gm, a, lo, d, cf);
    c.verdict = verdict(b < ratio * a && d < ratio * cf);
    c.note = "Fig. 7a, b";
  });
  claim("Poisson's ratio, fibre stretch vs nu_m", "nu decreases, lambda_f increases with nu_m", [&](Claim& c) {
    const Grid g(need(e.sweep_grid, "sweep grid"));
    std::vector<double> gn, gf;
    for (double G : g.G) {
      if (monotone(g.at_G(G, "mean_poisson"), -1)) gn.push_back(G);
      if (monotone(g.at_G(G, "mean_mean_fibre_stretch"), 1)) gf.push_back(G);
    }
    c.ours = strf("nu falls with nu_m at G = %s Pa; lambda_f rises at G = %s Pa (of %zu G values)", join(gn).c_str(), join(gf).c_str(), g.G.size());
    c.verdict = verdict(gn.size() == g.G.size() && gf.size() == g.G.size());
    c.note = "Fig. 7a, b. Holds where the network dominates (low G). Where the matrix dominates, nu_RVE rises with nu_m towards nu_m itself, "
             "the matrix-only limit lambda_2 = lambda_1^(-nu_m): a trend the paper's text does not mention";
  });
  claim("Poisson's ratio vs mean fibre stretch", "strong inverse correlation", [&](Claim& c) {
    const Table& p = need(e.sweep_stats, "sweep statistics").block("pearson");
    if (p.rows.empty() || p.at(0, "r") == "-") throw InputError(p.source + ": Pearson's r is undefined");
    const double r = p.number(0, "r");
    c.ours = strf("Pearson r = %.3f over %s runs", r, p.at(0, "n").c_str());
    c.verdict = verdict(r < P.get("claim.correlation.r_max"));
    c.note = "Fig. 7c";
  });
  claim("run time per simulation", "a few minutes (Matlab)", [&](Claim& c) {
    const Table& t = need(e.groups, "group runs");
    auto x = t.numbers("time_solve_s");
    if (x.empty()) throw InputError(t.source + ": no runs");
    std::sort(x.begin(), x.end());
    const size_t n = x.size();
    const double med = n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
    c.ours = strf("median %.1f ms (C++)", 1000 * med);
    c.verdict = verdict(med < P.get("run_time_s"));
    c.note = "solve only, this machine; see make bench";
  });
  return out;
}

std::string claims_markdown(const std::vector<Claim>& claims) {
  Markdown md;
  md.header = {"claim", "paper", "this reproduction", "holds", "note"};
  for (const auto& c : claims) md.rows.push_back({c.claim, c.paper, c.ours, verdict_name(c.verdict), c.note});
  return md.str();
}

}  // namespace fibnet
