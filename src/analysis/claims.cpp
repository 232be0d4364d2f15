#include "claims.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "bootstrap.hpp"
#include "error.hpp"
#include "stats.hpp"
#include "stress.hpp"

namespace fibnet {

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::holds: return "yes";
    case Verdict::fails: return "no";
    case Verdict::missing: return "no data";
    case Verdict::calibrated: return "calibrated";
    case Verdict::input: return "input";
    case Verdict::implied: return "by construction";
    case Verdict::partly: return "partly";
    case Verdict::undecided: return "undecided";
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
// A claim about a range, held at `held` of its `all` points: holds, partly, or fails.
Verdict over(size_t held, size_t all) { return held == all ? Verdict::holds : held > 0 ? Verdict::partly : Verdict::fails; }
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
std::string join(const std::vector<std::string>& x, const std::string& suffix = "") {
  std::string s;
  for (const auto& v : x) s += (s.empty() ? "" : ", ") + v + suffix;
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
  // The groups in order of G (data/groups.txt, as read_groups keeps them), those with a matrix
  // (G > 0), and the one without (the paper's NoAg).
  std::vector<std::string> groups() const {
    if (e.design.empty()) throw InputError("no groups (data/groups.txt)");
    std::vector<std::string> names;
    for (const auto& g : e.design) names.push_back(g.name);
    return names;
  }
  std::vector<std::string> matrix_groups() const {
    std::vector<std::string> names;
    for (const auto& g : groups())
      if (G_of(g) > 0) names.push_back(g);
    return names;
  }
  std::string bare() const {
    for (const auto& g : groups())
      if (G_of(g) == 0) return g;
    throw InputError("no group without a matrix (G = 0) in the groups");
  }
  double G_of(const std::string& name) const {
    for (const auto& g : e.design)
      if (g.name == name) return g.G;
    throw InputError("no group " + name);
  }
  // A column of the runs of the group without a matrix.
  std::vector<double> noag(const std::string& column) const {
    const Table& t = need(e.groups, "group runs");
    const std::string name = bare();
    std::vector<double> x;
    for (size_t r = 0; r < t.rows.size(); ++r)
      if (t.at(r, "label") == name) x.push_back(t.number(r, column));
    if (x.empty()) throw InputError(t.source + ": no " + name + " run");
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
  c.ours = strf("%.2f um / %.0f um^3 (means over the networks of s and of s^3)", mean(s), mean(v));
  // Not a target of make calibrate: the side is computed from the calibrated network (model.md 3).
  c.verdict = met(std::abs(mean(s) - target) <= x.P.get("claim.side.rel_tol") * target, Verdict::implied);
  c.note = "follows from the inputs (c, rho, r) and the calibrated network's fibre length: s = sqrt(A L / phi), doc/model.md 3";
}

void noag_poisson(const Context& x, Claim& c) {
  const std::string g = x.bare();
  const double nu = x.stat("poisson", g), h = x.stat("poisson", g, "ci95_half");
  c.ours = strf("%.2f ± %.2f (engineering strain; logarithmic %.2f, Green %.2f)", nu, h, x.stat("poisson_log", g), x.stat("poisson_green", g));
  c.verdict = met(std::abs(nu - x.P.get("noag_poisson")) <= x.P.get("claim.noag_poisson.abs_tol"), Verdict::calibrated);
  c.note = "the prestretch and seed density were chosen to give it, in engineering strain (make calibrate); in another strain "
           "measure the same networks give another value, and the calibration another prestretch (make sensitivity)";
}

void nfm_share(const Context& x, Claim& c, const std::string& g, const std::string& key) {
  const double ps = x.P.get(key), ours = x.stat("nfm_share", g), h = x.stat("nfm_share", g, "ci95_half");
  const double col = x.stat("sigma_col_11_Pa", g), nfm = x.stat("sigma_nfm_11_Pa", g);
  c.ours = strf("%.1f ± %.1f %%", 100 * ours, 100 * h);
  c.verdict = verdict(std::abs(100 * ours - ps) <= x.P.get("claim.nfm_share.rel_tol") * ps);
  c.statistic = 100 * ours;
  c.statistic_name = "the share, %";
  c.note = strf("the same under either reading of Eq. 2 (J cancels). sigma_11^nfm = %.1f Pa follows from the stretches and G; the "
                "paper's share needs sigma_11^col ~ %.0f Pa where ours is %.0f Pa (x %.2f). E_f, A, s and G enter the equilibrium only "
                "through G* = G s^2 / (E_f A) (doc/model.md 3): a stiffer network and a softer matrix are the same computation, so the "
                "model cannot tell which reading of the paper differs; make sensitivity lists those that would give the paper's shares",
                nfm, nfm * (100 / ps - 1), col, nfm * (100 / ps - 1) / col);
}

void groups_poisson(const Context& x, Claim& c) {
  std::vector<double> nu, j;
  const auto groups = x.groups();
  for (const auto& g : groups) nu.push_back(x.stat("poisson", g)), j.push_back(std::abs(x.stat("J", g) - 1));
  c.ours = "nu " + join(nu, "%.2f") + "; abs(J - 1) " + join(j, "%.3f");
  c.verdict = verdict(monotone(nu, -1) && monotone(j, -1));
  c.note = join(groups) + "; the same order in every strain measure (each is monotone in the lateral stretch)";
  // Beyond the groups: along the sweep at the groups' nu_m, J passes 1 and the RVE dilates.
  if (x.e.sweep_grid && x.e.groups) {
    const Grid g = x.sweep();
    const double nu_m = x.noag("nu_m").front();
    std::vector<double> dj;
    for (double J : g.at_nu(nu_m, "mean_J")) dj.push_back(std::abs(J - 1));
    if (dj.size() == g.G.size())
      c.note += strf(". Over the sweep at nu_m = %g, abs(J - 1) = %s at G = %s Pa: not monotone where J passes 1 (%s dilates, J %.3f)",
                     nu_m, join(dj, "%.3f").c_str(), join(g.G).c_str(), groups.back().c_str(), x.stat("J", groups.back()));
  }
}

void groups_stretch(const Context& x, Claim& c) {
  std::vector<double> s;
  for (const auto& g : x.groups()) s.push_back(x.stat("mean_fibre_stretch", g));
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
  c.ours = join(s, "%.4f") + strf("; ANOVA p = %.2g; largest post hoc p = %.2g", p, pmax);
  c.verdict = verdict(monotone(s, 1) && p < alpha && pmax < alpha);
  c.note = "one-way ANOVA, Bonferroni-corrected two-sample t-tests";
  // The rule of "by construction": the affine motion at the measured stretches gives the same order.
  std::vector<double> affine;
  for (const auto& g : x.groups()) affine.push_back(x.stat("affine_mean_fibre_stretch", g));
  if (c.verdict == Verdict::holds && monotone(affine, 1)) {
    c.verdict = Verdict::implied;
    c.note += "; the affine motion at the measured stretches gives the same order (" + join(affine, "%.4f") +
              "): the order follows from the lateral stretches (the Poisson's ratio row)";
  }
}

// Fig. 4: "the number of blue and gray fibers decreased" as the matrix grows: the compressed
// fibres (lambda_f < 1) and the unstretched, grey ones (within kUnstretchedBand of rest, on
// either side: the paper gives no interval, stress.hpp; a fibre just short of rest is both), each
// a mean over the networks. Each fraction judged; partly where one falls only; by construction
// where the affine motion at the measured lateral stretches gives both in the same order.
void groups_compressed(const Context& x, Claim& c) {
  std::vector<double> s, grey, affine, affine_grey;
  for (const auto& g : x.groups()) {
    s.push_back(x.stat("compression_fraction", g)), affine.push_back(x.stat("affine_compression_fraction", g));
    grey.push_back(x.stat("unstretched_fraction", g)), affine_grey.push_back(x.stat("affine_unstretched_fraction", g));
  }
  c.ours = "fraction of fibres in compression " + join(s, "%.3f") + "; unstretched (grey) " + join(grey, "%.3f");
  const bool blue = monotone(s, -1), grey_falls = monotone(grey, -1);
  c.verdict = blue && grey_falls ? Verdict::holds : blue || grey_falls ? Verdict::partly : Verdict::fails;
  c.note = strf("each network's fibres shorter than at rest, and within %g of rest (|lambda_f - 1| < %g: Fig. 4's grey, which the paper "
                "gives no interval for, is this project's band), means over the networks",
                kUnstretchedBand, kUnstretchedBand);
  if (c.verdict == Verdict::partly) c.note += blue ? "; the compressed fall, the grey do not" : "; the grey fall, the compressed do not";
  if (c.verdict == Verdict::holds && monotone(affine, -1) && monotone(affine_grey, -1)) {
    c.verdict = Verdict::implied;
    c.note += "; the affine motion at the measured stretches compresses " + join(affine, "%.3f") + " of the fibres and leaves " +
              join(affine_grey, "%.3f") + " unstretched, in the same order: the order follows from the lateral stretches (the Poisson's ratio row)";
  } else if (c.verdict == Verdict::holds) {
    c.note += "; the affine motion at the measured stretches compresses " + join(affine, "%.3f") + " of the fibres and leaves " +
              join(affine_grey, "%.3f") + " unstretched, not both in the network's order: " +
              (monotone(affine_grey, -1) ? "the compressed fibres'" : "the grey fibres'") + " fall is the network's own, not the lateral stretches'";
  }
}

void nfm_negative(const Context& x, Claim& c) {
  const Grid g = x.sweep();
  const double Gmax = x.P.get("claim.nfm_negative.G_max_Pa"), lo = x.P.get("claim.nfm_negative.nu_min"), hi = x.P.get("claim.nfm_negative.nu_max");
  int neg = 0, inside = 0, high_G = 0;
  double nu_lo = INFINITY, nu_hi = -INFINITY, G_hi = 0, most = 0, nu_most = 0;
  for (size_t r = 0; r < g.cells(); ++r) {
    const double G = g.at(r, "G_Pa"), nu = g.at(r, "nu_m"), v = g.at(r, "mean_sigma_nfm_11_Pa");
    if (!(v < 0)) continue;
    ++neg;
    if (v < most) most = v, nu_most = nu;
    inside += G <= Gmax && nu >= lo && nu <= hi;
    high_G += G > Gmax;
    nu_lo = std::min(nu_lo, nu), nu_hi = std::max(nu_hi, nu), G_hi = std::max(G_hi, G);
  }
  const int n = static_cast<int>(g.cells());
  c.ours = neg ? strf("%d of %d cells negative, all at G <= %g Pa and %g <= nu_m <= %g, %d of them in the claim's box (G <= %g Pa, "
                      "%g <= nu_m <= %g); the most negative at nu_m = %g",
                      neg, n, G_hi, nu_lo, nu_hi, inside, Gmax, lo, hi, nu_most)
               : strf("none of %d cells negative", n);
  // Negative at low G and moderate nu_m, nowhere at high G, and positive somewhere: the zero
  // contour crosses the map.
  c.verdict = verdict(inside > 0 && high_G == 0 && neg < n);
  c.note = "Fig. 6a; the negative region reaches high nu_m too, as Fig. 8's caption (\"low shear modulus and high Poisson's ratio\") "
           "has it; the sign is the same per reference volume (J > 0)";
}

// sigma^col and sigma^tot rise with G at every nu_m, per current volume (prefix "sigma_") or
// per reference volume ("sigmaV0_").
void stresses_rise(const Context& x, Claim& c, const std::string& prefix) {
  const Grid g = x.sweep();
  int mc = 0, mt = 0;
  std::vector<double> both;
  for (double nu : g.nu) {
    const bool col = monotone(g.at_nu(nu, "mean_" + prefix + "col_11_Pa"), 1), tot = monotone(g.at_nu(nu, "mean_" + prefix + "tot_11_Pa"), 1);
    mc += col, mt += tot;
    if (col && tot) both.push_back(nu);
  }
  const int n = static_cast<int>(g.nu.size());
  c.ours = strf("rising in G at %d of %d nu_m values (sigma^col), %d of %d (sigma^tot)", mc, n, mt, n);
  c.verdict = over(both.size(), g.nu.size());
  if (c.verdict == Verdict::partly) c.ours += "; both at nu_m = " + join(both);
  const auto J = g.at_nu(g.nu.front(), "mean_J");
  if (prefix == "sigma_") {
    c.note = strf("Fig. 6b, c. The force sum of Eq. 2 divided by the current volume, which grows with G (J %.2f to %.2f from G = %g to %g Pa "
                  "at nu_m = %g): the same force sums per reference volume rise (next row)",
                  J.front(), J.back(), g.G.front(), g.G.back(), g.nu.front());
  } else {
    c.note = "not the paper's definition (Cauchy); what a code that divided Eq. 2's force sums by the undeformed volume would give: J sigma = "
             "lambda_1 P, P the force over the undeformed area (the engineering stress of a tensile test)";
  }
}

// The spread over nu_m of column c at every G of the sweep, over the lowest G's.
std::vector<double> spread_ratios(const Grid& g, const std::string& c) {
  std::vector<double> r;
  for (double G : g.G) r.push_back(spread(g.at_G(G, c)) / spread(g.at_G(g.G.front(), c)));
  return r;
}
// The largest of the ratios at G >= threshold (the cut above which the verdict would hold).
double worst_above(const Grid& g, const std::vector<double>& r, double threshold) {
  double w = 0;
  for (size_t k = 0; k < g.G.size(); ++k)
    if (g.G[k] >= threshold) w = std::max(w, r[k]);
  return w;
}
std::vector<double> at_or_above(const Grid& g, double threshold) {
  std::vector<double> above;
  for (double G : g.G)
    if (G >= threshold) above.push_back(G);
  if (above.empty()) throw InputError("the sweep has no G >= " + fmt(threshold) + " Pa");
  return above;
}

// "For all stress measures, increasing nu_m had minimal impact at high G, but made a more
// significant impact at low values of G": "high G" as in the paper's same words about Fig. 7
// (G >= insensitive_G_Pa), "minimal" as there (below `ratio` of the lowest G's spread over nu_m),
// at every G from the threshold up; per current volume, or (the alternative) per reference volume.
void stresses_nu_m(const Context& x, Claim& c, const std::string& prefix) {
  const Grid g = x.sweep();
  const double threshold = x.P.get("insensitive_G_Pa"), ratio = x.P.get("claim.insensitive.ratio");
  at_or_above(g, threshold);
  std::string parts, failing;
  double worst = 0;
  for (const char* s : {"nfm", "col", "tot"}) {
    const auto r = spread_ratios(g, "mean_" + prefix + s + "_11_Pa");
    const double w = worst_above(g, r, threshold);
    worst = std::max(worst, w);
    if (!(w < ratio)) failing += strf("%ssigma^%s (%.2f)", failing.empty() ? "" : ", ", s, w);
    parts += strf("%s%s %s", parts.empty() ? "" : "; ", s, join(r, "%.2f").c_str());
  }
  c.ours = strf("spread over nu_m against G = %g Pa's, at G = %s Pa: %s", g.G.front(), join(g.G).c_str(), parts.c_str());
  c.verdict = verdict(failing.empty());
  c.statistic = worst;
  c.statistic_name = strf("the largest ratio at G >= %g Pa (threshold %g)", threshold, ratio);
  if (prefix != "sigma_") {
    c.note = "the same force sums per reference volume (the row above's alternative)";
    return;
  }
  // The matrix's stress scales with G (Eq. 3): per unit G its spread over nu_m falls, in Pa it grows.
  const double lo = spread(g.at_G(g.G.front(), "mean_sigma_nfm_11_Pa")) / g.G.front(), hi = spread(g.at_G(g.G.back(), "mean_sigma_nfm_11_Pa")) / g.G.back();
  c.note = strf("Fig. 6, right column; \"high G\": G >= %g Pa, as the paper's same words for Fig. 7; \"minimal\": below %g of the lowest G's "
                "spread. %s. The matrix's stress is proportional to G (Eq. 3): its spread over nu_m per unit G falls from %.3g to %.3g "
                "(G = %g to %g Pa), but in Pa it grows with G",
                threshold, ratio, failing.empty() ? "Holds for every stress" : ("Fails for " + failing + ", the largest ratio at G >= the threshold").c_str(), lo,
                hi, g.G.front(), g.G.back());
}

// "Relatively consistent values when G > 300 Pa": at every sweep G at or above the threshold,
// the spread over nu_m below `ratio` of the lowest G's, for Poisson's ratio and fibre stretch.
void insensitive(const Context& x, Claim& c) {
  const Grid g = x.sweep();
  const double threshold = x.P.get("insensitive_G_Pa"), ratio = x.P.get("claim.insensitive.ratio");
  at_or_above(g, threshold);
  const auto rn = spread_ratios(g, "mean_poisson"), rf = spread_ratios(g, "mean_mean_fibre_stretch");
  const double wn = worst_above(g, rn, threshold), wf = worst_above(g, rf, threshold);
  c.ours = strf("spread over nu_m against G = %g Pa's, at G = %s Pa: nu %s; mean lambda_f %s", g.G.front(), join(g.G).c_str(), join(rn, "%.2f").c_str(),
                join(rf, "%.2f").c_str());
  c.verdict = verdict(wn < ratio && wf < ratio);
  c.statistic = std::max(wn, wf);
  c.statistic_name = strf("the largest ratio at G >= %g Pa (threshold %g)", threshold, ratio);
  // Where the trend in nu_m changes sign (falls at low G, rises at high G), the spread passes a minimum.
  std::vector<double> rising;
  for (double G : g.G)
    if (monotone(g.at_G(G, "mean_poisson"), 1)) rising.push_back(G);
  std::string failing;
  if (!(wn < ratio)) failing += strf("nu (%.2f)", wn);
  if (!(wf < ratio)) failing += strf("%smean lambda_f (%.2f)", failing.empty() ? "" : " and ", wf);
  c.note = strf("Fig. 7a, b; \"insensitive\": below %g of the lowest G's spread, at every G >= %g Pa. %s. Poisson's ratio rises with nu_m at "
                "G = %s Pa and falls below it: the spread is smallest where the trend turns, and above it grows with G as nu_RVE follows "
                "nu_m (next row)",
                ratio, threshold,
                failing.empty() ? "Holds at every G above the threshold"
                                : ("Fails on " + failing + ", the largest ratio at G >= the threshold: the verdict would hold only for a cut above it").c_str(),
                join(rising).c_str());
}

void nu_m_trends(const Context& x, Claim& c) {
  const Grid g = x.sweep();
  std::vector<double> gn, gf;
  for (double G : g.G) {
    if (monotone(g.at_G(G, "mean_poisson"), -1)) gn.push_back(G);
    if (monotone(g.at_G(G, "mean_mean_fibre_stretch"), 1)) gf.push_back(G);
  }
  c.ours = strf("nu falls with nu_m at G = %s Pa; lambda_f rises at G = %s Pa (of %zu G values)", join(gn).c_str(), join(gf).c_str(), g.G.size());
  std::vector<double> both;
  for (double G : gn)
    if (std::find(gf.begin(), gf.end(), G) != gf.end()) both.push_back(G);
  c.verdict = over(both.size(), g.G.size());
  if (c.verdict == Verdict::partly) c.ours += "; both at G = " + join(both) + " Pa";
  // The matrix alone: lambda_2 = lambda_1^(-nu_m), an engineering Poisson's ratio (1 - l1^-nu_m) / (l1 - 1) that rises with nu_m.
  const double Gm = g.G.back(), num = g.nu.back(), l1 = g.at_G(Gm, "mean_lambda1").back();
  c.note = strf("Fig. 7a, b. Where the matrix dominates, nu_RVE rises with nu_m towards the matrix alone (lambda_2 = lambda_1^(-nu_m)): "
                "at G = %g Pa and nu_m = %g, %.3f against the matrix's %.3f; a trend the paper's text does not mention",
                Gm, num, g.at_G(Gm, "mean_poisson").back(), (1 - std::pow(l1, -num)) / (l1 - 1));
}

void correlation(const Context& x, Claim& c) {
  const Table& p = need(x.e.sweep_stats, "sweep statistics").block("pearson");
  if (p.rows.empty() || p.at(0, "r") == "-") throw InputError(p.source + ": Pearson's r is undefined");
  const double r = p.number(0, "r"), r_max = x.P.get("claim.correlation.r_max");
  c.ours = strf("Pearson r = %.3f over %s runs", r, p.at(0, "n").c_str());
  c.verdict = verdict(r < r_max);
  c.statistic = r;
  c.statistic_name = strf("r (threshold %g)", r_max);
  c.note = "Fig. 7c";
  // The rule of "by construction": the affine motion's fibre stretch at the measured stretches,
  // against the same Poisson's ratios, correlates as strongly.
  if (c.verdict == Verdict::holds && x.e.sweep_runs && x.e.sweep_runs->has("affine_mean_fibre_stretch")) {
    const Correlation a = pearson(x.e.sweep_runs->numbers("poisson"), x.e.sweep_runs->numbers("affine_mean_fibre_stretch"));
    if (a.defined && a.r < r_max) {
      c.verdict = Verdict::implied;
      c.note += strf("; the affine motion's mean fibre stretch at the measured stretches gives r = %.3f: the correlation follows from the "
                     "lateral stretches (kinematic)", a.r);
    }
  }
}

// Fig. 8: the matrix's mean stress p = -tr(sigma^nfm) / 3, in the matrix groups and every cell.
// Fig. 8's pressure, two ways: the matrix's mean stress p = -tr(sigma^nfm) / 3, and the part of Eq. 3
// that resists the volume change, p_vol = (G / J)(J^(-2 beta) - 1) (matrix_law.hpp), positive
// exactly where J < 1. Pressurised: p > 0 in the matrix groups and every cell of the sweep.
void pressurised(const Context& x, Claim& c) {
  const Grid g = x.sweep();
  const auto matrix = x.matrix_groups();
  std::vector<double> groups;
  bool ok = true;
  for (const char* column : {"pressure_nfm_Pa", "pressure_vol_nfm_Pa"})
    for (const auto& k : matrix) {
      groups.push_back(x.stat(column, k));
      ok &= groups.back() > 0;
    }
  auto positive = [&](const char* column, int& n, int& dilated, double& Gmax) {
    n = dilated = 0, Gmax = 0;
    for (size_t r = 0; r < g.cells(); ++r)
      if (g.at(r, column) > 0) ++n, dilated += g.at(r, "mean_J") > 1, Gmax = std::max(Gmax, g.at(r, "G_Pa"));
  };
  int n, nd, v, vd;
  double Gn, Gv;
  positive("mean_pressure_nfm_Pa", n, nd, Gn);
  positive("mean_pressure_vol_nfm_Pa", v, vd, Gv);
  const int cells = static_cast<int>(g.cells());
  c.ours = strf("p, p_vol = %s Pa (%s, %s); p > 0 in %d of %d cells (at G <= %g Pa), p_vol > 0 in %d (at G <= %g Pa)",
                join(groups, "%.2f").c_str(), join(matrix, " p").c_str(), join(matrix, " p_vol").c_str(), n, cells, Gn, v, Gv);
  // (Each network's p > 0 needs its J < 1, below; a mean over networks need not follow.)
  if (nd || vd) c.ours += strf("; of them with a mean J > 1: %d, %d", nd, vd);
  // Partly: in the groups and cells where both are positive (where the RVE loses volume).
  int both = 0;
  for (size_t r = 0; r < g.cells(); ++r) both += g.at(r, "mean_pressure_nfm_Pa") > 0 && g.at(r, "mean_pressure_vol_nfm_Pa") > 0;
  std::vector<std::string> pressed;
  for (const auto& k : matrix)
    if (x.stat("pressure_nfm_Pa", k) > 0 && x.stat("pressure_vol_nfm_Pa", k) > 0) pressed.push_back(k);
  c.verdict = ok && n == cells && v == cells ? Verdict::holds : both > 0 || !pressed.empty() ? Verdict::partly : Verdict::fails;
  if (c.verdict == Verdict::partly) c.ours += strf("; both positive in %s and in %d cells", join(pressed).c_str(), both);
  c.note = strf("p = -tr(sigma^nfm) / 3, the mean stress; p_vol = (G / J)(J^(-2 beta) - 1), Eq. 3's part that resists the volume change "
                "(doc/model.md 6; out/tables/pressure.md). By Eq. 3 either is positive only where J < 1 (p_vol by its form; p since "
                "tr B / 3 >= J^(2/3)), so the row asks whether the RVE loses volume: %s's is dilated (J = %.3f), its pressure negative. "
                "The matrix does resist the lateral contraction everywhere (next row). The paper does not say which split of Eq. 3 it "
                "calls the pressure: in the split (G / J) B - (G / J) J^(-2 beta) I the pressure, (G / J) J^(-2 beta), is positive "
                "whatever the deformation, and under that reading the row would hold trivially",
                matrix.back().c_str(), x.stat("J", matrix.back()));
}

void lateral_compression(const Context& x, Claim& c) {
  const Grid g = x.sweep();
  int comp = 0;
  for (size_t r = 0; r < g.cells(); ++r) comp += g.at(r, "mean_sigma_nfm_22_Pa") < 0 && g.at(r, "mean_sigma_nfm_33_Pa") < 0;
  bool groups = true;
  const auto matrix = x.matrix_groups();
  std::vector<double> s;
  for (const auto& k : matrix) {
    s.push_back(x.stat("sigma_nfm_22_Pa", k));
    groups &= x.stat("sigma_nfm_22_Pa", k) < 0 && x.stat("sigma_nfm_33_Pa", k) < 0;
  }
  c.ours = strf("in %d of %zu cells; sigma_22^nfm = %s Pa (%s), balancing the network's lateral tension", comp, g.cells(), join(s, "%.1f").c_str(),
                join(matrix).c_str());
  // The rule of "by construction": Eq. 3 at the measured stretches decides it, sigma_kk^nfm < 0
  // exactly where lambda_k^2 < J^(-2 beta) (lambda_k < lambda_1^(-nu_m) where lambda_2 = lambda_3):
  // the lateral compression is the Poisson's ratio row's lateral stretches, far below the matrix's own.
  c.verdict = groups && comp == static_cast<int>(g.cells()) ? Verdict::implied : over(static_cast<size_t>(comp), g.cells());
  c.note = "with free faces sigma_22^col = -sigma_22^nfm (sigma_col_lateral_Pa). By Eq. 3 at the measured stretches, sigma_kk^nfm < 0 "
           "exactly where lambda_k^2 < J^(-2 beta) (lambda_k < lambda_1^(-nu_m) at equal lateral stretches): it follows from the lateral "
           "stretches, the Poisson's ratio row, far above the matrix's own nu_m";
}

// A negative sigma_11^nfm where the matrix is pressurised. Where its lateral stresses are
// compressive too, tr sigma^nfm < 0 and p > 0 follow: by construction; a cell with sigma_11^nfm < 0
// and a lateral stress >= 0 is a real test.
void negative_where_pressurised(const Context& x, Claim& c) {
  const Grid g = x.sweep();
  int neg = 0, both = 0, tested = 0;
  for (size_t r = 0; r < g.cells(); ++r) {
    if (!(g.at(r, "mean_sigma_nfm_11_Pa") < 0)) continue;
    ++neg, both += g.at(r, "mean_pressure_nfm_Pa") > 0;
    tested += !(g.at(r, "mean_sigma_nfm_22_Pa") < 0 && g.at(r, "mean_sigma_nfm_33_Pa") < 0);
  }
  if (!neg) throw InputError("no cell of the sweep has sigma_11^nfm < 0");
  c.ours = strf("%d of the %d cells with sigma_11^nfm < 0 have p > 0", both, neg);
  c.verdict = both < neg ? Verdict::fails : tested ? Verdict::holds : Verdict::implied;
  c.note = tested ? "Fig. 8b: the pressure outweighs the matrix's reaction force along the load"
                  : "Fig. 8b. Every such cell has compressive lateral stresses too (row above), so tr sigma^nfm < 0 and p > 0 follow";
}

// "As lateral compaction decreased, the reorientation of the fibers towards the direction of
// loading was limited" (Discussion): the turn towards the load, dOmega_11 = Omega_11 after less
// before the load (the orientation tensor weighted by rest length, model.md 6), falls as G grows
// in the groups, and over the sweep rises with the lateral compaction (every cell, in order of
// its Poisson's ratio). The affine motion at the same stretches turns the fibres too: where it
// gives the same order, the row follows from the Poisson's ratio row (by construction).
struct Turn {
  std::vector<double> groups;  // dOmega_11 per group, in order of G
  int disorder = 0;            // sweep cells out of order, by Poisson's ratio
  bool ok() const { return monotone(groups, -1) && disorder == 0; }
};
Turn turn(const Context& x, const std::string& after) {
  Turn t;
  for (const auto& g : x.groups()) t.groups.push_back(x.stat(after, g) - x.stat("omega_reference_11", g));
  const Grid g = x.sweep();
  std::vector<std::pair<double, double>> cells;  // (Poisson's ratio, dOmega_11)
  for (size_t r = 0; r < g.cells(); ++r) cells.emplace_back(g.at(r, "mean_poisson"), g.at(r, "mean_" + after) - g.at(r, "mean_omega_reference_11"));
  std::sort(cells.begin(), cells.end());
  for (size_t k = 1; k < cells.size(); ++k) t.disorder += !(cells[k].second > cells[k - 1].second);
  return t;
}
void reorientation(const Context& x, Claim& c) {
  const Turn net = turn(x, "omega_deformed_11"), affine = turn(x, "omega_affine_11");
  const size_t cells = x.sweep().cells();
  std::vector<double> own;
  for (size_t k = 0; k < net.groups.size(); ++k) own.push_back(net.groups[k] - affine.groups[k]);
  c.ours = strf("dOmega_11 = %s (%s); over the sweep rising with Poisson's ratio at %zu of %zu cells", join(net.groups, "%.3f").c_str(),
                join(x.groups()).c_str(), cells - net.disorder, cells);
  c.verdict = !net.ok() ? Verdict::fails : affine.ok() ? Verdict::implied : Verdict::holds;
  c.note = strf("dOmega_11: Omega_11 after the load less before it (doc/model.md 6; out/tables/kinematics.md, figures/kinematics.png). "
                "The affine motion at the same stretches gives %s, %s: %s; the network's own part, %s",
                join(affine.groups, "%.3f").c_str(),
                affine.disorder ? strf("out of order at %d cells of the sweep", affine.disorder).c_str() : "in the same order over the sweep",
                affine.ok() ? "the order follows from the lateral stretches (the Poisson's ratio row)" : "the network's order is its own",
                join(own, "%+.3f").c_str());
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
  c.note = "not a claim of the model: solve only, this machine (doc/performance.md)";
}

// ---- the claims, in the README's order -------------------------------------------------------------
struct Rule {
  std::string claim;
  std::function<std::string(const Context&)> paper;
  std::function<void(const Context&, Claim&)> judge;
  Kind kind = Kind::reproduction;
};

std::vector<Rule> rules(const Context& x) {
  auto is = [](const char* s) { return [s](const Context&) { return std::string(s); }; };
  std::vector<Rule> r = {
      {"fibres per network", [](const Context& x) { return "~" + x.value("fibres_per_network", "%g"); }, fibres},
      {"networks per group", [](const Context& x) { return "n = " + x.value("networks_per_group", "%g"); }, networks},
      {"RVE side / volume", [](const Context& x) { return "~" + x.value("rve_side_um", "%g") + " um / ~" + x.value("rve_volume_um3", "%g") + " um^3"; }, side},
      {"NoAg RVE Poisson's ratio", [](const Context& x) { return "~" + x.value("noag_poisson", "%g"); }, noag_poisson},
  };
  // A row per matrix group, its paper value nfm_share_<label>_pct (data/paper.txt).
  std::vector<std::string> matrix;
  try {
    matrix = x.matrix_groups();
  } catch (const InputError&) {
    r.push_back({"NFM share of sigma_11", is("(per matrix group)"), [](const Context& x, Claim&) { x.matrix_groups(); }});
  }
  for (const auto& g : matrix) {
    std::string key = "nfm_share_" + g + "_pct";
    std::transform(key.begin(), key.end(), key.begin(), [](unsigned char ch) { return std::tolower(ch); });
    r.push_back({"NFM share of sigma_11, " + g, [key](const Context& x) { return x.value(key, "%g") + " %"; },
                 [g, key](const Context& x, Claim& c) { nfm_share(x, c, g, key); }});
  }
  const std::vector<Rule> rest = {
      {"Poisson's ratio, volume change vs G (groups)", is("decrease as G grows"), groups_poisson},
      {"mean fibre stretch vs G (groups)", [](const Context& x) { return "increases; groups differ, p < " + x.value("fibre_stretch_p", "%g"); }, groups_stretch},
      {"compressed fibres vs G (groups)", is("fewer blue (compressed) and grey (unstretched) fibres as the matrix grows (Fig. 4)"), groups_compressed},
      {"sigma_11^nfm over (G, nu_m)", is("negative at low G and moderate nu_m; a zero contour crosses the map"), nfm_negative},
      {"sigma^col, sigma^tot vs G (sweep), per current volume", is("increase with G"), [](const Context& x, Claim& c) { stresses_rise(x, c, "sigma_"); }},
      {"sigma^col, sigma^tot vs G (sweep), per reference volume (alternative)", is("increase with G"), [](const Context& x, Claim& c) { stresses_rise(x, c, "sigmaV0_"); },
       Kind::alternative},
      {"stresses vs nu_m, per current volume", is("minimal impact at high G, more at low G"), [](const Context& x, Claim& c) { stresses_nu_m(x, c, "sigma_"); }},
      {"stresses vs nu_m, per reference volume (alternative)", is("minimal impact at high G, more at low G"), [](const Context& x, Claim& c) { stresses_nu_m(x, c, "sigmaV0_"); },
       Kind::alternative},
      {"Poisson's ratio, fibre stretch vs nu_m", is("insensitive above G ~ 300-400 Pa"), insensitive},
      {"Poisson's ratio, fibre stretch vs nu_m", is("nu decreases, lambda_f increases with nu_m"), nu_m_trends},
      {"Poisson's ratio vs mean fibre stretch", is("strong inverse correlation"), correlation},
      {"fibre reorientation vs G", is("limited as lateral compaction decreases (Discussion)"), reorientation},
      {"the matrix is pressurised", is("extension pressurises the matrix (Abstract, Fig. 8)"), pressurised},
      {"the matrix's lateral stress", is("compressive in the 2- and 3-directions (Discussion)"), lateral_compression},
      {"negative sigma_11^nfm and pressure", is("negative where the pressure outweighs the reaction force (Fig. 8b)"), negative_where_pressurised},
      {"run time per simulation", is("a few minutes (Matlab)"), run_time, Kind::aside},
  };
  r.insert(r.end(), rest.begin(), rest.end());
  return r;
}

}  // namespace

namespace {
std::vector<Claim> judge(const Values& P, const Evidence& e) {
  const Context x{P, e};
  std::vector<Claim> out;
  // Each claim is judged on its own: what it lacks makes it "no data", not the report wrong.
  for (const Rule& rule : rules(x)) {
    Claim c;
    c.claim = rule.claim;
    c.paper = rule.paper(x);
    c.kind = rule.kind;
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

// A verdict the networks' resampling can move: the model's own (not an input, a calibration
// target or what follows by construction, whose rows say what they follow from).
bool tested(const Claim& c) {
  return c.kind != Kind::aside && (c.verdict == Verdict::holds || c.verdict == Verdict::fails || c.verdict == Verdict::partly);
}
}  // namespace

std::vector<Claim> compare(const Values& P, const Evidence& e, const Resampling* rs) {
  std::vector<Claim> out = judge(P, e);
  if (!rs || rs->draws < 1) return out;
  const std::vector<std::string> nets = networks_of(e);
  if (nets.size() < 2) return out;
  // Each draw judged afresh; per row, the draws that gave its verdict, and its statistic's values.
  std::vector<int> same(out.size(), 0);
  std::vector<std::vector<double>> values(out.size());
  const Resampler resampler(e);
  for (const auto& pick : draws(nets, *rs)) {
    const std::vector<Claim> d = judge(P, resampler.draw(pick));
    for (size_t k = 0; k < out.size() && k < d.size(); ++k) {
      same[k] += d[k].verdict == out[k].verdict;
      if (std::isfinite(d[k].statistic)) values[k].push_back(d[k].statistic);
    }
  }
  for (size_t k = 0; k < out.size(); ++k) {
    Claim& c = out[k];
    if (!tested(c)) continue;
    const double share = static_cast<double>(same[k]) / rs->draws;
    std::string interval;
    if (std::isfinite(c.statistic) && values[k].size() > 1) {
      std::vector<double> v = values[k];
      std::sort(v.begin(), v.end());
      const double tail = (1 - rs->level) / 2;
      auto at = [&](double q) { return v[static_cast<size_t>(std::min<double>(v.size() - 1, std::max(0.0, q * v.size())))]; };
      interval = strf("; %s %.3g, %.0f %% interval over the networks %.3g-%.3g", c.statistic_name.c_str(), c.statistic, 100 * rs->level, at(tail), at(1 - tail));
    }
    c.support = strf("%s in %.0f %% of %d resamples of the %zu networks", verdict_name(c.verdict), 100 * share, rs->draws, nets.size());
    if (share < rs->level) {
      c.support = strf("%s at the networks, and in %.0f %% of %d resamples of them", verdict_name(c.verdict), 100 * share, rs->draws);
      c.verdict = Verdict::undecided;
    }
    c.ours += interval;
  }
  return out;
}

std::string claims_count(const std::vector<Claim>& claims) {
  int verdicts[8] = {}, aside = 0, alternatives = 0, alternatives_hold = 0, reproductions = 0;
  for (const auto& c : claims) {
    const bool own = c.verdict == Verdict::holds || c.verdict == Verdict::fails || c.verdict == Verdict::missing ||
                     c.verdict == Verdict::partly || c.verdict == Verdict::undecided;
    if (c.kind == Kind::aside) ++aside;
    else if (c.kind == Kind::alternative) ++alternatives, alternatives_hold += c.verdict == Verdict::holds;
    else if (own) ++reproductions, ++verdicts[static_cast<int>(c.verdict)];
    else ++verdicts[static_cast<int>(c.verdict)];
  }
  auto v = [&](Verdict k) { return verdicts[static_cast<int>(k)]; };
  auto n = [](int k, const char* one, const char* many) { return strf("%d %s", k, k == 1 ? one : many); };
  std::string s = n(static_cast<int>(claims.size()), "row", "rows") + ". " + n(v(Verdict::input), "input", "inputs") + ", " +
                  n(v(Verdict::calibrated), "calibration target", "calibration targets") + " and " + n(v(Verdict::implied), "row", "rows") +
                  " by construction agree without testing the model; " + n(aside, "row compares", "rows compare") +
                  " what is not the model's (run time). Of the " + n(reproductions, "reproduction", "reproductions") +
                  " (the stresses as the paper defines them, per current volume), " + n(v(Verdict::holds), "holds", "hold") + ", " +
                  n(v(Verdict::partly), "holds in part", "hold in part") + ", " + n(v(Verdict::fails), "does not", "do not") + " and " +
                  n(v(Verdict::undecided), "is undecided", "are undecided") + " over the networks";
  if (v(Verdict::missing)) s += strf(" (%d without data)", v(Verdict::missing));
  if (alternatives) s += strf("; with the stresses per reference volume instead, %d of %d hold", alternatives_hold, alternatives);
  return s + ".";
}

namespace {
// A value's first clause (to the first "; " outside parentheses), at most `most` characters (cut
// at a space, "...").
std::string first_clause(const std::string& s, size_t most = 110) {
  size_t end = 0;
  for (int depth = 0; end < s.size() && !(depth == 0 && s.compare(end, 2, "; ") == 0); ++end)
    depth += (s[end] == '(') - (s[end] == ')');
  std::string f = s.substr(0, end);
  if (f.size() <= most) return f;
  const size_t cut = f.rfind(' ', most);
  return f.substr(0, cut == std::string::npos ? most : cut) + " ...";
}
}  // namespace

std::string claims_brief_markdown(const std::vector<Claim>& claims) {
  Markdown md;
  md.header = {"claim", "paper", "this reproduction", "holds"};
  for (const auto& c : claims) md.rows.push_back({c.claim, c.paper, first_clause(c.ours), verdict_name(c.verdict)});
  return md.str() + "\n" + claims_count(claims) + "\n";
}

std::string claims_headline(const std::vector<Claim>& claims) {
  std::string s = claims_count(claims) + "\n\nWhere this reproduction and the paper differ, or agree in part:\n\n";
  for (const auto& c : claims)
    if (c.kind == Kind::reproduction && (c.verdict == Verdict::fails || c.verdict == Verdict::partly || c.verdict == Verdict::undecided))
      s += "- **" + c.claim + "** (" + verdict_name(c.verdict) + "): paper " + c.paper + "; here " + first_clause(c.ours) + "\n";
  return s;
}

std::string claims_markdown(const std::vector<Claim>& claims) {
  Markdown md;
  md.header = {"claim", "paper", "this reproduction", "holds", "note"};
  for (const auto& c : claims) md.rows.push_back({c.claim, c.paper, c.ours, verdict_name(c.verdict), c.support.empty() ? c.note : c.note + (c.note.empty() ? "" : ". ") + c.support});
  return md.str() + "\n" + claims_count(claims) + "\n";
}

}  // namespace fibnet
