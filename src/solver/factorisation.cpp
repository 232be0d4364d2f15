#include "factorisation.hpp"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <malloc.h>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "cholmod_backend.hpp"
#include "cores.hpp"
#include "plugin.hpp"

#include <cholmod.h>

namespace fibnet {

namespace {
// The threads of FactorisationOptions: the value asked for, else OMP_THREAD_LIMIT, else 1.
int thread_count(int asked) {
  if (asked > 0) return asked;
  if (const char* limit = std::getenv("OMP_THREAD_LIMIT"))
    if (const int t = std::atoi(limit); t > 0) return t;
  return 1;
}

// The plugin (plugin.hpp), loaded once, on first use. Before OpenBLAS loads with
// it, OPENBLAS_NUM_THREADS is set to the most threads a solve may use (unless the user set it):
// its pool is made then, and with make -j running a solve per core, more would oversubscribe the
// machine (measured: minutes instead of seconds for a 1e5-fibre RVE with OpenBLAS unbounded).
using Factory = SparseLLT* (*)(int, const char*);
Factory cholmod_factory(int asked_threads) {
  static Factory factory = nullptr;
  static std::string failure;  // why it could not be loaded (plugin.hpp: nothing thrown in call_once)
  static std::once_flag once;
  std::call_once(once, [asked_threads] {
    // CHOLMOD allocates the supernodal kernel's dense workspace afresh at every factorisation:
    // with glibc's default thresholds, blocks of that size are mapped and unmapped each time and
    // their pages faulted in again, which cost 15-20 % of the factorisation time at 1e4 fibres,
    // depending on which blocks happened to raise glibc's adaptive threshold before. Large solves
    // keep their freed memory in the heap instead (32 MiB is glibc's largest mmap threshold; the
    // factor itself, far larger at 1e5 fibres, is allocated once per solve).
    ::mallopt(M_MMAP_THRESHOLD, 32 << 20);
    ::mallopt(M_TRIM_THRESHOLD, 512 << 20);
    const int threads = thread_count(asked_threads);
    if (!std::getenv("OPENBLAS_NUM_THREADS") || asked_threads > 0) ::setenv("OPENBLAS_NUM_THREADS", std::to_string(threads).c_str(), 1);
    factory = reinterpret_cast<Factory>(plugin_entry("libfibnet_cholmod.so", "fibnet_cholmod_llt", &failure));
  });
  if (!factory) throw std::runtime_error("the CHOLMOD backend could not be loaded: " + failure);
  return factory;
}
}  // namespace

// Measured (make bench, section 4): at 1e4 fibres (~1.4e4 unknowns) the nested dissections need
// 1.7x fewer flops per factorisation than AMD, and CHOLMOD's (NESDIS) solved the NoAg network
// the fastest in each of four runs, by 7-31 % over AMD (HiAg, with a quarter of the
// factorisations, within the spread); at 1e5 fibres METIS is 2.0-2.4x faster than AMD with 36 %
// less memory, NESDIS 4-7 % behind METIS.
Ordering choose_ordering(Ordering requested, Eigen::Index n) {
  if (requested != Ordering::kAuto) return requested;
  return n > 30000 ? Ordering::kMetis : Ordering::kNesdis;
}

// Measured (make bench-backends, network 1 at 120-400 seeds, NoAg and HiAg, best of 3), with
// CHOLMOD's parallel regions serial (cholmod_backend.cpp): at 1,091 unknowns the LDL^T is faster
// (HiAg 8.7 ms against 17.0 ms, CHOLMOD's chain loaded for the solve), at 1,850 the two split
// (NoAg 56 against 46 ms, HiAg 23 against 27 ms), above CHOLMOD is faster (2,549: NoAg 171
// against 110 ms; 3,326: 290 against 155 ms).
Backend choose_backend(Backend requested, Eigen::Index n) {
  if (requested != Backend::kAuto) return requested;
  return n > kCholmodAbove ? Backend::kCholmod : Backend::kEigenLdlt;
}

// The LDL^T factorises P A P^T for AMD's P. Eigen's SimplicialLDLT with its own ordering builds
// that permuted matrix afresh at every factorisation (a copy of A's values and pattern, above
// glibc's mmap threshold at the paper's size, so its pages are faulted in every time): here the
// permutation and the permuted matrix's pattern are made once, with where each of A's stored
// values lands in it, and a factorisation copies A's values into place and factorises that
// matrix with the natural ordering. The same permuted matrix, the same arithmetic: the factor is
// the one Eigen's ordering would give, to the bit.
//
// The analysis is once per solve, but at the paper's size it cost about as much as the solve's
// factorisations (by perf): Eigen's AMD of a general matrix orders A^T + A, a transpose and a sum
// of a pattern that is symmetric already (its overload for a self-adjoint view orders the pattern
// itself: the same pattern, in the same order, so the same permutation), and SimplicialLDLT's
// analyzePattern with NaturalOrdering<int> copies the matrix twice more, since it recognises the
// natural ordering only as NaturalOrdering<Eigen::Index>. LDLT::analyse_preordered calls the symbolic factorisation
// on the permuted upper triangle directly, as analyzePattern does after those copies.
class PermutedLdlt {
 public:
  struct LDLT : Eigen::SimplicialLDLT<SparseMatrix, Eigen::Upper, Eigen::NaturalOrdering<int>> {
    void analyse_preordered(const SparseMatrix& upper) {
      m_P.resize(0);
      m_Pinv.resize(0);
      analyzePattern_preordered(upper, true);
    }
  };
  using Permutation = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>;

  // The ordering and the symbolic factorisation of the lower triangle `pattern`.
  void analyse(const SparseMatrix& pattern) {
    Eigen::AMDOrdering<int>()(pattern.selfadjointView<Eigen::Lower>(), Pinv_);  // (an ordering gives the inverse permutation)
    P_ = Pinv_.inverse();
    // Stored value k of the pattern carries k, exactly, to its place in the permuted matrix
    // (every one of them: the pattern is a lower triangle, which the permutation keeps whole).
    SparseMatrix index = pattern;
    index.makeCompressed();
    for (Eigen::Index k = 0; k < index.nonZeros(); ++k) index.valuePtr()[k] = static_cast<double>(k);
    permuted_.resize(pattern.rows(), pattern.cols());
    permuted_.selfadjointView<Eigen::Upper>() = index.selfadjointView<Eigen::Lower>().twistedBy(P_);
    slot_.assign(static_cast<size_t>(index.nonZeros()), -1);
    for (Eigen::Index j = 0; j < permuted_.nonZeros(); ++j) slot_[static_cast<size_t>(permuted_.valuePtr()[j])] = static_cast<int>(j);
    if (std::find(slot_.begin(), slot_.end(), -1) != slot_.end()) throw std::logic_error("a factorisation's pattern is not a lower triangle");
    outer_.assign(index.outerIndexPtr(), index.outerIndexPtr() + index.outerSize() + 1);
    inner_.assign(index.innerIndexPtr(), index.innerIndexPtr() + index.nonZeros());
    ldlt_.analyse_preordered(permuted_);
    analysed_ = true;
  }
  bool analysed() const { return analysed_; }

  // A: the lower triangle, compressed, in the analysed pattern (its index arrays compared: a
  // matrix of another pattern would be factorised as if it had this one).
  void factorise(const SparseMatrix& A) {
    if (!A.isCompressed() || A.outerSize() + 1 != static_cast<Eigen::Index>(outer_.size()) || A.nonZeros() != static_cast<Eigen::Index>(inner_.size()) ||
        !std::equal(outer_.begin(), outer_.end(), A.outerIndexPtr()) || !std::equal(inner_.begin(), inner_.end(), A.innerIndexPtr()))
      throw std::logic_error("a factorisation was given a matrix outside the pattern it analysed (or not compressed)");
    const double* a = A.valuePtr();
    double* p = permuted_.valuePtr();
    for (size_t k = 0; k < slot_.size(); ++k) p[slot_[k]] = a[k];
    ldlt_.factorize(permuted_);
  }
  bool ok() const { return ldlt_.info() == Eigen::Success; }
  Eigen::VectorXd pivots() const { return ldlt_.vectorD(); }
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const { return Pinv_ * Eigen::VectorXd(ldlt_.solve(P_ * b)); }
  // P^-1 L^-T e_i: y^T A y = d_i.
  Eigen::VectorXd pivot_direction(Eigen::Index i) const {
    Eigen::VectorXd y = Eigen::VectorXd::Unit(ldlt_.rows(), i);
    ldlt_.matrixU().solveInPlace(y);
    return Pinv_ * y;
  }
  double factor_nonzeros() const { return static_cast<double>(ldlt_.matrixL().nestedExpression().nonZeros()); }

 private:
  Permutation P_, Pinv_;
  SparseMatrix permuted_;   // the upper triangle of P A P^T
  std::vector<int> slot_;   // A's stored value k goes to permuted_'s value slot_[k]
  std::vector<int> outer_, inner_;  // the analysed pattern's index arrays
  LDLT ldlt_;
  bool analysed_ = false;
};

struct Factorisation::Impl {
  PermutedLdlt ldlt;
  std::unique_ptr<SparseLLT> llt;  // the CHOLMOD backend only (the plugin)
  int most_threads = 1;            // allowed (FactorisationOptions::threads) ...
  bool adapt = false;              // ... or exactly these
  int threads = 1;                 // of the last factorisation
  CoreWatch cores;
  SparseMatrix last;         // (CHOLMOD: the matrix, for an LDL^T on demand)
  bool ldlt_current = false;
  int threads_now(double flops);
  // The LDL^T of the last matrix factorised.
  const PermutedLdlt& current_ldlt() {
    if (!ldlt_current) {
      if (!ldlt.analysed()) ldlt.analyse(last);
      ldlt.factorise(last);
      ldlt_current = true;
    }
    return ldlt;
  }
};

Factorisation::Factorisation(const FactorisationOptions& o, const SparseMatrix& pattern)
    : backend_(choose_backend(o.backend, pattern.rows())), impl_(std::make_unique<Impl>()) {
  if (backend_ == Backend::kCholmod) {
    ordering_ = choose_ordering(o.ordering, pattern.rows());
    impl_->most_threads = thread_count(o.threads);
    impl_->adapt = o.adapt;
    impl_->llt.reset(cholmod_factory(o.threads)(1, ordering_name(ordering_)));
    if (!impl_->llt) throw std::runtime_error(std::string("the CHOLMOD backend has no ordering '") + ordering_name(ordering_) + "'");
    impl_->llt->analyse(pattern);
  } else {
    impl_->ldlt.analyse(pattern);
  }
}

Factorisation::~Factorisation() = default;

int Factorisation::thread_limit() const { return impl_->llt ? impl_->most_threads : 1; }
int Factorisation::threads() const { return impl_->llt ? impl_->threads : 1; }

// The rule (factorisation.hpp): the most threads allowed where a factorisation is large enough
// to gain from them and the other cores are free, else one.
int Factorisation::Impl::threads_now(double flops) {
  if (!adapt) return most_threads;
  const double others = most_threads > 1 && flops >= kParallelFlops ? cores.others_busy() : 0;
  return adaptive_threads(most_threads, flops, others, static_cast<int>(std::thread::hardware_concurrency()), threads);
}

int adaptive_threads(int most, double flops, double others_busy, int cores, int previous) {
  if (most <= 1 || flops < kParallelFlops) return 1;
  if (others_busy < 0) return previous;  // (too soon to tell: as before)
  const int free = cores - static_cast<int>(std::ceil(others_busy - kBusyCore));
  return std::max(1, std::min(most, free));
}
double Factorisation::flops() const { return impl_->llt ? impl_->llt->flops() : 0; }
double Factorisation::factor_nonzeros() const { return impl_->llt ? impl_->llt->factor_nonzeros() : impl_->ldlt.factor_nonzeros(); }

bool Factorisation::factorise(const SparseMatrix& A) {
  Impl& m = *impl_;
  ++generation_;
  if (backend_ == Backend::kCholmod) {
    m.last = A;
    m.ldlt_current = false;
    if (const int t = m.threads_now(m.llt->flops()); t != m.threads) m.llt->set_threads(m.threads = t);
    return m.llt->factorise(A);
  }
  m.ldlt.factorise(A);
  m.ldlt_current = true;
  return m.ldlt.ok() && m.ldlt.pivots().minCoeff() > 0;
}

Eigen::VectorXd Factorisation::solve(const Eigen::VectorXd& b) const {
  return backend_ == Backend::kCholmod ? Eigen::VectorXd(impl_->llt->solve(b)) : impl_->ldlt.solve(b);
}

int Factorisation::negative_pivots() {
  const PermutedLdlt& f = impl_->current_ldlt();
  if (!f.ok()) return -1;
  return static_cast<int>((f.pivots().array() <= 0).count());
}

Eigen::VectorXd Factorisation::negative_curvature_direction() {
  const PermutedLdlt& f = impl_->current_ldlt();
  Eigen::Index i;
  f.pivots().minCoeff(&i);
  return f.pivot_direction(i);
}

std::string cholmod_version() {
  return std::to_string(CHOLMOD_MAIN_VERSION) + "." + std::to_string(CHOLMOD_SUB_VERSION) + "." + std::to_string(CHOLMOD_SUBSUB_VERSION);
}

}  // namespace fibnet
