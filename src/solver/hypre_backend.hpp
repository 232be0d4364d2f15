// Algebraic multigrid (hypre's BoomerAMG) as the CG steps' preconditioner, a plugin:
// libfibnet_hypre.so beside the tools, loaded (dlopen) only when a solve asks for it
// (fn-solve --preconditioner amg; preconditioner.hpp). hypre is built on MPI, so the plugin
// brings MPI in (a singleton, for which Open MPI forks its helper daemon, orted; or, under
// mpirun -np P, P ranks, which share the hierarchy: hypre_backend.cpp) and no other solve loads
// either.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "plugin.hpp"

namespace fibnet {

// One V-cycle of BoomerAMG, set up on a symmetric positive definite A, as M^-1: a symmetric
// smoother (l1-scaled symmetric Gauss-Seidel) before and after each coarse level, so that M is
// symmetric and conjugate gradients may use it.
struct SpdAmg {
  virtual ~SpdAmg() = default;
  // The hierarchy of A (its lower triangle); false if hypre reported an error in the setup:
  // then vcycle() must not be called.
  // functions: unknown i's function (its axis), for the systems AMG that coarsens each function
  // apart (hypre's "unknown" approach); empty: scalar AMG, every unknown alike.
  virtual bool setup(const SparseMatrix& lower, const std::vector<int>& functions) = 0;
  virtual void vcycle(const Eigen::VectorXd& r, Eigen::VectorXd& z) const = 0;
};

}  // namespace fibnet

// The plugin's entry points: MPI and hypre started (once; what a solve does before its clock
// starts, newton.hpp; on a rank other than 0 of an mpirun it does not return: that rank serves
// rank 0's hierarchies, and its process ends when rank 0's does); the ranks (MPI's world size);
// and a new BoomerAMG whose coarsening keeps a connection strong above strong_threshold (of the
// row's largest; 0.5 is hypre's advice for 3D problems).
extern "C" void fibnet_hypre_start();
extern "C" int fibnet_hypre_ranks();
extern "C" fibnet::SpdAmg* fibnet_hypre_amg(double strong_threshold);
