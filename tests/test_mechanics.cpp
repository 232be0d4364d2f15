// The solved RVE (doc/model.md 6) against the invariants of the mechanics: rest, free faces,
// symmetry of the network stress, and invariance under a rotation of the network.
#include <gtest/gtest.h>

#include "fixtures.hpp"
#include "network_io.hpp"
#include "newton.hpp"
#include "stress.hpp"

using namespace fibnet;

namespace {

// G in natural units: for the paper's networks (s ~ 20 um) 110 Pa ~ 1.8 and 720 Pa ~ 11.5.
const double kG[] = {0.0, 1.8, 11.5};

Network paper_like() { return fixtures::rve_network(3, 60, 2.0); }

TEST(Mechanics, ZeroStressAtRest) {
  const Rve rve(paper_like(), FibreLaw{3.8}, MatrixLaw(1.8, 0.1));
  const NewtonResult r = solve(rve, 1.0, NewtonOptions{});
  ASSERT_TRUE(r.converged()) << r.reason;
  const Measures m = measure(rve, r.q, 1.0);
  EXPECT_EQ(m.sigma_col.norm(), 0.0);
  EXPECT_EQ(m.sigma_tot.norm(), 0.0);
  EXPECT_EQ(m.lambda, Eigen::Vector3d::Ones());
  EXPECT_EQ(m.mean_stretch, 1.0);
}

class Equilibrium : public ::testing::TestWithParam<double> {};

TEST_P(Equilibrium, FreeFacesSymmetricStressAndStableMinimum) {
  const Network net = paper_like();
  const Rve rve(net, FibreLaw{3.8}, MatrixLaw(GetParam(), 0.1));
  NewtonOptions opt;
  const NewtonResult r = solve(rve, 1.1, opt);
  ASSERT_TRUE(r.converged()) << r.reason;
  EXPECT_LT(r.residual, opt.tol);
  EXPECT_TRUE(r.inertia.stable());
  EXPECT_GT(r.inertia.lambda_min, -r.inertia.shift);
  const Measures m = measure(rve, r.q, 1.1);
  EXPECT_LT(std::abs(m.sigma_tot(1, 1)), opt.tol);
  EXPECT_LT(std::abs(m.sigma_tot(2, 2)), opt.tol);
  EXPECT_LT((m.sigma_col - m.sigma_col.transpose()).cwiseAbs().maxCoeff(), 10 * opt.tol);
  EXPECT_GT(m.sigma_tot(0, 0), 0);
  // Eq. 2 at equilibrium equals the virial of the fibre tensions, (1/V) sum_f F l n n^T.
  Eigen::Matrix3d virial = Eigen::Matrix3d::Zero();
  for (const auto& f : rve.fibres(r.q, 1.1)) virial += f.force * f.length * f.direction * f.direction.transpose();
  virial /= m.J;
  EXPECT_LT((virial - m.sigma_col).cwiseAbs().maxCoeff(), 100 * opt.tol);
  // Poisson's ratio and volume fall as the matrix stiffens (checked across the parameters).
  EXPECT_GT(m.poisson, 0);
}

INSTANTIATE_TEST_SUITE_P(Groups, Equilibrium, ::testing::ValuesIn(kG),
                         [](const ::testing::TestParamInfo<double>& i) { return std::string(i.index == 0 ? "NoAg" : i.index == 1 ? "LoAg" : "HiAg"); });

TEST(Mechanics, MatrixReducesLateralContractionAndRaisesFibreStretch) {
  const Network net = paper_like();
  double last_nu = 1e9, last_stretch = 0;
  for (double G : kG) {
    const Rve rve(net, FibreLaw{3.8}, MatrixLaw(G, 0.1));
    const NewtonResult r = solve(rve, 1.1, NewtonOptions{});
    ASSERT_TRUE(r.converged()) << r.reason;
    const Measures m = measure(rve, r.q, 1.1);
    EXPECT_LT(m.poisson, last_nu);
    EXPECT_GT(m.mean_stretch, last_stretch);
    last_nu = m.poisson, last_stretch = m.mean_stretch;
  }
}

// Rotate the network by R: e2 -> e1, e1 -> -e2, e3 -> e3, i.e. X' = (X2, -X1, X3).
Network rotated(const Network& net) {
  Network out = net;
  for (int i = 0; i < net.nodes(); ++i) {
    out.X[i] = Eigen::Vector3d(net.X[i][1], -net.X[i][0], net.X[i][2]);
    const int f = net.face[i];
    if (f == 0 || face_axis(f) == 2) continue;
    const double side = face_coordinate(f);
    out.face[i] = face_axis(f) == 1 ? (side < 0 ? 1 : 2)   // +-y -> +-x
                                    : (side < 0 ? 4 : 3);  // -x -> +y, +x -> -y
  }
  return out;
}

TEST(Mechanics, RotatedNetworkStretchedAlongOneEqualsOriginalAlongTwo) {
  const Network net = paper_like(), rot = rotated(net);
  ASSERT_NO_THROW(validate_rve(rot));
  for (double G : {1.8, 0.0}) {
    const Rve a(net, FibreLaw{3.8}, MatrixLaw(G, 0.1), 1);  // original, loaded along 2
    const Rve b(rot, FibreLaw{3.8}, MatrixLaw(G, 0.1), 0);  // rotated, loaded along 1
    NewtonOptions opt;
    opt.tol = 1e-12;
    const NewtonResult ra = solve(a, 1.1, opt), rb = solve(b, 1.1, opt);
    ASSERT_TRUE(ra.converged() && rb.converged()) << ra.reason << rb.reason;
    const Measures ma = measure(a, ra.q, 1.1), mb = measure(b, rb.q, 1.1);
    // Floppy (G = 0) minima are degenerate in node positions but not in stretch and stress.
    const double tol = G > 0 ? 1e-9 : 1e-6;
    EXPECT_NEAR(mb.lambda[0], ma.lambda[1], 1e-15);
    EXPECT_NEAR(mb.lambda[1], ma.lambda[0], tol);
    EXPECT_NEAR(mb.lambda[2], ma.lambda[2], tol);
    EXPECT_NEAR(mb.poisson, ma.poisson, 10 * tol);
    EXPECT_NEAR(mb.sigma_tot(0, 0), ma.sigma_tot(1, 1), tol * std::abs(ma.sigma_tot(1, 1)));
    EXPECT_NEAR(mb.mean_stretch, ma.mean_stretch, tol);
  }
}

}  // namespace
