// The neo-Hookean matrix (Eq. 3, doc/model.md 5): stress from energy, limits, and the exact
// uniaxial solution of the matrix-only RVE.
#include <gtest/gtest.h>

#include <cmath>

#include "error.hpp"
#include "matrix_law.hpp"
#include "newton.hpp"
#include "stress.hpp"

using namespace fibnet;

namespace {

TEST(MatrixLaw, CauchyStressFromEnergyIsEquationThree) {
  for (double nu : {0.0, 0.1, 0.3, 0.45, 0.49, -0.3}) {
    const MatrixLaw m(720, nu);
    const Eigen::Vector3d l(1.1, 0.93, 0.97);
    const double J = l.prod(), beta = nu / (1 - 2 * nu);
    for (int i = 0; i < 3; ++i) {
      // sigma_ii = (l_i / J) dPsi/dl_i, dPsi/dl_i by central differences
      Eigen::Vector3d lp = l, lm = l;
      lp[i] += 1e-6, lm[i] -= 1e-6;
      const double dpsi = (m.energy(lp) - m.energy(lm)) / 2e-6;
      const double eq3 = 720 * (l[i] * l[i] / J - std::pow(J, -2 * beta - 1));
      EXPECT_NEAR(l[i] / J * dpsi, eq3, 1e-6 * 720);
      EXPECT_NEAR(m.cauchy(l)[i], eq3, 1e-12 * 720);
      EXPECT_NEAR(m.gradient(l)[i], dpsi, 1e-6 * 720);
    }
  }
}

TEST(MatrixLaw, HessianMatchesGradientDifferences) {
  const MatrixLaw m(110, 0.3);
  const Eigen::Vector3d l(1.1, 0.9, 0.95);
  const Eigen::Matrix3d H = m.hessian(l);
  for (int j = 0; j < 3; ++j) {
    Eigen::Vector3d lp = l, lm = l;
    lp[j] += 1e-6, lm[j] -= 1e-6;
    const Eigen::Vector3d fd = (m.gradient(lp) - m.gradient(lm)) / 2e-6;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(H(i, j), fd[i], 1e-6 * 110);
  }
}

TEST(MatrixLaw, ZeroAtRest) {
  const MatrixLaw m(720, 0.1);
  EXPECT_EQ(m.energy(Eigen::Vector3d::Ones()), 0.0);
  EXPECT_EQ(m.cauchy(Eigen::Vector3d::Ones()).norm(), 0.0);
}

TEST(MatrixLaw, BetaToZeroLimitIsLogarithmic) {
  const Eigen::Vector3d l(1.1, 0.9, 0.95);
  const double J = l.prod();
  const double log_form = 0.5 * (l.squaredNorm() - 3) - std::log(J);
  EXPECT_NEAR(MatrixLaw(1, 0).energy(l), log_form, 1e-15);
  EXPECT_NEAR(MatrixLaw(1, 1e-9).energy(l), log_form, 1e-9);
  EXPECT_NEAR(MatrixLaw(1, 1e-9).cauchy(l)[0], MatrixLaw(1, 0).cauchy(l)[0], 1e-9);
}

TEST(MatrixLaw, NoMatrixIsZeroEvenWhereTheVolumetricTermOverflows) {
  // beta = 249.5: J^(-2 beta) overflows for J < 0.24; without a matrix that must not be 0 * inf.
  const MatrixLaw m(0, 0.499);
  const Eigen::Vector3d l(1.5, 0.4, 0.4);
  EXPECT_EQ(m.energy(l), 0.0);
  EXPECT_EQ(m.gradient(l).norm(), 0.0);
  EXPECT_EQ(m.hessian(l).norm(), 0.0);
  EXPECT_EQ(MatrixLaw(1, 0.499).energy(l), INFINITY);  // with one, the state is inadmissible
}

TEST(MatrixLaw, RejectsIncompressibleAndNegativeModulus) {
  EXPECT_THROW(MatrixLaw(1, 0.5), InputError);
  EXPECT_THROW(MatrixLaw(1, 0.7), InputError);
  EXPECT_THROW(MatrixLaw(-1, 0.1), InputError);
  EXPECT_EQ(MatrixLaw(1, 0.1).energy(Eigen::Vector3d(1, -1, 1)), INFINITY);
}

// The matrix alone: with free sides, lambda_2 = lambda_3 = lambda_1^(-nu_m) exactly. The RVE
// holds one fibre along the 1-axis between two boundary nodes at (-1/2, 0, 0) and (1/2, 0, 0):
// it carries sigma_11 but cannot touch the lateral faces, so the lateral balance is the
// matrix's alone. Checked through the whole solver.
TEST(MatrixOnlyRve, UniaxialStretchGivesPowerLaw) {
  Network net;
  net.X = {Eigen::Vector3d(-0.5, 0, 0), Eigen::Vector3d(0.5, 0, 0)};
  net.face = {1, 2};
  net.fibres = {{0, 1}};
  for (double nu : {0.0, 0.1, 0.3, 0.49, -0.5})
    for (double l1 : {1.1, 0.9, 1.5, 2.0}) {
      const Rve rve(net, FibreLaw{3.8}, MatrixLaw(0.7, nu));
      NewtonOptions opt;
      opt.tol = 1e-13;
      const NewtonResult r = solve(rve, l1, opt);
      ASSERT_TRUE(r.converged()) << r.reason;
      const Eigen::Vector3d l = rve.stretches(r.q, l1);
      EXPECT_NEAR(l[1], std::pow(l1, -nu), 1e-10) << "nu " << nu << " l1 " << l1;
      EXPECT_NEAR(l[2], std::pow(l1, -nu), 1e-10) << "nu " << nu << " l1 " << l1;
      EXPECT_TRUE(r.inertia.stable());
    }
}

}  // namespace

// Eq. 3 splits into a reaction (G / J)(B - I) and an isotropic pressure that resists the volume
// change, sigma = (G / J)(B - I) - p_vol I: zero at J = 1, positive when compressed (J < 1).
TEST(MatrixLaw, VolumetricPressureIsTheIsotropicPartOfEquationThree) {
  for (double nu : {0.0, 0.1, 0.3, 0.49}) {
    const MatrixLaw m(110, nu);
    for (const Eigen::Vector3d& l : {Eigen::Vector3d(1.1, 0.8, 0.85), Eigen::Vector3d(1.1, 0.97, 0.98), Eigen::Vector3d(0.9, 1.2, 1.1)}) {
      const double J = l.prod(), p = m.volumetric_pressure(l);
      const Eigen::Vector3d s = m.cauchy(l);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(s[i], 110 / J * (l[i] * l[i] - 1) - p, 1e-12 * std::max(110.0, std::abs(s[i])));
      if (nu > 0) {
        EXPECT_EQ(p > 0, J < 1) << "nu " << nu << " J " << J;
      }
    }
    EXPECT_NEAR(m.volumetric_pressure(Eigen::Vector3d(1.1, 1 / std::sqrt(1.1), 1 / std::sqrt(1.1))), 0, 1e-12);  // J = 1
  }
}
