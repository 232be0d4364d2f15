// libfibnet_cholmod.so: CHOLMOD's supernodal LL^T through its own interface (cholmod_backend.hpp).
//
// Everything a factorisation needs is made once per solve, at analyse(): the fill-reducing
// permutation P (the ordering asked for), the symbolic factor, the pattern of the permuted
// matrix P A P^T (lower triangle, as CHOLMOD's supernodal kernel reads it) with a map from each
// of A's values to its place there, and the solves' workspace. A factorisation then scatters A's
// values into place and calls the supernodal kernel on them directly: no transpose, no copy of
// the pattern, no fresh factor storage (cholmod_factorize would permute and transpose A afresh
// each time); a solve reuses its workspace (cholmod_solve2).
#include "cholmod_backend.hpp"

#include <algorithm>
#include <cholmod.h>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

// Weak: resolved from the libraries CHOLMOD brings in, where they are there.
extern "C" void openblas_set_num_threads(int) __attribute__((weak));
extern "C" int openblas_get_num_threads(void) __attribute__((weak));

// CHOLMOD's parallel regions run serially. libgomp enters every parallel region, even one of a
// single thread, through a team whose barrier is released by a futex system call, and CHOLMOD's
// supernodal factorisation enters one per supernode: ~13,000 per factorisation at 1e4 fibres,
// which took 60 % of its time on this machine (make bench, "the factorisation's parallel
// regions"). The compiler's OpenMP code calls GOMP_parallel; defined here, it is found before
// libgomp's when libcholmod, which the plugin loads, resolves it (the plugin comes first in the
// scope it was loaded in), and runs the region's body on the calling thread, where
// omp_get_num_threads() is 1. The threads a solve asks for are OpenBLAS's, under CHOLMOD's dense
// kernels (measured faster than CHOLMOD's regions on 2 cores: make bench, "threads").
extern "C" void GOMP_parallel(void (*body)(void*), void* data, unsigned /*threads*/, unsigned /*flags*/) { body(data); }

namespace {

class CholmodLLT : public fibnet::SparseLLT {
 public:
  CholmodLLT(int ordering, int threads) : threads_(threads) {
    cholmod_start(&c_);
    c_.print = 0;     // "not positive definite" is an answer here, not a warning
    c_.nmethods = 1;  // this ordering only, not CHOLMOD's own trials
    c_.method[0].ordering = ordering;
    c_.supernodal = CHOLMOD_SUPERNODAL;
    if (openblas_set_num_threads) openblas_set_num_threads(threads);
  }
  ~CholmodLLT() override {
    if (L_) cholmod_free_factor(&L_, &c_);
    for (cholmod_dense** d : {&X_, &Y_, &E_})
      if (*d) cholmod_free_dense(d, &c_);
    cholmod_finish(&c_);
  }
  CholmodLLT(const CholmodLLT&) = delete;
  CholmodLLT& operator=(const CholmodLLT&) = delete;

  void analyse(const fibnet::SparseMatrix& pattern) override {
    n_ = pattern.rows();
    // The symbolic analysis of A (lower triangle) chooses P.
    std::vector<double> zeros(static_cast<size_t>(pattern.nonZeros()), 0.0);
    cholmod_sparse A = view(pattern.outerIndexPtr(), pattern.innerIndexPtr(), zeros.data(), pattern.nonZeros());
    L_ = cholmod_analyze(&A, &c_);
    if (!L_ || c_.status < CHOLMOD_OK) throw std::runtime_error("CHOLMOD could not analyse the matrix (status " + std::to_string(c_.status) + ")");
    flops_ = c_.fl, lnz_ = c_.lnz;
    // P A P^T's lower triangle: entry (i, j) of A goes to (max(p_i, p_j), min(p_i, p_j)), p_i the
    // new index of i (L->Perm[new] = old); counted, then filled column by column, rows sorted.
    const int* perm = static_cast<const int*>(L_->Perm);
    std::vector<int> inverse(static_cast<size_t>(n_));
    for (int k = 0; k < n_; ++k) inverse[perm[k]] = k;
    struct Entry {
      int row, col, from;
    };
    std::vector<Entry> e;
    e.reserve(static_cast<size_t>(pattern.nonZeros()));
    for (int j = 0; j < n_; ++j)
      for (int k = pattern.outerIndexPtr()[j]; k < pattern.outerIndexPtr()[j + 1]; ++k) {
        const int a = inverse[pattern.innerIndexPtr()[k]], b = inverse[j];
        e.push_back({std::max(a, b), std::min(a, b), k});
      }
    std::sort(e.begin(), e.end(), [](const Entry& x, const Entry& y) { return x.col != y.col ? x.col < y.col : x.row < y.row; });
    col_.assign(static_cast<size_t>(n_) + 1, 0);
    row_.resize(e.size());
    map_.resize(e.size());
    values_.assign(e.size(), 0.0);
    for (size_t k = 0; k < e.size(); ++k) {
      ++col_[static_cast<size_t>(e[k].col) + 1];
      row_[k] = e[k].row;
      map_[static_cast<size_t>(e[k].from)] = static_cast<int>(k);
    }
    for (int j = 0; j < n_; ++j) col_[static_cast<size_t>(j) + 1] += col_[static_cast<size_t>(j)];
    permuted_ = view(col_.data(), row_.data(), values_.data(), static_cast<long>(e.size()));
  }
  double flops() const override { return flops_; }
  double factor_nonzeros() const override { return lnz_; }

  bool factorise(const fibnet::SparseMatrix& A) override {
    const double* v = A.valuePtr();
    for (size_t k = 0; k < map_.size(); ++k) values_[static_cast<size_t>(map_[k])] = v[k];
    double beta[2] = {0, 0};
    if (!cholmod_super_numeric(&permuted_, nullptr, beta, L_, &c_)) throw std::runtime_error("CHOLMOD factorisation failed (status " + std::to_string(c_.status) + ")");
    return c_.status == CHOLMOD_OK;  // (CHOLMOD_NOT_POSDEF: not positive definite)
  }

  Eigen::VectorXd solve(const Eigen::VectorXd& b) const override {
    Eigen::VectorXd rhs = b;
    cholmod_dense B;
    std::memset(&B, 0, sizeof B);
    B.nrow = B.nzmax = B.d = static_cast<size_t>(n_);
    B.ncol = 1;
    B.x = rhs.data();
    B.xtype = CHOLMOD_REAL;
    B.dtype = CHOLMOD_DOUBLE;
    cholmod_solve2(CHOLMOD_A, L_, &B, nullptr, &X_, nullptr, &Y_, &E_, &c_);  // (X, Y, E reused from solve to solve)
    Eigen::VectorXd x(n_);
    std::memcpy(x.data(), X_->x, sizeof(double) * static_cast<size_t>(n_));
    return x;
  }
  int thread_limit() const override { return openblas_get_num_threads ? openblas_get_num_threads() : threads_; }
  void set_threads(int n) override {
    threads_ = n;
    if (openblas_set_num_threads) openblas_set_num_threads(n);
  }

 private:
  // A CHOLMOD header over compressed columns of a symmetric matrix's lower triangle.
  cholmod_sparse view(const int* col, const int* row, double* x, long nonzeros) const {
    cholmod_sparse s;
    std::memset(&s, 0, sizeof s);
    s.nrow = s.ncol = static_cast<size_t>(n_);
    s.p = const_cast<int*>(col);
    s.i = const_cast<int*>(row);
    s.x = x;
    s.nzmax = static_cast<size_t>(nonzeros);
    s.stype = -1;
    s.itype = CHOLMOD_INT;
    s.xtype = CHOLMOD_REAL;
    s.dtype = CHOLMOD_DOUBLE;
    s.sorted = 1;
    s.packed = 1;
    return s;
  }

  mutable cholmod_common c_;
  cholmod_factor* L_ = nullptr;
  mutable cholmod_dense *X_ = nullptr, *Y_ = nullptr, *E_ = nullptr;
  int n_ = 0, threads_ = 1;
  double flops_ = 0, lnz_ = 0;
  std::vector<int> col_, row_, map_;  // P A P^T's pattern, and where each of A's values goes in it
  std::vector<double> values_;
  cholmod_sparse permuted_;
};

}  // namespace

extern "C" fibnet::SparseLLT* fibnet_cholmod_llt(int threads, const char* ordering) {
  const std::string o = ordering;
  const int method = o == "amd" ? CHOLMOD_AMD : o == "metis" ? CHOLMOD_METIS : o == "nesdis" ? CHOLMOD_NESDIS : -1;
  if (method < 0) return nullptr;
  return new CholmodLLT(method, threads);
}
