#include "newton.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <limits>

#include "error.hpp"
#include "factorisation.hpp"
#include "format.hpp"
#include "krylov.hpp"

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
// fibres' bounded resistance (|F| < 1/B), shortening the sides shortens every fibre, and the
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
  // D_i = |H_ii|, floored at diagonal_floor of the largest entry of row i (a diagonal that is
  // zero to the rounding of its row), and a zero row at diagonal_floor of the largest diagonal.
  // Per row, because the stiffnesses span as many decades as the fibres' forces do: at
  // lambda_1 = 10 a fibre's stiffness reaches 1e82 E_f A, and a floor relative to it would make
  // the matrix's lateral stiffness (~G) look like a zero row, a free stretch.
  Eigen::VectorXd row = Eigen::VectorXd::Zero(n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (SparseMatrix::InnerIterator it(H, j); it; ++it)
      row[it.row()] = std::max(row[it.row()], std::abs(it.value())), row[j] = std::max(row[j], std::abs(it.value()));
  double big = 0;
  for (int k : diag_slots) big = std::max(big, std::abs(H.valuePtr()[k]));
  const double d0 = big > 0 ? c.diagonal_floor * big : 1;  // (H = 0: any scale will do)
  Eigen::VectorXd D(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    D[i] = std::max(std::abs(H.valuePtr()[diag_slots[i]]), c.diagonal_floor * row[i]);
    if (!(D[i] > 0)) D[i] = d0;
  }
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

class Iteration {
 public:
  Iteration(const Rve& rve, const NewtonOptions& opt, NewtonResult& res)
      : rve_(rve), opt_(opt), c_(opt.c), res_(res), factor_(opt.factorisation, rve.pattern()),  // analysed once
        reuse_(opt.reuse == FactorReuse::kOn ||
               (opt.reuse == FactorReuse::kAuto && factor_.backend() == Backend::kCholmod && rve.matrix_law().G > 0)) {}

  // mu0: the first shift; c.mu0 from the reference state (singular), c.mu_min from a warm start
  // (near an equilibrium, where Newton's own step is the one to take).
  Status run(Eigen::VectorXd& q, double l1, std::string& why, double mu0) {
    double E = assemble(q, l1);
    mu_ = mu0;  // a new load step (or a retry of a failed one) starts afresh
    mu_not_pd_ = 0;
    last_pd_ = true;
    double least_u = std::numeric_limits<double>::infinity();  // the least u of the unresolved states (below)
    int stalled = 0;  // unresolved states since u last fell
    for (int it = 0;; ++it) {
      if (!std::isfinite(E)) return why = "non-finite energy", Status::kNonFinite;
      residual_ = rve_.residual(q, l1, g_);
      res_.residual = residual_.max(), res_.residual_force = residual_.force, res_.residual_stress = residual_.stress;
      bool unresolved = false;
      if (converged(q, l1)) {
        // Converged: certify, and leave a saddle if it is one. Where the floor is the bound,
        // the answer must be resolved as well, else the iteration goes on (newton.hpp).
        res_.inertia = certify(factor_, H_, rve_.diagonal_slots(), c_, &g_);
        res_.factorisations += res_.inertia.factorisations;
        kept_ = false;  // (its factor is of H + sigma D, another shift: the next step factorises afresh)
        // Resolved: Poisson's ratio (u against the strain) and J and the stresses (u against each
        // lateral stretch: at a large stretch the sides may close to lambda ~ 1e-6) both to 1e-5.
        const Eigen::Vector3d l = rve_.stretches(q, l1);
        const double strain = std::abs(l1 - 1), u = res_.inertia.correction;
        const double scale = std::min({strain, l[rve_.free_axis(0)], l[rve_.free_axis(1)]});
        // Judged at every convergence, not only where the floor binds: a residual below its
        // bound says little where the lateral stretches are soft against the forces it weighs.
        unresolved = res_.inertia.negative == 0 && u > c_.resolution * scale;
        if (unresolved) {
          // Newton's steps shrink u until rounding dominates, where it only fluctuates: a few
          // states without a new least u are at that limit.
          if (u < least_u) least_u = u, stalled = 0;
          why = unresolved_reason(l1, scale, least_u, res_.floor, c_.resolution);
          if (++stalled > c_.unresolved_stall) return Status::kUnresolved;
        } else if (res_.inertia.negative == 0) {
          return res_.energy = E, Status::kConverged;
        } else if (res_.inertia.negative > 0 && res_.escapes < opt_.max_escapes && escape(q, l1, E)) {
          ++res_.escapes;
          E = assemble(q, l1);
          continue;
        } else {
          why = "converged to a saddle (" + std::to_string(res_.inertia.negative) + " eigenvalues below -" + fmt(res_.inertia.shift) + ") and could not leave it";
          return Status::kSaddle;
        }
      }
      if (unresolved && it >= opt_.max_iterations) return Status::kUnresolved;
      if (it >= opt_.max_iterations) {
        why = "no convergence in " + std::to_string(opt_.max_iterations) + " iterations (residual " + fmt(res_.residual) + ")";
        return Status::kMaxIterations;
      }
      ++res_.iterations;
      std::string failed;
      const Status s = step(q, l1, E, it, failed);  // trial_: the accepted step
      if (s != Status::kConverged && unresolved) {
        why += " (no step reduces that uncertainty: " + failed + ")";
        return Status::kUnresolved;
      }
      if (s != Status::kConverged) return why = failed, s;
      q = trial_;
      E = assemble(q, l1);
      const Eigen::Vector3d l = rve_.stretches(q, l1);
      if (rve_.matrix_law().G == 0 && std::min(l[rve_.free_axis(0)], l[rve_.free_axis(1)]) < c_.collapse) {
        why = "lateral collapse: the free faces close (lambda_" + std::to_string(rve_.free_axis(0) + 1) + " = " +
              fmt(l[rve_.free_axis(0)]) + ", lambda_" + std::to_string(rve_.free_axis(1) + 1) + " = " +
              fmt(l[rve_.free_axis(1)]) + ") with E still decreasing: no equilibrium at lambda_1 = " + fmt(l1);
        return Status::kCollapsed;
      }
    }
  }

 private:
  // One accepted step into trial_: the direction d = -(H + mu S)^-1 g with mu large enough for a
  // positive definite matrix, judged against the quadratic model, shortened if need be, and
  // the shift adapted to how well the model predicted the change in E. kConverged: a step was
  // accepted (the iteration goes on); otherwise why none can be.
  Status step(const Eigen::VectorXd& q, double l1, double E, int it, std::string& why) {
    for (;;) {
      if (!step_direction()) {
        if (opt_.verbose) std::fprintf(stderr, "newton: lambda1 %.6f it %3d mu %.1e: not positive definite\n", l1, it, mu_);
        mu_not_pd_ = std::max(mu_not_pd_, mu_);
        if ((mu_ = std::max(c_.up * mu_, c_.mu_min)) > c_.mu_max) return why = "Hessian could not be made positive definite", Status::kNotPositiveDefinite;
        continue;
      }
      const double gd = g_.dot(d_);
      const Trial t = judge(q, l1, E, gd);
      if (opt_.verbose)
        std::fprintf(stderr, "newton: lambda1 %.6f it %3d E %.17g force %.3e (bound %.3e) stress %.3e (bound %.3e) mu %.1e rho %.3g%s\n", l1,
                     it, E, residual_.force, res_.bound_force, residual_.stress, res_.bound_stress, mu_, t.rho, t.accept ? "" : " (rejected)");
      bool accept = t.accept;
      if (!accept && (accept = shorten(q, l1, gd, std::isfinite(t.dE)))) mu_ = std::max(c_.grow * mu_, c_.mu_min);
      if (!accept) {
        if ((mu_ = std::max(c_.up * mu_, c_.mu_min)) > c_.mu_max) return why = "no step decreases E (residual " + fmt(res_.residual) + ")", Status::kNoDescent;
        continue;
      }
      update_shift(t.rho);
      return Status::kConverged;
    }
  }

  // The full step q + d: accepted if E falls by at least eta of what the model predicts, or,
  // where the change is below what even the differences resolve, if the residual shrinks.
  struct Trial {
    double dE, rho;
    bool accept;
  };
  Trial judge(const Eigen::VectorXd& q, double l1, double E, double gd) {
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

  // Before a new factorisation, shorter steps along d (Armijo on E): cheaper, and the direction
  // is usually good where the model's step is too long, or leaves the admissible set (a lateral
  // stretch through 0, an overflowing fibre energy).
  bool shorten(const Eigen::VectorXd& q, double l1, double gd, bool finite) {
    for (double alpha = 0.5; alpha >= (finite ? c_.armijo_min : c_.armijo_min_nonfinite); alpha *= 0.5) {
      trial_ = q + alpha * d_;
      const double dEa = rve_.energy_change(q, trial_, l1);
      if (std::isfinite(dEa) && dEa < 0 && dEa <= c_.eta * alpha * gd) return true;
    }
    return false;
  }

  // The trust in the quadratic model after an accepted step, judged by rho where the full step
  // passed the test (rho >= eta): mu -> 0 where it predicts well (Newton's quadratic
  // convergence), more shift where it does not.
  void update_shift(double rho) {
    if (!(rho >= c_.eta)) {
    } else if (rho > c_.rho_good) mu_ = mu_ / c_.down < c_.mu_min ? 0 : mu_ / c_.down;
    else if (rho < c_.rho_poor) mu_ = std::max(c_.grow * mu_, c_.mu_min);
    // Each failed positive-definiteness test costs a factorisation: do not fall back below
    // the shift that recently failed one (a memory that halves every iteration).
    if (mu_ > 0 && mu_ < c_.pd_memory * mu_not_pd_) mu_ = c_.pd_memory * mu_not_pd_;
    mu_not_pd_ = mu_not_pd_ / 2 < c_.mu_min ? 0 : mu_not_pd_ / 2;
  }

  // The residual's bounds (newton.hpp), one per part: the interior forces against tol times the
  // larger of the largest fibre force and the load's stress (the latter counted up to E_f A);
  // the lateral stresses against tol times the larger of the lateral stresses the faces
  // balance (the network's and the matrix's) and the same load's scale, so that a face is free
  // in stress units whatever the fibres carry along the loaded axis. Neither below what the
  // residual resolves (its rounding floor, Rve::residual_scale). One floor for both parts: a
  // node's force imbalance at its floor reaches the boundary's forces through the fibres that
  // carry it (a 1e-11 fibre in a chain to a face leaves the lateral stresses uncertain by its
  // own floor). floor_binds_: the floor, not tol, is a bound.
  bool converged(const Eigen::VectorXd& q, double l1) {
    const Rve::ResidualScale rs = rve_.residual_scale(q, l1);
    res_.floor = rs.floor;
    energy_noise_ = rs.energy_noise;
    const double load = std::min(1.0, rs.load);
    asked_force_ = opt_.tol * std::max(rs.max_force, load);
    asked_stress_ = opt_.tol * std::max(rs.lateral_stress, load);
    floor_binds_ = rs.floor > std::min(asked_force_, asked_stress_);
    res_.bound_force = std::max(asked_force_, rs.floor);
    res_.bound_stress = std::max(asked_stress_, rs.floor);
    return residual_.force < res_.bound_force && residual_.stress < res_.bound_stress;
  }
  // The residual against its bounds, part by part (below 1: converged, to the residual).
  double relative(const Rve::Residual& r) const {
    constexpr double tiny = std::numeric_limits<double>::min();
    return std::max(r.force / (res_.bound_force + tiny), r.stress / (res_.bound_stress + tiny));
  }

  double assemble(const Eigen::VectorXd& q, double l1) {
    auto t = Clock::now();
    double E = rve_.evaluate(q, l1, &g_, &H_);
    res_.seconds_assembly += since(t);
    return E;
  }

  // d = -(H + mu S)^-1 g; false if H + mu S is not (found) positive definite.
  bool step_direction() {
    if (opt_.linear_solver == LinearSolver::kLdlt) {
      shifted(mu_);  // A_, for the kept factor's iterations and for a factorisation alike
      // The kept factor stands for matrices whose shift is at least 1 / reuse_shift of its own:
      // below that the matrix is factorised, which is the test that it is positive definite, so
      // that the shift does not fall, step by step, below what the Hessian needs untested.
      if (reuse_ && kept_ && mu_ * c_.reuse_shift >= mu_kept_ && kept_factor_step()) return true;
      kept_ = factorise();
      mu_kept_ = mu_;
      if (!kept_) return false;
      d_ = -factor_.solve(g_);
      return true;
    }
    // The baseline: Jacobi-preconditioned conjugate gradients, which converge only on a
    // positive definite matrix; failure to converge is taken as "not positive definite".
    auto t = Clock::now();
    shifted(mu_);
    Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower, Eigen::DiagonalPreconditioner<double>> cg;
    cg.setTolerance(opt_.cg_tolerance);
    cg.setMaxIterations(std::max<Eigen::Index>(100, 2 * A_.rows()));
    cg.compute(A_);
    d_ = -cg.solve(g_);
    res_.cg_iterations += cg.iterations();
    res_.seconds_factorisation += since(t);
    return cg.info() == Eigen::Success && g_.dot(d_) < 0;
  }

  // d from the factor kept from an earlier step (krylov.hpp): conjugate gradients on
  // A_ = H + mu S preconditioned by it, at most c_.reuse_iterations of them. False if they did not
  // converge, or met a direction of non-positive curvature: then H + mu S is factorised, which
  // also says whether it is positive definite.
  bool kept_factor_step() {
    auto t = Clock::now();
    // An inexact Newton step (a forcing term in Eisenstat and Walker's sense): far from the
    // equilibrium a step to a hundredth descends as an exact one does; near it the tolerance falls
    // with the residual (relative to the load's scale), so that the convergence stays quadratic.
    const double eta = std::min(c_.reuse_forcing, opt_.tol * relative(residual_));
    const KrylovResult k = preconditioned_cg(
        A_, g_, [this](const Eigen::VectorXd& r) { return factor_.solve(r); }, eta, c_.reuse_iterations, d_);
    res_.cg_iterations += k.iterations;
    res_.seconds_krylov += since(t);
    if (opt_.verbose)
      std::fprintf(stderr, "newton: mu %.1e: kept factor, %d conjugate gradient iterations, %s\n", mu_, k.iterations,
                   k.converged ? "converged" : k.negative_curvature ? "non-positive curvature" : "not converged");
    if (!k.converged) return false;
    ++res_.reused_steps;
    d_ = -d_;
    return true;
  }

  // A_ = H + mu S.
  void shifted(double mu) {
    A_ = H_;
    if (mu > 0) {
      // S = mean |H_ii| I: a Levenberg-Marquardt shift on the scale of the matrix.
      double* v = A_.valuePtr();
      const auto& ds = rve_.diagonal_slots();
      double mean = 0;
      for (int k : ds) mean += std::abs(v[k]);
      mean = mean / ds.size() + 1e-300;
      for (int k : ds) v[k] += mu * mean;
    }
  }

  // The failures come in runs: the shift falls below what the Hessian needs, and rises (x c_.up)
  // until it suffices. Even a shift rule that knew the needed shift exactly after a failure (a
  // single shift from the inertia) would keep the first failure of each run: the runs bound what
  // it can save (not_positive_definite - runs).
  // Factorises A_ = H + mu S (shifted()).
  bool factorise() {
    auto t = Clock::now();
    const bool pd = factor_.factorise(A_);
    res_.seconds_factorisation += since(t);
    ++res_.factorisations;
    res_.not_positive_definite += !pd;
    res_.not_positive_definite_runs += !pd && last_pd_;
    last_pd_ = pd;
    return pd;
  }

  // Move along the direction of most negative curvature of the unshifted LDL^T: for the most
  // negative pivot d_i, y with L^T y = e_i gives d = P^-1 y with d^T H d = d_i < 0.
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
      if (opt_.verbose) std::fprintf(stderr, "escape: alpha %g E %.17g, change %.6g (resolved to %.3g)\n", alpha, E, dE, energy_noise_);
      if (std::isfinite(dE) && dE < -energy_noise_) return q = trial, true;
    }
    return false;
  }

 public:
  const Factorisation& factorisation() const { return factor_; }
  bool reuses() const { return reuse_; }

 private:
  const Rve& rve_;
  const NewtonOptions& opt_;
  const SolverConstants& c_;
  NewtonResult& res_;
  Factorisation factor_;
  SparseMatrix H_, A_;
  Eigen::VectorXd g_, gt_, d_, trial_;
  double energy_noise_ = 0;  // what energy_change() resolves at the current state
  Rve::Residual residual_;   // at the current state
  double asked_force_ = 1, asked_stress_ = 1;  // tol times each part's scale (converged())
  bool floor_binds_ = false;  // the residual's bound is its rounding floor, not tol (converged())
  double mu_not_pd_ = 0;  // the largest recent shift at which H + mu S was not positive definite
  double mu_ = 0;  // the shift, carried from step to step and across load steps
  bool last_pd_ = true;  // whether the last factorisation found H + mu S positive definite
  const bool reuse_;     // a step may be solved with the kept factor (NewtonOptions::reuse)
  bool kept_ = false;    // factor_ holds a positive definite factor of a recent matrix ...
  double mu_kept_ = 0;   // ... H + mu_kept_ S
};

}  // namespace

bool NewtonOptions::validate(std::string* why) const {
  auto bad = [&](const std::string& w) { return (why ? *why = w : w), false; };
  if (!(tol > 0)) return bad("tol must be > 0, got " + fmt(tol));
  if (max_iterations < 1) return bad("max_iterations must be >= 1, got " + std::to_string(max_iterations));
  if (load_steps < 1) return bad("load_steps must be >= 1, got " + std::to_string(load_steps));
  if (max_halvings < 0 || max_escapes < 0) return bad("max_halvings and max_escapes must be >= 0");
  if (factorisation.threads < 0) return bad("threads must be >= 0 (0: OMP_THREAD_LIMIT or 1), got " + std::to_string(factorisation.threads));
  if (!(cg_tolerance > 0 && cg_tolerance < 1)) return bad("cg_tolerance must be in (0, 1), got " + fmt(cg_tolerance));
  return true;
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
  const auto start = Clock::now();
  NewtonResult res;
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
  auto mu0 = [&] { return from && res.load_steps == 0 && res.halvings == 0 ? opt.c.mu_min : opt.c.mu0; };
  if (lambda1 == at) {
    res.status = newton.run(q, at, why, mu0());
  } else {
    while (i < n) {
      const double next = i + 1 == n ? lambda1 : first + (lambda1 - first) * static_cast<double>(i + 1) / static_cast<double>(n);
      Eigen::VectorXd trial = q;
      rve.rescale(trial, at, next);
      const Status s = newton.run(trial, next, why, mu0());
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
  res.threads = newton.factorisation().thread_limit();
  res.ordering = newton.factorisation().ordering();
  res.flops = newton.factorisation().flops();
  res.factor_nonzeros = newton.factorisation().factor_nonzeros();
  res.reuse = newton.reuses();
  res.seconds = since(start);
  return res;
}

}  // namespace fibnet
