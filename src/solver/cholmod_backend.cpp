// libfibnet_cholmod.so: CHOLMOD's supernodal LL^T through Eigen (cholmod_backend.hpp).
#include "cholmod_backend.hpp"

#include <Eigen/CholmodSupport>
#include <string>

// Weak: resolved from the libraries CHOLMOD brings in, where they are there.
extern "C" void openblas_set_num_threads(int) __attribute__((weak));
extern "C" int omp_get_thread_limit(void) __attribute__((weak));

namespace {

class CholmodLLT : public fibnet::SparseLLT {
 public:
  explicit CholmodLLT(int ordering) {
    cholmod_common& c = llt_.cholmod();
    c.print = 0;  // "not positive definite" is an answer here, not a warning
    c.nmethods = 1;  // this ordering only, not CHOLMOD's own trials
    c.method[0].ordering = ordering;
  }
  void analyse(const fibnet::SparseMatrix& pattern) override { llt_.analyzePattern(pattern); }
  double flops() const override { return const_cast<Llt&>(llt_).cholmod().fl; }
  double factor_nonzeros() const override { return const_cast<Llt&>(llt_).cholmod().lnz; }
  bool factorise(const fibnet::SparseMatrix& A) override {
    llt_.factorize(A);
    return llt_.info() == Eigen::Success;
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const override { return llt_.solve(b); }
  int thread_limit() const override { return omp_get_thread_limit ? omp_get_thread_limit() : 1; }

 private:
  using Llt = Eigen::CholmodSupernodalLLT<fibnet::SparseMatrix, Eigen::Lower>;
  Llt llt_;
};

}  // namespace

// CHOLMOD's parallel regions (OpenMP, bounded by the thread limit set before libgomp loaded)
// call the BLAS from each of their threads: a BLAS with threads of its own under them would
// square the count (measured: a 1e4-fibre solve 7 times slower with 2 x 2 threads on 2 cores).
// OpenBLAS is kept to one thread; the threads asked for are OpenMP's.
extern "C" fibnet::SparseLLT* fibnet_cholmod_llt(int /*threads: OpenMP's, already set*/, const char* ordering) {
  const std::string o = ordering;
  const int method = o == "amd" ? CHOLMOD_AMD : o == "metis" ? CHOLMOD_METIS : o == "nesdis" ? CHOLMOD_NESDIS : -1;
  if (method < 0) return nullptr;
  if (openblas_set_num_threads) openblas_set_num_threads(1);
  return new CholmodLLT(method);
}
