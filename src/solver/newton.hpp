// The equilibrium solver (doc/model.md 6): Newton's method on E(q) with a Levenberg-Marquardt
// trust region, so that every accepted step descends on E.
//
// A step is d = -(H + mu S)^-1 g, S = mean|H_ii| I, factorised by the backend
// factorisation.hpp chooses by size (Eigen's sparse LDL^T with AMD ordering, or CHOLMOD's
// supernodal Cholesky; symbolic analysis once per solve), or, at CHOLMOD's sizes, solved with an
// earlier step's factor (FactorReuse, below). mu is first raised until every pivot is
// positive, so that d descends; then the step is judged by rho = (E - E(q + d)) / m, with m
// the reduction the quadratic model predicts: accepted if rho >= 1e-4 (then mu / 10 if
// rho > 0.75, mu x 2 if rho < 0.25; mu -> 0 gives Newton's quadratic convergence); otherwise
// the step is shortened to d/2, d/4, d/8 under Armijo's condition before mu is raised (x 4)
// and the matrix factorised again. Near convergence E changes by less than its rounding error, so there a step
// is accepted if it shrinks the residual. A trial step whose energy is not finite is
// shortened, like one that does not descend. A failed load step is halved, and starts with mu
// afresh.
//
// Convergence. The residual (Rve::residual, natural units) has two parts, each with its bound:
//   interior forces   r_f <= max(tol max(F_max, min(1, S)), floor),
//   lateral stresses  r_s <= max(tol max(Sigma, min(1, S)), floor),
// F_max the largest fibre force, S = |sigma^tot_11| the stress the applied stretch produces at
// the state (the load; Rve::ResidualScale::load), Sigma the larger lateral stress that a free
// face balances (the network's |sigma^col_kk| or the matrix's |sigma^nfm_kk|), floor what the
// residual resolves at all (Rve::residual_scale: the rounding of the forces and of the matrix
// stress). Every force and stress of the problem is of the load's size, and of the size of the
// strain h = lambda_1 - 1 when that is small (S ~ 30 h on the paper's networks): a bound
// absolute in the force unit E_f A accepts the starting guess at h = 1e-8 (a lone fibre in the
// matrix). So tol is relative to the load's scale below E_f A, absolute in E_f A above it (at
// the paper's lambda_1 = 1.1, S = 4.1 to 13: min(1, S) = 1), and relative to the forces and
// stresses each part balances above that (forces of hundreds, at large stretch and B, cannot
// balance to 1e-10 absolute in double precision). The free faces are judged in stress units
// apart: at lambda_1 = 4 a fibre along the loaded axis carries ~6e11 E_f A, and a bound
// relative to it would accept the matrix's lateral stress of the starting guess (~0.05, 8 Pa)
// as zero.
// The answer is then judged itself: the lateral part of the Newton correction
// (H + sigma D)^-1 g, from the certificate's factorisation, is how far lambda_2 and lambda_3 are
// from equilibrium to first order, their uncertainty u. Converged if u <= resolution
// min(|h|, lambda_2, lambda_3), else the iteration goes on. That matters most where the floor
// is a bound (small strains, or a floor raised by fibre lengths that span decades): the floor
// is the worst case of rounding at the stiffest nodes, where it moves nothing, while the same
// residual at a soft node leaves its position, and the lateral stretches, far from the
// equilibrium. If u stops falling (no new least u in unresolved_stall states, or no step
// accepted) before it is that small (rounding, ~ eps |x| / l0 in a fibre of rest length l0,
// outweighs the strain's forces), the solve ends "unresolved": the strain is below what the
// tolerance resolves, and u / resolution is a strain that it resolves.
// The certificate (Inertia, below) says whether the equilibrium is stable. A converged saddle
// is left along its direction of negative curvature and the iteration goes on; a saddle is
// never reported as an equilibrium.
#pragma once
#include <Eigen/Core>
#include <string>

#include "factorisation.hpp"
#include "options.hpp"
#include "rve.hpp"
#include "trust_region.hpp"

namespace fibnet {

// How a solve ended: the solution's `status` field (and fn-solve --outcome's). Only kConverged
// is an answer: a certified minimum with lambda_2 and lambda_3 determined.
enum class Status {
  kConverged,            // "converged"
  kMaxIterations,        // "max_iterations": no convergence in the iterations allowed
  kNoDescent,            // "no_descent": no step decreases E (the shift reached mu_max)
  kNotPositiveDefinite,  // "not_positive_definite": no shift made H + mu S positive definite
  kSaddle,               // "saddle": converged to a saddle and could not leave it
  kNonFinite,            // "nonfinite": E, or a number of the result, is not finite
  kCollapsed,            // "collapsed": without matrix, the free faces close with E decreasing
  kUndetermined,         // "undetermined": a lateral stretch costs no energy (J, nu undefined)
  kUnresolved,           // "unresolved": the strain is below what the tolerance resolves (above)
};
const char* status_name(Status s);

// The stability certificate, in the units of the problem itself. Fibre rest lengths span
// decades (7.5e4 on the paper's networks, more at scale), so H's diagonal does too, and a shift
// relative to its largest entry proves nothing about the soft degrees of freedom. The test is
// therefore made on the Jacobi-scaled Hessian  Hs = D^-1/2 H D^-1/2,  D = diag(max(|H_ii|, d_i)),
// d_i = 1e-12 max_j |H_ij| (a diagonal zero to its row's rounding), and 1e-12 max|H_ii| for a
// row of zeros (which stays a zero row, as it is in a PSD matrix):
//   LDL^T of H + sigma D with every pivot positive  <=>  Hs + sigma I positive definite
//   <=>  x^T H x > -sigma x^T D x for every x,
// i.e. no direction has negative curvature beyond sigma = 1e-9 of its own stiffness. A
// minimum may be degenerate (NoAg: slack parts are exact mechanisms, Hs singular); sigma
// separates those zero eigenvalues, which rounding blurs to ~n eps, from a saddle. The
// smallest eigenvalue of Hs is then estimated from above by inverse iteration.
// The reported unknowns lambda_2, lambda_3 must also be determined: with G = 0 a network may
// leave a lateral stretch free (a lone fibre along axis 1). Their stiffness is the Schur
// complement S of H on (lambda_2, lambda_3), interior nodes relaxed; computed from the
// factorisation of H + sigma D (two solves), scaled by D, at two shifts sigma and 100 sigma: a
// free stretch (a null vector of H reaching the lateral unknowns) has S proportional to the
// shift, a determined one has S independent of it.
struct Inertia {
  int positive = 0, negative = 0;  // pivots of H + sigma D; negative = -1: factorisation failed
  double shift = 0;                // sigma, in units of Hs (relative to each dof's stiffness)
  double lambda_min = 0;           // estimate of the smallest eigenvalue of Hs
  double lateral = 0;              // smallest eigenvalue of the scaled Schur complement, at sigma
  double lateral_ratio = 1;        // that eigenvalue at sigma over that at 100 sigma
  int factorisations = 0;          // made for it: 1, or 2 with the second shift
  double correction = 0;           // max |lateral part of (H + sigma D)^-1 g|, when solve() certifies
  bool stable() const { return negative == 0; }
  bool determined(const SolverConstants& c = {}) const { return lateral_ratio > c.determined_ratio; }
};

struct NewtonResult : StepCounts {  // (the linear algebra's counts: trust_region.hpp)
  Eigen::VectorXd q;
  double lambda1 = 1;
  Status status = Status::kMaxIterations;
  std::string reason;       // why not, if not converged
  bool converged() const { return status == Status::kConverged; }
  int iterations = 0;       // Newton iterations, all load steps and retries
  int load_steps = 0;       // load steps completed
  int halvings = 0;
  int escapes = 0;          // saddle escapes
  double residual = 0, energy = 0;  // the residual's larger part (Rve::Residual) ...
  double residual_force = 0, residual_stress = 0;  // ... and each part
  double bound_force = 0;   // the bounds its parts met: max(tol max(F_max, min(1, S)), floor) ...
  double bound_stress = 0;  // ... and max(tol max(Sigma_lat, min(1, S)), floor) (above)
  double floor = 0;         // the residual's rounding floor at the solution
  Inertia inertia;
  double seconds = 0, seconds_assembly = 0;  // the solve, and in it: the assembly of E, g, H (and H+) ...
  double seconds_trial = 0;        // ... the trial steps' energies (and residuals, near convergence) ...
  double seconds_scale = 0;        // ... the residual's scale and floor ...
  double seconds_certificate = 0;  // ... the certificate (its factorisation, inverse iteration, lateral solves)
  bool reuse = false;         // whether direct steps could use the kept factor (FactorReuse, as it applied)
  Backend backend = Backend::kEigenLdlt;  // of the factorisation, as chosen by size
  int threads = 1;                        // the threads of its last factorisation (CHOLMOD), else 1 ...
  int thread_limit = 1;                   // ... of at most these
  int ranks = 1;                          // the MPI ranks the multigrid preconditioner ran on (mpirun -np)
  Ordering ordering = Ordering::kAmd;     // its fill-reducing ordering
  double flops = 0;                       // per factorisation (CHOLMOD's count; 0 for the LDL^T)
  double factor_nonzeros = 0;             // in its factor
};

// Where a solve starts: by default the stress-free reference (lambda_1 = 1, every node affine);
// or a state q at lambda_1 = lambda1 (a warm start: Rve::state of a State file), from which the
// load steps go on to the lambda_1 asked for.
struct Start {
  Eigen::VectorXd q;
  double lambda1 = 1;
};

NewtonResult solve(const Rve& rve, double lambda1, const NewtonOptions& opt, const Start* start = nullptr);

// The certificate of the state q at lambda1, as solve() makes it at convergence.
Inertia certify(const Rve& rve, const Eigen::VectorXd& q, double lambda1, const FactorisationOptions& f = {},
                const SolverConstants& c = {});


}  // namespace fibnet
