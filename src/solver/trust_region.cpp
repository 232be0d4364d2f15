#include "trust_region.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <chrono>
#include <cmath>

#include "format.hpp"
#include "krylov.hpp"
#include "preconditioner.hpp"

namespace fibnet {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// A = B + mu S, S = diag(s), in place over A's copy of B's values (the pattern's diagonal slots).
void shift(SparseMatrix& A, const SparseMatrix& B, const std::vector<int>& diagonal_slots, double mu, const Eigen::VectorXd& s) {
  A = B;
  if (mu > 0)
    for (size_t i = 0; i < diagonal_slots.size(); ++i) A.valuePtr()[diagonal_slots[i]] += mu * s[static_cast<Eigen::Index>(i)];
}

// The scaling S of opt.scaling for B: mean |B_ii| for every unknown, or each its own (floored).
Eigen::VectorXd scaling_of(Scaling kind, const SparseMatrix& B, const std::vector<int>& diagonal_slots, const SolverConstants& c) {
  if (kind == Scaling::kDiagonal) return diagonal_scaling(B, diagonal_slots, c.diagonal_floor);
  double mean = 0;
  for (int k : diagonal_slots) mean += std::abs(B.valuePtr()[k]);
  return Eigen::VectorXd::Constant(static_cast<Eigen::Index>(diagonal_slots.size()), mean / diagonal_slots.size() + c.mean_floor);
}

// A factorisation, counted: the failures come in runs (the shift falls below what the Hessian
// needs and rises, x up, until it suffices); even a rule that knew the needed shift after a
// failure would keep the first failure of each run, so the runs bound what it could save.
// A preconditioner made afresh (an incomplete factor, a multigrid hierarchy) is counted as one.
class BuildCounter {
 public:
  explicit BuildCounter(StepCounts& n) : n_(n) {}
  // make(): true if what it made is positive definite.
  template <class Make>
  bool operator()(Make make) {
    const auto t = Clock::now();
    const bool pd = make();
    n_.seconds_factorisation += since(t);
    ++n_.factorisations;
    if (!pd) {
      ++n_.not_positive_definite;
      if (last_pd_) ++n_.not_positive_definite_runs;
    }
    last_pd_ = pd;
    return pd;
  }

 private:
  StepCounts& n_;
  bool last_pd_ = true;
};

// The solve's factorisation, each factorisation counted.
class CountedFactor {
 public:
  CountedFactor(Factorisation& f, StepCounts& n) : f_(f), count_(n) {}
  bool operator()(const SparseMatrix& A) {
    return count_([&] { return f_.factorise(A); });
  }
  // M.build(A), counted with the factorisations (M may be a factor of f_ itself).
  bool operator()(SpdPreconditioner& M, const SparseMatrix& A, const std::vector<int>& axes) {
    return count_([&] { return M.build(A, axes); });
  }
  Factorisation& factorisation() { return f_; }

 private:
  Factorisation& f_;
  BuildCounter count_;
};

// ---- the direct step ------------------------------------------------------------------------

class LevenbergMarquardt : public TrustRegionStrategy {
 public:
  LevenbergMarquardt(const NewtonOptions& opt, Factorisation& f, StepCounts& n, bool reuse, Trace trace)
      : opt_(opt), c_(opt.c), factor_(f, n), n_(n), reuse_(reuse), trace_(std::move(trace)),
        preconditioner_(opt.step == StepKind::kRegularisedCg ? make_preconditioner(opt.preconditioner, f, opt.c) : nullptr) {}

  void start(bool warm) override {
    mu_ = warm ? c_.mu_min : c_.mu0;
    mu_not_pd_ = 0;
  }

  StepOutcome compute(const StepInput& in, Eigen::VectorXd& d) override {
    const bool regularised = opt_.step == StepKind::kRegularisedCg;
    const SparseMatrix& B = opt_.matrix == StepMatrix::kConvex && !regularised ? in.H_plus : in.H;
    // H+ may be singular (slack fibres): its shift stays above mu_min.
    if (opt_.matrix == StepMatrix::kConvex && !regularised) mu_ = std::max(mu_, c_.mu_min);
    // (the regularised step's S is H+'s, its preconditioner's matrix)
    s_ = scaling_of(opt_.scaling, regularised ? in.H_plus : B, in.diagonal_slots, c_);
    const Eigen::VectorXd& s = s_;
    for (;;) {
      shift(A_, B, in.diagonal_slots, mu_, s);
      if (solve(in, d)) return StepOutcome::kStep;
      if (trace_) trace_("mu " + strf("%.1e", mu_) + ": not positive definite");
      mu_not_pd_ = std::max(mu_not_pd_, mu_);
      mu_ = std::max(c_.up * mu_, c_.mu_min);
      if (mu_ > c_.mu_max) return StepOutcome::kNotPositiveDefinite;
    }
  }

  // The trust in the quadratic model after an accepted step, judged by rho where the full step
  // passed the test (rho >= eta): mu -> 0 where it predicts well (Newton's quadratic
  // convergence), more shift where it does not. Where each failed positive-definiteness test
  // costs a factorisation (the direct step on H), the shift does not fall back below pd_memory x
  // the shift that recently failed one (a memory that halves every iteration); the regularised
  // step's test is a few conjugate gradient iterations, and its shift falls freely.
  void accepted(double rho) override {
    if (rho >= c_.eta) {
      if (rho > c_.rho_good) mu_ = mu_ / c_.down < c_.mu_min ? 0 : mu_ / c_.down;
      else if (rho < c_.rho_poor) mu_ = std::max(c_.grow * mu_, c_.mu_min);
    }
    if (opt_.step != StepKind::kDirect) return;
    if (mu_ > 0 && mu_ < c_.pd_memory * mu_not_pd_) mu_ = c_.pd_memory * mu_not_pd_;
    mu_not_pd_ = mu_not_pd_ / 2 < c_.mu_min ? 0 : mu_not_pd_ / 2;
  }
  void shortened(double) override { mu_ = std::max(c_.grow * mu_, c_.mu_min); }
  bool rejected() override {
    mu_ = std::max(c_.up * mu_, c_.mu_min);
    return mu_ <= c_.mu_max;
  }
  std::string state() const override { return strf("mu %.1e", mu_); }
  void forget_factor() override { kept_ = false; }
  bool reuses() const override { return reuse_; }

 private:
  // d = -A_^-1 g, false if A_ is not (found) positive definite.
  bool solve(const StepInput& in, Eigen::VectorXd& d) {
    if (opt_.linear_solver == LinearSolver::kPcg) return baseline(in, d);
    if (opt_.step == StepKind::kRegularisedCg) return regularised_cg_step(in, d);
    // The kept factor stands for matrices whose shift is at least 1 / reuse_shift of its own:
    // below that the matrix is factorised, which is the test that it is positive definite, so
    // that the shift does not fall, step by step, below what the Hessian needs untested.
    if (reuse_ && kept_ && mu_ * c_.reuse_shift >= mu_kept_ && kept_factor_step(in, d)) return true;
    kept_ = factor_(A_);
    mu_kept_ = mu_;
    if (!kept_) return false;
    d = -factor_.factorisation().solve(in.g);
    return true;
  }

  // d from the factor kept from an earlier step (krylov.hpp): conjugate gradients on A_
  // preconditioned by it, at most reuse_iterations of them, to the forcing term (an inexact
  // Newton step in Eisenstat and Walker's sense: far from the equilibrium a step to a hundredth
  // descends as an exact one does; near it the tolerance falls with the residual, so that the
  // convergence stays quadratic). False if they did not converge or met non-positive curvature:
  // then A_ is factorised, which also says whether it is positive definite.
  bool kept_factor_step(const StepInput& in, Eigen::VectorXd& d) {
    const auto t = Clock::now();
    const double eta = std::min(c_.reuse_forcing, in.forcing);
    Factorisation& f = factor_.factorisation();
    const KrylovResult k = preconditioned_cg(A_, in.g, [&f](const Eigen::VectorXd& r) { return f.solve(r); }, eta, c_.reuse_iterations, d);
    n_.cg_iterations += k.iterations;
    n_.seconds_krylov += since(t);
    if (trace_)
      trace_(strf("mu %.1e: kept factor, %d conjugate gradient iterations, %s", mu_, k.iterations,
                  k.converged ? "converged" : k.negative_curvature ? "non-positive curvature" : "not converged"));
    if (!k.converged) return false;
    ++n_.reused_steps;
    d = -d;
    return true;
  }

  // (H + mu S) d = -g by conjugate gradients preconditioned by the factor of H+ + mu_M S (never
  // indefinite; or another preconditioner of it, opt.preconditioner), made afresh where there is none (or the certificate used the factorisation),
  // where the shift fell below mu_M / cg_shift_ratio, where the last step needed more than
  // cg_refresh iterations (the state has moved on from the factor's), or where the iterations
  // did not converge with it. Truncated where they meet non-positive curvature (H + mu S is not
  // positive definite there): the iterate so far, which lowers the model, or at the first
  // iteration the convex part's own step -(H+ + mu_M S)^-1 g. So no step fails.
  bool regularised_cg_step(const StepInput& in, Eigen::VectorXd& d) {
    const double eta = std::min(c_.cg_forcing, in.forcing);
    Factorisation& f = factor_.factorisation();
    for (int attempt = 0;; ++attempt) {
      if (!kept_ || f.generation() != kept_generation_ || mu_ * c_.cg_shift_ratio < mu_kept_ || stale_ || attempt > 0) {
        mu_kept_ = std::max(mu_, c_.mu_min);
        shift(M_, in.H_plus, in.diagonal_slots, mu_kept_, s_);
        kept_ = factor_(*preconditioner_, M_, in.unknown_axes);  // (positive definite: H+ is PSD and mu_kept > 0)
        kept_generation_ = f.generation();
        stale_ = false;
        if (!kept_) return false;
      }
      const auto precondition = [this](const Eigen::VectorXd& r) {
        Eigen::VectorXd z;
        preconditioner_->apply(r, z);
        return z;
      };
      const auto t = Clock::now();
      const KrylovResult k = preconditioned_cg(A_, in.g, precondition, eta, c_.cg_iterations, d);
      n_.cg_iterations += k.iterations;
      n_.seconds_krylov += since(t);
      stale_ = k.iterations > c_.cg_refresh;  // (the state has moved from the factor's: the next step refactorises)
      if (trace_)
        trace_(strf("mu %.1e (factor's %.1e): %d conjugate gradient iterations, %s", mu_, mu_kept_, k.iterations,
                    k.converged ? "converged" : k.negative_curvature ? "non-positive curvature" : "not converged"));
      if (k.negative_curvature) {
        // Truncated where the curvature is not positive: the iterate so far (it lowers the model),
        // or at the first iteration the convex part's step, -(H+ + mu_M S)^-1 g.
        if (k.iterations <= 1) d = precondition(in.g);
        d = -d;
        return true;
      }
      if (k.converged || attempt > 0) {
        d = -d;
        return k.converged || in.g.dot(d) < 0;
      }
    }
  }

  // The baseline: Jacobi-preconditioned conjugate gradients, which converge only on a positive
  // definite matrix; failure to converge is taken as "not positive definite".
  bool baseline(const StepInput& in, Eigen::VectorXd& d) {
    const auto t = Clock::now();
    Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower, Eigen::DiagonalPreconditioner<double>> cg;
    cg.setTolerance(opt_.cg_tolerance);
    cg.setMaxIterations(std::max<Eigen::Index>(kBaselineMinIterations, 2 * A_.rows()));
    cg.compute(A_);
    d = -cg.solve(in.g);
    n_.cg_iterations += cg.iterations();
    n_.seconds_factorisation += since(t);
    return cg.info() == Eigen::Success && in.g.dot(d) < 0;
  }
  static constexpr Eigen::Index kBaselineMinIterations = 100;  // (or twice the unknowns: CG's bound, in exact arithmetic, is n)

  const NewtonOptions& opt_;
  const SolverConstants& c_;
  CountedFactor factor_;
  StepCounts& n_;
  const bool reuse_;
  Trace trace_;
  SparseMatrix A_;          // B + mu S
  SparseMatrix M_;          // H+ + mu S, the regularised step's preconditioner's matrix
  Eigen::VectorXd s_;       // S
  std::unique_ptr<SpdPreconditioner> preconditioner_;  // the regularised step's, of M_ (the factor: of the solve's factorisation)
  unsigned long kept_generation_ = 0;  // the factorisation's generation when the kept factor was made
  bool stale_ = false;      // the kept factor needed more than cg_refresh iterations: made afresh next
  double mu_ = 0;           // the shift, carried from step to step
  double mu_not_pd_ = 0;    // the largest recent shift at which H + mu S was not positive definite
  bool kept_ = false;       // the factorisation holds a positive definite factor of a recent A_ ...
  double mu_kept_ = 0;      // ... made at this shift
};

// ---- the truncated conjugate-gradient step --------------------------------------------------

class SteihaugCg : public TrustRegionStrategy {
 public:
  SteihaugCg(const NewtonOptions& opt, Factorisation& f, StepCounts& n, Trace trace)
      : opt_(opt), c_(opt.c), n_(n), trace_(std::move(trace)), M_(make_preconditioner(opt.preconditioner, f, opt.c)), count_(n) {}

  void start(bool) override {
    radius_ = 0;  // set from the first step's preconditioned gradient (compute)
    refresh_ = true;
  }

  StepOutcome compute(const StepInput& in, Eigen::VectorXd& d) override {
    if (!precondition(in)) return StepOutcome::kNotPositiveDefinite;
    const auto t = Clock::now();
    const Eigen::Index n = in.g.size();
    // CG on H d = -g from d = 0 (Steihaug's): r = H d + g, z = M^-1 r, p = -z; the M-norms of d
    // and p by their recurrences (d^T M z = d^T r = 0 by CG's orthogonality).
    d.setZero(n);
    Eigen::VectorXd r = in.g, z(n), Hp(n);
    M_->apply(r, z);
    Eigen::VectorXd p = -z;
    double rz = r.dot(z);
    if (!(rz > 0)) return StepOutcome::kExhausted;  // g = 0, or M^-1 not positive: no step
    if (radius_ == 0) radius_ = first_radius_ = std::sqrt(rz);  // ||M^-1 g||_M: the preconditioned gradient step's length
    const double forcing = std::min(c_.cg_forcing, in.forcing);
    const double stop = forcing * forcing * rz;  // on r^T M^-1 r, relative to g's
    double dMd = 0, dMp = 0, pMp = rz;
    boundary_ = false;
    int it = 0;
    for (; it < c_.cg_iterations; ++it) {
      Hp.noalias() = in.H.selfadjointView<Eigen::Lower>() * p;
      const double curvature = p.dot(Hp);
      // To the boundary along p where the curvature is not positive, or the step would leave the
      // region: the positive root tau of ||d + tau p||_M = radius.
      const double alpha = curvature > 0 ? rz / curvature : 0;
      if (!(curvature > 0) || dMd + 2 * alpha * dMp + alpha * alpha * pMp >= radius_ * radius_) {
        const double tau = (-dMp + std::sqrt(dMp * dMp + pMp * (radius_ * radius_ - dMd))) / pMp;
        d += tau * p;
        boundary_ = true;
        ++it;
        break;
      }
      d += alpha * p;
      r += alpha * Hp;
      dMd += 2 * alpha * dMp + alpha * alpha * pMp;
      M_->apply(r, z);
      const double rz_next = r.dot(z);
      if (rz_next <= stop) {
        ++it;
        break;
      }
      const double beta = rz_next / rz;
      dMp = beta * (dMp + alpha * pMp);
      pMp = rz_next + beta * beta * pMp;
      p = -z + beta * p;
      rz = rz_next;
    }
    last_norm_ = boundary_ ? radius_ : std::sqrt(std::max(dMd, 0.0));
    last_iterations_ = it;
    n_.cg_iterations += it;
    n_.seconds_krylov += since(t);
    // A kept factor serves while the steps it preconditions stay short.
    if (it > c_.cg_refresh) refresh_ = true;
    if (trace_) trace_(strf("radius %.2e: %d conjugate gradient iterations%s", radius_, it, boundary_ ? ", to the boundary" : ""));
    return StepOutcome::kStep;
  }

  void accepted(double rho) override {
    if (rho < c_.eta) return;  // (shortened: already narrowed)
    if (rho < c_.rho_poor) radius_ = c_.radius_shrink * last_norm_;
    else if (rho > c_.rho_good && boundary_) radius_ *= c_.radius_grow;
  }
  void shortened(double alpha) override { radius_ = alpha * last_norm_; }
  bool rejected() override {
    radius_ = c_.radius_shrink * last_norm_;
    return radius_ > c_.radius_min * first_radius_;
  }
  std::string state() const override { return strf("radius %.1e", radius_); }
  void forget_factor() override { refresh_ = true; }

 private:
  // M from H+ + mu S: afresh when asked (the first step, a step that needed more than cg_refresh
  // iterations) or when the shared factorisation has been used since; its shift raised (x 10)
  // until it is positive definite.
  bool precondition(const StepInput& in) {
    if (!refresh_ && M_->current()) return true;
    const Eigen::VectorXd s = scaling_of(opt_.scaling, in.H_plus, in.diagonal_slots, c_);
    for (double mu = c_.preconditioner_shift; mu <= c_.mu_max; mu *= 10) {
      shift(A_, in.H_plus, in.diagonal_slots, mu, s);
      const bool ok = count_([&] { return M_->build(A_, in.unknown_axes); });  // (an incomplete or a diagonal one too: each is M made afresh)
      if (ok) {
        refresh_ = false;
        return true;
      }
    }
    return false;
  }

  const NewtonOptions& opt_;
  const SolverConstants& c_;
  StepCounts& n_;
  Trace trace_;
  std::unique_ptr<SpdPreconditioner> M_;
  BuildCounter count_;
  SparseMatrix A_;
  double radius_ = 0, first_radius_ = 0;  // in M's norm
  double last_norm_ = 0;                   // ||d||_M of the last step
  int last_iterations_ = 0;
  bool boundary_ = false;  // the last step ended at the region's boundary
  bool refresh_ = true;
};

}  // namespace

Eigen::VectorXd diagonal_scaling(const SparseMatrix& A, const std::vector<int>& diagonal_slots, double floor) {
  const Eigen::Index n = A.rows();
  Eigen::VectorXd row = Eigen::VectorXd::Zero(n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (SparseMatrix::InnerIterator it(A, j); it; ++it) {
      const double a = std::abs(it.value());
      row[it.row()] = std::max(row[it.row()], a), row[j] = std::max(row[j], a);
    }
  double big = 0;
  for (int k : diagonal_slots) big = std::max(big, std::abs(A.valuePtr()[k]));
  const double zero_row = big > 0 ? floor * big : 1;
  Eigen::VectorXd D(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    D[i] = std::max(std::abs(A.valuePtr()[diagonal_slots[i]]), floor * row[i]);
    if (!(D[i] > 0)) D[i] = zero_row;
  }
  return D;
}

std::unique_ptr<TrustRegionStrategy> make_strategy(const NewtonOptions& opt, Factorisation& f, StepCounts& counts, bool reuse,
                                                   TrustRegionStrategy::Trace trace) {
  if (opt.step == StepKind::kTruncatedCg) return std::make_unique<SteihaugCg>(opt, f, counts, std::move(trace));
  return std::make_unique<LevenbergMarquardt>(opt, f, counts, reuse, std::move(trace));
}

}  // namespace fibnet
