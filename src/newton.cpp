#include "newton.hpp"

#include <Eigen/SparseCholesky>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <limits>

#include "textio.hpp"

namespace fibnet {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

constexpr double kUp = 4, kDown = 10;            // shift update on a rejected / a very good step
constexpr double kMu0 = 0.1;                      // first shift: the reference state is singular
constexpr double kEta = 1e-4;                     // accept a step if rho = actual / predicted >= eta
constexpr double kMuMin = 1e-8, kMuMax = 1e12;     // range of the shift
constexpr double kNoise = 1e-15;  // |E'- E| / |E| below which even the differences are noise
constexpr double kCertificateShift = 1e-9;  // sigma, relative to max |H_ii|

using LDLT = Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower>;

// The certificate (see newton.hpp): the inertia of H + sigma I, and the smallest eigenvalue of
// H by inverse iteration on that factorisation when it is positive definite.
Inertia certify(LDLT& ldlt, const SparseMatrix& H, const std::vector<int>& diag_slots) {
  Inertia in;
  double big = 0;
  for (int k : diag_slots) big = std::max(big, std::abs(H.valuePtr()[k]));
  in.shift = kCertificateShift * std::max(big, 1e-300);
  SparseMatrix A = H;
  for (int k : diag_slots) A.valuePtr()[k] += in.shift;
  ldlt.factorize(A);
  if (ldlt.info() != Eigen::Success) {
    in.negative = -1;
    return in;
  }
  const Eigen::VectorXd& D = ldlt.vectorD();
  for (Eigen::Index i = 0; i < D.size(); ++i) (D[i] > 0 ? in.positive : in.negative)++;
  if (in.negative == 0) {
    // Inverse iteration: the Rayleigh quotient of H is an upper bound on lambda_min(H), and
    // positive definiteness of H + sigma I the lower bound -sigma.
    Eigen::VectorXd y = Eigen::VectorXd::Ones(H.rows()).normalized(), z;
    for (int k = 0; k < 12; ++k) {
      z = ldlt.solve(y);
      y = z.normalized();
    }
    in.lambda_min = y.dot(A.selfadjointView<Eigen::Lower>() * y) - in.shift;
  }
  return in;
}

// One Newton solve at a fixed lambda_1, from q. Mutates q and counters in res.
class Iteration {
 public:
  Iteration(const Rve& rve, const NewtonOptions& opt, NewtonResult& res)
      : rve_(rve), opt_(opt), res_(res) {
    ldlt_.analyzePattern(rve.pattern());  // the symbolic factorisation, once
  }

  bool run(Eigen::VectorXd& q, double l1, std::string& why) {
    double E = assemble(q, l1);
    mu_ = kMu0;  // a new load step (or a retry of a failed one) starts afresh
    for (int it = 0;; ++it) {
      if (!std::isfinite(E)) return why = "non-finite energy", false;
      res_.residual = rve_.residual(q, l1, g_);
      if (res_.residual < tolerance(q, l1)) {
        // Converged: certify, and leave a saddle if it is one.
        res_.inertia = certify(ldlt_, H_, rve_.diagonal_slots());
        if (res_.inertia.negative == 0) return res_.energy = E, true;
        if (res_.inertia.negative > 0 && res_.escapes < opt_.max_escapes && escape(q, l1, E)) {
          ++res_.escapes;
          E = assemble(q, l1);
          continue;
        }
        return why = "converged to a saddle (" + std::to_string(res_.inertia.negative) + " eigenvalues below -" + fmt(res_.inertia.shift) + ") and could not leave it", false;
      }
      if (it >= opt_.max_iterations)
        return why = "no convergence in " + std::to_string(opt_.max_iterations) + " iterations (residual " + fmt(res_.residual) + ")", false;
      ++res_.iterations;
      // Step: d = -(H + mu S)^-1 g with mu large enough for a positive definite matrix, tried
      // as is; mu adapts to how well the quadratic model predicted the change in E.
      for (;;) {
        factorise(mu_);
        if (ldlt_.info() != Eigen::Success || ldlt_.vectorD().minCoeff() <= 0) {
          if ((mu_ = std::max(4 * mu_, kMuMin)) > kMuMax) return why = "Hessian could not be made positive definite", false;
          continue;
        }
        d_ = -ldlt_.solve(g_);
        const double gd = g_.dot(d_), dHd = d_.dot(H_.selfadjointView<Eigen::Lower>() * d_);
        double predicted = -(gd + 0.5 * dHd);
        if (!(predicted > 0)) predicted = -0.5 * gd;
        trial_ = q + d_;
        const double dE = rve_.energy_change(q, trial_, l1);
        const double rho = -dE / predicted;
        bool accept = std::isfinite(dE) && rho >= kEta;
        if (!accept && std::isfinite(dE) && dE <= kNoise * std::abs(E)) {
          // The change is below what even the differences resolve: judge by the residual.
          rve_.evaluate(trial_, l1, &gt_, nullptr);
          accept = rve_.residual(trial_, l1, gt_) < res_.residual;
        }
        if (opt_.verbose)
          std::fprintf(stderr, "newton: lambda1 %.6f it %3d E %.17g residual %.3e mu %.1e rho %.3g%s\n", l1, it, E,
                       res_.residual, mu_, rho, accept ? "" : " (rejected)");
        if (!accept && std::isfinite(dE)) {
          // Before a new factorisation, try shorter steps along d (Armijo on E): cheaper, and
          // the direction is usually good where the model's step is too long.
          for (double alpha = 0.5; alpha >= 0.125 && !accept; alpha *= 0.5) {
            trial_ = q + alpha * d_;
            const double dEa = rve_.energy_change(q, trial_, l1);
            accept = dEa < 0 && dEa <= kEta * alpha * gd;
          }
          if (accept) mu_ = std::max(2 * mu_, kMuMin);
        }
        if (!accept) {
          if ((mu_ = std::max(kUp * mu_, kMuMin)) > kMuMax) return why = "no step decreases E (residual " + fmt(res_.residual) + ")", false;
          continue;
        }
        if (rho < kEta) break;  // a shortened step: mu already raised
        if (rho > 0.75) mu_ = mu_ / kDown < kMuMin ? 0 : mu_ / kDown;
        else if (rho < 0.25) mu_ = std::max(2 * mu_, kMuMin);
        break;
      }
      q = trial_;
      E = assemble(q, l1);
    }
  }

 private:
  // tol, relative to the largest fibre force where that exceeds E_f A (forces of hundreds, at
  // large stretch and B, cannot balance to 1e-10 absolute in double precision), and never below
  // the rounding floor of the matrix stress, ~ eps G (1 + 2 beta) (a stiff, nearly
  // incompressible matrix).
  double tolerance(const Eigen::VectorXd& q, double l1) const {
    double fmax = 1;
    for (const auto& f : rve_.fibres(q, l1)) fmax = std::max(fmax, std::abs(f.force));
    const MatrixLaw& m = rve_.matrix_law();
    return std::max(opt_.tol * fmax, 100 * std::numeric_limits<double>::epsilon() * m.G * (1 + 2 * std::abs(m.beta)));
  }

  double assemble(const Eigen::VectorXd& q, double l1) {
    auto t = Clock::now();
    double E = rve_.evaluate(q, l1, &g_, &H_);
    res_.seconds_assembly += since(t);
    return E;
  }

  void factorise(double mu) {
    auto t = Clock::now();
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
    ldlt_.factorize(A_);
    res_.seconds_factorisation += since(t);
  }

  // Move along the direction of most negative curvature of the unshifted LDL^T: for the most
  // negative pivot d_i, y with L^T y = e_i gives d = P^-1 y with d^T H d = d_i < 0.
  bool escape(Eigen::VectorXd& q, double l1, double E) {
    Eigen::Index i;
    ldlt_.vectorD().minCoeff(&i);
    Eigen::VectorXd y = Eigen::VectorXd::Unit(q.size(), i);
    ldlt_.matrixU().solveInPlace(y);
    Eigen::VectorXd d = ldlt_.permutationPinv() * y;
    if (g_.dot(d) > 0) d = -d;
    d /= d.cwiseAbs().maxCoeff();
    const double noise = kNoise * std::abs(E);
    for (double alpha = 0.05; alpha > 1e-8; alpha *= 0.5) {
      Eigen::VectorXd trial = q + alpha * d;
      const double Et = rve_.energy(trial, l1);
      if (std::isfinite(Et) && Et < E - noise) return q = trial, true;
    }
    return false;
  }

  const Rve& rve_;
  const NewtonOptions& opt_;
  NewtonResult& res_;
  LDLT ldlt_;
  SparseMatrix H_, A_;
  Eigen::VectorXd g_, gt_, d_, trial_;
  double mu_ = kMu0;  // the shift, carried from step to step and across load steps
};

}  // namespace

NewtonResult solve(const Rve& rve, double lambda1, const NewtonOptions& opt) {
  const auto start = Clock::now();
  NewtonResult res;
  res.lambda1 = lambda1;
  Iteration newton(rve, opt, res);
  Eigen::VectorXd q = rve.affine_state(1, 1, 1);  // lambda_1 = 1: the stress-free reference
  double at = 1;
  double step = (lambda1 - 1) / std::max(opt.load_steps, 1);
  std::string why;
  if (lambda1 == 1) {
    res.converged = newton.run(q, 1, why);
  } else {
    while (at != lambda1) {
      double next = std::abs(lambda1 - at) <= std::abs(step) * (1 + 1e-12) ? lambda1 : at + step;
      Eigen::VectorXd trial = q;
      rve.rescale(trial, at, next);
      if (newton.run(trial, next, why)) {
        q = trial, at = next;
        ++res.load_steps;
        continue;
      }
      if (++res.halvings > opt.max_halvings) break;
      step *= 0.5;
    }
    res.converged = at == lambda1;
  }
  if (!res.converged)
    res.reason = why + "; " + std::to_string(res.load_steps) + " load steps done, " +
                 std::to_string(res.halvings) + " halvings";
  res.q = q;
  res.seconds = since(start);
  return res;
}

Inertia inertia(const Rve& rve, const Eigen::VectorXd& q, double lambda1) {
  SparseMatrix H;
  Eigen::VectorXd g;
  rve.evaluate(q, lambda1, &g, &H);
  LDLT ldlt;
  ldlt.analyzePattern(H);
  return certify(ldlt, H, rve.diagonal_slots());
}

}  // namespace fibnet
