#include "rve_size.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_fit.h>
#include "markdown.hpp"

#include "error.hpp"

namespace fibnet {


std::string size_markdown(const Table& grid, const std::map<double, std::string>& group_names) {
  Markdown md;
  md.header = {"seed density", "group", "n", "fibres", "Poisson's ratio (mean, SD, 95% CI half-width)", "σ11 tot [Pa] (mean, SD, CI)", "time per solve [s]", "iterations"};
  for (size_t r = 0; r < grid.rows.size(); ++r) {
    const auto g = group_names.find(grid.number(r, "G_Pa"));
    md.rows.push_back({grid.at(r, "seed_density"), g != group_names.end() ? g->second : "G = " + grid.at(r, "G_Pa") + " Pa", grid.at(r, "n"),
                       strf("%.0f", grid.number(r, "mean_fibres")),
                       strf("%.3f, %.3f, %.3f", grid.number(r, "mean_poisson"), grid.number(r, "sd_poisson"), grid.number(r, "ci95_half_poisson")),
                       strf("%.1f, %.1f, %.1f", grid.number(r, "mean_sigma_tot_11_Pa"), grid.number(r, "sd_sigma_tot_11_Pa"), grid.number(r, "ci95_half_sigma_tot_11_Pa")),
                       strf("%.3f", grid.number(r, "mean_time_solve_s")), strf("%.0f", grid.number(r, "mean_iterations"))});
  }
  return md.str();
}


// ---- make rve-size ---------------------------------------------------------------------------------
namespace {
// The distinct values of a numeric column, in order.
std::vector<double> distinct(const Table& t, const std::string& column) {
  std::set<double> s;
  for (size_t r = 0; r < t.rows.size(); ++r) s.insert(t.number(r, column));
  return {s.begin(), s.end()};
}
std::string group_name(const std::map<double, std::string>& names, double G) {
  auto it = names.find(G);
  return it != names.end() ? it->second : strf("G%g", G);
}
}  // namespace


Tables size_fit_tables(const Table& g, const std::map<double, std::string>& names, double reference_density) {
  Tables out;
  Table fits, curves;
  fits.name = "fits";
  fits.title = "y = a + b x over the sizes, x = n^(-1/3) (limit) or ln n (log), weighted by 1/SE^2";
  fits.columns = {"group", "G_Pa", "variable", "model", "sizes", "a", "se_a", "b", "se_b", "chi2_dof", "fibres_last", "mean_last", "change_last",
                  "ci95_change_last", "converged", "fibres_ref", "mean_ref", "ci95_ref"};
  curves.name = "curves";
  curves.title = "each fit sampled over the sizes";
  curves.columns = {"group", "G_Pa", "variable", "model", "fibres", "value"};
  for (double G : distinct(g, "G_Pa")) {
    std::vector<size_t> rows;  // this group's sizes, in order of fibre count
    for (size_t r = 0; r < g.rows.size(); ++r)
      if (g.number(r, "G_Pa") == G) rows.push_back(r);
    std::sort(rows.begin(), rows.end(), [&](size_t a, size_t b) { return g.number(a, "mean_fibres") < g.number(b, "mean_fibres"); });
    const std::string name = group_name(names, G);
    for (const std::string v : {"poisson", "sigma_tot_11_Pa", "nfm_share"}) {
      if (!g.has("mean_" + v)) continue;
      if (v == "nfm_share" && G == 0) continue;  // no matrix: the share is 0
      std::vector<double> n, y, w;
      for (size_t r : rows) {
        const double sd = g.number(r, "sd_" + v), k = g.number(r, "n");
        if (!(k >= 2 && sd > 0)) throw InputError(g.source + ": " + name + " " + v + " at seed density " + g.at(r, "seed_density") +
                                                  ": no spread between networks to weight the fit by (n < 2 or SD 0)");
        n.push_back(g.number(r, "mean_fibres")), y.push_back(g.number(r, "mean_" + v)), w.push_back(k / (sd * sd));
      }
      if (n.size() < 3) throw InputError(g.source + ": " + name + ": fewer than 3 sizes, nothing to fit a trend to");
      const auto ref = std::find_if(rows.begin(), rows.end(), [&](size_t r) { return g.number(r, "seed_density") == reference_density; });
      if (ref == rows.end()) throw InputError(g.source + ": " + name + ": no size at the calibrated seed density " + fmt(reference_density));
      const size_t L = rows.size() - 1;
      const double change = y[L] - y[L - 1];
      const double ci = std::hypot(g.number(rows[L], "ci95_half_" + v), g.number(rows[L - 1], "ci95_half_" + v));
      for (const char* model : {"limit", "log"}) {
        auto x_of = [&](double f) { return std::string(model) == "limit" ? std::pow(f, -1.0 / 3) : std::log(f); };
        std::vector<double> x;
        for (double f : n) x.push_back(x_of(f));
        double a, b, c00, c01, c11, chisq;
        gsl_fit_wlinear(x.data(), 1, w.data(), 1, y.data(), 1, x.size(), &a, &b, &c00, &c01, &c11, &chisq);
        fits.rows.push_back({name, fmt(G), v, model, std::to_string(n.size()), fmt(a), fmt(std::sqrt(c00)), fmt(b), fmt(std::sqrt(c11)),
                             fmt(chisq / static_cast<double>(n.size() - 2)), fmt(n[L]), fmt(y[L]), fmt(change), fmt(ci),
                             std::abs(change) <= ci ? "yes" : "no", g.at(*ref, "mean_fibres"), g.at(*ref, "mean_" + v),
                             g.at(*ref, "ci95_half_" + v)});
        const int samples = 40;
        for (int i = 0; i <= samples; ++i) {
          const double f = n.front() * std::pow(n.back() / n.front(), static_cast<double>(i) / samples);
          curves.rows.push_back({name, fmt(G), v, model, fmt(f), fmt(a + b * x_of(f))});
        }
      }
    }
  }
  out.blocks = {fits, curves};
  return out;
}


namespace {
// A fit row whose form the data reject: chi^2 over its degrees of freedom (sizes less two) this
// large or larger has probability below 1 %.
bool rejected(const Table& f, size_t r) {
  const double dof = f.number(r, "sizes") - 2;
  return gsl_cdf_chisq_Q(f.number(r, "chi2_dof") * dof, dof) < 0.01;
}
}  // namespace

std::string size_fit_markdown(const Tables& t) {
  const Table& f = t.block("fits");
  Markdown md;
  md.header = {"group", "variable", "sizes", "limit a + b n^(-1/3): a", "χ²/dof", "log a + b ln n: b (per e-fold of n)", "χ²/dof",
               "change between the two largest sizes", "converged",
               "at the calibrated size: mean − a, in CI half-widths (– where the limit form is rejected, χ² p < 0.01)"};
  for (size_t r = 0; r + 1 < f.rows.size(); r += 2) {
    if (f.at(r, "model") != "limit" || f.at(r + 1, "model") != "log") throw InputError(f.source + ": the fits are not in limit, log pairs");
    const bool pct = f.at(r, "variable") == "nfm_share";
    const double k = pct ? 100 : 1;
    const char* fm = f.at(r, "variable") == "sigma_tot_11_Pa" ? "%.1f" : pct ? "%.2f" : "%.3f";
    md.rows.push_back({f.at(r, "group"), f.at(r, "variable") + (pct ? " [%]" : ""), f.at(r, "sizes"), pm(k * f.number(r, "a"), k * f.number(r, "se_a"), fm),
                       strf("%.2g", f.number(r, "chi2_dof")), pm(k * f.number(r + 1, "b"), k * f.number(r + 1, "se_b"), fm),
                       strf("%.2g", f.number(r + 1, "chi2_dof")),
                       pm(k * f.number(r, "change_last"), k * f.number(r, "ci95_change_last"), fm) + strf(" (at %.0f fibres)", f.number(r, "fibres_last")),
                       f.at(r, "converged"),
                       rejected(f, r) ? std::string("–")
                                      : strf("%.1f (at %.0f fibres)", (f.number(r, "mean_ref") - f.number(r, "a")) / f.number(r, "ci95_ref"), f.number(r, "fibres_ref"))});
  }
  return md.str();
}


std::string size_calibration_markdown(const Table& g, const std::map<double, std::string>& names, double target) {
  std::string out;
  const std::vector<double> Gs = distinct(g, "G_Pa");
  if (Gs.empty() || Gs.front() != 0) throw InputError(g.source + ": no NoAg (G = 0) rows to calibrate with");
  auto cell = [&](double d, double p, double G) -> long {
    for (size_t r = 0; r < g.rows.size(); ++r)
      if (g.number(r, "seed_density") == d && g.number(r, "prestretch") == p && g.number(r, "G_Pa") == G) return static_cast<long>(r);
    return -1;
  };
  for (double d : distinct(g, "seed_density")) {
    Markdown md;
    md.header = {"prestretch", "fibres", "NoAg Poisson's ratio"};
    for (size_t k = 1; k < Gs.size(); ++k) md.header.push_back(group_name(names, Gs[k]) + " matrix share [%]");
    std::vector<double> ps, nus, fib;
    std::vector<std::vector<double>> shares(Gs.size());
    for (double p : distinct(g, "prestretch")) {
      const long r0 = cell(d, p, 0);
      if (r0 < 0) continue;
      std::vector<std::string> row{strf("%g", p), strf("%.0f", g.number(r0, "mean_fibres")), pm(g.number(r0, "mean_poisson"), g.number(r0, "ci95_half_poisson"), "%.3f")};
      std::vector<double> here(Gs.size(), NAN);
      for (size_t k = 1; k < Gs.size(); ++k) {
        const long r = cell(d, p, Gs[k]);
        row.push_back(r < 0 ? "-" : pm(100 * g.number(r, "mean_nfm_share"), 100 * g.number(r, "ci95_half_nfm_share"), "%.1f"));
        if (r >= 0) here[k] = 100 * g.number(r, "mean_nfm_share");
      }
      md.rows.push_back(row);
      if (std::any_of(here.begin() + 1, here.end(), [](double x) { return std::isnan(x); })) continue;  // a group missing here
      ps.push_back(p), nus.push_back(g.number(r0, "mean_poisson")), fib.push_back(g.number(r0, "mean_fibres"));
      for (size_t k = 1; k < Gs.size(); ++k) shares[k].push_back(here[k]);
    }
    out += strf("*seed density %g*\n\n", d) + md.str() + "\n";
    long at = -1;  // the first interval [p_i, p_i+1] over which the NoAg ratio crosses the target
    for (size_t i = 0; i + 1 < ps.size(); ++i)
      if ((nus[i] - target) * (nus[i + 1] - target) <= 0 && nus[i] != nus[i + 1]) {
        at = static_cast<long>(i);
        break;
      }
    if (at < 0) {
      out += strf("The NoAg Poisson's ratio does not reach %g between prestretch %g and %g at this size.\n\n", target, ps.empty() ? NAN : ps.front(),
                  ps.empty() ? NAN : ps.back());
      continue;
    }
    const size_t i = static_cast<size_t>(at);
    const double s = (target - nus[i]) / (nus[i + 1] - nus[i]);
    const double p = ps[i] + s * (ps[i + 1] - ps[i]);
    out += strf("NoAg Poisson's ratio %g at prestretch %.3g (%.0f fibres)", target, p, fib[i] + s * (fib[i + 1] - fib[i]));
    for (size_t k = 1; k < Gs.size(); ++k)
      out += strf("; %s share %.1f %%", group_name(names, Gs[k]).c_str(), shares[k][i] + s * (shares[k][i + 1] - shares[k][i]));
    out += " (linear between the grid's prestretches).\n\n";
  }
  return out;
}

}  // namespace fibnet
