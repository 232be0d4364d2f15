// Every choice of a solve, in the style of Ceres' Solver::Options (newton.hpp solves with them):
// the steps, the linear algebra, the constants with their reasons. The tools set these, and
// the defaults are the study's (fn-solve's options take theirs from here, tol from the
// parameter table); validate() checks every field before anything is solved.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "factorisation.hpp"
#include "names.hpp"
#include "parameters.hpp"

namespace fibnet {

// The step of each iteration (trust_region.hpp): a direct step, d = -(B + mu S)^-1 g with one
// factorisation (Levenberg-Marquardt); or a truncated conjugate-gradient step on the true
// Hessian inside a trust region, following negative curvature to its boundary (Steihaug-Toint),
// preconditioned.
// Or the Levenberg-Marquardt step on the true Hessian, (H + mu S) d = -g, solved by conjugate
// gradients preconditioned by a factor of H+ + mu' S kept while it serves: where H + mu S is not
// positive definite the iterations meet negative curvature and stop there, with the iterate so
// far or the convex part's step, so that no factorisation fails.
enum class StepKind { kDirect, kRegularisedCg, kTruncatedCg };
inline constexpr auto kStepKindNames = names(std::pair{StepKind::kDirect, "direct"}, std::pair{StepKind::kRegularisedCg, "regularised-cg"},
                                             std::pair{StepKind::kTruncatedCg, "truncated-cg"});

// The direct step's matrix B: the Hessian H, its shift raised until H + mu S is positive
// definite (each failure a factorisation), or its convex part H+ (rve.hpp), positive definite
// for any mu > 0, so that no factorisation fails.
enum class StepMatrix { kHessian, kConvex };
inline constexpr auto kStepMatrixNames = names(std::pair{StepMatrix::kHessian, "hessian"}, std::pair{StepMatrix::kConvex, "convex"});

// The shift's scaling S: mean |B_ii| I (Levenberg's: one shift for every unknown), or diag(B)
// floored (Marquardt's: each unknown's shift against its own stiffness, which spans as many
// decades as the fibres' lengths and forces do).
enum class Scaling { kMean, kDiagonal };
inline constexpr auto kScalingNames = names(std::pair{Scaling::kMean, "mean"}, std::pair{Scaling::kDiagonal, "diagonal"});

// The CG steps' preconditioner M (preconditioner.hpp): a factor of H+ + mu S, kept
// while it serves; an incomplete Cholesky factor of it; a V-cycle of algebraic multigrid
// (hypre's BoomerAMG); its diagonal (Jacobi).
enum class PreconditionerKind { kFactor, kIncompleteCholesky, kAmg, kAmgScalar, kJacobi };
inline constexpr auto kPreconditionerNames = names(std::pair{PreconditionerKind::kFactor, "factor"},
                                                   std::pair{PreconditionerKind::kIncompleteCholesky, "ichol"},
                                                   std::pair{PreconditionerKind::kAmg, "amg"},
                                                   std::pair{PreconditionerKind::kAmgScalar, "amg-scalar"},
                                                   std::pair{PreconditionerKind::kJacobi, "jacobi"});

// The direct step's linear solver: the sparse factorisation (ours), or the baseline of the
// Barocas lab's public RVE code, conjugate gradients with a diagonal (Jacobi) preconditioner.
enum class LinearSolver { kLdlt, kPcg };
inline constexpr auto kLinearSolverNames = names(std::pair{LinearSolver::kLdlt, "ldlt"}, std::pair{LinearSolver::kPcg, "pcg"});

// Whether a direct step may be solved with the factor of an earlier one (krylov.hpp: conjugate
// gradients preconditioned by it, refactorising when they do not converge in
// SolverConstants::reuse_iterations, or when the shift has fallen below the factor's own / 2).
// kAuto: where the backend is CHOLMOD (large systems, where a factorisation costs many solves
// with it) and there is a matrix (G > 0): without it the steps taken change which of a network's
// minima the descent reaches (make bench, section 3b), and the studies' NoAg answers would change
// with them. (A weak matrix may leave several minima too; the groups' 110 and 720 Pa reach the
// same one: tests/test_krylov.cpp, tests/pipeline/reuse.sh, section 3b.)
enum class FactorReuse { kAuto, kOff, kOn };
inline constexpr auto kFactorReuseNames = names(std::pair{FactorReuse::kAuto, "auto"}, std::pair{FactorReuse::kOff, "off"}, std::pair{FactorReuse::kOn, "on"});

// The solver's constants, each with its reason; the defaults made every result of the project.
struct SolverConstants {
  // The Levenberg-Marquardt shift mu (of S, Scaling).
  double mu0 = 0.1;          // first shift from the reference state, which is singular (slack fibres)
  double mu_min = 1e-8;      // below it the shift is 0 (of H+: mu_min, which may be singular): Newton's own step
  double mu_max = 1e12;      // above it the step is a vanishing gradient step: give up
  double up = 4;             // mu x up after a rejected step or a failed positive-definiteness test
  double down = 10;          // mu / down after a very good step ...
  double grow = 2;           // ... and mu x grow after a poor or a shortened one
  double pd_memory = 2;      // never back below pd_memory x the recent shift that was not positive definite
  double mean_floor = 1e-300;  // added to mean |H_ii| (an H of zeros: any shift will do)
  // Accepting a step: rho = actual / predicted decrease of E.
  double eta = 1e-4;         // accepted if rho >= eta (a descent, not merely a non-increase)
  double rho_good = 0.75;    // the model predicted well: trust it more (mu / down, the radius x radius_grow)
  double rho_poor = 0.25;    // poorly: trust it less (mu x grow, the radius x radius_shrink)
  double armijo_min = 0.125; // a rejected step is shortened to 1/2, 1/4, 1/8 (Armijo) before a new factorisation
  double armijo_min_nonfinite = 1.0 / 1024;  // further when it left the admissible set (E infinite)
  double noise = 1e-15;      // |dE| / |E| below which energy differences are rounding: judge by the residual
  // Leaving a saddle: steps along the direction of most negative curvature, halved from the first.
  double escape_first = 0.05, escape_last = 1e-8;  // (of the direction scaled to max |d_i| = 1)
  // G = 0: a lateral stretch below this ends the solve as a collapse (see newton.cpp).
  double collapse = 1e-3;
  // A step with the kept factor (FactorReuse): conjugate gradients preconditioned by it, to the
  // relative residual min(reuse_forcing, r / scale) in the preconditioner's norm (r the Newton
  // residual, scale its bound's: an inexact Newton step, exact enough to converge quadratically),
  // in at most reuse_iterations (each a multiplication by H + mu S and a solve with the factor),
  // else a factorisation.
  double reuse_forcing = 0.01;
  int reuse_iterations = 8;
  double reuse_shift = 2;  // a kept factor of H + mu S serves shifts down to mu / reuse_shift (newton.cpp)
  // The truncated-CG step (StepKind::kTruncatedCg): its forcing term (as reuse_forcing), the
  // iterations it may take, the radius' updates, and its preconditioner's shift (of S: H+ is
  // singular where fibres are slack) and how long a kept factor serves (refactorised when a step
  // took more than cg_refresh iterations; 0: every step).
  double cg_forcing = 0.01;
  int cg_iterations = 200;
  double radius_grow = 2, radius_shrink = 0.25;
  double radius_min = 1e-14;  // of the first radius: below it no step descends (no_descent)
  double preconditioner_shift = 1e-6;
  int cg_refresh = 10;
  double amg_strong_threshold = 0.5;  // BoomerAMG's strength of connection (of a row's largest): hypre's advice in 3D
  double cg_shift_ratio = 10;  // the regularised step's factor of H+ + mu' S serves shifts down to mu' / cg_shift_ratio
  // The certificate (Inertia, newton.hpp).
  double certificate_shift = 1e-9;   // sigma, in units of the Jacobi-scaled Hessian
  double diagonal_floor = 1e-12;     // of its row's largest entry: where a diagonal entry is zero
  int inverse_iterations = 12;       // for the estimate of lambda_min(Hs)
  double determined_lateral = 1e-4;  // a scaled lateral stiffness above it needs no second shift
  double second_shift = 100;         // the second shift, in units of sigma
  double determined_ratio = 0.1;     // lateral(sigma) / lateral(100 sigma) above it: determined
  // The lateral stretches' uncertainty (the Newton correction) must be below this fraction of
  // min(strain, lambda_2, lambda_3): Poisson's ratio to ~1e-5 relative. (A lateral stretch is
  // itself a double: at h = 1e-10, resolved to eps / h = 2e-6.)
  double resolution = 1e-5;
  int unresolved_stall = 4;  // states without a new least uncertainty: rounding's limit (unresolved)
  // True if every constant is in its range; else false, with the first that is not in *why.
  bool validate(std::string* why) const;
};

struct NewtonOptions {
  double tol = parameter("tol").value;  // on the residual, natural units (relative to the load's scale: newton.hpp)
  int max_iterations = 500; // per load step
  int load_steps = 1;       // initial number of equal steps from lambda_1 = 1
  int max_halvings = 12;    // of a failed load step
  int max_escapes = 20;     // from saddles
  // The trace: called with a line for each Newton iteration and trust-region event (a step taken
  // or refused, a shift that failed its factorisation, an escape from a saddle), empty for none
  // (fn-solve --verbose prints each line on stderr; a test reads them).
  std::function<void(const std::string&)> trace;
  StepKind step = StepKind::kDirect;
  StepMatrix matrix = StepMatrix::kHessian;    // of the direct step
  Scaling scaling = Scaling::kMean;            // of the shift (direct) or the preconditioner's shift (truncated CG)
  PreconditionerKind preconditioner = PreconditionerKind::kFactor;  // of the truncated- and regularised-CG steps
  LinearSolver linear_solver = LinearSolver::kLdlt;          // of the direct step
  FactorReuse reuse = FactorReuse::kAuto;                    // of the direct step
  FactorisationOptions factorisation;  // backend, ordering, threads (factorisation.hpp)
  double cg_tolerance = 1e-10;  // relative residual of each PCG solve (baseline only)
  SolverConstants c;
  // True if every option and constant is in its range; else false, with the first that is not in *why.
  bool validate(std::string* why) const;
};

// The solve's choices as command-line flags (fn-solve), each declared once: its flag, its default
// (NewtonOptions{}'s, spelled by its Names table), what it does, and how a value given sets the
// options. The tool makes its command line of the table and reads it back through it, so that a
// flag's name, default, choices and field cannot drift apart.
struct SolverFlag {
  const char* flag;          // "step"
  std::string default_text;  // "direct"
  std::string doc;           // the help text
  // Sets o from the value as given: "" if it is admissible, else the refusal without the flag
  // ("must be direct, regularised-cg or truncated-cg, got 'x'").
  std::function<std::string(const std::string& value, NewtonOptions& o)> set;
};
const std::vector<SolverFlag>& solver_flags();

}  // namespace fibnet
