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

// The kinematics against the affine motion (stress.hpp): at the affine state they coincide with
// the network's and the non-affinity is 0; at equilibrium they differ, the orientation turns
// towards the load, and each measure follows its definition computed here independently.
TEST(Mechanics, AffineKinematicsAndReorientation) {
  const Network net = paper_like();
  const Rve rve(net, FibreLaw{3.8}, MatrixLaw(1.8, 0.1));
  const Measures a = measure(rve, rve.affine_state(1.1, 0.97, 0.95), 1.1);
  EXPECT_NEAR(a.non_affinity, 0.0, 1e-15);
  EXPECT_NEAR(a.affine_stretch, a.mean_stretch, 1e-14);
  EXPECT_EQ(a.affine_compression, a.compression);
  EXPECT_EQ(a.affine_unstretched, a.unstretched);
  EXPECT_LT((a.omega_affine - a.omega_deformed).cwiseAbs().maxCoeff(), 1e-15);
  // At rest the deformed orientation is the reference one, a trace-1 tensor.
  const Measures rest = measure(rve, rve.affine_state(1, 1, 1), 1);
  EXPECT_LT((rest.omega_deformed - rest.omega_reference).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_NEAR(rest.omega_reference.trace(), 1, 1e-14);
  EXPECT_NEAR(rest.weighted_stretch, 1.0, 1e-15);
  EXPECT_EQ(rest.unstretched, 1.0);  // at rest every fibre is grey, none blue
  EXPECT_EQ(rest.compression, 0.0);

  const NewtonResult r = solve(rve, 1.1, NewtonOptions{});
  ASSERT_TRUE(r.converged()) << r.reason;
  const Measures m = measure(rve, r.q, 1.1);
  const auto x = rve.positions(r.q, 1.1);
  double weighted = 0, affine = 0, L = 0, off = 0;
  int interior = 0, squeezed = 0;
  Eigen::Matrix3d turned = Eigen::Matrix3d::Zero(), affine_turned = Eigen::Matrix3d::Zero();
  for (int f = 0; f < net.size(); ++f) {
    const Eigen::Vector3d D = net.X[net.fibres[f].b] - net.X[net.fibres[f].a];
    const Eigen::Vector3d d = x[net.fibres[f].b] - x[net.fibres[f].a];
    const Eigen::Vector3d FD(m.lambda[0] * D[0], m.lambda[1] * D[1], m.lambda[2] * D[2]);
    const double s = FD.norm() / D.norm();
    weighted += d.norm(), L += D.norm(), affine += s, squeezed += s < 1;
    turned += D.norm() * d.normalized() * d.normalized().transpose();  // directions after, weights before
    affine_turned += D.norm() * FD.normalized() * FD.normalized().transpose();
  }
  EXPECT_LT((m.omega_deformed - turned / L).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((m.omega_affine - affine_turned / L).cwiseAbs().maxCoeff(), 1e-14);
  for (int i = 0; i < net.nodes(); ++i)
    if (!net.boundary(i)) off += (x[i] - Eigen::Vector3d(m.lambda[0] * net.X[i][0], m.lambda[1] * net.X[i][1], m.lambda[2] * net.X[i][2])).norm(), ++interior;
  EXPECT_NEAR(m.weighted_stretch, weighted / L, 1e-14);
  EXPECT_NEAR(m.affine_stretch, affine / net.size(), 1e-14);
  EXPECT_NEAR(m.affine_compression, static_cast<double>(squeezed) / net.size(), 1e-15);
  EXPECT_NEAR(m.non_affinity, off / interior / (L / net.size()), 1e-14);
  EXPECT_GT(m.non_affinity, 0);
  EXPECT_GT(m.omega_deformed(0, 0), m.omega_reference(0, 0));  // the fibres turn towards the load
  EXPECT_NEAR(m.omega_deformed.trace(), 1, 1e-14);
  EXPECT_LT((m.omega_deformed - m.omega_deformed.transpose()).cwiseAbs().maxCoeff(), 1e-15);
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
    EXPECT_NEAR(mb.affine_stretch, ma.affine_stretch, tol);
    EXPECT_NEAR(mb.omega_deformed(0, 0), ma.omega_deformed(1, 1), tol);
    if (G > 0) {  // (floppy minima differ in node positions)
      EXPECT_NEAR(mb.non_affinity, ma.non_affinity, tol);
    }
  }
}

}  // namespace
