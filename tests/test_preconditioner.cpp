// The truncated- and regularised-CG steps' preconditioners (preconditioner.hpp): each kind is a
// symmetric positive definite M^-1 on a symmetric positive definite A (conjugate gradients need
// both), on a 3D Laplacian and on a network's H+ + mu S; and algebraic multigrid, on the problem
// it is made for (the Laplacian), solves in a number of iterations that does not grow with the
// grid, where Jacobi's grows with its side.
#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>
#include <iostream>
#include <random>

#include "fixtures.hpp"
#include "krylov.hpp"
#include "preconditioner.hpp"
#include "rve.hpp"
#include "units.hpp"

using namespace fibnet;

namespace {

// The 7-point Laplacian on an m^3 grid, Dirichlet boundary (its lower triangle).
SparseMatrix laplacian(int m) {
  const int n = m * m * m;
  auto at = [m](int i, int j, int k) { return (i * m + j) * m + k; };
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < m; ++k) {
        const int r = at(i, j, k);
        t.emplace_back(r, r, 6.0);
        if (i > 0) t.emplace_back(r, at(i - 1, j, k), -1.0);
        if (j > 0) t.emplace_back(r, at(i, j - 1, k), -1.0);
        if (k > 0) t.emplace_back(r, at(i, j, k - 1), -1.0);
      }
  SparseMatrix A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

// A matrix and the axis of each of its unknowns (Rve::unknown_axes; the Laplacian's: none).
struct Problem {
  SparseMatrix A;
  std::vector<int> axes;
};

// H+ + mu mean|diag| I of a NoAg network stretched to lambda_1 = 1.1 (the state the affine map
// gives: fibres in tension and in compression), as the truncated-CG step builds it.
Problem network_problem(int density = 60) {
  const Network net = fixtures::rve_network(1, density, 2.0);
  const Rve rve(net, FibreLaw{3.8}, MatrixLaw(0.0, 0.1));
  const Eigen::VectorXd q = rve.affine_state(1.1, 1, 1);
  SparseMatrix H, Hp;
  rve.evaluate(q, 1.1, nullptr, &H, &Hp);
  const double mean = Hp.diagonal().cwiseAbs().mean();
  SparseMatrix S(Hp.rows(), Hp.cols());
  S.setIdentity();
  return {Hp + 1e-6 * mean * S, rve.unknown_axes()};
}

const PreconditionerKind kKinds[] = {PreconditionerKind::kFactor, PreconditionerKind::kIncompleteCholesky, PreconditionerKind::kAmg,
                                     PreconditionerKind::kAmgScalar, PreconditionerKind::kJacobi};

Eigen::VectorXd apply(const SpdPreconditioner& M, const Eigen::VectorXd& r) {
  Eigen::VectorXd z;
  M.apply(r, z);
  return z;
}

}  // namespace

TEST(Preconditioner, EveryKindIsSymmetricAndPositive) {
  const SolverConstants c;
  // (the Laplacian's unknowns given the functions i % 3: neighbours differ in index by 1, 8 or 64,
  // so none shares a function and the systems set-up finds no strong coupling; its V-cycle must
  // still be symmetric and positive)
  std::vector<int> thirds(512);
  for (size_t i = 0; i < thirds.size(); ++i) thirds[i] = static_cast<int>(i % 3);
  for (const auto& [A, axes] : {Problem{laplacian(8), thirds}, network_problem()}) {
    std::mt19937 rng(3);
    std::normal_distribution<double> g;
    Eigen::VectorXd u(A.rows()), v(A.rows());
    for (Eigen::Index i = 0; i < A.rows(); ++i) u[i] = g(rng), v[i] = g(rng);
    for (PreconditionerKind kind : kKinds) {
      const char* name = kPreconditionerNames(kind);
      Factorisation f(FactorisationOptions{}, A);
      const auto M = make_preconditioner(kind, f, c);
      ASSERT_TRUE(M->build(A, axes)) << name;
      EXPECT_TRUE(M->current()) << name;
      const double uMv = u.dot(apply(*M, v)), vMu = v.dot(apply(*M, u));
      EXPECT_NEAR(uMv, vMu, 1e-9 * (std::abs(uMv) + u.norm() * apply(*M, v).norm())) << name << ", " << A.rows() << " unknowns";
      EXPECT_GT(u.dot(apply(*M, u)), 0) << name;
      EXPECT_GT(v.dot(apply(*M, v)), 0) << name;
    }
  }
}

// PCG to 1e-8 on the Laplacian at two grid sizes: with AMG the iterations stay few (5 here) as the
// side doubles and the answer is the direct solve's; with Jacobi they grow with the side (the
// condition number ~ side^2).
TEST(Preconditioner, MultigridSolvesTheLaplacianInIterationsThatDoNotGrowWithTheGrid) {
  const SolverConstants c;
  int amg_iterations[2], jacobi_iterations[2];
  for (int which : {0, 1}) {
    const SparseMatrix A = laplacian(which == 0 ? 12 : 24);
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(A.rows(), -1, 2);
    Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower> direct(A);
    const Eigen::VectorXd exact = direct.solve(b);
    Factorisation f(FactorisationOptions{}, A);
    for (PreconditionerKind kind : {PreconditionerKind::kAmgScalar, PreconditionerKind::kJacobi}) {
      const auto M = make_preconditioner(kind, f, c);
      ASSERT_TRUE(M->build(A, {}));
      Eigen::VectorXd x;
      const KrylovResult k = preconditioned_cg(A, b, [&M](const Eigen::VectorXd& r) { return apply(*M, r); }, 1e-8, 1000, x);
      ASSERT_TRUE(k.converged) << kPreconditionerNames(kind);
      EXPECT_LT((x - exact).norm(), 1e-6 * exact.norm()) << kPreconditionerNames(kind);
      (kind == PreconditionerKind::kAmgScalar ? amg_iterations : jacobi_iterations)[which] = k.iterations;
    }
  }
  std::cout << "conjugate gradients on the Laplacian at 12^3 and 24^3: multigrid " << amg_iterations[0] << " and " << amg_iterations[1]
            << " iterations, Jacobi " << jacobi_iterations[0] << " and " << jacobi_iterations[1] << "\n";
  EXPECT_LE(amg_iterations[0], 10);
  EXPECT_LE(amg_iterations[1], amg_iterations[0] + 3);
  EXPECT_GE(jacobi_iterations[1], 1.7 * jacobi_iterations[0]);
  EXPECT_GE(jacobi_iterations[0], 2 * amg_iterations[0]);
}

// On a network's H+ + mu S the unknowns are three displacements per node whose stiffnesses differ
// by axis (the prestretch aligns the fibres with axis 1): the systems AMG, which coarsens each
// axis apart (Rve::unknown_axes), takes fewer PCG iterations than the scalar AMG, which lets a
// node's three unknowns interpolate from one another. Both to the direct solve's answer; the
// counts printed.
TEST(Preconditioner, SystemsMultigridTakesFewerIterationsThanScalarOnANetwork) {
  const SolverConstants c;
  const Problem p = network_problem(400);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(p.A.rows(), -1, 2);
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower> direct(p.A);
  const Eigen::VectorXd exact = direct.solve(b);
  Factorisation f(FactorisationOptions{}, p.A);
  int iterations[2];
  for (PreconditionerKind kind : {PreconditionerKind::kAmg, PreconditionerKind::kAmgScalar}) {
    const auto M = make_preconditioner(kind, f, c);
    ASSERT_TRUE(M->build(p.A, p.axes));
    Eigen::VectorXd x;
    const KrylovResult k = preconditioned_cg(p.A, b, [&M](const Eigen::VectorXd& r) { return apply(*M, r); }, 1e-8, 20000, x);
    ASSERT_TRUE(k.converged) << kPreconditionerNames(kind);
    EXPECT_LT((x - exact).norm(), 1e-5 * exact.norm()) << kPreconditionerNames(kind);
    iterations[kind == PreconditionerKind::kAmg] = k.iterations;
  }
  std::cout << "conjugate gradients on a network's H+ + mu S (" << p.A.rows() << " unknowns): systems multigrid " << iterations[1]
            << " iterations, scalar " << iterations[0] << "\n";
  EXPECT_LT(2 * iterations[1], iterations[0]);
}

// A process that no launcher started is one rank to MPI: multigrid's hierarchy is its alone (on
// several ranks, mpirun's, it is shared: tests/pipeline/mpi.sh).
TEST(Preconditioner, MultigridInOneProcessIsOneRank) {
  for (auto kind : {PreconditionerKind::kAmg, PreconditionerKind::kAmgScalar}) EXPECT_EQ(load_preconditioner(kind), 1) << kPreconditionerNames(kind);
}
