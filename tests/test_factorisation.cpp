// The factorisation of the Newton matrix (factorisation.hpp): the two backends (Eigen's LDL^T for
// small systems, CHOLMOD's supernodal LL^T for large ones) solve the same systems; the pivots'
// signs count the negative eigenvalues (Sylvester's law of inertia), whichever backend found the
// matrix indefinite, and the direction of negative curvature has negative curvature.
#include <gtest/gtest.h>

#include <chrono>
#include <sys/wait.h>
#include <unistd.h>

#include "cores.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <stdexcept>

#include "factorisation.hpp"
#include "fixtures.hpp"

using namespace fibnet;

namespace {

// The Hessian of a clipped RVE under stretch (G > 0), and its pattern.
struct Problem {
  Network net = fixtures::rve_network(11, 20, 1.5);
  Rve rve{net, FibreLaw{3.8}, MatrixLaw(0.01, 0.1), 0};
  SparseMatrix H;
  Problem() {
    H = rve.pattern();
    Eigen::VectorXd q = rve.affine_state(1.08, 0.97, 0.98), g;
    rve.evaluate(q, 1.08, &g, &H);
  }
  // H + shift * mean|H_ii| on the diagonal.
  SparseMatrix shifted(double shift) const {
    SparseMatrix A = H;
    double mean = 0;
    for (int k : rve.diagonal_slots()) mean += std::abs(A.valuePtr()[k]);
    mean /= rve.diagonal_slots().size();
    for (int k : rve.diagonal_slots()) A.valuePtr()[k] += shift * mean;
    return A;
  }
};

TEST(Factorisation, CholmodSolvesTheSameSystems) {
  const Problem p;
  const SparseMatrix A = p.shifted(0.3);  // positive definite (the compressed fibres' negative stiffness shifted away)
  Factorisation small({Backend::kEigenLdlt}, p.rve.pattern()), large({Backend::kCholmod}, p.rve.pattern());
  ASSERT_TRUE(small.factorise(A));
  ASSERT_TRUE(large.factorise(A));
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(A.rows());
  const Eigen::VectorXd x = small.solve(b), y = large.solve(b);
  EXPECT_LT((x - y).norm(), 1e-9 * x.norm());
  EXPECT_LT((A.selfadjointView<Eigen::Lower>() * y - b).norm(), 1e-9 * b.norm());
}

// The LDL^T keeps the permuted matrix and copies each new matrix's values into it
// (factorisation.cpp, PermutedLdlt): the answers are those of Eigen's SimplicialLDLT with its own
// AMD ordering, which permutes afresh every time, to the bit, over a sequence of refactorisations
// of one pattern with other values (definite and not); a matrix outside the pattern is refused.
TEST(Factorisation, RefactorisingInPlaceGivesEigensOwnFactorToTheBit) {
  const Problem p;
  Factorisation f({Backend::kEigenLdlt}, p.rve.pattern());
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>> eigen;
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(p.H.rows(), -1.0, 2.0);
  for (double shift : {0.3, -0.05, 1e-3, 0.3}) {
    const SparseMatrix A = p.shifted(shift);
    eigen.compute(A);
    ASSERT_EQ(eigen.info(), Eigen::Success);
    EXPECT_EQ(f.factorise(A), eigen.vectorD().minCoeff() > 0) << shift;
    const Eigen::VectorXd x = f.solve(b), y = eigen.solve(b);
    EXPECT_EQ((x - y).cwiseAbs().maxCoeff(), 0.0) << shift;
    EXPECT_EQ(f.negative_pivots(), (eigen.vectorD().array() <= 0).count()) << shift;
  }
  SparseMatrix wider = p.H;
  Eigen::Index row = 0;  // the first entry of column 0 that the pattern does not have
  for (SparseMatrix::InnerIterator it(p.H, 0); it && it.row() == row; ++it) ++row;
  wider.insert(row, 0) = 1.0;
  wider.makeCompressed();
  ASSERT_EQ(wider.nonZeros(), p.H.nonZeros() + 1);
  EXPECT_THROW(f.factorise(wider), std::logic_error);
  // As many entries, one of them elsewhere: refused too (the index arrays are compared).
  Eigen::Index gone = -1;  // column 1's first entry below the diagonal, moved to column 0
  for (SparseMatrix::InnerIterator it(p.H, 1); it; ++it)
    if (it.row() > 1) {
      gone = it.row();
      break;
    }
  ASSERT_GE(gone, 0);
  SparseMatrix other = p.H;
  other.prune([gone](Eigen::Index r, Eigen::Index c, double) { return !(c == 1 && r == gone); });
  other.insert(row, 0) = 1.0;
  other.makeCompressed();
  ASSERT_EQ(other.nonZeros(), p.H.nonZeros());
  EXPECT_THROW(f.factorise(other), std::logic_error);
}

TEST(Factorisation, PivotsCountTheNegativeEigenvalues) {
  const Problem p;
  // Shifted down by a fraction of the diagonal's mean: indefinite, with a known inertia.
  const SparseMatrix A = p.shifted(-0.05);
  SparseMatrix full;
  full = A.selfadjointView<Eigen::Lower>();
  const Eigen::MatrixXd dense(full);
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(dense, Eigen::EigenvaluesOnly).eigenvalues();
  const int negative = static_cast<int>((ev.array() < 0).count());
  ASSERT_GT(negative, 0);
  ASSERT_GT(ev.cwiseAbs().minCoeff(), 1e-8 * ev.cwiseAbs().maxCoeff());  // no eigenvalue near 0: the count is robust
  for (Backend backend : {Backend::kEigenLdlt, Backend::kCholmod}) {
    Factorisation f({backend}, p.rve.pattern());
    EXPECT_FALSE(f.factorise(A));
    EXPECT_EQ(f.negative_pivots(), negative);
    const Eigen::VectorXd d = f.negative_curvature_direction();
    EXPECT_LT(d.dot(A.selfadjointView<Eigen::Lower>() * d), 0);
  }
}

// The adaptive rule (FactorisationOptions::adapt): one thread below kParallelFlops or where the
// other cores are busy, the most allowed where they are free, as before where it cannot tell.
TEST(Threads, TheAdaptiveRuleTakesFreeCoresForLargeFactorisations) {
  EXPECT_EQ(adaptive_threads(2, 0.5 * kParallelFlops, 0, 2, 2), 1);  // small: one
  EXPECT_EQ(adaptive_threads(2, 2 * kParallelFlops, 0, 2, 1), 2);    // large, the machine free
  EXPECT_EQ(adaptive_threads(2, 2 * kParallelFlops, 1.0, 2, 2), 1);  // another job on a core
  EXPECT_EQ(adaptive_threads(2, 2 * kParallelFlops, 0.1, 2, 1), 2);  // a little load is no job
  EXPECT_EQ(adaptive_threads(4, 2 * kParallelFlops, 1.0, 4, 1), 3);  // of four cores, one busy
  EXPECT_EQ(adaptive_threads(2, 2 * kParallelFlops, -1, 2, 1), 1);   // unknown: as before
  EXPECT_EQ(adaptive_threads(1, 2 * kParallelFlops, 0, 2, 1), 1);    // at most one
}

// The ranks a launcher started the process among: Open MPI's count where it is more than one,
// else PMI's, else 1 (a count of 1, or one that is not a number, is no launch of several).
TEST(Threads, LaunchedRanksAreTheLaunchersCount) {
  auto with = [](const char* ompi, const char* pmi) {
    ompi ? ::setenv("OMPI_COMM_WORLD_SIZE", ompi, 1) : ::unsetenv("OMPI_COMM_WORLD_SIZE");
    pmi ? ::setenv("PMI_SIZE", pmi, 1) : ::unsetenv("PMI_SIZE");
    const int n = launched_ranks();
    ::unsetenv("OMPI_COMM_WORLD_SIZE"), ::unsetenv("PMI_SIZE");
    return n;
  };
  EXPECT_EQ(with(nullptr, nullptr), 1);
  EXPECT_EQ(with("2", nullptr), 2);
  EXPECT_EQ(with(nullptr, "3"), 3);
  EXPECT_EQ(with("1", "4"), 4);
  EXPECT_EQ(with("1", nullptr), 1);
  EXPECT_EQ(with("two", nullptr), 1);
  EXPECT_EQ(with("2x", ""), 1);
}

// CoreWatch sees another process's busy core, and not this process's own work.
TEST(Threads, TheWatchSeesAnotherProcessNotItsOwn) {
  CoreWatch w;
  const pid_t child = ::fork();
  if (child == 0) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(400);
    volatile double x = 0;
    while (std::chrono::steady_clock::now() < end) x = x + 1;
    ::_exit(0);
  }
  ::waitpid(child, nullptr, 0);
  EXPECT_GT(w.others_busy(), 0.5);  // (the child's 0.4 s over ~0.4 s; other tests may add to it)
  CoreWatch own;
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(200);
  volatile double x = 0;
  while (std::chrono::steady_clock::now() < end) x = x + 1;
  const double others = own.others_busy();
  EXPECT_GE(others, 0);
  EXPECT_LT(others, 1.5);  // this process's core is not counted (another test may hold the other)
}

}  // namespace
