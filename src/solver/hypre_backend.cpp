// libfibnet_hypre.so: BoomerAMG through hypre's IJ interface (hypre_backend.hpp), on one MPI
// rank, or on every rank of an mpirun.
//
// A is handed to hypre as a ParCSR matrix: both triangles (hypre's AMG reads whole rows), each
// row's diagonal first, a block of rows per rank. On one rank the block is A. On P ranks
// (mpirun -np P fn-solve ...) rank 0 runs the solve and the others serve it (serve(), below):
// at a set-up rank 0 sends rank k its rows [n k / P, n (k + 1) / P), at a V-cycle its part of r,
// and gathers z; set-up and cycle are hypre's, collective, on every rank's block at once. The
// hierarchy and its work are spread; the assembly, CG's vectors and the certificate stay on
// rank 0 (doc/performance.md, "Beyond one machine").
#include "hypre_backend.hpp"

#include <HYPRE.h>
#include <HYPRE_parcsr_ls.h>
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-parameter"
#include <_hypre_utilities.h>  // hypre_CTAlloc: the dof map is hypre's to free
#pragma GCC diagnostic pop
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <cstdlib>
#include <map>
#include <memory>
#include <mpi.h>
#include <thread>
#include <vector>

namespace {

int rank = 0, ranks = 1;

// What rank 0 asks of the others, each command two numbers (what, the hierarchy's id).
enum Command : long long { kSetup = 1, kCycle, kDestroy, kQuit };
constexpr int kCommandTag = 1, kDataTag = 2;
void command(Command what, long long id) {
  const long long c[2] = {what, id};
  for (int k = 1; k < ranks; ++k) MPI_Send(c, 2, MPI_LONG_LONG, k, kCommandTag, MPI_COMM_WORLD);
}

// Rank k's block of n rows: [first(n, k), first(n, k + 1)) (the product in 64 bits: Debian's
// hypre indexes in 32).
HYPRE_BigInt first(HYPRE_BigInt n, int k) { return static_cast<HYPRE_BigInt>(static_cast<long long>(n) * k / ranks); }

// A failure between two ranks' halves of a collective would leave the others waiting in it for
// good (and MPI_Finalize waits for them): the job is ended instead, with the reason, exit 1.
[[noreturn]] void abort_job(const char* where, const char* what) {
  std::fprintf(stderr, "fn-solve: multigrid on %d MPI ranks: rank %d failed in %s: %s\n", ranks, rank, where, what);
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, 1);
  std::_Exit(1);
}
template <class F>
void or_abort(const char* where, F&& f) {
  if (ranks == 1) return f();  // (alone, a failure is the solve's: thrown on)
  try {
    f();
  } catch (const std::exception& e) {
    abort_job(where, e.what());
  } catch (...) {
    abort_job(where, "an unknown exception");
  }
}

// A block of A's rows, as rank 0 sends it: row lo + i has counts[i] entries, its diagonal first,
// in cols and values; functions[i] its unknown's function (empty: scalar AMG).
struct Rows {
  HYPRE_BigInt lo = 0, hi = 0;
  std::vector<HYPRE_Int> counts;
  std::vector<HYPRE_BigInt> cols;
  std::vector<double> values;
  std::vector<int> functions;
  int num_functions = 0;  // over every block (0: scalar)
};

// This rank's part of one hierarchy: its rows of A, the vectors, and BoomerAMG on them.
class Part {
 public:
  explicit Part(double strong_threshold) : strong_(strong_threshold) {}
  ~Part() { clear(); }
  Part(const Part&) = delete;
  Part& operator=(const Part&) = delete;

  // Collective: every rank sets up its part of the same hierarchy; true on every rank if none
  // reported an error.
  bool setup(const Rows& r) {
    clear();
    const HYPRE_Int m = static_cast<HYPRE_Int>(r.hi - r.lo);
    HYPRE_IJMatrixCreate(MPI_COMM_WORLD, r.lo, r.hi - 1, r.lo, r.hi - 1, &A_);
    HYPRE_IJMatrixSetObjectType(A_, HYPRE_PARCSR);
    HYPRE_IJMatrixSetRowSizes(A_, r.counts.data());
    HYPRE_IJMatrixInitialize(A_);
    index_.resize(static_cast<size_t>(m));
    for (HYPRE_Int i = 0; i < m; ++i) index_[static_cast<size_t>(i)] = r.lo + i;
    HYPRE_IJMatrixSetValues(A_, m, const_cast<HYPRE_Int*>(r.counts.data()), index_.data(), r.cols.data(), r.values.data());
    HYPRE_IJMatrixAssemble(A_);
    HYPRE_IJMatrixGetObject(A_, reinterpret_cast<void**>(&parA_));
    for (HYPRE_IJVector* v : {&b_, &x_}) {
      HYPRE_IJVectorCreate(MPI_COMM_WORLD, r.lo, r.hi - 1, v);
      HYPRE_IJVectorSetObjectType(*v, HYPRE_PARCSR);
      HYPRE_IJVectorInitialize(*v);
      HYPRE_IJVectorAssemble(*v);
    }
    HYPRE_IJVectorGetObject(b_, reinterpret_cast<void**>(&parb_));
    HYPRE_IJVectorGetObject(x_, reinterpret_cast<void**>(&parx_));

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
    if (r.num_functions > 0) {
      // The systems AMG by unknown: strength, coarsening and interpolation within each function
      // only (the three axes' displacements; a fibre couples them, but an axis' stiffness
      // dominates its own). The map is of this rank's rows; hypre owns it, and frees it with
      // the solver.
      HYPRE_Int* map = hypre_CTAlloc(HYPRE_Int, m, HYPRE_MEMORY_HOST);
      for (HYPRE_Int i = 0; i < m; ++i) map[i] = r.functions[static_cast<size_t>(i)];
      HYPRE_BoomerAMGSetNumFunctions(amg_, r.num_functions);
      HYPRE_BoomerAMGSetDofFunc(amg_, map);
    }
    HYPRE_ClearAllErrors();
    HYPRE_BoomerAMGSetup(amg_, parA_, parb_, parx_);
    int ok = HYPRE_GetError() == 0, all = 0;
    MPI_Allreduce(&ok, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    return all == 1;
  }

  void clear() {
    if (amg_) HYPRE_BoomerAMGDestroy(amg_);
    if (A_) HYPRE_IJMatrixDestroy(A_);
    if (b_) HYPRE_IJVectorDestroy(b_);
    if (x_) HYPRE_IJVectorDestroy(x_);
    amg_ = nullptr, A_ = nullptr, b_ = nullptr, x_ = nullptr;
  }

  // Collective: z = M^-1 r on this rank's rows.
  void cycle(const double* r, double* z) const {
    const HYPRE_Int m = static_cast<HYPRE_Int>(index_.size());
    HYPRE_IJVectorSetValues(b_, m, index_.data(), r);
    std::fill(z, z + m, 0.0);
    HYPRE_IJVectorSetValues(x_, m, index_.data(), z);
    HYPRE_BoomerAMGSolve(amg_, parA_, parb_, parx_);
    HYPRE_IJVectorGetValues(x_, m, index_.data(), z);
  }

 private:
  double strong_;
  std::vector<HYPRE_BigInt> index_;
  HYPRE_Solver amg_ = nullptr;
  HYPRE_IJMatrix A_ = nullptr;
  HYPRE_IJVector b_ = nullptr, x_ = nullptr;
  HYPRE_ParCSRMatrix parA_ = nullptr;
  HYPRE_ParVector parb_ = nullptr, parx_ = nullptr;
};

// The blocks' sizes and offsets of n rows, for MPI's scatter and gather of a vector.
void blocks(HYPRE_BigInt n, std::vector<int>& sizes, std::vector<int>& offsets) {
  sizes.resize(static_cast<size_t>(ranks));
  offsets.resize(static_cast<size_t>(ranks));
  for (int k = 0; k < ranks; ++k) {
    offsets[static_cast<size_t>(k)] = static_cast<int>(first(n, k));
    sizes[static_cast<size_t>(k)] = static_cast<int>(first(n, k + 1) - first(n, k));
  }
}

// A rank other than 0: receives its block of each hierarchy rank 0 sets up and takes its part
// in every cycle, until rank 0 quits (it writes nothing). It waits for a command asleep, not
// spinning as MPI's blocking receive does: between cycles the machine is rank 0's (its assembly,
// and its factorisation's threads where mpirun binds no rank to a core: --bind-to none).
void serve_commands() {
  std::map<long long, std::unique_ptr<Part>> parts;
  std::map<long long, HYPRE_BigInt> size;  // each hierarchy's n
  std::vector<double> r, z;
  for (;;) {
    long long c[2];
    MPI_Request request;
    MPI_Irecv(c, 2, MPI_LONG_LONG, 0, kCommandTag, MPI_COMM_WORLD, &request);
    for (int done = 0; MPI_Test(&request, &done, MPI_STATUS_IGNORE), !done;) std::this_thread::sleep_for(std::chrono::microseconds(50));
    const long long id = c[1];
    if (c[0] == kSetup) {
      Rows rows;
      long long head[5];  // lo, hi, nonzeros, num_functions, n
      double strong = 0;
      MPI_Recv(head, 5, MPI_LONG_LONG, 0, kDataTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      MPI_Recv(&strong, 1, MPI_DOUBLE, 0, kDataTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      rows.lo = head[0], rows.hi = head[1], rows.num_functions = static_cast<int>(head[3]);
      const size_t m = static_cast<size_t>(rows.hi - rows.lo), nnz = static_cast<size_t>(head[2]);
      rows.counts.resize(m), rows.cols.resize(nnz), rows.values.resize(nnz);
      MPI_Recv(rows.counts.data(), static_cast<int>(m), HYPRE_MPI_INT, 0, kDataTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      MPI_Recv(rows.cols.data(), static_cast<int>(nnz), HYPRE_MPI_BIG_INT, 0, kDataTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      MPI_Recv(rows.values.data(), static_cast<int>(nnz), MPI_DOUBLE, 0, kDataTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (rows.num_functions > 0) {
        rows.functions.resize(m);
        MPI_Recv(rows.functions.data(), static_cast<int>(m), MPI_INT, 0, kDataTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      }
      auto& part = parts[id];
      part = std::make_unique<Part>(strong);
      size[id] = head[4];
      part->setup(rows);
    } else if (c[0] == kCycle) {
      std::vector<int> sizes, offsets;
      blocks(size.at(id), sizes, offsets);
      const int m = sizes[static_cast<size_t>(rank)];
      r.resize(static_cast<size_t>(m)), z.resize(static_cast<size_t>(m));
      MPI_Scatterv(nullptr, nullptr, nullptr, MPI_DOUBLE, r.data(), m, MPI_DOUBLE, 0, MPI_COMM_WORLD);
      parts.at(id)->cycle(r.data(), z.data());
      MPI_Gatherv(z.data(), m, MPI_DOUBLE, nullptr, nullptr, nullptr, MPI_DOUBLE, 0, MPI_COMM_WORLD);
    } else if (c[0] == kDestroy) {
      parts.erase(id), size.erase(id);
    } else {  // kQuit
      return;
    }
  }
}
// ... and then the process ends (nothing thrown out of it: it runs inside the loader's
// std::call_once, plugin.hpp).
[[noreturn]] void serve() {
  or_abort("serving rank 0", serve_commands);
  HYPRE_Finalize();
  MPI_Finalize();
  std::exit(0);
}

// MPI (as a singleton, for which Open MPI starts its helper daemon, orted: ~0.35 s here; or as
// one of mpirun's ranks) and hypre, each initialised once, on the plugin's first use; rank 0
// finalises them when the process exits, the others serve it from here on.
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
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  HYPRE_Init();
  if (rank != 0) serve();
  std::atexit([] {
    command(kQuit, 0);
    HYPRE_Finalize();
    int done = 0;
    MPI_Finalized(&done);
    if (!done) MPI_Finalize();
  });
}

// Rank 0's handle of a hierarchy: its own part, and the commands that make the others do theirs.
class BoomerAmg : public fibnet::SpdAmg {
 public:
  explicit BoomerAmg(double strong_threshold) : strong_(strong_threshold), part_(strong_threshold) {
    start();
    static long long ids = 0;
    id_ = ++ids;
  }
  ~BoomerAmg() override {
    if (set_) command(kDestroy, id_);
  }
  BoomerAmg(const BoomerAmg&) = delete;
  BoomerAmg& operator=(const BoomerAmg&) = delete;

  bool setup(const fibnet::SparseMatrix& lower, const std::vector<int>& functions) override {
    // The last hierarchy goes first, on every rank: a failed set-up leaves none to cycle with.
    if (set_) command(kDestroy, id_);
    set_ = false;
    part_.clear();
    n_ = static_cast<HYPRE_BigInt>(lower.rows());
    if (!functions.empty() && functions.size() != static_cast<size_t>(n_)) return false;  // (not this matrix's unknowns)
    if (n_ < ranks) return false;                                                          // (a block per rank)
    // Whole rows, diagonal first (hypre's smoothers find it there), every row's.
    const fibnet::SparseMatrix full = lower.selfadjointView<Eigen::Lower>();
    Rows all;
    all.hi = n_;
    all.counts.resize(static_cast<size_t>(n_));
    all.cols.reserve(static_cast<size_t>(full.nonZeros()));
    all.values.reserve(static_cast<size_t>(full.nonZeros()));
    std::vector<size_t> row_start(static_cast<size_t>(n_) + 1);
    for (HYPRE_BigInt j = 0; j < n_; ++j) {  // (symmetric: column j is row j)
      row_start[static_cast<size_t>(j)] = all.values.size();
      all.cols.push_back(j);
      all.values.push_back(0);
      const size_t diag = all.values.size() - 1;
      for (fibnet::SparseMatrix::InnerIterator it(full, static_cast<Eigen::Index>(j)); it; ++it) {
        if (it.row() == j) all.values[diag] = it.value();
        else {
          all.cols.push_back(static_cast<HYPRE_BigInt>(it.row()));
          all.values.push_back(it.value());
        }
      }
      all.counts[static_cast<size_t>(j)] = static_cast<HYPRE_Int>(all.values.size() - diag);
    }
    row_start.back() = all.values.size();
    if (!functions.empty()) {
      all.functions = functions;
      all.num_functions = *std::max_element(functions.begin(), functions.end()) + 1;
    }
    // From the command on, the others are in the set-up with this rank: a failure here ends the
    // job (abort_job), not this solve alone.
    set_ = true;
    if (ranks > 1) command(kSetup, id_);
    bool ok = false;
    or_abort("the set-up", [&] { ok = share_and_set_up(all, row_start); });
    return ok;
  }

  void vcycle(const Eigen::VectorXd& r, Eigen::VectorXd& z) const override {
    z.resize(static_cast<Eigen::Index>(n_));
    if (ranks == 1) return part_.cycle(r.data(), z.data());
    command(kCycle, id_);
    or_abort("a V-cycle", [&] {
      const int m = sizes_[0];
      r0_.resize(static_cast<size_t>(m));
      MPI_Scatterv(r.data(), sizes_.data(), offsets_.data(), MPI_DOUBLE, r0_.data(), m, MPI_DOUBLE, 0, MPI_COMM_WORLD);
      part_.cycle(r0_.data(), z.data());  // (rank 0's block is z's first m entries)
      MPI_Gatherv(MPI_IN_PLACE, m, MPI_DOUBLE, z.data(), sizes_.data(), offsets_.data(), MPI_DOUBLE, 0, MPI_COMM_WORLD);
    });
  }

 private:
  // Each other rank's block of `all` (rows starting at row_start), sent; this rank's kept and set up.
  bool share_and_set_up(Rows& all, const std::vector<size_t>& row_start) {
    for (int k = 1; k < ranks; ++k) {
      const size_t lo = static_cast<size_t>(first(n_, k)), hi = static_cast<size_t>(first(n_, k + 1));
      const size_t a = row_start[lo], b = row_start[hi];
      const long long head[5] = {static_cast<long long>(lo), static_cast<long long>(hi), static_cast<long long>(b - a), all.num_functions, n_};
      MPI_Send(head, 5, MPI_LONG_LONG, k, kDataTag, MPI_COMM_WORLD);
      MPI_Send(&strong_, 1, MPI_DOUBLE, k, kDataTag, MPI_COMM_WORLD);
      MPI_Send(all.counts.data() + lo, static_cast<int>(hi - lo), HYPRE_MPI_INT, k, kDataTag, MPI_COMM_WORLD);
      MPI_Send(all.cols.data() + a, static_cast<int>(b - a), HYPRE_MPI_BIG_INT, k, kDataTag, MPI_COMM_WORLD);
      MPI_Send(all.values.data() + a, static_cast<int>(b - a), MPI_DOUBLE, k, kDataTag, MPI_COMM_WORLD);
      if (all.num_functions > 0) MPI_Send(all.functions.data() + lo, static_cast<int>(hi - lo), MPI_INT, k, kDataTag, MPI_COMM_WORLD);
    }
    const size_t own = static_cast<size_t>(first(n_, 1));
    all.hi = static_cast<HYPRE_BigInt>(own);
    all.counts.resize(own), all.cols.resize(row_start[own]), all.values.resize(row_start[own]);
    if (!all.functions.empty()) all.functions.resize(own);
    blocks(n_, sizes_, offsets_);
    return part_.setup(all);
  }

  double strong_;
  Part part_;
  long long id_ = 0;
  bool set_ = false;  // whether the other ranks hold a part of it
  HYPRE_BigInt n_ = 0;
  std::vector<int> sizes_, offsets_;
  mutable std::vector<double> r0_;
};

}  // namespace

extern "C" void fibnet_hypre_start() { start(); }
extern "C" int fibnet_hypre_ranks() { return ranks; }
extern "C" fibnet::SpdAmg* fibnet_hypre_amg(double strong_threshold) { return new BoomerAmg(strong_threshold); }
