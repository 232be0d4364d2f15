#include "stats.hpp"

#include <map>
#include <mutex>

#include <algorithm>
#include <cmath>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_statistics_double.h>
#include <limits>
#include <numeric>

#include "error.hpp"

namespace fibnet {

namespace {
double two_sided_p(double t, double df) { return 2 * gsl_cdf_tdist_Q(std::abs(t), df); }

// Whether a sum of squares ss over n values no larger than scale in magnitude is rounding.
bool negligible(double ss, size_t n, double scale) {
  const double e = 8 * std::numeric_limits<double>::epsilon() * scale;
  return ss <= n * e * e;
}

double largest(const std::vector<std::vector<double>>& groups) {
  double m = 0;
  for (const auto& g : groups) for (double x : g) m = std::max(m, std::abs(x));
  return m;
}
}  // namespace

namespace {
// t_{0.975, dof}, each dof computed once (the networks' resampling asks for the same few
// thousands of times; GSL's inverse is a continued fraction).
double t_quantile(int dof) {
  static std::map<int, double> known;
  static std::mutex m;
  std::lock_guard<std::mutex> lock(m);
  const auto it = known.find(dof);
  if (it != known.end()) return it->second;
  return known[dof] = gsl_cdf_tdist_Qinv(0.025, dof);
}
}  // namespace

Describe describe(const std::vector<double>& x) {
  Describe d;
  d.n = static_cast<int>(x.size());
  if (d.n == 0) return d;
  d.mean = gsl_stats_mean(x.data(), 1, x.size());
  if (d.n > 1) {
    d.sd = gsl_stats_sd_m(x.data(), 1, x.size(), d.mean);
    d.ci_half = t_quantile(d.n - 1) * d.sd / std::sqrt(d.n);
  }
  return d;
}

FTest anova_oneway(const std::vector<std::vector<double>>& groups) {
  const int k = static_cast<int>(groups.size());
  int N = 0;
  double total = 0;
  for (const auto& g : groups) N += g.size(), total = std::accumulate(g.begin(), g.end(), total);
  if (k < 2) throw InputError("ANOVA needs at least 2 groups");
  FTest r;
  r.df1 = k - 1, r.df2 = N - k;
  if (N <= k) {
    r.defined = false, r.why = "no degrees of freedom within the groups (every group holds one value)";
    return r;
  }
  const double grand = total / N;
  double ssb = 0, ssw = 0;
  for (const auto& g : groups) {
    const double m = gsl_stats_mean(g.data(), 1, g.size());
    ssb += g.size() * (m - grand) * (m - grand);
    for (double x : g) ssw += (x - m) * (x - m);
  }
  if (negligible(ssw, N, largest(groups))) {
    r.defined = false, r.why = "zero variance within every group";
    return r;
  }
  r.F = (ssb / r.df1) / (ssw / r.df2);
  r.p = gsl_cdf_fdist_Q(r.F, r.df1, r.df2);
  return r;
}

FTest anova_repeated(const std::vector<std::vector<double>>& groups) {
  const int k = static_cast<int>(groups.size());
  if (k < 2) throw InputError("repeated-measures ANOVA needs at least 2 groups");
  const size_t n = groups[0].size();
  for (const auto& g : groups)
    if (g.size() != n) throw InputError("repeated-measures ANOVA needs the same subjects in every group");
  FTest r;
  r.df1 = k - 1, r.df2 = (k - 1) * (n - 1.0);
  if (n < 2) {
    r.defined = false, r.why = "one subject: no degrees of freedom for the error";
    return r;
  }
  double grand = 0;
  for (const auto& g : groups) for (double x : g) grand += x;
  grand /= k * n;
  double ss_groups = 0, ss_subjects = 0, ss_total = 0;
  for (const auto& g : groups) {
    const double m = gsl_stats_mean(g.data(), 1, n);
    ss_groups += n * (m - grand) * (m - grand);
    for (double x : g) ss_total += (x - grand) * (x - grand);
  }
  for (size_t s = 0; s < n; ++s) {
    double m = 0;
    for (const auto& g : groups) m += g[s];
    m /= k;
    ss_subjects += k * (m - grand) * (m - grand);
  }
  const double ss_error = std::max(ss_total - ss_groups - ss_subjects, 0.0);
  // ss_error is a difference of sums: its rounding is relative to ss_total.
  if (negligible(ss_error, k * n, largest(groups)) || ss_error <= 1e-13 * ss_total) {
    r.defined = false, r.why = "zero residual variance (group differences identical for every subject)";
    return r;
  }
  r.F = (ss_groups / r.df1) / (ss_error / r.df2);
  r.p = gsl_cdf_fdist_Q(r.F, r.df1, r.df2);
  return r;
}

TTest ttest_two_sample(const std::vector<double>& a, const std::vector<double>& b) {
  // The pooled-variance test: a group of one value adds to the difference, not to the variance;
  // it needs n_a + n_b - 2 >= 1 degrees of freedom.
  if (a.empty() || b.empty()) throw InputError("a t-test needs a value in each group");
  const Describe da = describe(a), db = describe(b);
  TTest r;
  r.diff = da.mean - db.mean;
  r.df = da.n + db.n - 2.0;
  if (r.df < 1) {
    r.defined = false, r.why = "one value in each group: no degrees of freedom";
    return r;
  }
  const double pooled = ((da.n - 1) * da.sd * da.sd + (db.n - 1) * db.sd * db.sd) / r.df;
  if (negligible(pooled * r.df, a.size() + b.size(), largest({a, b}))) {
    r.defined = false, r.why = "zero variance in both groups";
    return r;
  }
  r.t = r.diff / std::sqrt(pooled * (1.0 / da.n + 1.0 / db.n));
  r.p = two_sided_p(r.t, r.df);
  return r;
}

TTest ttest_paired(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size() || a.empty()) throw InputError("a paired t-test needs two equal samples");
  TTest r;
  if (a.size() < 2) {
    r.defined = false, r.why = "one pair: no degrees of freedom";
    return r;
  }
  std::vector<double> d(a.size());
  for (size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
  const Describe dd = describe(d);
  r.diff = dd.mean;
  r.df = dd.n - 1.0;
  if (negligible(dd.sd * dd.sd * r.df, d.size(), largest({a, b}))) {
    r.defined = false, r.why = "zero variance of the paired differences";
    return r;
  }
  r.t = dd.mean / (dd.sd / std::sqrt(dd.n));
  r.p = two_sided_p(r.t, r.df);
  return r;
}

double bonferroni(double p, int comparisons) { return std::min(1.0, p * comparisons); }

double correlation(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.size() < 2) throw InputError("correlation needs two equal samples of at least 2");
  return gsl_stats_correlation(x.data(), 1, y.data(), 1, x.size());
}

Correlation pearson(const std::vector<double>& x, const std::vector<double>& y) {
  Correlation c;
  const Describe dx = describe(x), dy = describe(y);
  if (negligible(dx.sd * dx.sd * (dx.n - 1), x.size(), largest({x})) ||
      negligible(dy.sd * dy.sd * (dy.n - 1), y.size(), largest({y}))) {
    c.defined = false, c.why = "a constant column has no correlation";
    return c;
  }
  c.r = correlation(x, y);
  const double n = static_cast<double>(x.size());
  if (n <= 2) {
    c.p = 1;  // two points always lie on a line: no evidence either way
    return c;
  }
  const double t = c.r * std::sqrt((n - 2) / std::max(1e-300, 1 - c.r * c.r));
  c.p = two_sided_p(t, n - 2);
  return c;
}

}  // namespace fibnet
