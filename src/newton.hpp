// The equilibrium solver (MODEL.md 6): Newton's method on E(q) with a Levenberg-Marquardt
// trust region, so that every accepted step descends on E.
//
// A step is d = -(H + mu S)^-1 g, S = mean|H_ii| I, factorised with Eigen's sparse LDL^T (AMD
// ordering, symbolic analysis once per solve). mu is first raised until every pivot is
// positive, so that d descends; then the step is judged by rho = (E - E(q + d)) / m, with m
// the reduction the quadratic model predicts: accepted if rho >= 1e-4 (then mu / 10 if
// rho > 0.75, mu x 2 if rho < 0.25; mu -> 0 gives Newton's quadratic convergence); otherwise
// the step is shortened to d/2, d/4, d/8 under Armijo's condition before mu is raised (x 4)
// and the matrix factorised again. Near convergence E changes by less than its rounding error, so there a step
// is accepted if it shrinks the residual. Convergence: the residual (Rve::residual, natural
// units: interior forces and the lateral stresses) below tol, times the largest fibre force
// where that exceeds 1 (E_f A), and not below the matrix stress's rounding floor,
// 100 eps G (1 + 2 beta). A failed load step is halved, and starts with mu afresh.
// The certificate (Inertia, below) says whether the equilibrium is stable. A converged saddle
// is left along its direction of negative curvature and the iteration goes on; a saddle is
// never reported as an equilibrium.
#pragma once
#include <Eigen/Core>
#include <string>

#include "factorisation.hpp"
#include "rve.hpp"

namespace fibnet {

// The linear solver of each Newton step: the sparse LDL^T (ours), or the baseline of the
// Barocas lab's public RVE code, conjugate gradients with a diagonal (Jacobi) preconditioner.
enum class LinearSolver { kLdlt, kPcg };

struct NewtonOptions {
  double tol = 1e-10;       // on the residual, natural units (relative to max |F| if > 1)
  int max_iterations = 500; // per load step
  int load_steps = 1;       // initial number of equal steps from lambda_1 = 1
  int max_halvings = 12;    // of a failed load step
  int max_escapes = 20;     // from saddles
  bool verbose = false;     // one line per iteration on stderr
  LinearSolver linear_solver = LinearSolver::kLdlt;
  Backend backend = Backend::kAuto;  // of the factorisation (factorisation.hpp)
  double cg_tolerance = 1e-10;  // relative residual of each PCG solve (baseline only)
};

// The stability certificate. A minimum of E may be degenerate: without the matrix (NoAg) parts
// of the network go slack and their mechanisms make H exactly singular, and the LDL^T of a
// singular matrix, unpivoted, gives no reliable inertia. So the certificate is the inertia of
// H + sigma I, sigma = 1e-9 max|H_ii|: all pivots positive proves lambda_min(H) > -sigma (the
// LDL^T of a positive definite matrix is backward stable). lambda_min is then estimated from
// above by inverse iteration.
struct Inertia {
  int positive = 0, negative = 0;  // pivots of H + sigma I; negative = -1: factorisation failed
  double shift = 0;                // sigma
  double lambda_min = 0;           // estimate of the smallest eigenvalue of H (natural units)
  bool stable() const { return negative == 0; }
};

struct NewtonResult {
  Eigen::VectorXd q;
  double lambda1 = 1;
  bool converged = false;
  std::string reason;       // why not, if not
  int iterations = 0;       // Newton iterations, all load steps and retries
  int load_steps = 0;       // load steps completed
  int halvings = 0;
  int escapes = 0;          // saddle escapes
  double residual = 0, energy = 0;
  Inertia inertia;
  double seconds = 0, seconds_assembly = 0, seconds_factorisation = 0;  // (PCG: time in CG)
  long cg_iterations = 0;
};

NewtonResult solve(const Rve& rve, double lambda1, const NewtonOptions& opt);


}  // namespace fibnet
