#include "newton.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <limits>

#include "cores.hpp"
#include "error.hpp"
#include "factorisation.hpp"
#include "format.hpp"
#include "preconditioner.hpp"
#include "trust_region.hpp"

namespace fibnet {

namespace {

using Clock = std::chrono::steady_clock;
std::string brief(double x) {  // a number in a message
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2g", x);
  return buf;
}
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Without the matrix (G = 0), a lateral stretch below SolverConstants::collapse ends the solve:
// the RVE's free sides have closed to a thousandth of their width and still E decreases. Under
// a stretch large enough for the fibres' exponential stiffness to dominate the compressed
// fibres' bounded resistance (|F| < (1 - exp(-B/2)) / B), shortening the sides shortens every fibre, and the
// network's energy, bounded at J = 0, falls all the way there: there is no equilibrium with free
// faces to report. (With a matrix, J -> 0 costs infinite energy and an equilibrium exists; for
// the stiff cases of make stability it has lambda_2 ~ G^0.4 -> 0 as G -> 0, the evidence that
// G = 0 collapses.)

// The certificate (see newton.hpp): the inertia of H + sigma D, and when it is positive
// definite, the smallest eigenvalue of Hs, the lateral stiffness at sigma and 100 sigma, and
// (given the gradient g) the lateral part of the Newton correction (H + sigma D)^-1 g.
Inertia certify(Factorisation& f, const SparseMatrix& H, const std::vector<int>& diag_slots, const SolverConstants& c, const Eigen::VectorXd* g = nullptr) {
  Inertia in;
  const Eigen::Index n = H.rows();
  // D (diagonal_scaling): per row, because the stiffnesses span as many decades as the fibres'
  // forces do: at lambda_1 = 10 a fibre's stiffness reaches 1e82 E_f A, and a floor relative to
  // the largest diagonal would make the matrix's lateral stiffness (~G) look like a zero row.
  const Eigen::VectorXd D = diagonal_scaling(H, diag_slots, c.diagonal_floor);
  in.shift = c.certificate_shift;
  auto shifted = [&](double sigma) {
    SparseMatrix A = H;
    for (Eigen::Index i = 0; i < n; ++i) A.valuePtr()[diag_slots[i]] += sigma * D[i];
    return A;
  };
  // The smallest eigenvalue of the scaled Schur complement of A on the last two unknowns:
  // S^-1 is the trailing 2x2 block of A^-1.
  auto lateral = [&]() {
    Eigen::Matrix2d M;
    for (int c = 0; c < 2; ++c) {
      const Eigen::VectorXd x = f.solve(Eigen::VectorXd::Unit(n, n - 2 + c));
      M.col(c) = x.tail(2);
    }
    const Eigen::Vector2d s = D.tail(2).cwiseSqrt();
    const Eigen::Matrix2d Ms = s.asDiagonal() * (0.5 * (M + M.transpose())) * s.asDiagonal();  // = Ss^-1
    return 1 / Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(Ms, Eigen::EigenvaluesOnly).eigenvalues()[1];
  };
  const SparseMatrix A = shifted(in.shift);
  ++in.factorisations;
  if (!f.factorise(A)) {
    in.negative = f.negative_pivots();
    in.positive = in.negative < 0 ? 0 : static_cast<int>(n) - in.negative;
    return in;
  }
  in.positive = static_cast<int>(n);
  // Inverse iteration on Hs + sigma I = D^-1/2 A D^-1/2: its Rayleigh quotient, less sigma,
  // bounds lambda_min(Hs) from above; positive definiteness bounds it below by -sigma.
  const Eigen::VectorXd s = D.cwiseSqrt();
  Eigen::VectorXd y = Eigen::VectorXd::Ones(n).normalized();
  for (int k = 0; k < c.inverse_iterations; ++k) y = s.cwiseProduct(f.solve(s.cwiseProduct(y))).normalized();
  const Eigen::VectorXd z = y.cwiseQuotient(s);
  in.lambda_min = z.dot(A.selfadjointView<Eigen::Lower>() * z) - in.shift;
  in.lateral = lateral();
  if (g) in.correction = f.solve(*g).tail(2).cwiseAbs().maxCoeff();
  // A free stretch has lateral ~ K sigma with K = O(1) (the stiffness-weighted share of the
  // interior in its null vector); far above that it is determined without the second shift.
  if (in.lateral < c.determined_lateral && (++in.factorisations, f.factorise(shifted(c.second_shift * in.shift))))
    in.lateral_ratio = in.lateral / lateral();
  return in;  // (the factorisation is no longer needed: the solve ends here)
}

// One Newton solve at a fixed lambda_1, from q. Mutates q and counters in res.
// Why an answer at the rounding floor is not yet resolved: the smallest of the strain and the
// lateral stretches (scale) against the least uncertainty u reached.
std::string unresolved_reason(double l1, double scale, double u, double floor, double resolution) {
  const double strain = std::abs(l1 - 1);
  if (scale < strain)
    return "the lateral stretches (down to " + brief(scale) + ") are below what the tolerance resolves: with the residual at its rounding floor (" +
           brief(floor) + "), they are uncertain by " + brief(u) + ", " + brief(u / scale) + " of themselves (resolved: below " +
           brief(resolution) + "), so J and the stresses are not determined";
  return "the strain " + brief(l1 - 1) + " is below what the tolerance resolves: with the residual at its rounding floor (" + brief(floor) +
         "), lambda_2 and lambda_3 are uncertain by " + brief(u) + ", " + brief(u / strain) + " of the strain (resolved: below " + brief(resolution) +
         "); if that uncertainty does not change with the strain, a strain above about " + brief(u / resolution) + " resolves";
}

// How an iteration's step went: taken (the iteration goes on), or why none could be.
enum class StepStatus { kTaken, kNotPositiveDefinite, kNoDescent };

class Iteration {
 public:
  Iteration(const Rve& rve, const NewtonOptions& opt, NewtonResult& res)
      : rve_(rve), opt_(opt), c_(opt.c), res_(res), factor_(opt.factorisation, rve.pattern()),  // analysed once
        strategy_(make_strategy(opt, factor_, res, reuses(opt, factor_, rve), trace())) {}

  // One Newton solve at lambda_1 = l1, from q (mutated); warm: from near an equilibrium (a warm
  // start), where Newton's own step is the one to take.
  Status run(Eigen::VectorXd& q, double l1, std::string& why, bool warm) {
    double E = assemble(q, l1);
    strategy_->start(warm);  // a new load step (or a retry of a failed one) starts afresh
    Resolution resolution;
    for (int it = 0;; ++it) {
      if (!std::isfinite(E)) {
        why = "non-finite energy";
        return Status::kNonFinite;
      }
      residual_ = rve_.residual(q, l1, g_);
      res_.residual = residual_.max(), res_.residual_force = residual_.force, res_.residual_stress = residual_.stress;
      bool unresolved = false;
      if (converged(q, l1)) {
        const Verdict v = judge_answer(q, l1, E, resolution, why);
        if (v == Verdict::kAnswer) {
          res_.energy = E;
          return Status::kConverged;
        }
        if (v == Verdict::kEscaped) {
          E = assemble(q, l1);
          continue;
        }
        if (v == Verdict::kSaddle) return Status::kSaddle;
        if (v == Verdict::kStalled) return Status::kUnresolved;
        unresolved = true;  // (Verdict::kUnresolved: the iteration goes on)
      }
      if (it >= opt_.max_iterations) {
        if (unresolved) return Status::kUnresolved;
        why = "no convergence in " + std::to_string(opt_.max_iterations) + " iterations (residual " + fmt(res_.residual) + ")";
        return Status::kMaxIterations;
      }
      ++res_.iterations;
      std::string failed;
      const StepStatus s = step(q, l1, E, it, failed);  // into trial_: the step taken
      if (s != StepStatus::kTaken) {
        if (unresolved) {
          why += " (no step reduces that uncertainty: " + failed + ")";
          return Status::kUnresolved;
        }
        why = failed;
        return s == StepStatus::kNotPositiveDefinite ? Status::kNotPositiveDefinite : Status::kNoDescent;
      }
      q = trial_;
      E = assemble(q, l1);
      if (collapsed(q, l1, why)) return Status::kCollapsed;
    }
  }

  const Factorisation& factorisation() const { return factor_; }
  bool reuses() const { return strategy_->reuses(); }

 private:
  // ---- at a state that meets the residual's bounds: the answer judged itself (newton.hpp) ----

  // What the state is: the answer; a saddle left along its negative curvature (the iteration
  // goes on from there), or one that could not be left; not yet resolved (the iteration goes on),
  // or not resolved and no longer resolving (rounding's limit).
  enum class Verdict { kAnswer, kEscaped, kSaddle, kUnresolved, kStalled };
  // The least uncertainty reached among the unresolved states, and the states since it fell.
  struct Resolution {
    double least = std::numeric_limits<double>::infinity();
    int stalled = 0;
  };

  // Certify the state; leave a saddle; judge the lateral stretches' uncertainty u (the lateral
  // part of the Newton correction) against the resolution: Poisson's ratio (u against the
  // strain) and J and the stresses (u against each lateral stretch: at a large stretch the
  // sides may close to lambda ~ 1e-6) both to 1e-5. Judged at every convergence, not only where
  // the floor binds: a residual below its bound says little where the lateral stretches are
  // soft against the forces it weighs.
  Verdict judge_answer(Eigen::VectorXd& q, double l1, double E, Resolution& r, std::string& why) {
    const auto t = Clock::now();
    res_.inertia = certify(factor_, H_, rve_.diagonal_slots(), c_, &g_);
    res_.seconds_certificate += since(t);
    res_.factorisations += res_.inertia.factorisations;
    strategy_->forget_factor();  // (the certificate's factor is of H + sigma D: a later step factorises afresh)
    if (res_.inertia.negative != 0) {
      if (res_.inertia.negative > 0 && res_.escapes < opt_.max_escapes && escape(q, l1, E)) {
        ++res_.escapes;
        return Verdict::kEscaped;
      }
      why = "converged to a saddle (" + std::to_string(res_.inertia.negative) + " eigenvalues below -" + fmt(res_.inertia.shift) + ") and could not leave it";
      return Verdict::kSaddle;
    }
    const Eigen::Vector3d l = rve_.stretches(q, l1);
    const double strain = std::abs(l1 - 1), u = res_.inertia.correction;
    const double scale = std::min({strain, l[rve_.free_axis(0)], l[rve_.free_axis(1)]});
    if (u <= c_.resolution * scale) return Verdict::kAnswer;
    // Newton's steps shrink u until rounding dominates, where it only fluctuates: a few states
    // without a new least u are at that limit.
    if (u < r.least) {
      r.least = u;
      r.stalled = 0;
    }
    why = unresolved_reason(l1, scale, r.least, res_.floor, c_.resolution);
    return ++r.stalled > c_.unresolved_stall ? Verdict::kStalled : Verdict::kUnresolved;
  }

  // Without the matrix, the free faces closing with E still falling (see above).
  bool collapsed(const Eigen::VectorXd& q, double l1, std::string& why) const {
    const Eigen::Vector3d l = rve_.stretches(q, l1);
    if (rve_.matrix_law().G != 0 || std::min(l[rve_.free_axis(0)], l[rve_.free_axis(1)]) >= c_.collapse) return false;
    why = "lateral collapse: the free faces close (lambda_" + std::to_string(rve_.free_axis(0) + 1) + " = " + fmt(l[rve_.free_axis(0)]) + ", lambda_" +
          std::to_string(rve_.free_axis(1) + 1) + " = " + fmt(l[rve_.free_axis(1)]) + ") with E still decreasing: no equilibrium at lambda_1 = " + fmt(l1);
    return true;
  }

  // ---- a step -----------------------------------------------------------------------------

  // One step taken into trial_: the strategy's step, judged against the quadratic model of the
  // true Hessian, shortened if need be, and the region adapted to how well the model predicted
  // the change in E.
  StepStatus step(const Eigen::VectorXd& q, double l1, double E, int it, std::string& why) {
    for (;;) {
      const StepInput in{H_, H_plus_, g_, rve_.diagonal_slots(), rve_.unknown_axes(), forcing()};
      const StepOutcome o = strategy_->compute(in, d_);
      if (o == StepOutcome::kNotPositiveDefinite) {
        why = "Hessian could not be made positive definite";
        return StepStatus::kNotPositiveDefinite;
      }
      if (o == StepOutcome::kExhausted) {
        why = "no step decreases E (residual " + fmt(res_.residual) + ")";
        return StepStatus::kNoDescent;
      }
      const double gd = g_.dot(d_);
      const Trial t = judge(q, l1, E, gd);
      if (opt_.trace)
        opt_.trace(strf("newton: lambda1 %.6f it %3d E %.17g force %.3e (bound %.3e) stress %.3e (bound %.3e) %s rho %.3g%s", l1, it, E,
                        residual_.force, res_.bound_force, residual_.stress, res_.bound_stress, strategy_->state().c_str(), t.rho,
                        t.accept ? "" : " (rejected)"));
      if (t.accept) {
        strategy_->accepted(t.rho);
        return StepStatus::kTaken;
      }
      if (const double alpha = shorten(q, l1, gd, std::isfinite(t.dE)); alpha > 0) {
        strategy_->shortened(alpha);
        strategy_->accepted(t.rho);
        return StepStatus::kTaken;
      }
      if (!strategy_->rejected()) {
        why = "no step decreases E (residual " + fmt(res_.residual) + ")";
        return StepStatus::kNoDescent;
      }
    }
  }

  // The forcing term of an inexact step: min(c, tol times the residual over its bound), so that
  // it falls with the residual and the convergence stays quadratic (Eisenstat and Walker).
  double forcing() const { return opt_.tol * relative(residual_); }

  // The full step q + d: accepted if E falls by at least eta of what the model predicts, or,
  // where the change is below what even the differences resolve, if the residual shrinks.
  struct Trial {
    double dE, rho;
    bool accept;
  };
  Trial judge(const Eigen::VectorXd& q, double l1, double E, double gd) {
    const auto t0 = Clock::now();
    const Trial t = judge_untimed(q, l1, E, gd);
    res_.seconds_trial += since(t0);
    return t;
  }
  Trial judge_untimed(const Eigen::VectorXd& q, double l1, double E, double gd) {
    const double dHd = d_.dot(H_.selfadjointView<Eigen::Lower>() * d_);
    double predicted = -(gd + 0.5 * dHd);
    if (!(predicted > 0)) predicted = -0.5 * gd;
    trial_ = q + d_;
    const double dE = rve_.energy_change(q, trial_, l1);
    const double rho = -dE / predicted;
    bool accept = std::isfinite(dE) && rho >= c_.eta;
    if (!accept && std::isfinite(dE) && dE <= std::max(c_.noise * std::abs(E), energy_noise_)) {
      rve_.evaluate(trial_, l1, &gt_, nullptr);
      accept = relative(rve_.residual(trial_, l1, gt_)) < relative(residual_);
    }
    return {dE, rho, accept};
  }

  // Before a narrower region, shorter steps along d (Armijo on E): cheaper, and the direction is
  // usually good where the model's step is too long, or leaves the admissible set (a lateral
  // stretch through 0, an overflowing fibre energy). The step length taken, or 0.
  double shorten(const Eigen::VectorXd& q, double l1, double gd, bool finite) {
    const auto t = Clock::now();
    const double alpha = shortened_step(q, l1, gd, finite);
    res_.seconds_trial += since(t);
    return alpha;
  }
  double shortened_step(const Eigen::VectorXd& q, double l1, double gd, bool finite) {
    for (double alpha = 0.5; alpha >= (finite ? c_.armijo_min : c_.armijo_min_nonfinite); alpha *= 0.5) {
      trial_ = q + alpha * d_;
      const double dEa = rve_.energy_change(q, trial_, l1);
      if (std::isfinite(dEa) && dEa < 0 && dEa <= c_.eta * alpha * gd) return alpha;
    }
    return 0;
  }

  // ---- convergence ------------------------------------------------------------------------

  // The residual's bounds (newton.hpp), one per part: the interior forces against tol times the
  // larger of the largest fibre force and the load's stress (the latter counted up to E_f A);
  // the lateral stresses against tol times the larger of the lateral stresses the faces
  // balance (the network's and the matrix's) and the same load's scale, so that a face is free
  // in stress units whatever the fibres carry along the loaded axis. Neither below what the
  // residual resolves (its rounding floor, Rve::residual_scale). One floor for both parts: a
  // node's force imbalance at its floor reaches the boundary's forces through the fibres that
  // carry it (a 1e-11 fibre in a chain to a face leaves the lateral stresses uncertain by its
  // own floor).
  bool converged(const Eigen::VectorXd& q, double l1) {
    const auto t = Clock::now();
    const Rve::ResidualScale rs = rve_.residual_scale(q, l1);
    res_.seconds_scale += since(t);
    res_.floor = rs.floor;
    energy_noise_ = rs.energy_noise;
    const double load = std::min(1.0, rs.load);
    res_.bound_force = std::max(opt_.tol * std::max(rs.max_force, load), rs.floor);
    res_.bound_stress = std::max(opt_.tol * std::max(rs.lateral_stress, load), rs.floor);
    return residual_.force < res_.bound_force && residual_.stress < res_.bound_stress;
  }
  // The residual against its bounds, part by part (below 1: converged, to the residual).
  double relative(const Rve::Residual& r) const {
    constexpr double tiny = std::numeric_limits<double>::min();
    return std::max(r.force / (res_.bound_force + tiny), r.stress / (res_.bound_stress + tiny));
  }

  double assemble(const Eigen::VectorXd& q, double l1) {
    auto t = Clock::now();
    const bool convex = opt_.step != StepKind::kDirect || opt_.matrix == StepMatrix::kConvex;
    double E = rve_.evaluate(q, l1, &g_, &H_, convex ? &H_plus_ : nullptr);
    res_.seconds_assembly += since(t);
    return E;
  }

  // Move along the direction of most negative curvature of the certificate's LDL^T: for the most
  // negative pivot d_i, y with L^T y = e_i gives d = P^-1 y with d^T (H + sigma D) d = d_i < 0.
  // The descent is judged by energy_change() (accurate relative to itself) against what it
  // resolves here, not by two energies whose difference may be below their rounding (a small
  // strain under a stiff matrix).
  bool escape(Eigen::VectorXd& q, double l1, double E) {
    Eigen::VectorXd d = factor_.negative_curvature_direction();
    if (g_.dot(d) > 0) d = -d;
    d /= d.cwiseAbs().maxCoeff();
    for (double alpha = c_.escape_first; alpha > c_.escape_last; alpha *= 0.5) {
      Eigen::VectorXd trial = q + alpha * d;
      const double dE = rve_.energy_change(q, trial, l1);
      if (opt_.trace) opt_.trace(strf("escape: alpha %g E %.17g, change %.6g (resolved to %.3g)", alpha, E, dE, energy_noise_));
      if (std::isfinite(dE) && dE < -energy_noise_) {
        q = trial;
        return true;
      }
    }
    return false;
  }

  // Whether direct steps may use the kept factor (FactorReuse): on, or auto where the backend is
  // CHOLMOD and there is a matrix (options.hpp).
  static bool reuses(const NewtonOptions& opt, const Factorisation& f, const Rve& rve) {
    return opt.reuse == FactorReuse::kOn ||
           (opt.reuse == FactorReuse::kAuto && f.backend() == Backend::kCholmod && rve.matrix_law().G > 0);
  }
  TrustRegionStrategy::Trace trace() const {
    if (!opt_.trace) return nullptr;
    return [this](const std::string& line) { opt_.trace("newton: " + line); };
  }

  const Rve& rve_;
  const NewtonOptions& opt_;
  const SolverConstants& c_;
  NewtonResult& res_;
  Factorisation factor_;
  std::unique_ptr<TrustRegionStrategy> strategy_;
  SparseMatrix H_, H_plus_;
  Eigen::VectorXd g_, gt_, d_, trial_;
  Rve::Residual residual_;    // at the current state
  double energy_noise_ = 0;   // what energy_change() resolves at the current state
};

}  // namespace

namespace {
// The first of the checks that fails, into *why: each "name: must be ..., got x".
struct Checks {
  std::string* why;
  bool ok = true;
  void operator()(bool holds, const char* name, const std::string& rule, double got) {
    if (ok && !holds) {
      ok = false;
      if (why) *why = std::string(name) + " must be " + rule + ", got " + fmt(got);
    }
  }
};
}  // namespace

bool SolverConstants::validate(std::string* why) const {
  Checks check{why};
  check(mu0 > 0, "mu0", "> 0", mu0);
  check(mu_min > 0 && mu_min < mu_max, "mu_min", "in (0, mu_max)", mu_min);
  check(up > 1, "up", "> 1", up);
  check(down > 1, "down", "> 1", down);
  check(grow > 1, "grow", "> 1", grow);
  check(pd_memory >= 1, "pd_memory", ">= 1", pd_memory);
  check(mean_floor >= 0, "mean_floor", ">= 0", mean_floor);
  check(eta > 0 && eta < rho_poor, "eta", "in (0, rho_poor)", eta);
  check(rho_poor < rho_good && rho_good < 1, "rho_good", "in (rho_poor, 1)", rho_good);
  check(armijo_min > 0 && armijo_min <= 0.5, "armijo_min", "in (0, 0.5]", armijo_min);
  check(armijo_min_nonfinite > 0 && armijo_min_nonfinite <= armijo_min, "armijo_min_nonfinite", "in (0, armijo_min]", armijo_min_nonfinite);
  check(noise >= 0 && noise < 1, "noise", "in [0, 1)", noise);
  check(escape_last > 0 && escape_last < escape_first && escape_first <= 1, "escape_first", "in (escape_last, 1]", escape_first);
  check(collapse > 0 && collapse < 1, "collapse", "in (0, 1)", collapse);
  check(reuse_forcing > 0 && reuse_forcing < 1, "reuse_forcing", "in (0, 1)", reuse_forcing);
  check(reuse_iterations >= 1, "reuse_iterations", ">= 1", reuse_iterations);
  check(reuse_shift >= 1, "reuse_shift", ">= 1", reuse_shift);
  check(cg_forcing > 0 && cg_forcing < 1, "cg_forcing", "in (0, 1)", cg_forcing);
  check(cg_iterations >= 1, "cg_iterations", ">= 1", cg_iterations);
  check(radius_grow > 1, "radius_grow", "> 1", radius_grow);
  check(radius_shrink > 0 && radius_shrink < 1, "radius_shrink", "in (0, 1)", radius_shrink);
  check(radius_min > 0 && radius_min < 1, "radius_min", "in (0, 1)", radius_min);
  check(preconditioner_shift > 0, "preconditioner_shift", "> 0", preconditioner_shift);
  check(cg_refresh >= 0, "cg_refresh", ">= 0", cg_refresh);
  check(cg_shift_ratio >= 1, "cg_shift_ratio", ">= 1", cg_shift_ratio);
  check(amg_strong_threshold > 0 && amg_strong_threshold < 1, "amg_strong_threshold", "in (0, 1)", amg_strong_threshold);
  check(certificate_shift > 0 && certificate_shift < 1, "certificate_shift", "in (0, 1)", certificate_shift);
  check(diagonal_floor > 0 && diagonal_floor < 1, "diagonal_floor", "in (0, 1)", diagonal_floor);
  check(inverse_iterations >= 1, "inverse_iterations", ">= 1", inverse_iterations);
  check(determined_lateral > 0, "determined_lateral", "> 0", determined_lateral);
  check(second_shift > 1, "second_shift", "> 1", second_shift);
  check(determined_ratio > 0 && determined_ratio < 1, "determined_ratio", "in (0, 1)", determined_ratio);
  check(resolution > 0 && resolution < 1, "resolution", "in (0, 1)", resolution);
  check(unresolved_stall >= 1, "unresolved_stall", ">= 1", unresolved_stall);
  return check.ok;
}

bool NewtonOptions::validate(std::string* why) const {
  Checks check{why};
  check(tol > 0, "tol", "> 0", tol);
  check(max_iterations >= 1, "max_iterations", ">= 1", max_iterations);
  check(load_steps >= 1, "load_steps", ">= 1", load_steps);
  check(max_halvings >= 0, "max_halvings", ">= 0", max_halvings);
  check(max_escapes >= 0, "max_escapes", ">= 0", max_escapes);
  check(factorisation.threads >= 0, "threads", ">= 0 (0: OMP_THREAD_LIMIT or 1)", factorisation.threads);
  check(cg_tolerance > 0 && cg_tolerance < 1, "cg_tolerance", "in (0, 1)", cg_tolerance);
  check(!(linear_solver == LinearSolver::kPcg && step == StepKind::kTruncatedCg), "linear_solver", "ldlt with the truncated-CG step (its own CG)", 0);
  return check.ok && c.validate(why);
}

const char* status_name(Status s) {
  switch (s) {
    case Status::kConverged: return "converged";
    case Status::kMaxIterations: return "max_iterations";
    case Status::kNoDescent: return "no_descent";
    case Status::kNotPositiveDefinite: return "not_positive_definite";
    case Status::kSaddle: return "saddle";
    case Status::kNonFinite: return "nonfinite";
    case Status::kCollapsed: return "collapsed";
    case Status::kUndetermined: return "undetermined";
    case Status::kUnresolved: return "unresolved";
  }
  return "?";
}

Inertia certify(const Rve& rve, const Eigen::VectorXd& q, double lambda1, const FactorisationOptions& fo, const SolverConstants& c) {
  SparseMatrix H = rve.pattern();
  Eigen::VectorXd g;
  rve.evaluate(q, lambda1, &g, &H);
  Factorisation f(fo, rve.pattern());
  return certify(f, H, rve.diagonal_slots(), c);
}

NewtonResult solve(const Rve& rve, double lambda1, const NewtonOptions& opt, const Start* from) {
  if (std::string why; !opt.validate(&why)) throw InputError("solver options: " + why);
  // Under mpirun every rank runs this solve: only multigrid shares it out (rank 0 solves, the
  // others serve its hierarchies from load_preconditioner on); any other would be solved, and
  // written, once per rank.
  const bool multigrid = opt.step != StepKind::kDirect && opt.linear_solver == LinearSolver::kLdlt &&
                         (opt.preconditioner == PreconditionerKind::kAmg || opt.preconditioner == PreconditionerKind::kAmgScalar);
  if (const int n = launched_ranks(); n > 1 && !multigrid)
    throw InputError("started as one of " + std::to_string(n) + " MPI ranks: only the multigrid preconditioner runs on more than one "
                     "(--step regularised-cg or truncated-cg, --preconditioner amg or amg-scalar); start any other solve alone");
  // (a plugin's start, MPI's for multigrid, is the process's cost, not the solve's)
  const int ranks = opt.step != StepKind::kDirect ? load_preconditioner(opt.preconditioner) : 1;  // (1 for all but multigrid)
  const auto start = Clock::now();
  NewtonResult res;
  res.ranks = ranks;
  res.lambda1 = lambda1;
  Iteration newton(rve, opt, res);
  // By default lambda_1 = 1, the stress-free reference.
  Eigen::VectorXd q = from ? from->q : rve.affine_state(1, 1, 1);
  double at = from ? from->lambda1 : 1;
  // The load steps by index: step i of n ends at lambda_1 = start + (lambda1 - start) i / n, the
  // last exactly at lambda1 (a sum of n steps would end a rounding short of it, and take that
  // rounding as one more step); halving a step doubles both i and n.
  const double first = at;
  long long i = 0, n = std::max(opt.load_steps, 1);
  std::string why, why_halved;
  // The first shift: a warm start is near an equilibrium, where Newton's own step is the one.
  auto warm = [&] { return from && res.load_steps == 0 && res.halvings == 0; };
  if (lambda1 == at) {
    res.status = newton.run(q, at, why, warm());
  } else {
    while (i < n) {
      const double next = i + 1 == n ? lambda1 : first + (lambda1 - first) * static_cast<double>(i + 1) / static_cast<double>(n);
      Eigen::VectorXd trial = q;
      rve.rescale(trial, at, next);
      const Status s = newton.run(trial, next, why, warm());
      if (s == Status::kConverged) {
        q = trial, at = next, ++i;
        ++res.load_steps;
        continue;
      }
      // A shorter step does not resolve a strain better: an unresolved step is no load step's
      // failure. If it came of halving, the failure that made the step shorter is the one.
      if (s == Status::kUnresolved && res.halvings > 0) {
        why = why_halved + " (then halved down to a step of " + brief(std::abs(next - at)) + ", below what the tolerance resolves)";
        break;
      }
      res.status = s;  // the last failure is the one reported
      if (s == Status::kUnresolved || ++res.halvings > opt.max_halvings) break;
      why_halved = why;
      i *= 2, n *= 2;
    }
    if (i == n) res.status = Status::kConverged;
  }
  if (res.converged() && !res.inertia.determined(opt.c)) {
    res.status = Status::kUndetermined;
    why = "lambda_2 or lambda_3 is undetermined: the lateral stiffness vanishes to the certificate's resolution (scaled Schur complement " +
          fmt(res.inertia.lateral) + ", proportional to the certificate's shift), so J and Poisson's ratio are not defined";
    res.reason = why;
  } else if (!res.converged()) {
    res.reason = why + "; " + std::to_string(res.load_steps) + " load steps done, " +
                 std::to_string(res.halvings) + " halvings, " + std::to_string(res.iterations) + " iterations";
  }
  res.q = q;
  res.backend = newton.factorisation().backend();
  res.threads = newton.factorisation().threads();
  res.thread_limit = newton.factorisation().thread_limit();
  res.ordering = newton.factorisation().ordering();
  res.flops = newton.factorisation().flops();
  res.factor_nonzeros = newton.factorisation().factor_nonzeros();
  res.reuse = newton.reuses();
  res.seconds = since(start);
  return res;
}

}  // namespace fibnet
