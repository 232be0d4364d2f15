#include "preconditioner.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <cstdlib>
#include <mutex>

#include "hypre_backend.hpp"
#include "plugin.hpp"

namespace fibnet {

namespace {

class FactorPreconditioner : public SpdPreconditioner {
 public:
  explicit FactorPreconditioner(Factorisation& f) : f_(f) {}
  bool build(const SparseMatrix& A, const std::vector<int>&) override {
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
  bool build(const SparseMatrix& A, const std::vector<int>&) override {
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
  bool build(const SparseMatrix& A, const std::vector<int>&) override {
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

// The multigrid plugin (hypre_backend.hpp), loaded and started once. OpenBLAS comes with
// hypre's chain: unless the user set its threads, it takes one (the solve's threads are the
// factorisation's, factorisation.cpp, which bounds them likewise before CHOLMOD loads).
using AmgFactory = SpdAmg* (*)(double);
struct Amg {
  AmgFactory factory = nullptr;
  int ranks = 1;
};
const Amg& amg_plugin() {
  static Amg amg;
  static std::string failure;  // (plugin.hpp: nothing thrown in call_once)
  static std::once_flag once;
  std::call_once(once, [] {
    if (!std::getenv("OPENBLAS_NUM_THREADS")) ::setenv("OPENBLAS_NUM_THREADS", "1", 1);
    void* start = plugin_entry("libfibnet_hypre.so", "fibnet_hypre_start", &failure);
    void* ranks = start ? plugin_entry("libfibnet_hypre.so", "fibnet_hypre_ranks", &failure) : nullptr;
    if (!ranks) return;
    reinterpret_cast<void (*)()>(start)();
    amg.ranks = reinterpret_cast<int (*)()>(ranks)();
    amg.factory = reinterpret_cast<AmgFactory>(plugin_entry("libfibnet_hypre.so", "fibnet_hypre_amg", &failure));
  });
  if (!amg.factory) throw std::runtime_error("the multigrid preconditioner could not be loaded: " + failure);
  return amg;
}
AmgFactory amg_factory() { return amg_plugin().factory; }

// BoomerAMG from the plugin.
class AmgPreconditioner : public SpdPreconditioner {
 public:
  AmgPreconditioner(double strong_threshold, bool systems) : amg_(amg_factory()(strong_threshold)), systems_(systems) {}
  bool build(const SparseMatrix& A, const std::vector<int>& axes) override { return ok_ = amg_->setup(A, systems_ ? axes : std::vector<int>{}); }
  void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const override { amg_->vcycle(r, z); }
  bool current() const override { return ok_; }

 private:
  std::unique_ptr<SpdAmg> amg_;
  bool systems_;
  bool ok_ = false;
};

}  // namespace

int load_preconditioner(PreconditionerKind kind) {
  return kind == PreconditionerKind::kAmg || kind == PreconditionerKind::kAmgScalar ? amg_plugin().ranks : 1;
}

std::unique_ptr<SpdPreconditioner> make_preconditioner(PreconditionerKind kind, Factorisation& f, const SolverConstants& c) {
  switch (kind) {
    case PreconditionerKind::kFactor: return std::make_unique<FactorPreconditioner>(f);
    case PreconditionerKind::kIncompleteCholesky: return std::make_unique<IncompleteCholeskyPreconditioner>();
    case PreconditionerKind::kJacobi: return std::make_unique<JacobiPreconditioner>();
    case PreconditionerKind::kAmg: return std::make_unique<AmgPreconditioner>(c.amg_strong_threshold, true);
    case PreconditionerKind::kAmgScalar: return std::make_unique<AmgPreconditioner>(c.amg_strong_threshold, false);
  }
  return nullptr;
}

}  // namespace fibnet
