// The fibre law (Eq. 1, doc/model.md 4) against its definition and its limits.
#include <gtest/gtest.h>

#include <cmath>

#include "fibre_law.hpp"

using fibnet::FibreLaw;

namespace {

const double kBs[] = {0.0, 1e-6, 0.01, 1.0, 3.8, 10.0, 30.0};

TEST(FibreLaw, ForceIsEquationOne) {
  for (double B : {0.01, 1.0, 3.8, 30.0})
    for (double lam = 0.3; lam <= 3.0; lam += 0.05) {
      const double eps = 0.5 * (lam * lam - 1);
      const double expected = (std::exp(B * eps) - 1) / B;
      EXPECT_NEAR(FibreLaw{B}.force(lam), expected, 1e-12 * std::max(1.0, std::abs(expected))) << B << " " << lam;
    }
}

TEST(FibreLaw, CompressionTendsToItsBoundAsTheFibreVanishes) {  // -(1 - exp(-B / 2)) / B, eps -> -1/2
  EXPECT_NEAR(FibreLaw{3.8}.force(1e-9), -(1 - std::exp(-1.9)) / 3.8, 1e-15);
  EXPECT_LT(FibreLaw{3.8}.force(0.5), 0);
}

TEST(FibreLaw, EnergyDerivativeIsForce) {
  // dU/dl = F, i.e. du/dlambda = F: central differences over [0.3, 3].
  for (double B : kBs) {
    const FibreLaw law{B};
    for (double lam = 0.3; lam <= 3.0; lam += 0.01) {
      const double h = 1e-5 / (1 + B * lam * lam);  // F'' / F ~ (B lambda)^2
      const double fd = (law.energy(lam + h) - law.energy(lam - h)) / (2 * h);
      const double F = law.force(lam);
      EXPECT_NEAR(fd, F, 1e-8 * std::max(1.0, std::abs(F)) + 1e-9) << "B " << B << " lambda " << lam;
    }
  }
}

TEST(FibreLaw, StiffnessIsForceDerivative) {
  for (double B : kBs) {
    const FibreLaw law{B};
    for (double lam = 0.3; lam <= 3.0; lam += 0.05) {
      const double h = 1e-6;
      const double fd = (law.force(lam + h) - law.force(lam - h)) / (2 * h);
      EXPECT_NEAR(fd, law.stiffness(lam), 1e-7 * std::max(1.0, law.stiffness(lam)));
    }
  }
}

TEST(FibreLaw, EnergyIsZeroAtRestAndPositiveElsewhere) {
  for (double B : kBs) {
    const FibreLaw law{B};
    EXPECT_EQ(law.energy(1.0), 0.0);
    for (double lam : {1e-3, 0.3, 0.9, 0.999999, 1.000001, 1.1, 2.0, 3.0}) EXPECT_GT(law.energy(lam), 0.0) << B << " " << lam;
  }
}

TEST(FibreLaw, EnergyIsAccurateNearRest) {
  // Near lambda = 1, u = du^2/2 + (1/6 + B/4... ) du^3: compare with the leading term, where the
  // closed form alone would have lost every digit.
  const FibreLaw law{3.8};
  for (double du : {1e-8, 1e-6, 1e-4}) {
    EXPECT_NEAR(law.energy(1 + du) / (0.5 * du * du), 1.0, 10 * du);
    EXPECT_NEAR(law.energy(1 - du) / (0.5 * du * du), 1.0, 10 * du);
  }
}

TEST(FibreLaw, SeriesAndClosedFormAgreeWhereTheyMeet) {
  // The switch is at |a w| = 1/2, w = lambda^2 - 1: lambda = sqrt(1 +- 1 / B).
  for (double B : {1.0, 3.8, 10.0, 30.0}) {
    const FibreLaw law{B};
    for (double sign : {-1.0, 1.0}) {
      const double lam = std::sqrt(1 + sign * 2 * FibreLaw::kSwitch / B);
      for (double d : {-1e-3, 0.0, 1e-3}) {
        const double s = law.energy_series(lam + d), c = law.energy_closed(lam + d);
        EXPECT_NEAR(s, c, 1e-13 * std::abs(c)) << "B " << B << " lambda " << lam + d;
      }
    }
  }
}

TEST(FibreLaw, SeriesMatchesClosedFormAcrossItsRange) {
  // Inside the series' range but where the closed form still has most of its digits
  // (|a w| >= 0.05, cancellation at most a factor ~40).
  for (double B : {0.01, 0.1, 1.0, 3.8, 30.0}) {
    const FibreLaw law{B};
    for (double lam = 0.05; lam <= 8.0; lam += 0.01) {
      const double aw = std::abs(0.5 * B * (lam * lam - 1));
      if (aw < 0.05 || aw > FibreLaw::kSwitch) continue;
      EXPECT_NEAR(law.energy_series(lam), law.energy_closed(lam), 1e-12 * law.energy_closed(lam)) << B << " " << lam;
    }
  }
}

TEST(FibreLaw, LinearLimitAsBVanishes) {
  // B -> 0: F = eps, u = (lambda^3 / 3 - lambda + 2/3) / 2.
  for (double lam = 0.3; lam <= 3.0; lam += 0.1) {
    const double eps = 0.5 * (lam * lam - 1), u = 0.5 * (lam * lam * lam / 3 - lam + 2.0 / 3);
    EXPECT_NEAR(FibreLaw{0}.force(lam), eps, 1e-15);
    EXPECT_NEAR(FibreLaw{0}.energy(lam), u, 1e-14);
    EXPECT_NEAR(FibreLaw{1e-8}.force(lam), eps, 1e-7);
    EXPECT_NEAR(FibreLaw{1e-8}.energy(lam), u, 1e-7);
  }
}

}  // namespace
