// The step of a Newton iteration and the region it is trusted in, as a strategy (Ceres'
// TrustRegionStrategy): the iteration (newton.cpp) asks for a step from the state's gradient
// and Hessians, judges it by the energy (rho = actual / predicted decrease, the model
// m(d) = g.d + d^T H d / 2 of the true Hessian), and tells the strategy how it went, which
// widens or narrows the region. Two kinds (options.hpp, StepKind):
//  - LevenbergMarquardt, the direct step d = -(B + mu S)^-1 g: one factorisation, the region
//    the shift mu (mu / 10 after a good step, x 2 after a poor one, x 4 after a rejected one).
//    B = H needs H + mu S positive definite, found by factorising: a failure raises mu and
//    costs a factorisation (the runs of failures: newton.hpp). B = H+, the Hessian's convex part
//    (rve.hpp), is positive semi-definite, so H+ + mu S with mu > 0 never fails; the step then
//    takes no account of the compressed fibres' negative stiffness.
//  - SteihaugCg, the truncated conjugate-gradient step on the true H (Steihaug 1983, Toint 1981):
//    CG on H d = -g preconditioned by M (preconditioner.hpp, from H+ + mu S), in the region
//    ||d||_M <= radius; a direction of non-positive curvature, or an iterate that leaves the
//    region, is followed to its boundary. It needs no positive definite H, so no factorisation
//    of H fails: M's is of H+ + mu S, positive definite. The radius grows (x 2) after a good step
//    that reached it, shrinks (to a quarter of the step) after a poor or a rejected one.
#pragma once
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "factorisation.hpp"
#include "options.hpp"

namespace fibnet {

// What a step is made from, at the current state.
struct StepInput {
  const SparseMatrix& H;       // the Hessian (lower triangle, the RVE's pattern)
  const SparseMatrix& H_plus;  // its convex part (rve.hpp)
  const Eigen::VectorXd& g;
  const std::vector<int>& diagonal_slots;  // of the pattern's diagonal (Rve::diagonal_slots)
  const std::vector<int>& unknown_axes;    // each unknown's axis (Rve::unknown_axes), for a systems multigrid
  double forcing;  // the relative residual an inexact step may stop at (newton.cpp: min(c, tol r / bound))
};

// The linear algebra's counts, reported with the solution (NewtonResult).
struct StepCounts {
  int factorisations = 0;         // of H + mu S, H+ + mu S, or a preconditioner (the certificate's too) ...
  int not_positive_definite = 0;  // ... of which found not positive definite (a retry with a larger shift),
  int not_positive_definite_runs = 0;  // ... in this many runs of consecutive failures (see newton.hpp)
  long cg_iterations = 0;  // conjugate gradient iterations (the baseline's, the kept factor's, the truncated steps')
  int reused_steps = 0;    // direct steps solved with the kept factor, not factorised
  double seconds_factorisation = 0;  // (the PCG baseline: its time in CG)
  double seconds_krylov = 0;         // in conjugate gradients with a factor or a preconditioner
};

// A step, or why there is none.
enum class StepOutcome { kStep, kNotPositiveDefinite, kExhausted };

class TrustRegionStrategy {
 public:
  using Trace = std::function<void(const std::string&)>;  // a line of the -v trace (empty: none)
  virtual ~TrustRegionStrategy() = default;
  // A new load step (or a retry of one): the region afresh; warm: from near an equilibrium,
  // where Newton's own step is the one to take.
  virtual void start(bool warm) = 0;
  // The step d from the state (kStep), or why none can be made: H + mu S positive definite at no
  // shift below mu_max (kNotPositiveDefinite), or a region too small for any step (kExhausted).
  virtual StepOutcome compute(const StepInput& in, Eigen::VectorXd& d) = 0;
  // The step d was taken whole, with rho = actual / predicted decrease (rho < eta: it was taken
  // shortened, at alpha, after shortened(alpha)).
  virtual void accepted(double rho) = 0;
  virtual void shortened(double alpha) = 0;
  // The step was not taken: narrow the region; false if it cannot narrow further.
  virtual bool rejected() = 0;
  // The region as the trace shows it ("mu 1.0e-02", "radius 3.1e-01").
  virtual std::string state() const = 0;
  // The factorisation the strategy keeps for later steps, no longer of the matrix it was made
  // of (the certificate factorised the shared Factorisation).
  virtual void forget_factor() = 0;
  virtual bool reuses() const { return false; }  // direct steps with the kept factor (FactorReuse)
};

// The strategy of opt.step, factorising with f (the solve's, shared with the certificate),
// counting into counts; reuse: whether the direct step may use the kept factor (newton.cpp
// decides it: FactorReuse, the backend and G).
std::unique_ptr<TrustRegionStrategy> make_strategy(const NewtonOptions& opt, Factorisation& f, StepCounts& counts, bool reuse,
                                                   TrustRegionStrategy::Trace trace);

// The scaling of a shift and of the certificate: D_i = |A_ii|, floored at floor times the
// largest entry of row i (a diagonal that is zero to its row's rounding), and a row of zeros at
// floor times the largest |A_jj| (1 if A is zero).
Eigen::VectorXd diagonal_scaling(const SparseMatrix& A, const std::vector<int>& diagonal_slots, double floor);

}  // namespace fibnet
