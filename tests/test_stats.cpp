// Statistics (doc/model.md 7) against values worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <gsl/gsl_cdf.h>

#include "error.hpp"
#include "stats.hpp"

using namespace fibnet;

namespace {

TEST(Stats, DescribeGivesMeanSdAndStudentInterval) {
  const Describe d = describe({1, 2, 3, 4, 5});
  EXPECT_DOUBLE_EQ(d.mean, 3);
  EXPECT_NEAR(d.sd, std::sqrt(2.5), 1e-15);
  EXPECT_NEAR(d.ci_half, 2.7764451051977987 * std::sqrt(2.5) / std::sqrt(5.0), 1e-12);  // t_{0.975,4}
  EXPECT_TRUE(d.spread_defined());
  // One value: a mean, and no spread (n - 1 = 0 degrees of freedom), which fn-stats writes '-'.
  const Describe one = describe({4});
  EXPECT_EQ(one.mean, 4);
  EXPECT_FALSE(one.spread_defined());
}

TEST(Stats, OneWayAnova) {
  // Means 2, 5, 8; SS_between = 3 (9 + 0 + 9) = 54 on 2 dof, SS_within = 6 on 6 dof: F = 27.
  const FTest a = anova_oneway({{1, 2, 3}, {4, 5, 6}, {7, 8, 9}});
  EXPECT_NEAR(a.F, 27, 1e-12);
  EXPECT_EQ(a.df1, 2);
  EXPECT_EQ(a.df2, 6);
  EXPECT_NEAR(a.p, gsl_cdf_fdist_Q(27, 2, 6), 1e-15);
  EXPECT_NEAR(a.p, 0.001, 0.0005);
}

TEST(Stats, RepeatedMeasuresRemovesTheSubjects) {
  // Subjects differ by large offsets, groups by +1 each: the within-subject error is zero-ish.
  const std::vector<std::vector<double>> g = {{10, 20, 30}, {11.1, 21, 30.9}, {12, 22.1, 31.9}};
  const FTest oneway = anova_oneway(g), rm = anova_repeated(g);
  EXPECT_GT(oneway.p, 0.5);  // the offsets swamp the effect
  EXPECT_LT(rm.p, 1e-3);     // pairing finds it
  EXPECT_EQ(rm.df1, 2);
  EXPECT_EQ(rm.df2, 4);
}

TEST(Stats, TwoSampleAndPairedT) {
  const std::vector<double> a = {1, 2, 3, 4, 5}, b = {2, 4, 6, 8, 11};
  // Pooled: means 3 and 6.2, variances 2.5 and 12.2, pooled 7.35, se = sqrt(7.35 * 0.4).
  const TTest t = ttest_two_sample(b, a);
  EXPECT_NEAR(t.diff, 3.2, 1e-12);
  EXPECT_NEAR(t.t, 3.2 / std::sqrt(7.35 * 0.4), 1e-12);
  EXPECT_EQ(t.df, 8);
  EXPECT_NEAR(t.p, 2 * gsl_cdf_tdist_Q(t.t, 8), 1e-15);
  // Paired differences 1, 2, 3, 4, 6: mean 3.2, sd sqrt(3.7).
  const TTest p = ttest_paired(b, a);
  EXPECT_NEAR(p.t, 3.2 / (std::sqrt(3.7) / std::sqrt(5.0)), 1e-12);
  EXPECT_EQ(p.df, 4);
  EXPECT_DOUBLE_EQ(bonferroni(0.02, 3), 0.06);
  EXPECT_DOUBLE_EQ(bonferroni(0.5, 3), 1.0);
}

TEST(Stats, Correlation) {
  EXPECT_NEAR(correlation({1, 2, 3, 4}, {2, 4, 6, 8}), 1.0, 1e-15);
  EXPECT_NEAR(correlation({1, 2, 3, 4}, {8, 6, 4, 2}), -1.0, 1e-15);
}

// Degenerate data: the statistics are undefined, never p = 0 (or 1) by arithmetic accident.
TEST(Stats, ZeroVarianceIsUndefined) {
  // Constant within groups (x / 0) and everywhere (0 / 0); values whose mean is inexact (0.1).
  for (const auto& g : {std::vector<std::vector<double>>{{0.1, 0.1, 0.1}, {0.3, 0.3, 0.3}},
                        std::vector<std::vector<double>>{{0.1, 0.1, 0.1}, {0.1, 0.1, 0.1}}}) {
    const FTest a = anova_oneway(g);
    EXPECT_FALSE(a.defined);
    EXPECT_FALSE(a.why.empty());
    EXPECT_FALSE(anova_repeated(g).defined);
    EXPECT_FALSE(ttest_two_sample(g[0], g[1]).defined);
    EXPECT_FALSE(ttest_paired(g[0], g[1]).defined);
  }
  // Paired differences all equal (a shift): the paired test is undefined, the two-sample one is not.
  const std::vector<double> a = {1, 2, 4}, b = {2, 3, 5};
  EXPECT_FALSE(ttest_paired(b, a).defined);
  EXPECT_TRUE(ttest_two_sample(b, a).defined);
  EXPECT_FALSE(anova_repeated({a, b}).defined);
  // A constant column has no correlation; a varying one has.
  EXPECT_FALSE(pearson({1, 1, 1, 1}, {1, 2, 3, 4}).defined);
  const Correlation c = pearson({1, 2, 3, 4}, {1, 3, 2, 5});
  EXPECT_TRUE(c.defined);
  EXPECT_GT(c.p, 0);
  EXPECT_LT(c.p, 1);
}

}  // namespace

// A group of one value: the pooled t-test is defined (it adds to the difference, not to the
// variance; df = n_a + n_b - 2), and what has no degrees of freedom is undefined, not an error.
TEST(Stats, AGroupOfOneValue) {
  const TTest t = ttest_two_sample({1}, {2, 4});
  ASSERT_TRUE(t.defined) << t.why;
  EXPECT_DOUBLE_EQ(t.diff, -2);
  EXPECT_DOUBLE_EQ(t.df, 1);
  EXPECT_NEAR(t.t, -2 / std::sqrt(3.0), 1e-14);                          // pooled variance 2, sqrt(2 (1 + 1/2))
  EXPECT_NEAR(t.p, 1 - 2 / M_PI * std::atan(2 / std::sqrt(3.0)), 1e-12);  // t with 1 dof is Cauchy's
  EXPECT_FALSE(ttest_two_sample({1}, {2}).defined);
  EXPECT_FALSE(ttest_paired({1}, {2}).defined);
  EXPECT_FALSE(anova_oneway({{1}, {2}, {3}}).defined);
  EXPECT_TRUE(anova_oneway({{1}, {2, 3}}).defined);
  EXPECT_FALSE(anova_repeated({{1}, {2}}).defined);
  EXPECT_THROW(ttest_two_sample({}, {2, 3}), InputError);
}
