// The sparse symmetric factorisation of the Newton matrix, chosen by measurement (make bench):
//  - Eigen's SimplicialLDLT with AMD ordering, for small systems (the paper's ~700 fibres,
//    ~1000 unknowns: 0.4 ms, where CHOLMOD's supernodal set-up costs 2 ms);
//  - CHOLMOD's supernodal LL^T (SuiteSparse, through Eigen) for large ones: its dense (BLAS)
//    kernels factorise a 1e5-fibre RVE in ~1 s where the simplicial LDL^T takes over a minute;
//    its fill-reducing ordering CHOLMOD's nested dissection up to 30000 unknowns, METIS' above.
// Both analyse the pattern once and refactorise many times. factorise() says whether the matrix
// is positive definite. The pivots and a direction of negative curvature (for the stability
// certificate and leaving a saddle) come from an LDL^T, made on demand for the CHOLMOD backend.
// CHOLMOD stays out of this header and out of the library: it is a plugin (cholmod_backend.hpp),
// loaded only for a large system.
#pragma once
#include <string>
#include <memory>

#include "names.hpp"
#include "rve.hpp"

namespace fibnet {

enum class Backend { kAuto, kEigenLdlt, kCholmod };
inline constexpr auto kBackendNames = names(std::pair{Backend::kAuto, "auto"}, std::pair{Backend::kEigenLdlt, "ldlt"}, std::pair{Backend::kCholmod, "cholmod"});
// The CHOLMOD backend's fill-reducing ordering (the Eigen LDL^T's is AMD): approximate minimum
// degree, METIS' nested dissection, or CHOLMOD's (METIS on separators, constrained AMD).
enum class Ordering { kAuto, kAmd, kMetis, kNesdis };
inline constexpr auto kOrderingNames = names(std::pair{Ordering::kAuto, "auto"}, std::pair{Ordering::kAmd, "amd"}, std::pair{Ordering::kMetis, "metis"},
                                             std::pair{Ordering::kNesdis, "nesdis"});
inline const char* ordering_name(Ordering o) { return kOrderingNames(o); }

// The CHOLMOD the plugin is compiled against (its header's version; nothing is loaded).
std::string cholmod_version();

// How to factorise (Solver::Options in Ceres' style: every choice here, none a process global).
struct FactorisationOptions {
  Backend backend = Backend::kAuto;  // kAuto: by size (choose_backend)
  Ordering ordering = Ordering::kAuto;  // of the CHOLMOD backend; kAuto: by size (choose_ordering)
  // The threads of the CHOLMOD backend's factorisations (OpenBLAS's, under CHOLMOD's dense
  // kernels; CHOLMOD's own OpenMP regions run serially: cholmod_backend.cpp); 0: OMP_THREAD_LIMIT
  // if set, else 1. adapt: these are the most, and each factorisation takes them only where it
  // is large enough to gain (kParallelFlops) and the other cores are free (CoreWatch), else one.
  int threads = 0;
  bool adapt = false;
};

class Factorisation {
 public:
  Factorisation(const FactorisationOptions& options, const SparseMatrix& pattern);
  ~Factorisation();
  Factorisation(const Factorisation&) = delete;
  Factorisation& operator=(const Factorisation&) = delete;
  bool factorise(const SparseMatrix& A);  // true if A is positive definite
  // Counts the factorisations: a factor kept for later (a preconditioner) is still the one it
  // was made as while this is unchanged.
  unsigned long generation() const { return generation_; }
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
  Backend backend() const { return backend_; }
  int thread_limit() const;  // the most threads its factorisations may use (CHOLMOD; 1 otherwise)
  int threads() const;       // those the last factorisation used
  Ordering ordering() const { return ordering_; }  // the CHOLMOD backend's (kAmd for the LDL^T)
  double flops() const;            // of one factorisation (CHOLMOD's count; 0 for the LDL^T)
  double factor_nonzeros() const;  // in the factor

  // From an LDL^T of the last matrix given to factorise (made now if the backend is CHOLMOD):
  // the number of negative pivots (-1 if the factorisation broke down), and for the most
  // negative pivot d_i the direction y = P^-1 L^-T e_i, with y^T A y = d_i.
  int negative_pivots();
  Eigen::VectorXd negative_curvature_direction();

 private:
  struct Impl;
  Backend backend_;
  Ordering ordering_ = Ordering::kAmd;
  std::unique_ptr<Impl> impl_;
  unsigned long generation_ = 0;
};

// A CHOLMOD factorisation of fewer flops is single-threaded: measured (make bench, "threads"),
// 2 threads on 2 cores were slower at 1e4 fibres (1.6e8 flops: the HiAg solve 0.35 s against
// 0.32 s), faster at 3e4 (1.5e9: its factorisations 0.85 s against 0.97 s) and at 1e5 (1.9e10:
// 9.9 s against 11.9 s).
constexpr double kParallelFlops = 1e9;
// Another process's load on a core above this (in cores) makes that core busy for the rule.
constexpr double kBusyCore = 0.25;
// The rule of FactorisationOptions::adapt: the threads of a factorisation of these flops, at most
// most, on a machine of this many cores of which other processes keep others_busy busy (negative:
// not known yet, then as the previous factorisation's).
int adaptive_threads(int most, double flops, double others_busy, int cores, int previous);

// The backend kAuto picks for a system of n unknowns: CHOLMOD above kCholmodAbove, the LDL^T
// at and below it (the measured crossover, factorisation.cpp).
constexpr Eigen::Index kCholmodAbove = 2000;
Backend choose_backend(Backend requested, Eigen::Index n);
// The ordering kAuto picks for n unknowns (by measurement, make bench).
Ordering choose_ordering(Ordering requested, Eigen::Index n);

}  // namespace fibnet
