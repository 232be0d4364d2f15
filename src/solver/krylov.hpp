// Preconditioned conjugate gradients for a Newton step solved with a kept factorisation
// (doc/model.md 6, "Reusing a factorisation"): A x = b with A = H + mu S symmetric, its lower
// triangle stored (rve.hpp), and the preconditioner M^-1 the factor of a nearby matrix, the one
// of an earlier step. When A is close to that matrix, M^-1 A is close to the identity and a few
// iterations give the step, each costing a multiplication by A and a solve with the factor:
// far less than factorising A, at the sizes where CHOLMOD factorises (above 2000 unknowns).
//
// Eigen's ConjugateGradient is not used because the step also needs what it does not report:
// whether A showed a direction of non-positive curvature (p^T A p <= 0). Then A may not be
// positive definite, the step may not descend, and the caller factorises A to know.
// Convergence is judged in the preconditioner's norm, sqrt(r^T M^-1 r) <= tol sqrt(b^T M^-1 b),
// which does not depend on the units of the unknowns (fibre stiffnesses span decades, and
// the 2-norm of r would be that of the stiffest nodes).
#pragma once
#include <Eigen/Core>
#include <functional>

#include "rve.hpp"

namespace fibnet {

struct KrylovResult {
  int iterations = 0;              // multiplications by A
  bool converged = false;          // the tolerance met within the iterations allowed
  bool negative_curvature = false; // stopped at p^T A p <= 0: A may be indefinite
};

// x from x = 0, at most max_iterations iterations.
KrylovResult preconditioned_cg(const SparseMatrix& A, const Eigen::VectorXd& b,
                               const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& precondition,
                               double tolerance, int max_iterations, Eigen::VectorXd& x);

}  // namespace fibnet
