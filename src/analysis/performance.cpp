#include "performance.hpp"

#include <algorithm>
#include <cmath>
#include <gsl/gsl_fit.h>
#include "markdown.hpp"
#include "run_key.hpp"

#include "error.hpp"

namespace fibnet {


// ---- accuracy ----------------------------------------------------------------------------------
namespace {
// A run's base and setting. make accuracy's runs are named by their keys (run_key.hpp), the
// setting the last field: "s1_d120_p2.5_G0_nu0.1_t1e-6" -> ("s1_d120_p2.5_G0_nu0.1", "1e-6").
// The bench's work-precision solves are its own files, named <run>_<method letter><tolerance>
// (c cold, w warm): the setting is the last '_' field whole, "c1e-6".
std::pair<std::string, std::string> split_setting(const std::string& run, const std::string& where, bool bench) {
  if (!bench) {
    const RunKey key = run_key(where, run);
    const auto& last = key.fields().back();
    if (key.fields().size() < 2) throw InputError(where + ": run '" + run + "' has no setting field (\"..._t1e-6\")");
    return {key.without(last.field->key), last.value};
  }
  const size_t u = run.rfind('_');
  if (u == std::string::npos || u + 2 > run.size()) throw InputError(where + ": run '" + run + "' has no setting field (\"..._c1e-6\")");
  return {run.substr(0, u), run.substr(u + 1)};
}
double median(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  const size_t n = x.size();
  return n == 0 ? NAN : n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}
}  // namespace


namespace {
Table accuracy_rows(const Table& s, const std::string& reference, bool bench) {
  std::map<std::pair<std::string, std::string>, size_t> at;  // (base, setting) -> row
  std::vector<std::string> settings;
  for (size_t r = 0; r < s.rows.size(); ++r) {
    const auto [base, set] = split_setting(decode_token(s.at(r, "run")), s.source + ":" + std::to_string(s.row_line.empty() ? 0 : s.row_line[r]), bench);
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

}  // namespace fibnet
