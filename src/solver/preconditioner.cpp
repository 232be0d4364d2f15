#include "preconditioner.hpp"

#include <Eigen/IterativeLinearSolvers>

namespace fibnet {

namespace {

class FactorPreconditioner : public SpdPreconditioner {
 public:
  explicit FactorPreconditioner(Factorisation& f) : f_(f) {}
  bool build(const SparseMatrix& A) override {
    ok_ = f_.factorise(A);
    generation_ = f_.generation();
    return ok_;
  }
  void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const override { z = f_.solve(r); }
  bool current() const override { return ok_ && f_.generation() == generation_; }

 private:
  Factorisation& f_;
  unsigned long generation_ = 0;
  bool ok_ = false;
};

class IncompleteCholeskyPreconditioner : public SpdPreconditioner {
 public:
  bool build(const SparseMatrix& A) override {
    ic_.compute(A);
    ok_ = ic_.info() == Eigen::Success;
    return ok_;
  }
  void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const override { z = ic_.solve(r); }
  bool current() const override { return ok_; }

 private:
  Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::AMDOrdering<int>> ic_;
  bool ok_ = false;
};

class JacobiPreconditioner : public SpdPreconditioner {
 public:
  bool build(const SparseMatrix& A) override {
    inverse_ = A.diagonal();
    ok_ = (inverse_.array() > 0).all();
    inverse_ = inverse_.cwiseInverse();
    return ok_;
  }
  void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const override { z = inverse_.cwiseProduct(r); }
  bool current() const override { return ok_; }

 private:
  Eigen::VectorXd inverse_;
  bool ok_ = false;
};

}  // namespace

std::unique_ptr<SpdPreconditioner> make_preconditioner(PreconditionerKind kind, Factorisation& f) {
  switch (kind) {
    case PreconditionerKind::kFactor: return std::make_unique<FactorPreconditioner>(f);
    case PreconditionerKind::kIncompleteCholesky: return std::make_unique<IncompleteCholeskyPreconditioner>();
    case PreconditionerKind::kJacobi: return std::make_unique<JacobiPreconditioner>();
  }
  return nullptr;
}

}  // namespace fibnet
