// Statistics of the paper's Statistical Analysis (doc/model.md 7), with GSL's distributions.
//
//  - per group: mean, SD (n - 1), 95% CI = mean -+ t_{0.975, n-1} SD / sqrt(n);
//  - one-way ANOVA: F = [SS_between / (k - 1)] / [SS_within / (N - k)], p = Q_F(F; k-1, N-k);
//  - post hoc two-sample t-tests (pooled variance, n_a + n_b - 2 dof), Bonferroni: p x m;
//  - the paired alternative, since the same networks appear in every group: paired t-tests
//    (n - 1 dof) and the one-way repeated-measures ANOVA,
//    F = [SS_groups / (k - 1)] / [SS_error / ((k - 1)(n - 1))], SS_error = SS_within - SS_subjects.
//
// A statistic that the data cannot define is reported as undefined (defined = false, with the
// reason), never as a number: zero variance within groups makes F and t 0/0 or x/0 (the
// tests' assumptions fail, and p = 0 would claim certainty from degenerate data), and a
// constant column has no correlation. "Zero" is relative: a sum of squares below
// N (8 eps max|x|)^2 is rounding, not variation.
#pragma once
#include <string>
#include <vector>

namespace fibnet {

struct Describe {
  int n = 0;
  double mean = 0, sd = 0, ci_half = 0;  // ci_half: half-width of the 95% CI
  // One value has no spread: sd and the CI are undefined (n - 1 = 0 degrees of freedom), not 0.
  bool spread_defined() const { return n > 1; }
};
Describe describe(const std::vector<double>& x);

struct FTest {
  double F = 0, df1 = 0, df2 = 0, p = 1;
  bool defined = true;
  std::string why;  // if not defined
};
FTest anova_oneway(const std::vector<std::vector<double>>& groups);
// groups[g][s]: subject s in group g; every group has the same subjects in the same order.
FTest anova_repeated(const std::vector<std::vector<double>>& groups);

struct TTest {
  double diff = 0, t = 0, df = 0, p = 1;  // diff = mean(a) - mean(b); two-sided p
  bool defined = true;
  std::string why;  // if not defined (t and p then meaningless; diff is still the difference)
};
TTest ttest_two_sample(const std::vector<double>& a, const std::vector<double>& b);
TTest ttest_paired(const std::vector<double>& a, const std::vector<double>& b);

double bonferroni(double p, int comparisons);
double correlation(const std::vector<double>& x, const std::vector<double>& y);  // Pearson r

// Pearson's r with its two-sided p, from t = r sqrt((n - 2) / (1 - r^2)) on n - 2 dof.
struct Correlation {
  double r = 0, p = 1;
  bool defined = true;
  std::string why;
};
Correlation pearson(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace fibnet
