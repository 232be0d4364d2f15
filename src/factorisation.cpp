#include "factorisation.hpp"

// OpenBLAS, under CHOLMOD, would start a thread per core for every dense kernel; with make -j
// running a solve per core that oversubscribes the machine (measured: minutes instead of
// seconds for a 1e5-fibre RVE). Where OpenBLAS is the BLAS, keep it to one thread.
extern "C" void openblas_set_num_threads(int) __attribute__((weak));

namespace fibnet {

Backend choose_backend(Backend requested, Eigen::Index n) {
  if (requested != Backend::kAuto) return requested;
  return n > 6000 ? Backend::kCholmod : Backend::kEigenLdlt;  // the crossover, make bench
}

Factorisation::Factorisation(Backend backend, const SparseMatrix& pattern)
    : backend_(choose_backend(backend, pattern.rows())) {
  if (backend_ == Backend::kCholmod) {
    if (openblas_set_num_threads) openblas_set_num_threads(1);
    llt_ = std::make_unique<LLT>();
    llt_->cholmod().print = 0;  // "not positive definite" is an answer here, not a warning
    llt_->analyzePattern(pattern);
  } else {
    ldlt_.analyzePattern(pattern);
  }
}

bool Factorisation::factorise(const SparseMatrix& A) {
  if (backend_ == Backend::kCholmod) {
    last_ = A;
    ldlt_current_ = false;
    llt_->factorize(A);
    return llt_->info() == Eigen::Success;
  }
  ldlt_.factorize(A);
  ldlt_current_ = true;
  return ldlt_.info() == Eigen::Success && ldlt_.vectorD().minCoeff() > 0;
}

Eigen::VectorXd Factorisation::solve(const Eigen::VectorXd& b) const {
  return backend_ == Backend::kCholmod ? Eigen::VectorXd(llt_->solve(b)) : Eigen::VectorXd(ldlt_.solve(b));
}

const Factorisation::LDLT& Factorisation::ldlt() {
  if (!ldlt_current_) {
    ldlt_.compute(last_);
    ldlt_current_ = true;
  }
  return ldlt_;
}

int Factorisation::negative_pivots() {
  const LDLT& f = ldlt();
  if (f.info() != Eigen::Success) return -1;
  return static_cast<int>((f.vectorD().array() <= 0).count());
}

Eigen::VectorXd Factorisation::negative_curvature_direction() {
  const LDLT& f = ldlt();
  Eigen::Index i;
  f.vectorD().minCoeff(&i);
  Eigen::VectorXd y = Eigen::VectorXd::Unit(f.rows(), i);
  f.matrixU().solveInPlace(y);
  return f.permutationPinv() * y;
}

}  // namespace fibnet
