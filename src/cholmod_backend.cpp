// libfibnet_cholmod.so: CHOLMOD's supernodal LL^T through Eigen (cholmod_backend.hpp).
#include "cholmod_backend.hpp"

#include <Eigen/CholmodSupport>

// Weak: resolved from the libraries CHOLMOD brings in, where they are there.
extern "C" void openblas_set_num_threads(int) __attribute__((weak));
extern "C" int omp_get_thread_limit(void) __attribute__((weak));

namespace {

class CholmodLLT : public fibnet::SparseLLT {
 public:
  CholmodLLT() { llt_.cholmod().print = 0; }  // "not positive definite" is an answer here, not a warning
  void analyse(const fibnet::SparseMatrix& pattern) override { llt_.analyzePattern(pattern); }
  bool factorise(const fibnet::SparseMatrix& A) override {
    llt_.factorize(A);
    return llt_.info() == Eigen::Success;
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const override { return llt_.solve(b); }
  int thread_limit() const override { return omp_get_thread_limit ? omp_get_thread_limit() : 1; }

 private:
  Eigen::CholmodSupernodalLLT<fibnet::SparseMatrix, Eigen::Lower> llt_;
};

}  // namespace

// CHOLMOD's parallel regions (OpenMP, bounded by the thread limit set before libgomp loaded)
// call the BLAS from each of their threads: a BLAS with threads of its own under them would
// square the count (measured: a 1e4-fibre solve 7 times slower with 2 x 2 threads on 2 cores).
// OpenBLAS is kept to one thread; the threads asked for are OpenMP's.
extern "C" fibnet::SparseLLT* fibnet_cholmod_llt(int /*threads: OpenMP's, already set*/) {
  if (openblas_set_num_threads) openblas_set_num_threads(1);
  return new CholmodLLT();
}
