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

#include "rve.hpp"

namespace fibnet {

enum class Backend { kAuto, kEigenLdlt, kCholmod };
// The CHOLMOD backend's fill-reducing ordering (the Eigen LDL^T's is AMD): approximate minimum
// degree, METIS' nested dissection, or CHOLMOD's (METIS on separators, constrained AMD).
enum class Ordering { kAuto, kAmd, kMetis, kNesdis };
const char* ordering_name(Ordering o);  // "auto", "amd", "metis", "nesdis"

// The CHOLMOD the plugin is compiled against (its header's version; nothing is loaded).
std::string cholmod_version();

// How to factorise (Solver::Options in Ceres' style: every choice here, none a process global).
struct FactorisationOptions {
  Backend backend = Backend::kAuto;  // kAuto: by size (choose_backend)
  Ordering ordering = Ordering::kAuto;  // of the CHOLMOD backend; kAuto: by size (choose_ordering)
  // The CHOLMOD backend's threads (its OpenMP regions; OpenBLAS under them stays single-
  // threaded); 0: OMP_THREAD_LIMIT if set, else 1. libgomp reads its limit once, when the plugin
  // loads: the first CHOLMOD factorisation of a process fixes it for the process.
  int threads = 0;
};

class Factorisation {
 public:
  Factorisation(const FactorisationOptions& options, const SparseMatrix& pattern);
  ~Factorisation();
  Factorisation(const Factorisation&) = delete;
  Factorisation& operator=(const Factorisation&) = delete;
  bool factorise(const SparseMatrix& A);  // true if A is positive definite
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
  Backend backend() const { return backend_; }
  int thread_limit() const;  // OpenMP's thread limit as the CHOLMOD backend sees it (1 otherwise)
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
};

// The backend kAuto picks for a system of n unknowns: CHOLMOD above kCholmodAbove, the LDL^T
// at and below it (the measured crossover, factorisation.cpp).
constexpr Eigen::Index kCholmodAbove = 8000;
Backend choose_backend(Backend requested, Eigen::Index n);
// The ordering kAuto picks for n unknowns (by measurement, make bench).
Ordering choose_ordering(Ordering requested, Eigen::Index n);

}  // namespace fibnet
