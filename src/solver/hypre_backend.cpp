// libfibnet_hypre.so: BoomerAMG through hypre's IJ interface (hypre_backend.hpp).
//
// A is handed over as a ParCSR matrix of one rank: both triangles (hypre's AMG reads whole rows),
// each row's diagonal first. The vectors are made once per hierarchy and reused by every cycle.
#include "hypre_backend.hpp"

#include <HYPRE.h>
#include <HYPRE_parcsr_ls.h>
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-parameter"
#include <_hypre_utilities.h>  // hypre_CTAlloc: the dof map is hypre's to free
#pragma GCC diagnostic pop
#include <algorithm>
#include <cstdlib>
#include <mpi.h>
#include <vector>

namespace {

// MPI as a singleton (Open MPI starts its helper daemon, orted, for it: ~0.35 s here) and hypre,
// each initialised once, on the plugin's first use, and finalised when the process exits.
void start() {
  static bool started = false;
  if (started) return;
  started = true;
  int mpi = 0;
  MPI_Initialized(&mpi);
  if (!mpi) {
    int argc = 0;
    char** argv = nullptr;
    MPI_Init(&argc, &argv);
  }
  HYPRE_Init();
  std::atexit([] {
    HYPRE_Finalize();
    int done = 0;
    MPI_Finalized(&done);
    if (!done) MPI_Finalize();
  });
}

class BoomerAmg : public fibnet::SpdAmg {
 public:
  explicit BoomerAmg(double strong_threshold) : strong_(strong_threshold) { start(); }
  ~BoomerAmg() override { clear(); }
  BoomerAmg(const BoomerAmg&) = delete;
  BoomerAmg& operator=(const BoomerAmg&) = delete;

  bool setup(const fibnet::SparseMatrix& lower, const std::vector<int>& functions) override {
    clear();
    n_ = static_cast<HYPRE_Int>(lower.rows());
    // Whole rows, diagonal first (hypre's smoothers find it there).
    const fibnet::SparseMatrix full = lower.selfadjointView<Eigen::Lower>();
    std::vector<HYPRE_Int> counts(n_), rows(n_), cols;
    std::vector<double> values;
    cols.reserve(static_cast<size_t>(full.nonZeros()));
    values.reserve(static_cast<size_t>(full.nonZeros()));
    for (HYPRE_Int j = 0; j < n_; ++j) {  // (symmetric: column j is row j)
      rows[j] = j;
      cols.push_back(j);
      values.push_back(0);
      const size_t diag = values.size() - 1;
      for (fibnet::SparseMatrix::InnerIterator it(full, j); it; ++it) {
        if (it.row() == j) values[diag] = it.value();
        else {
          cols.push_back(static_cast<HYPRE_Int>(it.row()));
          values.push_back(it.value());
        }
      }
      counts[j] = static_cast<HYPRE_Int>(values.size() - diag);
    }
    HYPRE_IJMatrixCreate(MPI_COMM_SELF, 0, n_ - 1, 0, n_ - 1, &A_);
    HYPRE_IJMatrixSetObjectType(A_, HYPRE_PARCSR);
    HYPRE_IJMatrixSetRowSizes(A_, counts.data());
    HYPRE_IJMatrixInitialize(A_);
    HYPRE_IJMatrixSetValues(A_, n_, counts.data(), rows.data(), cols.data(), values.data());
    HYPRE_IJMatrixAssemble(A_);
    HYPRE_IJMatrixGetObject(A_, reinterpret_cast<void**>(&parA_));
    for (HYPRE_IJVector* v : {&b_, &x_}) {
      HYPRE_IJVectorCreate(MPI_COMM_SELF, 0, n_ - 1, v);
      HYPRE_IJVectorSetObjectType(*v, HYPRE_PARCSR);
      HYPRE_IJVectorInitialize(*v);
      HYPRE_IJVectorAssemble(*v);
    }
    HYPRE_IJVectorGetObject(b_, reinterpret_cast<void**>(&parb_));
    HYPRE_IJVectorGetObject(x_, reinterpret_cast<void**>(&parx_));
    index_.resize(n_);
    for (HYPRE_Int i = 0; i < n_; ++i) index_[i] = i;

    HYPRE_BoomerAMGCreate(&amg_);
    HYPRE_BoomerAMGSetPrintLevel(amg_, 0);
    HYPRE_BoomerAMGSetMaxIter(amg_, 1);  // one V-cycle per application: a preconditioner
    HYPRE_BoomerAMGSetTol(amg_, 0.0);
    HYPRE_BoomerAMGSetCoarsenType(amg_, 10);  // HMIS, with
    HYPRE_BoomerAMGSetInterpType(amg_, 6);    // extended+i interpolation, truncated to
    HYPRE_BoomerAMGSetPMaxElmts(amg_, 4);     // 4 entries a row: hypre's advice for 3D
    HYPRE_BoomerAMGSetStrongThreshold(amg_, strong_);
    HYPRE_BoomerAMGSetRelaxType(amg_, 8);     // l1-scaled symmetric Gauss-Seidel: M symmetric
    HYPRE_BoomerAMGSetRelaxOrder(amg_, 0);
    HYPRE_BoomerAMGSetNumSweeps(amg_, 1);
    if (!functions.empty()) {
      if (functions.size() != static_cast<size_t>(n_)) return ok_ = false;  // (not this matrix's unknowns)
      // The systems AMG by unknown: strength, coarsening and interpolation within each function
      // only (the three axes' displacements; a fibre couples them, but an axis' stiffness
      // dominates its own). hypre owns the map, and frees it with the solver.
      int most = 0;
      for (int f : functions) most = std::max(most, f);
      HYPRE_Int* map = hypre_CTAlloc(HYPRE_Int, n_, HYPRE_MEMORY_HOST);
      for (HYPRE_Int i = 0; i < n_; ++i) map[i] = functions[static_cast<size_t>(i)];
      HYPRE_BoomerAMGSetNumFunctions(amg_, most + 1);
      HYPRE_BoomerAMGSetDofFunc(amg_, map);
    }
    HYPRE_ClearAllErrors();
    HYPRE_BoomerAMGSetup(amg_, parA_, parb_, parx_);
    ok_ = HYPRE_GetError() == 0;
    return ok_;
  }

  void vcycle(const Eigen::VectorXd& r, Eigen::VectorXd& z) const override {
    HYPRE_IJVectorSetValues(b_, n_, index_.data(), r.data());
    z.setZero(n_);
    HYPRE_IJVectorSetValues(x_, n_, index_.data(), z.data());
    HYPRE_BoomerAMGSolve(amg_, parA_, parb_, parx_);
    HYPRE_IJVectorGetValues(x_, n_, index_.data(), z.data());
  }

 private:
  void clear() {
    if (amg_) HYPRE_BoomerAMGDestroy(amg_);
    if (A_) HYPRE_IJMatrixDestroy(A_);
    if (b_) HYPRE_IJVectorDestroy(b_);
    if (x_) HYPRE_IJVectorDestroy(x_);
    amg_ = nullptr, A_ = nullptr, b_ = nullptr, x_ = nullptr;
    ok_ = false;
  }
  double strong_;
  HYPRE_Int n_ = 0;
  std::vector<HYPRE_Int> index_;
  HYPRE_Solver amg_ = nullptr;
  HYPRE_IJMatrix A_ = nullptr;
  HYPRE_IJVector b_ = nullptr, x_ = nullptr;
  HYPRE_ParCSRMatrix parA_ = nullptr;
  HYPRE_ParVector parb_ = nullptr, parx_ = nullptr;
  bool ok_ = false;
};

}  // namespace

extern "C" void fibnet_hypre_start() { start(); }
extern "C" fibnet::SpdAmg* fibnet_hypre_amg(double strong_threshold) { return new BoomerAmg(strong_threshold); }
