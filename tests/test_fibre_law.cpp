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

// The compression control (doc/model.md 4): in compression c F, c u and c dF/dlambda, in tension
// Eq. 1 itself; c = 1 is Eq. 1 bit for bit; the energy's derivative is the force on both sides and
// across lambda = 1, and energy_difference across it is the difference of the energies.
TEST(FibreLawCompression, ScalesTheCompressedSideOnly) {
  for (double B : {0.0, 3.8, 30.0})
    for (double c : {0.0, 0.1, 0.5}) {
      const FibreLaw eq1{B}, law{B, c};
      for (double lam : {0.2, 0.7, 0.999, 1.0, 1.001, 1.3, 2.5}) {
        const double s = lam < 1 ? c : 1;
        EXPECT_EQ(law.force(lam), s * eq1.force(lam)) << B << " " << c << " " << lam;
        EXPECT_EQ(law.stiffness(lam), s * eq1.stiffness(lam));
        EXPECT_EQ(law.energy(lam), s * eq1.energy(lam));
      }
    }
  const FibreLaw paper{3.8}, one{3.8, 1.0};
  for (double a : {0.5, 0.99, 0.999999})
    for (double b : {0.9999995, 1.000001, 1.2}) EXPECT_EQ(one.energy_difference(a, b), paper.energy_difference(a, b));
}

TEST(FibreLawCompression, EnergyDerivativeIsForceOnBothSides) {
  for (double B : {0.0, 3.8, 30.0})
    for (double c : {0.0, 0.1, 0.5}) {
      const FibreLaw law{B, c};
      for (double lam = 0.3; lam <= 2.0; lam += 0.0137) {
        const double h = 1e-5 / (1 + B * lam * lam);
        if (std::abs(lam - 1) < 2 * h) continue;  // (the kink of the second derivative)
        const double fd = (law.energy(lam + h) - law.energy(lam - h)) / (2 * h);
        EXPECT_NEAR(fd, law.force(lam), 1e-8 * std::max(1.0, std::abs(law.force(lam))) + 1e-9) << B << " " << c << " " << lam;
        const double h2 = 1e-6;
        const double fk = (law.force(lam + h2) - law.force(lam - h2)) / (2 * h2);
        EXPECT_NEAR(fk, law.stiffness(lam), 1e-7 * std::max(1.0, law.stiffness(lam))) << B << " " << c << " " << lam;
      }
    }
}

TEST(FibreLawCompression, EnergyDifferenceAcrossRestIsTheDifferenceOfEnergies) {
  for (double c : {0.0, 0.1, 0.5}) {
    const FibreLaw law{3.8, c};
    for (double a : {0.9, 0.99, 0.9999})
      for (double b : {1.0001, 1.01, 1.1}) {
        const double exact = law.energy(b) - law.energy(a);
        EXPECT_NEAR(law.energy_difference(a, b), exact, 1e-15 + 1e-12 * std::abs(exact)) << c << " " << a << " " << b;
        EXPECT_NEAR(law.energy_difference(b, a), -exact, 1e-15 + 1e-12 * std::abs(exact));
      }
    // Short intervals on one side: the quadrature, c times Eq. 1's on the compressed side.
    EXPECT_NEAR(law.energy_difference(0.9, 0.9 + 1e-7), c * FibreLaw{3.8}.energy_difference(0.9, 0.9 + 1e-7), 1e-25);
  }
}
