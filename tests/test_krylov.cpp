// The kept factor (krylov.hpp, newton.hpp FactorReuse): conjugate gradients preconditioned by an
// earlier factor solve what a fresh factorisation solves, stop at a direction of non-positive
// curvature, and a solve whose steps use them ends at the same equilibrium as one that
// factorises every step, within what each answer's certificate says it is determined to.
#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>
#include <random>

#include "fixtures.hpp"
#include "krylov.hpp"
#include "newton.hpp"
#include "units.hpp"

using namespace fibnet;

namespace {

// A random sparse symmetric matrix (its lower triangle) with the given diagonal shift.
SparseMatrix random_symmetric(int n, double shift, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, shift + std::abs(u(rng)));
    for (int k = 0; k < 3; ++k)
      if (const int j = static_cast<int>(std::uniform_int_distribution<int>(0, n - 1)(rng)); j < i) t.emplace_back(i, j, 0.3 * u(rng));
  }
  SparseMatrix A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

using Ldlt = Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower>;

}  // namespace

TEST(PreconditionedCg, WithTheExactFactorItConvergesInOneIteration) {
  const SparseMatrix A = random_symmetric(200, 3, 1);
  const Ldlt f(A);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(200, -1, 2);
  Eigen::VectorXd x;
  const KrylovResult k = preconditioned_cg(A, b, [&](const Eigen::VectorXd& r) { return Eigen::VectorXd(f.solve(r)); }, 1e-12, 5, x);
  EXPECT_TRUE(k.converged);
  EXPECT_EQ(k.iterations, 1);
  EXPECT_LT((A.selfadjointView<Eigen::Lower>() * x - b).norm(), 1e-12 * b.norm());
}

TEST(PreconditionedCg, WithANearbyFactorItSolvesToTheToleranceAsked) {
  const SparseMatrix A = random_symmetric(300, 3, 2);
  SparseMatrix M = A;  // the "earlier" matrix: another shift
  for (int i = 0; i < 300; ++i) M.coeffRef(i, i) *= 1.3;
  const Ldlt f(M), exact(A);
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(300);
  Eigen::VectorXd x;
  const KrylovResult k = preconditioned_cg(A, b, [&](const Eigen::VectorXd& r) { return Eigen::VectorXd(f.solve(r)); }, 1e-10, 50, x);
  ASSERT_TRUE(k.converged);
  EXPECT_GT(k.iterations, 1);
  const Eigen::VectorXd x0 = exact.solve(b);
  EXPECT_LT((x - x0).norm(), 1e-8 * x0.norm());
  // ... and stops, not converged, when given fewer iterations than it needs.
  const KrylovResult short_run = preconditioned_cg(A, b, [&](const Eigen::VectorXd& r) { return Eigen::VectorXd(f.solve(r)); }, 1e-14, 1, x);
  EXPECT_FALSE(short_run.converged);
  EXPECT_FALSE(short_run.negative_curvature);
}

TEST(PreconditionedCg, AnIndefiniteMatrixShowsItsNegativeCurvature) {
  // diag(1, 1, -1) preconditioned by the identity: b along the negative direction.
  SparseMatrix A(3, 3);
  A.insert(0, 0) = 1;
  A.insert(1, 1) = 1;
  A.insert(2, 2) = -1;
  Eigen::VectorXd x;
  const KrylovResult k = preconditioned_cg(A, Eigen::Vector3d(0.1, 0, 1), [](const Eigen::VectorXd& r) { return r; }, 1e-12, 10, x);
  EXPECT_TRUE(k.negative_curvature);
  EXPECT_FALSE(k.converged);
}

// Two converged answers, each within its certificate's correction u of the equilibrium (to
// first order), are within u_a + u_b of each other; the energies agree to rounding.
void expect_same_equilibrium(const Rve& rve, const NewtonResult& a, const NewtonResult& b, const std::string& what) {
  ASSERT_TRUE(a.converged()) << what << ": " << a.reason;
  ASSERT_TRUE(b.converged()) << what << ": " << b.reason;
  const Eigen::Vector3d la = rve.stretches(a.q, a.lambda1), lb = rve.stretches(b.q, b.lambda1);
  const double u = a.inertia.correction + b.inertia.correction + 1e-14;
  EXPECT_LE(std::abs(la[1] - lb[1]), u) << what;
  EXPECT_LE(std::abs(la[2] - lb[2]), u) << what;
  EXPECT_NEAR(a.energy, b.energy, 1e-12 * std::abs(a.energy)) << what;
}

TEST(FactorReuse, TheGroupNetworksReachTheEquilibriumOfAFactorisationPerStep) {
  // The paper's five networks (120 seeds, prestretch 2.5) and its matrix groups (LoAg, HiAg: G =
  // 110 and 720 Pa, in the units of each network as fn-solve makes them). (Weaker matrices may
  // leave a network more than one minimum, and then another path may end in another: make minima.)
  int reused = 0, fell_back = 0;
  const Physical phys;
  for (unsigned long seed = 1; seed <= 5; ++seed) {
    const Network net = fixtures::rve_network(seed, 120, 2.5);
    for (const double G_Pa : {110.0, 720.0}) {
      const double G = G_Pa / phys.stress_unit(phys.side(net.total_length()));
      const Rve rve(net, FibreLaw{3.8}, MatrixLaw(G, 0.1));
      NewtonOptions fresh, kept, short_cg;
      fresh.reuse = FactorReuse::kOff;
      kept.reuse = FactorReuse::kOn;  // (with the LDL^T: the backend does not matter to the method)
      short_cg = kept;
      short_cg.c.reuse_iterations = 1;  // most tries fall back to a factorisation
      const NewtonResult a = solve(rve, 1.1, fresh), b = solve(rve, 1.1, kept), c = solve(rve, 1.1, short_cg);
      const std::string what = "seed " + std::to_string(seed) + ", G " + std::to_string(G_Pa) + " Pa";
      EXPECT_FALSE(a.reuse);
      EXPECT_TRUE(b.reuse);
      EXPECT_EQ(a.reused_steps, 0);
      // (where the shift falls tenfold a step, each step is factorised: the shift rule)
      EXPECT_LE(b.factorisations, a.factorisations) << what;
      reused += b.reused_steps;
      fell_back += c.cg_iterations - c.reused_steps;  // tries that fell back: one CG iteration each
      expect_same_equilibrium(rve, a, b, what);
      expect_same_equilibrium(rve, a, c, what + ", one CG iteration");
    }
  }
  EXPECT_GT(reused, 10);
  EXPECT_GT(fell_back, 10);
}

TEST(FactorReuse, AutoReusesOnlyWithCholmodAndAMatrix) {
  const Network net = fixtures::rve_network(1, 120, 2.5);
  for (const double G : {0.0, 0.3}) {
    const Rve rve(net, FibreLaw{3.8}, MatrixLaw(G, 0.1));
    NewtonOptions ldlt, cholmod;
    cholmod.factorisation.backend = Backend::kCholmod;
    const NewtonResult l = solve(rve, 1.1, ldlt), c = solve(rve, 1.1, cholmod);
    EXPECT_FALSE(l.reuse);
    EXPECT_EQ(l.reused_steps, 0);
    EXPECT_EQ(c.reuse, G > 0) << "G* " << G;
    EXPECT_EQ(c.reused_steps > 0, G > 0) << "G* " << G;
  }
}
