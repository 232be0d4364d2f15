#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <set>

#include "error.hpp"
#include "stats.hpp"

#include <gsl/gsl_fit.h>

namespace fibnet {


std::string Markdown::str() const {
  auto line = [](const std::vector<std::string>& cells) {
    std::string s = "|";
    for (const auto& c : cells) s += " " + c + " |";
    return s + "\n";
  };
  std::string s = line(header) + "|";
  for (size_t i = 0; i < header.size(); ++i) s += "---|";
  s += "\n";
  for (const auto& r : rows) s += line(r);
  return s;
}

// ---- values ------------------------------------------------------------------------------------
double Values::get(const std::string& name) const {
  auto it = v.find(name);
  if (it == v.end()) throw InputError(source + ": no value '" + name + "'");
  return it->second;
}

namespace {
Values parse_values(LineReader& in) {
  Values out;
  out.source = in.path();
  std::vector<std::string> t;
  while (in.next(t)) {
    if (t.size() < 2 || (t.size() > 2 && t[2][0] != '#')) in.fail("expected 'name value', optionally followed by a '#' comment");
    if (out.v.count(t[0])) in.fail("'" + t[0] + "' given twice");
    out.v[t[0]] = in.to_double(t[1], t[0].c_str());
  }
  return out;
}
}  // namespace

Values read_values(const std::string& path) {
  LineReader in(path);
  return parse_values(in);
}
Values parse_values(const std::string& name, const std::string& text) {
  LineReader in(name, text);
  return parse_values(in);
}

std::vector<Group> read_groups(const std::string& path) {
  LineReader in(path);
  std::vector<Group> out;
  std::vector<std::string> t;
  while (in.next(t)) {
    if (t.size() < 3) in.fail("expected 'name G_Pa nu_m ...'");
    out.push_back({t[0], in.to_double(t[1], "G_Pa"), in.to_double(t[2], "nu_m")});
  }
  return out;
}

// ---- statistics files ----------------------------------------------------------------------------
double group_stat(const Tables& stats, const std::string& variable, const std::string& group, const std::string& field) {
  const Table& d = stats.block("describe");
  for (size_t r = 0; r < d.rows.size(); ++r)
    if (d.at(r, "variable") == variable && d.at(r, "group") == group) return d.number(r, field);
  throw InputError(stats.source + ": no statistics of '" + variable + "' in group '" + group + "'");
}

std::vector<std::string> stat_groups(const Tables& stats) {
  const Table& d = stats.block("describe");
  std::vector<std::string> g;
  for (size_t r = 0; r < d.rows.size(); ++r)
    if (std::find(g.begin(), g.end(), d.at(r, "group")) == g.end()) g.push_back(d.at(r, "group"));
  return g;
}

std::string pm(double m, double h, const char* f) { return strf(f, m) + " ± " + strf(f, h); }

std::string describe_markdown(const Tables& stats, const std::vector<Described>& columns) {
  Markdown md;
  md.header = {"group", "n"};
  for (const auto& c : columns) md.header.push_back(c.header);
  for (const auto& g : stat_groups(stats)) {
    std::vector<std::string> row{g, strf("%.0f", group_stat(stats, columns.front().variable, g, "n"))};
    for (const auto& c : columns) {
      const std::string& v = c.variable;
      const char* f = v.size() > 3 && v.compare(v.size() - 3, 3, "_Pa") == 0 ? "%.1f" : "%.4f";
      row.push_back(pm(group_stat(stats, v, g, "mean"), group_stat(stats, v, g, "ci95_half"), f));
    }
    md.rows.push_back(row);
  }
  return md.str();
}

std::string groups_markdown(const Tables& stats) {
  return describe_markdown(stats, {{"poisson", "Poisson's ratio"}, {"sigma_col_11_Pa", "σ11 col [Pa]"}, {"sigma_nfm_11_Pa", "σ11 nfm [Pa]"},
                                   {"sigma_tot_11_Pa", "σ11 tot [Pa]"}, {"nfm_share", "NFM share"}, {"mean_fibre_stretch", "mean fibre stretch"},
                                   {"J", "J"}});
}

std::string pressure_markdown(const Tables& stats) {
  return describe_markdown(stats, {{"pressure_nfm_Pa", "matrix pressure p [Pa]"}, {"sigma_nfm_11_Pa", "σ11 nfm [Pa]"},
                                   {"sigma_nfm_22_Pa", "σ22 nfm [Pa]"}, {"sigma_nfm_33_Pa", "σ33 nfm [Pa]"},
                                   {"sigma_col_lateral_Pa", "network lateral σ col [Pa]"}, {"J", "J"}});
}

std::string tests_markdown(const Tables& stats) {
  Markdown md;
  md.header = {"test", "on", "statistic", "p (Bonferroni-corrected for the t-tests)"};
  const Table& a = stats.block("anova");
  for (size_t r = 0; r < a.rows.size(); ++r)
    md.rows.push_back({a.at(r, "test") == "oneway" ? "one-way ANOVA (paper)" : "repeated-measures ANOVA (paired)", a.at(r, "variable"),
                       "F(" + a.at(r, "df1") + ", " + a.at(r, "df2") + ") = " + (a.at(r, "F") == "-" ? "-" : strf("%.4g", a.number(r, "F"))),
                       a.at(r, "p") == "-" ? "-" : strf("%.3g", a.number(r, "p"))});
  const Table& t = stats.block("posthoc");
  for (size_t r = 0; r < t.rows.size(); ++r)
    md.rows.push_back({t.at(r, "test") == "two_sample" ? "two-sample t-test (paper)" : "paired t-test", t.at(r, "group_b") + " vs " + t.at(r, "group_a"),
                       "t(" + t.at(r, "df") + ") = " + (t.at(r, "t") == "-" ? "-" : strf("%.4g", t.number(r, "t"))) + strf(", diff = %.5f", t.number(r, "diff")),
                       t.at(r, "p_bonferroni") == "-" ? "-" : strf("%.3g", t.number(r, "p_bonferroni"))});
  return md.str();
}

std::string sweep_markdown(const Table& grid) {
  Markdown md;
  md.header = {"G [Pa]", "ν_m", "n", "σ11 nfm [Pa]", "σ11 col [Pa]", "σ11 tot [Pa]", "Poisson's ratio", "mean fibre stretch", "J"};
  for (size_t r = 0; r < grid.rows.size(); ++r) {
    std::vector<std::string> row{strf("%g", grid.number(r, "G_Pa")), strf("%g", grid.number(r, "nu_m")), grid.at(r, "n")};
    for (const char* v : {"sigma_nfm_11_Pa", "sigma_col_11_Pa", "sigma_tot_11_Pa", "poisson", "mean_fibre_stretch", "J"})
      row.push_back(strf("%.4g", grid.number(r, std::string("mean_") + v)) + " ± " + strf("%.2g", grid.number(r, std::string("sd_") + v)));
    md.rows.push_back(row);
  }
  return md.str();
}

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


std::string table_markdown(const Tables& t) {
  std::string s;
  for (const auto& b : t.blocks) {
    if (!s.empty()) s += "\n";
    if (!b.title.empty()) s += "*" + b.title + "*\n\n";
    Markdown md;
    md.header = b.columns;
    md.rows = b.rows;
    s += md.str();
  }
  return s;
}

std::string stability_markdown(const Table& c) {
  std::map<std::string, int> status;
  std::map<std::string, int> undetermined;  // by lambda_1 and G
  std::vector<size_t> others;
  int most_iterations = 0;
  double slowest = -1;
  size_t slow = 0;
  for (size_t r = 0; r < c.rows.size(); ++r) {
    const std::string& s = c.at(r, "status");
    ++status[s];
    if (s == "undetermined") ++undetermined["lambda_1 = " + c.at(r, "lambda1") + " and G = " + c.at(r, "G_Pa") + " Pa"];
    else if (s != "converged") others.push_back(r);
    else {
      most_iterations = std::max(most_iterations, static_cast<int>(c.number(r, "iterations")));
      if (c.number(r, "time_solve_s") > slowest) slowest = c.number(r, "time_solve_s"), slow = r;
    }
  }
  std::string out = std::to_string(c.rows.size()) + " cases: ";
  for (const auto& [k, n] : status) out += std::to_string(n) + " " + k + "; ";
  out += strf("most iterations %d; slowest %.3f s.\n\n", most_iterations, slowest);
  for (const auto& [k, n] : undetermined) out += strf("Undetermined: %d cases at %s (every network and B).\n\n", n, k.c_str());
  if (slowest >= 0) others.push_back(slow);
  Markdown md;
  md.header = {"network", "B", "λ1", "G [Pa]", "ν_m", "status", "iterations", "load steps", "halvings", "residual", "time [s]", "λ_min", "reason"};
  for (size_t r : others) {
    std::vector<std::string> row;
    for (const char* k : {"network", "B", "lambda1", "G_Pa", "nu_m", "status", "iterations", "load_steps", "halvings", "residual", "time_solve_s", "lambda_min"})
      row.push_back(c.at(r, k));
    row.push_back(decode_token(c.at(r, "reason")));
    md.rows.push_back(row);
  }
  return out + md.str();
}

// ---- key numbers -------------------------------------------------------------------------------
std::string key_numbers(const Tables& gs, const Table& grid, const Tables& ss) {
  std::string out;
  const Table& d = gs.block("describe");
  for (size_t r = 0; r < d.rows.size(); ++r) out += "group." + d.at(r, "group") + "." + d.at(r, "variable") + " " + d.at(r, "mean") + "\n";
  for (size_t r = 0; r < grid.rows.size(); ++r)
    for (const auto& c : grid.columns)
      if (c.rfind("mean_", 0) == 0)
        out += strf("sweep.G%g.nu%g.", grid.number(r, "G_Pa"), grid.number(r, "nu_m")) + c.substr(5) + " " + grid.at(r, c) + "\n";
  const Table& p = ss.block("pearson");
  out += "sweep.pearson_r " + p.at(0, "r") + "\n";
  return out;
}

// ---- accuracy ----------------------------------------------------------------------------------
namespace {
// "s1_d120_p2.5_G0_nu0.1_t1e-6" -> ("s1_d120_p2.5_G0_nu0.1", "1e-6"), or with the field's letter
// kept, "t1e-6".
std::pair<std::string, std::string> split_setting(const std::string& run, const std::string& where, bool letter) {
  const size_t u = run.rfind('_');
  if (u == std::string::npos || u + 2 > run.size()) throw InputError(where + ": run '" + run + "' has no setting field (\"..._t1e-6\")");
  return {run.substr(0, u), run.substr(u + (letter ? 1 : 2))};
}
double median(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  const size_t n = x.size();
  return n == 0 ? NAN : n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}
}  // namespace

namespace {
Table accuracy_rows(const Table& s, const std::string& reference, bool letter) {
  std::map<std::pair<std::string, std::string>, size_t> at;  // (base, setting) -> row
  std::vector<std::string> settings;
  for (size_t r = 0; r < s.rows.size(); ++r) {
    const auto [base, set] = split_setting(decode_token(s.at(r, "run")), s.source + ":" + std::to_string(s.row_line.empty() ? 0 : s.row_line[r]), letter);
    at[{base, set}] = r;
    if (std::find(settings.begin(), settings.end(), set) == settings.end()) settings.push_back(set);
  }
  Table t;
  t.columns = {"setting", "runs", "max_rel_err_sigma_tot11", "max_abs_err_poisson", "max_abs_err_mean_stretch", "median_iterations",
               "median_load_steps", "median_time_s", "total_time_s"};
  for (const auto& set : settings) {
    double es = 0, en = 0, ef = 0, total = 0;
    std::vector<double> it, ks, ts;
    for (const auto& [key, r] : at) {
      if (key.second != set) continue;
      auto ref = at.find({key.first, reference});
      if (ref == at.end()) continue;
      const size_t q = ref->second;
      const double s_ref = s.number(q, "sigma_tot_11_Pa");
      if (s_ref == 0) throw InputError(s.source + ": a reference run has sigma_tot_11_Pa = 0 (no relative error)");
      es = std::max(es, std::abs((s.number(r, "sigma_tot_11_Pa") - s_ref) / s_ref));
      en = std::max(en, std::abs(s.number(r, "poisson") - s.number(q, "poisson")));
      ef = std::max(ef, std::abs(s.number(r, "mean_fibre_stretch") - s.number(q, "mean_fibre_stretch")));
      it.push_back(s.number(r, "iterations"));
      ks.push_back(s.number(r, "load_steps"));
      ts.push_back(s.number(r, "time_solve_s"));
      total += ts.back();
    }
    if (it.empty()) throw InputError(s.source + ": no run at setting '" + set + "' has a reference run at '" + reference + "'");
    t.rows.push_back({set, std::to_string(it.size()), strf("%.3e", es), strf("%.3e", en), strf("%.3e", ef), strf("%g", median(it)),
                      strf("%g", median(ks)), strf("%.5f", median(ts)), strf("%.4f", total)});
  }
  return t;
}
}  // namespace

Table accuracy_table(const Table& s, const std::string& reference) { return accuracy_rows(s, reference, false); }

Table work_precision_table(const std::vector<Table>& reps, const std::string& reference) {
  if (reps.empty()) throw InputError("work-precision: no repetitions");
  std::vector<Table> acc;
  for (const auto& r : reps) acc.push_back(accuracy_rows(r, reference, true));
  Table t;
  t.columns = {"setting", "method", "tolerance", "runs", "repetitions", "max_rel_err_sigma_tot11", "max_abs_err_poisson", "median_iterations",
               "median_time_s", "min_time_s", "max_time_s"};
  const Table& a = acc.front();
  for (size_t r = 0; r < a.rows.size(); ++r) {
    const std::string& set = a.at(r, "setting");
    std::vector<double> times;
    for (const auto& b : acc) {
      long q = -1;
      for (size_t k = 0; k < b.rows.size(); ++k)
        if (b.at(k, "setting") == set) q = static_cast<long>(k);
      if (q < 0) throw InputError(b.source + ": repetition without setting '" + set + "'");
      for (const char* c : {"runs", "max_rel_err_sigma_tot11", "max_abs_err_poisson", "median_iterations"})
        if (b.at(q, c) != a.at(r, c))
          throw InputError("work-precision: setting '" + set + "' differs between repetitions in " + c + " (" + a.at(r, c) + ", " + b.at(q, c) + ")");
      times.push_back(b.number(q, "median_time_s"));
    }
    const char m = set.empty() ? '?' : set[0];
    if (m != 'c' && m != 'w') throw InputError("work-precision: setting '" + set + "' is not c<tolerance> (cold) or w<tolerance> (warm)");
    t.rows.push_back({set, m == 'c' ? "cold" : "warm", set.substr(1), a.at(r, "runs"), std::to_string(reps.size()), a.at(r, "max_rel_err_sigma_tot11"),
                      a.at(r, "max_abs_err_poisson"), a.at(r, "median_iterations"), strf("%.6f", median(times)),
                      strf("%.6f", *std::min_element(times.begin(), times.end())), strf("%.6f", *std::max_element(times.begin(), times.end()))});
  }
  return t;
}

// ---- stability cases ---------------------------------------------------------------------------
Table cases_table(const std::vector<std::string>& files) {
  Table t;
  t.columns = {"network", "B", "lambda1", "G_Pa", "nu_m", "status", "iterations", "load_steps", "halvings", "residual", "time_solve_s", "lambda_min",
               "poisson", "sigma_tot_11_Pa", "reason"};
  for (const auto& path : files) {
    LineReader in(path);
    std::string line;
    if (!in.raw(line) || line != "# fibnet case 1") in.fail("not a fibnet case file, format 1");
    std::map<std::string, std::string> v;
    while (in.raw(line)) {
      if (line.empty() || line[0] == '#') continue;
      const size_t sp = line.find(' ');
      if (sp == std::string::npos) in.fail("expected 'key value'");
      v[line.substr(0, sp)] = line.substr(sp + 1);
    }
    if (!v.count("status")) in.fail("no status");
    // The case's parameters are the fields of its name: s1_d120_p2.5_B3.8_L1.1_G0_nu0.1.case
    std::string stem = path.substr(path.find_last_of('/') + 1);
    stem = stem.substr(0, stem.rfind('.'));
    std::map<std::string, std::string> f;
    size_t a = 0;
    while (a <= stem.size()) {
      size_t b = stem.find('_', a);
      if (b == std::string::npos) b = stem.size();
      const std::string p = stem.substr(a, b - a);
      if (p.rfind("nu", 0) == 0) f["nu"] = p.substr(2);
      else if (!p.empty()) f[p.substr(0, 1)] = p.substr(1);
      a = b + 1;
    }
    auto get = [](const std::map<std::string, std::string>& m, const std::string& k) {
      auto it = m.find(k);
      return it == m.end() || it->second.empty() ? std::string("-") : it->second;
    };
    t.rows.push_back({"s" + get(f, "s"), get(f, "B"), get(f, "L"), get(f, "G"), get(f, "nu"), get(v, "status"), get(v, "iterations"),
                      get(v, "load_steps"), get(v, "halvings"), get(v, "residual"), get(v, "time_solve_s"), get(v, "lambda_min"),
                      get(v, "poisson"), get(v, "sigma_tot_11_Pa"), encode_token(decode_token(get(v, "reason")))});
  }
  return t;
}

// ---- the strain path's end against the one-step solve ---------------------------------------------

// ---- calibration (make calibrate) ----------------------------------------------------------------
std::string calibration_verdict(const Table& g, const Values& rec, const std::string& grid_name) {
  const double fmin = rec.get("calibration.fibres_min"), fmax = rec.get("calibration.fibres_max"), target = rec.get("calibration.poisson_target");
  // The cell of the fibre-count range whose mean Poisson's ratio (in a strain measure) is nearest the target.
  auto nearest = [&](const std::string& column) {
    long best = -1;
    for (size_t r = 0; r < g.rows.size(); ++r) {
      const double f = g.number(r, "mean_fibres");
      if (f < fmin || f > fmax) continue;
      if (best < 0 || std::abs(g.number(r, column) - target) < std::abs(g.number(best, column) - target)) best = static_cast<long>(r);
    }
    return best;
  };
  std::string out = "# fibnet calibration verdict (from " + grid_name + ")\n" +
                    strf("# rule: mean fibres in [%g, %g], mean NoAg Poisson's ratio (engineering strain) nearest %g\n", fmin, fmax, target);
  const long best = nearest("mean_poisson");
  if (best < 0) return out + "no cell of the grid has its mean fibre count in the range\n";
  const double d = g.number(best, "seed_density"), p = g.number(best, "prestretch");
  out += strf("chosen seed_density %g prestretch %g: %.0f fibres, NoAg Poisson ratio %.3f\n", d, p, g.number(best, "mean_fibres"), g.number(best, "mean_poisson"));
  const double rd = rec.get("seed_density"), rp = rec.get("prestretch");
  out += strf("recorded in %s: seed_density %g prestretch %g: %s\n", rec.source.c_str(), rd, rp, rd == d && rp == p ? "agrees" : "DIFFERS from the verdict");
  // The same rule in the other strain measures (the study's choice is engineering strain).
  // The same rule in the other strain measures (the study's choice is engineering strain); the
  // target is reached if the range's cells lie on both sides of it.
  for (const auto& [name, column] : {std::pair<const char*, const char*>{"logarithmic", "mean_poisson_log"}, {"Green", "mean_poisson_green"}}) {
    if (!g.has(column)) continue;
    const long b = nearest(column);
    bool above = false, below = false;
    for (size_t r = 0; r < g.rows.size(); ++r)
      if (g.number(r, "mean_fibres") >= fmin && g.number(r, "mean_fibres") <= fmax) (g.number(r, column) >= target ? above : below) = true;
    out += strf("in %s strain the rule would choose seed_density %g prestretch %g: %.0f fibres, NoAg Poisson ratio %.3f (%.3f at the recorded cell)%s\n",
                name, g.number(b, "seed_density"), g.number(b, "prestretch"), g.number(b, "mean_fibres"), g.number(b, column), g.number(best, column),
                above && below ? "" : strf("; the target %g is not reached in the grid", target).c_str());
  }
  return out;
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

Tables size_fit_tables(const Table& g, const std::map<double, std::string>& names) {
  Tables out;
  Table fits, curves;
  fits.name = "fits";
  fits.title = "y = a + b x over the sizes, x = n^(-1/3) (limit) or ln n (log), weighted by 1/SE^2";
  fits.columns = {"group", "G_Pa", "variable", "model", "sizes", "a", "se_a", "b", "se_b", "chi2_dof", "fibres_last", "mean_last", "change_last",
                  "ci95_change_last", "converged"};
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
                             std::abs(change) <= ci ? "yes" : "no"});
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

std::string size_fit_markdown(const Tables& t) {
  const Table& f = t.block("fits");
  Markdown md;
  md.header = {"group", "variable", "sizes", "limit a + b n^(-1/3): a", "χ²/dof", "log a + b ln n: b (per e-fold of n)", "χ²/dof",
               "change between the two largest sizes", "converged"};
  for (size_t r = 0; r + 1 < f.rows.size(); r += 2) {
    if (f.at(r, "model") != "limit" || f.at(r + 1, "model") != "log") throw InputError(f.source + ": the fits are not in limit, log pairs");
    const bool pct = f.at(r, "variable") == "nfm_share";
    const double k = pct ? 100 : 1;
    const char* fm = f.at(r, "variable") == "sigma_tot_11_Pa" ? "%.1f" : pct ? "%.2f" : "%.3f";
    md.rows.push_back({f.at(r, "group"), f.at(r, "variable") + (pct ? " [%]" : ""), f.at(r, "sizes"), pm(k * f.number(r, "a"), k * f.number(r, "se_a"), fm),
                       strf("%.2g", f.number(r, "chi2_dof")), pm(k * f.number(r + 1, "b"), k * f.number(r + 1, "se_b"), fm),
                       strf("%.2g", f.number(r + 1, "chi2_dof")),
                       pm(k * f.number(r, "change_last"), k * f.number(r, "ci95_change_last"), fm) + strf(" (at %.0f fibres)", f.number(r, "fibres_last")),
                       f.at(r, "converged")});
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

// ---- make bench ----------------------------------------------------------------------------------
namespace {
struct Timing {
  std::string group;
  int runs;
  double fibres, median, lo, hi, iterations, assembly, factorise, rest;
};
std::vector<Timing> timings(const Table& t) {
  std::vector<std::string> groups;
  for (size_t r = 0; r < t.rows.size(); ++r)
    if (std::find(groups.begin(), groups.end(), t.at(r, "label")) == groups.end()) groups.push_back(t.at(r, "label"));
  std::vector<Timing> out;
  for (const auto& g : groups) {
    std::vector<double> time, it;
    double fib = 0, asm_s = 0, fac_s = 0, total = 0;
    for (size_t r = 0; r < t.rows.size(); ++r) {
      if (t.at(r, "label") != g) continue;
      time.push_back(t.number(r, "time_solve_s"));
      it.push_back(t.number(r, "iterations"));
      fib += t.number(r, "fibres"), asm_s += t.number(r, "time_assembly_s"), fac_s += t.number(r, "time_factorisation_s");
      total += time.back();
    }
    const int n = static_cast<int>(time.size());
    if (!(total > 0)) throw InputError(t.source + ": group " + g + " has no solve time to share out");
    out.push_back({g, n, fib / n, median(time), *std::min_element(time.begin(), time.end()), *std::max_element(time.begin(), time.end()),
                   median(it), 100 * asm_s / total, 100 * fac_s / total, 100 * (total - asm_s - fac_s) / total});
  }
  return out;
}
}  // namespace

std::string timing_text(const Table& ours, const Table* baseline) {
  auto table = [](const std::vector<Timing>& v) {
    std::string s = "group  runs fibres median_ms    min_ms    max_ms  iters assembly factorise    rest\n";
    for (const auto& x : v)
      s += strf("%-5s %5d %6.0f %9.2f %9.2f %9.2f %6g %7.0f%% %7.0f%% %7.0f%%\n", x.group.c_str(), x.runs, x.fibres, 1e3 * x.median, 1e3 * x.lo,
                1e3 * x.hi, x.iterations, x.assembly, x.factorise, x.rest);
    return s;
  };
  const auto a = timings(ours);
  std::string out = table(a);
  if (baseline) {
    const auto b = timings(*baseline);
    out += "\n" + table(b) + "\n";
    for (const auto& x : a)
      for (const auto& y : b)
        if (x.group == y.group) out += strf("ratio baseline / ours, %s median: %.1f\n", x.group.c_str(), y.median / x.median);
  }
  return out;
}

std::string scaling_fits(const Table& t) {
  std::vector<std::string> groups;
  for (size_t r = 0; r < t.rows.size(); ++r)
    if (std::find(groups.begin(), groups.end(), t.at(r, "group")) == groups.end()) groups.push_back(t.at(r, "group"));
  std::string out;
  for (const auto& g : groups) {
    std::vector<double> x, y;
    for (size_t r = 0; r < t.rows.size(); ++r)
      if (t.at(r, "group") == g) x.push_back(std::log(t.number(r, "fibres"))), y.push_back(std::log(t.number(r, "time_s")));
    if (x.size() < 2) {
      out += "fitted exponent, " + g + ": - (fewer than two sizes)\n";
      continue;
    }
    double c0, c1, cov00, cov01, cov11, sumsq;
    gsl_fit_linear(x.data(), 1, y.data(), 1, x.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
    out += strf("fitted exponent, %s: time ~ fibres^%.2f\n", g.c_str(), c1);
  }
  return out;
}

// ---- make stability: the collapsed cases with weak matrices --------------------------------------
Table collapse_table(const Table& runs) {
  std::map<std::string, std::map<double, double>> lat;  // case -> G -> smaller lateral stretch
  std::vector<std::string> order;
  for (size_t r = 0; r < runs.rows.size(); ++r) {
    const std::string run = decode_token(runs.at(r, "run"));
    const size_t u = run.rfind("_G");
    if (u == std::string::npos) throw InputError(runs.source + ": run '" + run + "' is not named <case>_G<G>");
    const std::string name = run.substr(0, u);
    if (!lat.count(name)) order.push_back(name);
    lat[name][runs.number(r, "G_Pa")] = std::min(runs.number(r, "lambda2"), runs.number(r, "lambda3"));
  }
  Table t;
  std::vector<double> Gs;
  for (const auto& [G, l] : lat[order.empty() ? "" : order[0]]) Gs.push_back(G);
  std::sort(Gs.rbegin(), Gs.rend());
  t.columns = {"case"};
  for (double G : Gs) t.columns.push_back("lat_G" + strf("%g", G));
  t.columns.push_back("exponent");
  for (const auto& name : order) {
    const auto& m = lat[name];
    if (m.size() != Gs.size()) throw InputError(runs.source + ": case " + name + " lacks a G of the others");
    std::vector<std::string> row{name};
    for (double G : Gs) row.push_back(strf("%.4g", m.at(G)));
    // lambda_lat ~ G^k between the largest and the smallest G
    const double a = m.at(Gs.front()), b = m.at(Gs.back());
    row.push_back(Gs.size() > 1 && Gs.back() > 0 && a > 0 && b > 0 ? strf("%.3f", std::log(a / b) / std::log(Gs.front() / Gs.back())) : "-");
    t.rows.push_back(row);
  }
  return t;
}

// ---- masking -------------------------------------------------------------------------------------
std::string masked(const std::string& path) {
  LineReader in(path);
  std::string line, out;
  std::vector<bool> mask;  // the time_* columns of the current block
  bool table = false, expect_header = true;
  int blanks = 0;
  auto provenance = [](const std::string& l) {
    for (const char* p : {"# tool = ", "# build = ", "# param.output = ", "# input_sha256."})
      if (l.rfind(p, 0) == 0) return true;
    return false;
  };
  while (in.raw(line)) {
    if (in.line_number() == 1) table = line.rfind("# fibnet ", 0) == 0 && line.size() > 2 && line.compare(line.size() - 2, 2, " 2") == 0;
    if (line.rfind("# slurm_job = ", 0) == 0) continue;  // present only where Slurm ran the tool
    if (provenance(line) && line.find(" = ") != std::string::npos) { out += line.substr(0, line.find(" = ") + 3) + "*\n"; continue; }
    if (!table) {  // "key value" records: a solution, a case
      out += (line.rfind("time_", 0) == 0 ? line.substr(0, line.find(' ')) + " *" : line) + "\n";
      continue;
    }
    if (line.empty()) {
      if (++blanks == 2) expect_header = true;
      out += "\n";
      continue;
    }
    blanks = 0;
    if (line[0] == '#') { out += line + "\n"; continue; }
    std::vector<std::string> f;
    for (size_t a = 0;;) {
      const size_t b = line.find('\t', a);
      f.push_back(line.substr(a, b == std::string::npos ? std::string::npos : b - a));
      if (b == std::string::npos) break;
      a = b + 1;
    }
    if (expect_header) {
      mask.assign(f.size(), false);
      for (size_t i = 0; i < f.size(); ++i) mask[i] = f[i].rfind("time_", 0) == 0 || f[i].find("_time_") != std::string::npos;
      expect_header = false;
    } else {
      for (size_t i = 0; i < f.size() && i < mask.size(); ++i)
        if (mask[i]) f[i] = "*";
    }
    std::string s;
    for (const auto& x : f) s += (s.empty() ? "" : "\t") + x;
    out += s + "\n";
  }
  return out;
}

}  // namespace fibnet
