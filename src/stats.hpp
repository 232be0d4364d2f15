// Statistics of the paper's Statistical Analysis (MODEL.md 7), with GSL's distributions.
//
//  - per group: mean, SD (n - 1), 95% CI = mean -+ t_{0.975, n-1} SD / sqrt(n);
//  - one-way ANOVA: F = [SS_between / (k - 1)] / [SS_within / (N - k)], p = Q_F(F; k-1, N-k);
//  - post hoc two-sample t-tests (pooled variance, n_a + n_b - 2 dof), Bonferroni: p x m;
//  - the paired alternative, since the same networks appear in every group: paired t-tests
//    (n - 1 dof) and the one-way repeated-measures ANOVA,
//    F = [SS_groups / (k - 1)] / [SS_error / ((k - 1)(n - 1))], SS_error = SS_within - SS_subjects.
#pragma once
#include <vector>

namespace fibnet {

struct Describe {
  int n = 0;
  double mean = 0, sd = 0, ci_half = 0;  // ci_half: half-width of the 95% CI (0 if n < 2)
};
Describe describe(const std::vector<double>& x);

struct FTest {
  double F = 0, df1 = 0, df2 = 0, p = 1;
};
FTest anova_oneway(const std::vector<std::vector<double>>& groups);
// groups[g][s]: subject s in group g; every group has the same subjects in the same order.
FTest anova_repeated(const std::vector<std::vector<double>>& groups);

struct TTest {
  double diff = 0, t = 0, df = 0, p = 1;  // diff = mean(a) - mean(b); two-sided p
};
TTest ttest_two_sample(const std::vector<double>& a, const std::vector<double>& b);
TTest ttest_paired(const std::vector<double>& a, const std::vector<double>& b);

double bonferroni(double p, int comparisons);
double correlation(const std::vector<double>& x, const std::vector<double>& y);  // Pearson r

}  // namespace fibnet
