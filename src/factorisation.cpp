#include "factorisation.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCholesky>

// OpenBLAS, under CHOLMOD, would start a thread per core for every dense kernel; with make -j
// running a solve per core that oversubscribes the machine (measured: minutes instead of
// seconds for a 1e5-fibre RVE). Where OpenBLAS is the BLAS, keep it to one thread.
extern "C" void openblas_set_num_threads(int) __attribute__((weak));

namespace fibnet {

Backend choose_backend(Backend requested, Eigen::Index n) {
  if (requested != Backend::kAuto) return requested;
  return n > 6000 ? Backend::kCholmod : Backend::kEigenLdlt;  // the crossover, make bench
}

struct Factorisation::Impl {
  using LDLT = Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower>;
  using LLT = Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower>;
  LDLT ldlt;
  std::unique_ptr<LLT> llt;  // the CHOLMOD backend only
  SparseMatrix last;         // (CHOLMOD: the matrix, for an LDL^T on demand)
  bool ldlt_current = false;
  // The LDL^T of the last matrix factorised.
  const LDLT& current_ldlt() {
    if (!ldlt_current) {
      ldlt.compute(last);
      ldlt_current = true;
    }
    return ldlt;
  }
};

Factorisation::Factorisation(Backend backend, const SparseMatrix& pattern)
    : backend_(choose_backend(backend, pattern.rows())), impl_(std::make_unique<Impl>()) {
  if (backend_ == Backend::kCholmod) {
    if (openblas_set_num_threads) openblas_set_num_threads(1);
    impl_->llt = std::make_unique<Impl::LLT>();
    impl_->llt->cholmod().print = 0;  // "not positive definite" is an answer here, not a warning
    impl_->llt->analyzePattern(pattern);
  } else {
    impl_->ldlt.analyzePattern(pattern);
  }
}

Factorisation::~Factorisation() = default;

bool Factorisation::factorise(const SparseMatrix& A) {
  Impl& m = *impl_;
  if (backend_ == Backend::kCholmod) {
    m.last = A;
    m.ldlt_current = false;
    m.llt->factorize(A);
    return m.llt->info() == Eigen::Success;
  }
  m.ldlt.factorize(A);
  m.ldlt_current = true;
  return m.ldlt.info() == Eigen::Success && m.ldlt.vectorD().minCoeff() > 0;
}

Eigen::VectorXd Factorisation::solve(const Eigen::VectorXd& b) const {
  return backend_ == Backend::kCholmod ? Eigen::VectorXd(impl_->llt->solve(b)) : Eigen::VectorXd(impl_->ldlt.solve(b));
}

int Factorisation::negative_pivots() {
  const Impl::LDLT& f = impl_->current_ldlt();
  if (f.info() != Eigen::Success) return -1;
  return static_cast<int>((f.vectorD().array() <= 0).count());
}

Eigen::VectorXd Factorisation::negative_curvature_direction() {
  const Impl::LDLT& f = impl_->current_ldlt();
  Eigen::Index i;
  f.vectorD().minCoeff(&i);
  Eigen::VectorXd y = Eigen::VectorXd::Unit(f.rows(), i);
  f.matrixU().solveInPlace(y);
  return f.permutationPinv() * y;
}

}  // namespace fibnet
