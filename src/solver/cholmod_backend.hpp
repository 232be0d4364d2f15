// The CHOLMOD backend of Factorisation, as a plugin: libfibnet_cholmod.so beside the tools,
// loaded (dlopen) only when a solve is large enough to use it (factorisation.hpp). A small solve
// then does not load SuiteSparse and its chain (OpenBLAS, LAPACK, gfortran, METIS, libgomp), and
// OpenBLAS's thread pool is bounded (OPENBLAS_NUM_THREADS) before it starts.
#pragma once
#include <Eigen/Core>

#include "plugin.hpp"

namespace fibnet {

// A supernodal LL^T: the pattern analysed once (its fill-reducing ordering chosen then), then
// factorised many times.
struct SparseLLT {
  virtual ~SparseLLT() = default;
  virtual void analyse(const SparseMatrix& pattern) = 0;
  virtual double flops() const = 0;             // of one factorisation, as the analysis counts them
  virtual double factor_nonzeros() const = 0;   // in L
  virtual bool factorise(const SparseMatrix& A) = 0;  // true if A is positive definite
  virtual Eigen::VectorXd solve(const Eigen::VectorXd& b) const = 0;
  virtual int thread_limit() const = 0;  // OpenBLAS's threads now
  virtual void set_threads(int n) = 0;    // for the factorisations that follow
};

}  // namespace fibnet

// The plugin's entry point: a new LL^T whose factorisations use this many OpenBLAS threads (its
// pool bounded before the plugin loaded) with the given fill-reducing ordering: "amd"
// (approximate minimum degree), "metis" (METIS' nested dissection of A + A^T) or "nesdis"
// (CHOLMOD's own nested dissection, METIS on separators, then constrained minimum degree); null
// if unknown.
extern "C" fibnet::SparseLLT* fibnet_cholmod_llt(int threads, const char* ordering);
