// The preconditioner M of the truncated-CG step (trust_region.hpp): made from a symmetric
// positive definite A = H+ + mu S (its lower triangle, the Hessian's pattern), applied as
// z = M^-1 r. Four kinds (options.hpp, PreconditionerKind):
//  - the factor: A factorised by the solve's Factorisation (the backend chosen by size), M = A;
//    exact for A, one triangular solve pair per application;
//  - an incomplete Cholesky factor of A (Eigen's IncompleteCholesky, AMD ordering; its own
//    diagonal shift until the incomplete factor exists): no fill beyond A's pattern, cheaper to
//    make and apply, a poorer M;
//  - algebraic multigrid: one V-cycle of hypre's BoomerAMG set up on A (a plugin,
//    hypre_backend.hpp), with no fill: its set-up and cycle cost in proportion to A's nonzeros.
//    By axis (amg): the unknowns are three displacements per node, each axis' coarsened and
//    interpolated apart (hypre's systems AMG by unknown), which on a network takes 3x fewer
//    iterations than the scalar form (amg-scalar, every unknown alike; test_preconditioner), and
//    less time in every solve of the regularised step in make bench-amg (its block in
//    doc/performance.md);
//  - Jacobi, M = diag(A): the baseline, which the fibres' stiffnesses (four decades and more)
//    leave far from A.
#pragma once
#include <Eigen/Core>
#include <memory>

#include "factorisation.hpp"
#include "options.hpp"

namespace fibnet {

class SpdPreconditioner {
 public:
  virtual ~SpdPreconditioner() = default;
  // Makes M from A, whose unknown i moves along axis axes[i] (a systems multigrid's functions;
  // the other kinds do not need them); false if A is not positive definite to it (then M is not
  // usable).
  virtual bool build(const SparseMatrix& A, const std::vector<int>& axes) = 0;
  virtual void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const = 0;
  // Whether M is still the one build() made (a shared factorisation may have been used since).
  virtual bool current() const = 0;
};

// Loads what a kind needs from outside the library (the multigrid plugin, and MPI with it),
// so that a solve can do so before its clock starts; nothing for the others. Returns the MPI
// ranks the kind runs on: mpirun's, for multigrid (on a rank other than 0 it does not return:
// hypre_backend.hpp); 1 for the others.
int load_preconditioner(PreconditionerKind kind);

// A preconditioner of the kind asked for; the factor kind factorises with f (shared with the
// solve: its generation tells whether the factor is still M).
std::unique_ptr<SpdPreconditioner> make_preconditioner(PreconditionerKind kind, Factorisation& f, const SolverConstants& c);

}  // namespace fibnet
