#include "krylov.hpp"

#include <cmath>

namespace fibnet {

KrylovResult preconditioned_cg(const SparseMatrix& A, const Eigen::VectorXd& b,
                               const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& precondition,
                               double tolerance, int max_iterations, Eigen::VectorXd& x) {
  KrylovResult k;
  x = Eigen::VectorXd::Zero(b.size());
  Eigen::VectorXd r = b, z = precondition(r), p = z, Ap(b.size());
  double rz = r.dot(z);
  const double bound = tolerance * tolerance * rz;  // on r^T M^-1 r
  if (!(rz > 0)) {  // b = 0 (x = 0 is the answer), or M^-1 not positive
    k.converged = rz == 0;
    return k;
  }
  while (k.iterations < max_iterations) {
    Ap.noalias() = A.selfadjointView<Eigen::Lower>() * p;
    ++k.iterations;
    const double pAp = p.dot(Ap);
    if (!(pAp > 0)) {
      k.negative_curvature = true;
      return k;
    }
    const double alpha = rz / pAp;
    x += alpha * p;
    r -= alpha * Ap;
    z = precondition(r);
    const double rz_next = r.dot(z);
    if (rz_next <= bound) {
      k.converged = true;
      return k;
    }
    p = z + (rz_next / rz) * p;
    rz = rz_next;
  }
  return k;
}

}  // namespace fibnet
