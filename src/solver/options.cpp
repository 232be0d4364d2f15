#include "options.hpp"

#include <cstdlib>

#include "cores.hpp"
#include "format.hpp"

namespace fibnet {

namespace {

// A flag that names one of an enumeration's values (its Names table), into the field at(o). (A
// refused value leaves o as it was: Names::parse writes only what it finds.)
template <class E, size_t N, class At>
SolverFlag named(const char* flag, const Names<E, N>& names, At at, std::string doc) {
  NewtonOptions defaults;
  return {flag, names(at(defaults)), std::move(doc), [&names, at](const std::string& v, NewtonOptions& o) {
            return names.parse(v, at(o)) ? std::string() : "must be " + names.choices() + ", got '" + v + "'";
          }};
}

// --threads: a count, or auto (the cores the situation allows: cores.hpp), adapted per
// factorisation to the other cores' load.
std::string set_threads(const std::string& t, NewtonOptions& o) {
  const bool automatic = t == "auto";
  char* end = nullptr;
  const long n = automatic ? auto_threads() : std::strtol(t.c_str(), &end, 10);
  if (!automatic && (t.empty() || *end != '\0' || n < 1 || n > 1024)) return "must be auto or an integer in [1, 1024], got '" + t + "'";
  o.factorisation.threads = static_cast<int>(n);
  o.factorisation.adapt = automatic;
  return "";
}

}  // namespace

const std::vector<SolverFlag>& solver_flags() {
  static const std::vector<SolverFlag> flags = {
      named("step", kStepKindNames, [](auto& o) -> auto& { return o.step; },
            "the step of each iteration: direct (d = -(B + mu S)^-1 g, one factorisation), regularised-cg ((H + mu S) d = -g by "
            "conjugate gradients preconditioned by H+ + mu' S, truncated at negative curvature: --preconditioner), or truncated-cg "
            "(conjugate gradients on the true Hessian in a trust region, following negative curvature to its boundary, preconditioned: --preconditioner)"),
      named("step-matrix", kStepMatrixNames, [](auto& o) -> auto& { return o.matrix; },
            "the direct step's B: hessian (H, its shift raised until H + mu S is positive definite, each failure a factorisation), "
            "or convex (H+: H without the compressed fibres' negative stiffness, positive definite for any shift)"),
      named("scaling", kScalingNames, [](auto& o) -> auto& { return o.scaling; },
            "the shift's scaling S: mean (mean |B_ii| for every unknown) or diagonal (each unknown's own |B_ii|)"),
      named("preconditioner", kPreconditionerNames, [](auto& o) -> auto& { return o.preconditioner; },
            "the CG steps' preconditioner, of H+ + mu S: factor (kept while it serves), ichol (incomplete Cholesky), amg (a V-cycle of hypre's BoomerAMG, a plugin, each axis' unknowns coarsened apart), amg-scalar (every unknown alike) or jacobi; multigrid alone may run on several MPI ranks (mpirun -np P fn-solve ...: its hierarchy shared among them, rank 0 solving and writing)"),
      named("linear-solver", kLinearSolverNames, [](auto& o) -> auto& { return o.linear_solver; },
            "the direct step's: ldlt (the sparse factorisation), or pcg: the baseline, Jacobi-preconditioned conjugate gradients"),
      named("factorisation", kBackendNames, [](auto& o) -> auto& { return o.factorisation.backend; },
            "ldlt (Eigen's simplicial LDL^T), cholmod (CHOLMOD's supernodal LL^T), or auto: by size"),
      named("reuse-factor", kFactorReuseNames, [](auto& o) -> auto& { return o.reuse; },
            "solve a Newton step with the factorisation of an earlier one (conjugate gradients preconditioned by it), "
            "factorising afresh when they do not converge in a few iterations: on, off, or auto: with the CHOLMOD backend and G > 0 only (make bench)"),
      named("ordering", kOrderingNames, [](auto& o) -> auto& { return o.factorisation.ordering; },
            "fill-reducing ordering of the CHOLMOD backend: amd (approximate minimum degree), metis (METIS' nested dissection), "
            "nesdis (CHOLMOD's nested dissection), or auto: by size, as measured (make bench)"),
      {"threads", "auto",
       "threads of the CHOLMOD backend's factorisations (systems above " + std::to_string(kCholmodAbove) +
           " unknowns; the small ones are single-threaded): a number, or auto: at most SLURM_CPUS_PER_TASK under Slurm, 1 under "
           "make -j (a solve per core), else OMP_THREAD_LIMIT if set, else the cores this process may run on (its affinity), each "
           "factorisation taking them only where it has more than " + shortest(kParallelFlops) + " flops and the other cores are free, else one",
       set_threads},
  };
  return flags;
}

}  // namespace fibnet
