// The RVE energy's gradient and Hessian against central finite differences, on a random
// clipped network and a random periodic one at a random perturbed state, for the paper's law
// and for hard cases.
#include <gsl/gsl_rng.h>
#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "fixtures.hpp"
#include "rve.hpp"

using namespace fibnet;

namespace {

struct Case {
  double B, G, nu, l1;
  bool periodic = false;
  double compression = 1;  // the fibres' compressive fraction (FibreLaw): 1, Eq. 1
};

// (gtest prints a parameter so, not as its bytes)
void PrintTo(const Case& c, std::ostream* os) {
  *os << "B " << c.B << ", G " << c.G << ", nu_m " << c.nu << ", lambda_1 " << c.l1 << (c.periodic ? ", periodic" : "")
      << (c.compression != 1 ? ", compression " + std::to_string(c.compression) : "");
}

class RveDerivatives : public ::testing::TestWithParam<Case> {};

Eigen::VectorXd perturbed_state(const Rve& rve, double l1, unsigned long seed, double amp) {
  gsl_rng* r = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r, seed);
  Eigen::VectorXd q = rve.affine_state(l1, 0.9, 0.95);
  for (int i = 0; i < q.size() - 2; ++i) q[i] += amp * (2 * gsl_rng_uniform(r) - 1);
  gsl_rng_free(r);
  return q;
}

TEST_P(RveDerivatives, GradientAndHessianMatchFiniteDifferences) {
  const Case c = GetParam();
  const Network net = c.periodic ? fixtures::periodic_network() : fixtures::rve_network();
  ASSERT_EQ(net.periodic, c.periodic);
  const Rve rve(net, FibreLaw{c.B, c.compression}, MatrixLaw(c.G, c.nu));
  // Perturb by a fraction of the shortest fibre, so that no fibre is inverted or overstretched.
  double lmin = 1;
  for (int f = 0; f < net.size(); ++f) lmin = std::min(lmin, net.rest_length(f));
  const Eigen::VectorXd q = perturbed_state(rve, c.l1, 11, 0.1 * lmin);
  Eigen::VectorXd g;
  SparseMatrix H;
  const double E = rve.evaluate(q, c.l1, &g, &H);
  ASSERT_TRUE(std::isfinite(E));
  const Eigen::MatrixXd Hfull = Eigen::MatrixXd(H).selfadjointView<Eigen::Lower>();
  const double h = 1e-4 * lmin / (1 + c.B);  // central differences: error ~ h^2 relative to the shortest fibre
  double gerr = 0, herr = 0, gscale = g.cwiseAbs().maxCoeff(), hscale = Hfull.cwiseAbs().maxCoeff();
  Eigen::VectorXd gp, gm;
  for (int i = 0; i < q.size(); ++i) {
    Eigen::VectorXd qp = q, qm = q;
    qp[i] += h, qm[i] -= h;
    const double fd = (rve.energy(qp, c.l1) - rve.energy(qm, c.l1)) / (2 * h);
    gerr = std::max(gerr, std::abs(fd - g[i]));
    rve.evaluate(qp, c.l1, &gp, nullptr);
    rve.evaluate(qm, c.l1, &gm, nullptr);
    herr = std::max(herr, ((gp - gm) / (2 * h) - Hfull.col(i)).cwiseAbs().maxCoeff());
  }
  // Allowed: truncation relative to the largest entry, plus the rounding of E (or g) over h.
  const double eps = std::numeric_limits<double>::epsilon();
  EXPECT_LT(gerr, 1e-6 * std::max(gscale, 1.0) + 100 * eps * std::abs(E) / h) << "gradient";
  EXPECT_LT(herr, 1e-6 * std::max(hscale, 1.0) + 100 * eps * g.cwiseAbs().sum() / h) << "Hessian";
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  const char* names[] = {"NoAg", "WithMatrix", "LinearFibresBetaZero", "StiffNearlyIncompressible", "Compression",
                         "PeriodicNoAg", "PeriodicWithMatrix", "PeriodicStiffNearlyIncompressible", "PeriodicCompression",
                         "CompressionControl", "PeriodicNoAgCompressionControl"};
  return names[info.index];
}

INSTANTIATE_TEST_SUITE_P(Laws, RveDerivatives,
                         ::testing::Values(Case{3.8, 0.0, 0.1, 1.1},   // NoAg
                                           Case{3.8, 0.05, 0.1, 1.1},  // with matrix
                                           Case{0.0, 0.02, 0.0, 1.1},  // linear fibres, beta = 0
                                           Case{30, 0.01, 0.49, 1.2},  // stiff, nearly incompressible
                                           Case{3.8, 0.01, 0.3, 0.9},   // compression
                                           Case{3.8, 0.0, 0.1, 1.1, true},
                                           Case{3.8, 0.05, 0.1, 1.1, true},
                                           Case{30, 0.01, 0.49, 1.2, true},
                                           Case{3.8, 0.01, 0.3, 0.9, true},
                                           Case{3.8, 0.01, 0.3, 0.9, false, 0.2},  // fibres that carry a fifth in compression
                                           Case{3.8, 0.0, 0.1, 1.1, true, 0.2}),
                         case_name);

// The Hessian's convex part H+ (rve.hpp): H less each compressed fibre's transverse (geometric)
// stiffness F / l (I - n n^T), mapped onto the unknowns. Checked against an assembly of that
// difference of the test's own from the fibres' states; H+ = H where no fibre is compressed; and
// H+ positive semi-definite on compressed networks (its smallest eigenvalue, dense, against the
// rounding of its largest), where H is not.
TEST_P(RveDerivatives, TheConvexPartIsTheHessianLessTheCompressedFibresGeometricStiffness) {
  const Case c = GetParam();
  const Network net = c.periodic ? fixtures::periodic_network() : fixtures::rve_network();
  const Rve rve(net, FibreLaw{c.B, c.compression}, MatrixLaw(c.G, c.nu));
  double lmin = 1;
  for (int f = 0; f < net.size(); ++f) lmin = std::min(lmin, net.rest_length(f));
  const Eigen::VectorXd q = perturbed_state(rve, c.l1, 11, 0.1 * lmin);
  Eigen::VectorXd g;
  SparseMatrix H, Hp;
  rve.evaluate(q, c.l1, &g, &H, &Hp);
  const Eigen::MatrixXd Hd = Eigen::MatrixXd(H).selfadjointView<Eigen::Lower>(), Hpd = Eigen::MatrixXd(Hp).selfadjointView<Eigen::Lower>();
  // The difference from the fibres: x is linear in q (x = P q + c), so P's columns are the
  // positions' change per unknown, from two states; each compressed fibre adds
  // (F / l) (P_b - P_a)^T (I - n n^T) (P_b - P_a).
  const int n = rve.dofs();
  const auto x0 = rve.positions(q, c.l1);
  const Eigen::Vector3d l0 = rve.stretches(q, c.l1);
  std::vector<std::vector<Eigen::Vector3d>> dx(n);  // d(fibre vector f)/dq_i
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd qi = q;
    qi[i] += 1;
    const auto xi = rve.positions(qi, c.l1);
    const Eigen::Vector3d li = rve.stretches(qi, c.l1);
    for (int f = 0; f < net.size(); ++f) dx[i].push_back(net.vector(f, xi, li) - net.vector(f, x0, l0));
  }
  Eigen::MatrixXd geometric = Eigen::MatrixXd::Zero(n, n);
  int compressed = 0;
  for (const auto& [f, s] : [&] {
         std::vector<std::pair<int, FibreState>> v;
         const auto st = rve.fibres(q, c.l1);
         for (int k = 0; k < net.size(); ++k) v.push_back({k, st[k]});
         return v;
       }()) {
    if (s.force >= 0) continue;
    ++compressed;
    const Eigen::Matrix3d T = (s.force / s.length) * (Eigen::Matrix3d::Identity() - s.direction * s.direction.transpose());
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) geometric(i, j) += dx[i][f].dot(T * dx[j][f]);
  }
  const double scale = Hd.cwiseAbs().maxCoeff();
  if (c.nu >= 0) {
    EXPECT_LT((Hd - Hpd - geometric).cwiseAbs().maxCoeff(), 1e-12 * scale) << compressed << " compressed fibres";
  }
  // PSD, and where fibres are compressed the Hessian itself is not always.
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ep(Hpd, Eigen::EigenvaluesOnly);
  EXPECT_GE(ep.eigenvalues().minCoeff(), -1e-12 * scale);
  if (compressed == 0) {
    EXPECT_EQ((Hd - Hpd).cwiseAbs().maxCoeff(), 0.0);
  }
}

// The reference state of a network with every fibre stretched (lambda_1 = 1.1 on a chain along
// axis 1): H+ is H.
TEST(Rve, TheConvexPartOfATensionNetworkIsItsHessian) {
  Network net;
  for (double x : {-0.5, -0.2, 0.1, 0.5}) net.X.emplace_back(x, 0.1, 0.2), net.face.push_back(x == -0.5 ? 1 : x == 0.5 ? 2 : 0);
  net.fibres = {{0, 1}, {1, 2}, {2, 3}};
  const Rve rve(net, FibreLaw{3.8}, MatrixLaw(0.5, 0.1));
  Eigen::VectorXd g;
  SparseMatrix H, Hp;
  rve.evaluate(rve.affine_state(1.1, 1, 1), 1.1, &g, &H, &Hp);
  EXPECT_EQ(Eigen::MatrixXd(H), Eigen::MatrixXd(Hp));
}

TEST(Rve, ZeroEnergyAndGradientAtRest) {
  for (const Network& net : {fixtures::rve_network(), fixtures::periodic_network()}) {
    const Rve rve(net, FibreLaw{3.8}, MatrixLaw(0.05, 0.1));
    Eigen::VectorXd g;
    const Eigen::VectorXd q = rve.affine_state(1, 1, 1);
    EXPECT_EQ(rve.evaluate(q, 1, &g, nullptr), 0.0);
    EXPECT_LT(g.cwiseAbs().maxCoeff(), 1e-15);
  }
}

// Rve::unknown_axes, the axis each unknown moves along (a systems multigrid's functions): moving
// unknown i alone moves node coordinates along axes[i] only (an interior node's one coordinate;
// a stretch, every pinned node's coordinate along its free axis), on clipped and periodic
// networks and for each loaded axis.
TEST(Rve, EachUnknownMovesTheNodesAlongItsAxis) {
  for (const Network& net : {fixtures::rve_network(), fixtures::periodic_network()})
    for (int axis = 0; axis < 3; ++axis) {
      const Rve rve(net, FibreLaw{3.8}, MatrixLaw(0.05, 0.1), axis);
      const std::vector<int>& axes = rve.unknown_axes();
      ASSERT_EQ(axes.size(), static_cast<size_t>(rve.dofs()));
      EXPECT_EQ(axes[axes.size() - 2], rve.free_axis(0));
      EXPECT_EQ(axes[axes.size() - 1], rve.free_axis(1));
      const Eigen::VectorXd q = rve.affine_state(1.1, 0.97, 0.98);
      const auto x0 = rve.positions(q, 1.1);
      for (int i = 0; i < rve.dofs(); ++i) {
        Eigen::VectorXd p = q;
        p[i] += 1e-3;
        const auto x = rve.positions(p, 1.1);
        int moved = 0;
        for (size_t n = 0; n < x.size(); ++n)
          for (int c = 0; c < 3; ++c)
            if (x[n][c] != x0[n][c]) {
              ++moved;
              EXPECT_EQ(c, axes[static_cast<size_t>(i)]) << "unknown " << i << ", node " << n << (net.periodic ? ", periodic" : ", clipped");
            }
        EXPECT_GT(moved, 0) << "unknown " << i;
      }
    }
}

}  // namespace
