#include "claims.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "error.hpp"

namespace fibnet {

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::holds: return "yes";
    case Verdict::fails: return "no";
    case Verdict::missing: return "no data";
    case Verdict::calibrated: return "calibrated";
    case Verdict::input: return "input";
  }
  return "?";
}

namespace {

template <class T>
const T& need(const std::optional<T>& x, const char* what) {
  if (!x) throw InputError(std::string("no ") + what);
  return *x;
}

Verdict verdict(bool ok) { return ok ? Verdict::holds : Verdict::fails; }
// A calibration target or an input: what it is if met, a failure if not.
Verdict met(bool ok, Verdict kind) { return ok ? kind : Verdict::fails; }

bool monotone(const std::vector<double>& x, int direction) {
  for (size_t i = 1; i < x.size(); ++i)
    if (direction > 0 ? !(x[i] > x[i - 1]) : !(x[i] < x[i - 1])) return false;
  return true;
}
double spread(const std::vector<double>& x) { return *std::max_element(x.begin(), x.end()) - *std::min_element(x.begin(), x.end()); }
double mean(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += v;
  return s / x.size();
}
std::string join(const std::vector<double>& x, const char* f = "%g") {
  std::string s;
  for (double v : x) s += (s.empty() ? "" : ", ") + strf(f, v);
  return s.empty() ? "none" : s;
}

// The sweep grid (fn-stats --grid G_Pa,nu_m) as cells (G, nu_m) -> row.
struct Grid {
  const Table& t;
  std::vector<double> G, nu;  // distinct, ascending
  explicit Grid(const Table& g) : t(g) {
    if (t.rows.empty()) throw InputError(t.source + ": the grid has no rows");
    for (size_t r = 0; r < t.rows.size(); ++r) G.push_back(t.number(r, "G_Pa")), nu.push_back(t.number(r, "nu_m"));
    for (auto* v : {&G, &nu}) {
      std::sort(v->begin(), v->end());
      v->erase(std::unique(v->begin(), v->end()), v->end());
    }
  }
  // Column c along a line of fixed G (by nu_m) or fixed nu_m (by G), in ascending order.
  std::vector<double> at_G(double g, const std::string& c) const { return line("G_Pa", g, c); }
  std::vector<double> at_nu(double n, const std::string& c) const { return line("nu_m", n, c); }
  std::vector<double> line(const char* key, double v, const std::string& c) const {
    std::vector<double> out;
    for (size_t r = 0; r < t.rows.size(); ++r)
      if (t.number(r, key) == v) out.push_back(t.number(r, c));
    return out;
  }
  size_t cells() const { return t.rows.size(); }
  double at(size_t r, const std::string& c) const { return t.number(r, c); }
};

// What every judge reads.
struct Context {
  const Values& P;
  const Evidence& e;
  double stat(const std::string& v, const std::string& g, const char* field = "mean") const {
    return group_stat(need(e.group_stats, "group statistics"), v, g, field);
  }
  // A column of the NoAg group runs.
  std::vector<double> noag(const std::string& column) const {
    const Table& t = need(e.groups, "group runs");
    std::vector<double> x;
    for (size_t r = 0; r < t.rows.size(); ++r)
      if (t.at(r, "label") == "NoAg") x.push_back(t.number(r, column));
    if (x.empty()) throw InputError(t.source + ": no NoAg run");
    return x;
  }
  Grid sweep() const { return Grid(need(e.sweep_grid, "sweep grid")); }
  std::string value(const std::string& k, const char* f) const {
    try {
      return strf(f, P.get(k));
    } catch (const InputError&) {
      return "?";
    }
  }
};

const char* kGroups[] = {"NoAg", "LoAg", "HiAg"};
const char* kMatrixGroups[] = {"LoAg", "HiAg"};

// ---- the judges, one per claim ------------------------------------------------------------------

void fibres(const Context& x, Claim& c) {
  const auto f = x.noag("fibres");
  const double m = mean(f), target = x.P.get("fibres_per_network"), tol = x.P.get("claim.fibres.rel_tol");
  c.ours = strf("%.0f (range %.0f-%.0f)", m, *std::min_element(f.begin(), f.end()), *std::max_element(f.begin(), f.end()));
  c.verdict = met(std::abs(m - target) <= tol * target, Verdict::calibrated);
  c.note = "the seed density was chosen to give it (make calibrate)";
}

void networks(const Context& x, Claim& c) {
  const size_t n = x.noag("fibres").size();
  c.ours = strf("n = %zu", n);
  c.verdict = met(n == static_cast<size_t>(x.P.get("networks_per_group")), Verdict::input);
  c.note = "data/seeds.txt; the same networks in every group and in the sweep";
}

void side(const Context& x, Claim& c) {
  const auto s = x.noag("side_um");
  std::vector<double> v;
  for (double a : s) v.push_back(a * a * a);
  const double target = x.P.get("rve_side_um");
  c.ours = strf("%.2f um / %.0f um^3", mean(s), mean(v));
  c.verdict = met(std::abs(mean(s) - target) <= x.P.get("claim.side.rel_tol") * target, Verdict::input);
  c.note = "follows from the inputs (c, rho, r) and the calibrated network's fibre length: s = sqrt(A L / phi), doc/model.md 3";
}

void noag_poisson(const Context& x, Claim& c) {
  const double nu = x.stat("poisson", "NoAg"), h = x.stat("poisson", "NoAg", "ci95_half");
  c.ours = strf("%.2f ± %.2f (engineering strain; logarithmic %.2f, Green %.2f)", nu, h, x.stat("poisson_log", "NoAg"), x.stat("poisson_green", "NoAg"));
  c.verdict = met(std::abs(nu - x.P.get("noag_poisson")) <= x.P.get("claim.noag_poisson.abs_tol"), Verdict::calibrated);
  c.note = "the prestretch and seed density were chosen to give it, in engineering strain (make calibrate); in another strain "
           "measure the same networks give another value, and the calibration another prestretch (make sensitivity)";
}

void nfm_share(const Context& x, Claim& c, const char* g, const std::string& key) {
  const double ps = x.P.get(key), ours = x.stat("nfm_share", g), h = x.stat("nfm_share", g, "ci95_half");
  const double col = x.stat("sigma_col_11_Pa", g), nfm = x.stat("sigma_nfm_11_Pa", g);
  c.ours = strf("%.1f ± %.1f %%", 100 * ours, 100 * h);
  c.verdict = verdict(std::abs(100 * ours - ps) <= x.P.get("claim.nfm_share.rel_tol") * ps);
  c.note = strf("the same under either reading of Eq. 2 (J cancels). sigma_11^nfm = %.1f Pa follows from the stretches and G; the "
                "paper's share needs sigma_11^col ~ %.0f Pa where ours is %.0f Pa (x %.2f). E_f, A, s and G enter the equilibrium only "
                "through G* = G s^2 / (E_f A) (doc/model.md 3): a stiffer network and a softer matrix are the same computation, so the "
                "model cannot tell which reading of the paper differs; make sensitivity lists those that would give the paper's shares",
                nfm, nfm * (100 / ps - 1), col, nfm * (100 / ps - 1) / col);
}

void groups_poisson(const Context& x, Claim& c) {
  std::vector<double> nu, j;
  for (const char* g : kGroups) nu.push_back(x.stat("poisson", g)), j.push_back(std::abs(x.stat("J", g) - 1));
  c.ours = strf("nu %.2f, %.2f, %.2f; abs(J - 1) %.3f, %.3f, %.3f", nu[0], nu[1], nu[2], j[0], j[1], j[2]);
  c.verdict = verdict(monotone(nu, -1) && monotone(j, -1));
  c.note = "NoAg, LoAg, HiAg; the same order in every strain measure (each is monotone in the lateral stretch)";
}

void groups_stretch(const Context& x, Claim& c) {
  std::vector<double> s;
  for (const char* g : kGroups) s.push_back(x.stat("mean_fibre_stretch", g));
  const Tables& st = need(x.e.group_stats, "group statistics");
  const Table& a = st.block("anova");
  double p = NAN, pmax = 0;
  for (size_t r = 0; r < a.rows.size(); ++r)
    if (a.at(r, "test") == "oneway") p = a.number(r, "p");
  const Table& t = st.block("posthoc");
  for (size_t r = 0; r < t.rows.size(); ++r)
    if (t.at(r, "test") == "two_sample") pmax = std::max(pmax, t.number(r, "p_bonferroni"));
  if (std::isnan(p)) throw InputError(st.source + ": no one-way ANOVA");
  const double alpha = x.P.get("fibre_stretch_p");
  c.ours = strf("%.4f, %.4f, %.4f; ANOVA p = %.2g; largest post hoc p = %.2g", s[0], s[1], s[2], p, pmax);
  c.verdict = verdict(monotone(s, 1) && p < alpha && pmax < alpha);
  c.note = "one-way ANOVA, Bonferroni-corrected two-sample t-tests";
}

void nfm_negative(const Context& x, Claim& c) {
  const Grid g = x.sweep();
  const double Gmax = x.P.get("claim.nfm_negative.G_max_Pa"), lo = x.P.get("claim.nfm_negative.nu_min"), hi = x.P.get("claim.nfm_negative.nu_max");
  int neg = 0, inside = 0, high_G = 0;
  double nu_lo = INFINITY, nu_hi = -INFINITY, G_hi = 0;
  for (size_t r = 0; r < g.cells(); ++r) {
    const double G = g.at(r, "G_Pa"), nu = g.at(r, "nu_m");
    if (!(g.at(r, "mean_sigma_nfm_11_Pa") < 0)) continue;
    ++neg;
    inside += G <= Gmax && nu >= lo && nu <= hi;
    high_G += G > Gmax;
    nu_lo = std::min(nu_lo, nu), nu_hi = std::max(nu_hi, nu), G_hi = std::max(G_hi, G);
  }
  const int n = static_cast<int>(g.cells());
  c.ours = neg ? strf("%d of %d cells negative, all at G <= %g Pa and %g <= nu_m <= %g; %d of them at G <= %g Pa, %g <= nu_m <= %g", neg, n,
                      G_hi, nu_lo, nu_hi, inside, Gmax, lo, hi)
               : strf("none of %d cells negative", n);
  // Negative at low G and moderate nu_m, nowhere at high G, and positive somewhere: the zero
  // contour crosses the map.
  c.verdict = verdict(inside > 0 && high_G == 0 && neg < n);
  c.note = "Fig. 6a; the sign is the same under either reading of Eq. 2 (J > 0)";
}

// sigma^col and sigma^tot rise with G at every nu_m, per current volume (prefix "sigma_") or
// per reference volume ("sigmaV0_").
void stresses_rise(const Context& x, Claim& c, const std::string& prefix) {
  const Grid g = x.sweep();
  int mc = 0, mt = 0;
  for (double nu : g.nu) {
    mc += monotone(g.at_nu(nu, "mean_" + prefix + "col_11_Pa"), 1);
    mt += monotone(g.at_nu(nu, "mean_" + prefix + "tot_11_Pa"), 1);
  }
  const int n = static_cast<int>(g.nu.size());
  c.ours = strf("rising in G at %d of %d nu_m values (sigma^col), %d of %d (sigma^tot)", mc, n, mt, n);
  c.verdict = verdict(mc == n && mt == n);
  const auto J = g.at_nu(g.nu.front(), "mean_J");
  if (prefix == "sigma_")
    c.note = strf("Fig. 6b, c. The force sum of Eq. 2 divided by the current volume, which grows with G (J %.2f to %.2f from G = %g to %g Pa "
                  "at nu_m = %g): the network's force sum per reference volume is the next row",
                  J.front(), J.back(), g.G.front(), g.G.back(), g.nu.front());
  else
    c.note = "the same force sums over the reference volume V0 (J times the row above); the matrix's likewise";
}

// "For all stress measures, increasing nu_m had minimal impact at high G, but made a more
// significant impact at low values of G": at every sweep G at or above the threshold, the spread
// over nu_m of each stress [Pa] below `ratio` of the lowest G's, per current or reference volume.
void stresses_nu_m(const Context& x, Claim& c, const std::string& prefix) {
  const Grid g = x.sweep();
  const double threshold = x.P.get("insensitive_G_Pa"), ratio = x.P.get("claim.insensitive.ratio");
  std::vector<double> above;
  for (double G : g.G)
    if (G >= threshold) above.push_back(G);
  if (above.empty()) throw InputError("the sweep has no G >= " + fmt(threshold) + " Pa");
  bool ok = true;
  std::string parts;
  for (const char* s : {"nfm", "col", "tot"}) {
    const std::string col = "mean_" + prefix + s + "_11_Pa";
    std::vector<double> sp;
    for (double G : above) sp.push_back(spread(g.at_G(G, col)));
    const double low = spread(g.at_G(g.G.front(), col));
    for (double v : sp) ok &= v < ratio * low;
    parts += strf("%s%s %.1f / %s", parts.empty() ? "" : "; ", s, low, join(sp, "%.1f").c_str());
  }
  c.ours = strf("spread over nu_m [Pa] at G = %g / %s Pa: %s", g.G.front(), join(above).c_str(), parts.c_str());
  c.verdict = verdict(ok);
  // Relative to the stress itself: the matrix's stress grows with G, and with it nu_m's effect.
  auto relative = [&](const char* s, double G) {
    const auto v = g.at_G(G, "mean_" + prefix + s + "_11_Pa");
    return spread(v) / std::abs(mean(v));
  };
  c.note = strf("Fig. 6, right column; \"minimal\": below %g of the lowest G's spread, at every G >= %g Pa%s. Relative to the mean "
                "stress at that G, sigma^col's spread falls from %.2f to %.2f (G = %g to %g Pa), sigma^tot's is %.2f and %.2f: at high G "
                "the matrix's own stress, which nu_m changes, is a large part of the total",
                ratio, threshold, prefix == "sigma_" ? "" : "; the same force sums over the reference volume", relative("col", g.G.front()),
                relative("col", g.G.back()), g.G.front(), g.G.back(), relative("tot", g.G.front()), relative("tot", g.G.back()));
}

// "Relatively consistent values when G > 300 Pa": at every sweep G at or above the threshold,
// the spread over nu_m below `ratio` of the lowest G's spread, for Poisson's ratio and fibre stretch.
void insensitive(const Context& x, Claim& c) {
  const Grid g = x.sweep();
  const double threshold = x.P.get("insensitive_G_Pa"), ratio = x.P.get("claim.insensitive.ratio");
  std::vector<double> above;
  for (double G : g.G)
    if (G >= threshold) above.push_back(G);
  if (above.empty()) throw InputError("the sweep has no G >= " + fmt(threshold) + " Pa");
  const double lo = g.G.front();
  bool ok = true;
  std::vector<double> rn, rf;
  for (double G : above) {
    rn.push_back(spread(g.at_G(G, "mean_poisson")) / spread(g.at_G(lo, "mean_poisson")));
    rf.push_back(spread(g.at_G(G, "mean_mean_fibre_stretch")) / spread(g.at_G(lo, "mean_mean_fibre_stretch")));
    ok &= rn.back() < ratio && rf.back() < ratio;
  }
  c.ours = strf("spread over nu_m against G = %g Pa's, at G = %s Pa: nu %s; mean lambda_f %s", lo, join(above).c_str(), join(rn, "%.2f").c_str(),
                join(rf, "%.2f").c_str());
  c.verdict = verdict(ok);
  // Where the trend in nu_m changes sign (falls at low G, rises at high G), the spread passes a minimum.
  std::vector<double> rising;
  for (double G : g.G)
    if (monotone(g.at_G(G, "mean_poisson"), 1)) rising.push_back(G);
  c.note = strf("Fig. 7a, b; \"insensitive\": below %g of the lowest G's spread, at every G >= %g Pa. Poisson's ratio rises with nu_m at "
                "G = %s Pa and falls below: the spread is smallest where the trend turns",
                ratio, threshold, join(rising).c_str());
}

void nu_m_trends(const Context& x, Claim& c) {
  const Grid g = x.sweep();
  std::vector<double> gn, gf;
  for (double G : g.G) {
    if (monotone(g.at_G(G, "mean_poisson"), -1)) gn.push_back(G);
    if (monotone(g.at_G(G, "mean_mean_fibre_stretch"), 1)) gf.push_back(G);
  }
  c.ours = strf("nu falls with nu_m at G = %s Pa; lambda_f rises at G = %s Pa (of %zu G values)", join(gn).c_str(), join(gf).c_str(), g.G.size());
  c.verdict = verdict(gn.size() == g.G.size() && gf.size() == g.G.size());
  // The matrix alone: lambda_2 = lambda_1^(-nu_m), an engineering Poisson's ratio (1 - l1^-nu_m) / (l1 - 1) that rises with nu_m.
  const double Gm = g.G.back(), num = g.nu.back(), l1 = g.at_G(Gm, "mean_lambda1").back();
  c.note = strf("Fig. 7a, b. Where the matrix dominates, nu_RVE rises with nu_m towards the matrix alone (lambda_2 = lambda_1^(-nu_m)): "
                "at G = %g Pa and nu_m = %g, %.3f against the matrix's %.3f; a trend the paper's text does not mention",
                Gm, num, g.at_G(Gm, "mean_poisson").back(), (1 - std::pow(l1, -num)) / (l1 - 1));
}

void correlation(const Context& x, Claim& c) {
  const Table& p = need(x.e.sweep_stats, "sweep statistics").block("pearson");
  if (p.rows.empty() || p.at(0, "r") == "-") throw InputError(p.source + ": Pearson's r is undefined");
  const double r = p.number(0, "r");
  c.ours = strf("Pearson r = %.3f over %s runs", r, p.at(0, "n").c_str());
  c.verdict = verdict(r < x.P.get("claim.correlation.r_max"));
  c.note = "Fig. 7c";
}

// Fig. 8: the matrix's mean stress p = -tr(sigma^nfm) / 3, in the matrix groups and every cell.
void pressurised(const Context& x, Claim& c) {
  const Grid g = x.sweep();
  std::vector<double> pg;
  for (const char* k : kMatrixGroups) pg.push_back(x.stat("pressure_nfm_Pa", k));
  int pos = 0, pos_dilated = 0;
  double Gmax = 0;
  for (size_t r = 0; r < g.cells(); ++r)
    if (g.at(r, "mean_pressure_nfm_Pa") > 0) ++pos, pos_dilated += g.at(r, "mean_J") > 1, Gmax = std::max(Gmax, g.at(r, "G_Pa"));
  const int n = static_cast<int>(g.cells());
  c.ours = strf("p = %.2f Pa (LoAg), %.2f Pa (HiAg); p > 0 in %d of %d cells%s", pg[0], pg[1], pos, n,
                pos ? strf(", all at G <= %g Pa, %d of them with J > 1", Gmax, pos_dilated).c_str() : "");
  c.verdict = verdict(pg[0] > 0 && pg[1] > 0 && pos == n);
  c.note = strf("p = -tr(sigma^nfm) / 3 (out/tables/pressure.md). HiAg's matrix is dilated (J = %.3f) and its mean stress tensile; the "
                "matrix resists the lateral contraction in every case (next row)",
                x.stat("J", "HiAg"));
}

void lateral_compression(const Context& x, Claim& c) {
  const Grid g = x.sweep();
  int comp = 0;
  for (size_t r = 0; r < g.cells(); ++r) comp += g.at(r, "mean_sigma_nfm_22_Pa") < 0 && g.at(r, "mean_sigma_nfm_33_Pa") < 0;
  bool groups = true;
  std::vector<double> s;
  for (const char* k : kMatrixGroups) {
    s.push_back(x.stat("sigma_nfm_22_Pa", k));
    groups &= x.stat("sigma_nfm_22_Pa", k) < 0 && x.stat("sigma_nfm_33_Pa", k) < 0;
  }
  c.ours = strf("in %d of %zu cells; sigma_22^nfm = %.1f Pa (LoAg), %.1f Pa (HiAg), balancing the network's lateral tension", comp, g.cells(), s[0], s[1]);
  c.verdict = verdict(groups && comp == static_cast<int>(g.cells()));
  c.note = "with free faces sigma_22^col = -sigma_22^nfm (sigma_col_lateral_Pa)";
}

void negative_where_pressurised(const Context& x, Claim& c) {
  const Grid g = x.sweep();
  int neg = 0, both = 0;
  for (size_t r = 0; r < g.cells(); ++r)
    if (g.at(r, "mean_sigma_nfm_11_Pa") < 0) ++neg, both += g.at(r, "mean_pressure_nfm_Pa") > 0;
  if (!neg) throw InputError("no cell of the sweep has sigma_11^nfm < 0");
  c.ours = strf("%d of the %d cells with sigma_11^nfm < 0 have p > 0", both, neg);
  c.verdict = verdict(both == neg);
  c.note = "Fig. 8b: the pressure outweighs the matrix's reaction force along the load";
}

void run_time(const Context& x, Claim& c) {
  const Table& t = need(x.e.groups, "group runs");
  auto v = t.numbers("time_solve_s");
  if (v.empty()) throw InputError(t.source + ": no runs");
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  const double med = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  c.ours = strf("median %.1f ms (C++)", 1000 * med);
  c.verdict = verdict(med < x.P.get("run_time_s"));
  c.note = "solve only, this machine; see make bench";
}

// ---- the claims, in the README's order -------------------------------------------------------------
struct Rule {
  std::string claim;
  std::function<std::string(const Context&)> paper;
  std::function<void(const Context&, Claim&)> judge;
};

std::vector<Rule> rules() {
  auto is = [](const char* s) { return [s](const Context&) { return std::string(s); }; };
  std::vector<Rule> r = {
      {"fibres per network", [](const Context& x) { return "~" + x.value("fibres_per_network", "%g"); }, fibres},
      {"networks per group", [](const Context& x) { return "n = " + x.value("networks_per_group", "%g"); }, networks},
      {"RVE side / volume", [](const Context& x) { return "~" + x.value("rve_side_um", "%g") + " um / ~" + x.value("rve_volume_um3", "%g") + " um^3"; }, side},
      {"NoAg RVE Poisson's ratio", [](const Context& x) { return "~" + x.value("noag_poisson", "%g"); }, noag_poisson},
  };
  for (const char* g : kMatrixGroups) {
    const std::string key = std::string("nfm_share_") + (g[0] == 'L' ? "loag" : "hiag") + "_pct";
    r.push_back({std::string("NFM share of sigma_11, ") + g, [key](const Context& x) { return x.value(key, "%g") + " %"; },
                 [g, key](const Context& x, Claim& c) { nfm_share(x, c, g, key); }});
  }
  const std::vector<Rule> rest = {
      {"Poisson's ratio, volume change vs G (groups)", is("decrease as G grows"), groups_poisson},
      {"mean fibre stretch vs G (groups)", [](const Context& x) { return "increases; groups differ, p < " + x.value("fibre_stretch_p", "%g"); }, groups_stretch},
      {"sigma_11^nfm over (G, nu_m)", is("negative at low G and moderate nu_m; a zero contour crosses the map"), nfm_negative},
      {"sigma^col, sigma^tot vs G (sweep), per current volume", is("increase with G"), [](const Context& x, Claim& c) { stresses_rise(x, c, "sigma_"); }},
      {"sigma^col, sigma^tot vs G (sweep), per reference volume", is("increase with G"), [](const Context& x, Claim& c) { stresses_rise(x, c, "sigmaV0_"); }},
      {"stresses vs nu_m, per current volume", is("minimal impact at high G, more at low G"), [](const Context& x, Claim& c) { stresses_nu_m(x, c, "sigma_"); }},
      {"stresses vs nu_m, per reference volume", is("minimal impact at high G, more at low G"), [](const Context& x, Claim& c) { stresses_nu_m(x, c, "sigmaV0_"); }},
      {"Poisson's ratio, fibre stretch vs nu_m", is("insensitive above G ~ 300-400 Pa"), insensitive},
      {"Poisson's ratio, fibre stretch vs nu_m", is("nu decreases, lambda_f increases with nu_m"), nu_m_trends},
      {"Poisson's ratio vs mean fibre stretch", is("strong inverse correlation"), correlation},
      {"the matrix is pressurised", is("extension pressurises the matrix (Abstract, Fig. 8)"), pressurised},
      {"the matrix's lateral stress", is("compressive in the 2- and 3-directions (Discussion)"), lateral_compression},
      {"negative sigma_11^nfm and pressure", is("negative where the pressure outweighs the reaction force (Fig. 8b)"), negative_where_pressurised},
      {"run time per simulation", is("a few minutes (Matlab)"), run_time},
  };
  r.insert(r.end(), rest.begin(), rest.end());
  return r;
}

}  // namespace

std::vector<Claim> compare(const Values& P, const Evidence& e) {
  const Context x{P, e};
  std::vector<Claim> out;
  // Each claim is judged on its own: what it lacks makes it "no data", not the report wrong.
  for (const Rule& rule : rules()) {
    Claim c;
    c.claim = rule.claim;
    c.paper = rule.paper(x);
    try {
      rule.judge(x, c);
    } catch (const InputError& err) {
      c.verdict = Verdict::missing;
      c.ours = std::string("no data: ") + err.what();
      c.note.clear();
    }
    out.push_back(c);
  }
  return out;
}

std::string claims_markdown(const std::vector<Claim>& claims) {
  Markdown md;
  md.header = {"claim", "paper", "this reproduction", "holds", "note"};
  int count[5] = {0, 0, 0, 0, 0};
  for (const auto& c : claims) {
    md.rows.push_back({c.claim, c.paper, c.ours, verdict_name(c.verdict), c.note});
    ++count[static_cast<int>(c.verdict)];
  }
  const int reproductions = count[0] + count[1] + count[2];
  std::string s = md.str() + strf("\n%zu claims: %d inputs and %d calibration targets, which agree by construction; of the %d reproductions, "
                                  "%d hold and %d do not",
                                  claims.size(), count[4], count[3], reproductions, count[0], count[1]);
  return s + (count[2] ? strf(" (%d without data).\n", count[2]) : std::string(".\n"));
}

}  // namespace fibnet
