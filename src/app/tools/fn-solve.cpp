// fn-solve: an RVE network, lambda_1 and the material parameters -> the solved RVE
// (doc/model.md 4-6): stretches, Poisson's ratio, the stress tensors in Pa, fibre-stretch
// statistics, and how the solve went (iterations, residual, time, stability certificate).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <gsl/gsl_rng.h>
#include <memory>
#include <optional>
#include <iostream>

#include "cli.hpp"
#include "run_key.hpp"
#include "parameters.hpp"
#include "error.hpp"
#include "network_io.hpp"
#include "newton.hpp"
#include "solution.hpp"
#include "state.hpp"
#include "stress.hpp"
#include "table.hpp"
#include "vtk.hpp"

using namespace fibnet;

namespace {

void write_fibres(const std::string& path, const Rve& rve, const Eigen::VectorXd& q, double l1,
                  const Header& header, double force_unit) {
  const Network& net = rve.network();
  const auto x = rve.positions(q, l1);
  const auto fs = rve.fibres(q, l1);
  const Eigen::Vector3d lambda = rve.stretches(q, l1);
  TableWriter out(path, header);
  out.comment("fibres = " + std::to_string(net.size()));
  out.comment("X: reference, x: deformed, both in RVE-side units; stretch = l / l0; affine_stretch = |F (Xb - Xa)| / l0,");
  out.comment("F = diag(lambda1, lambda2, lambda3), the stretch under the affine motion; face_a, face_b:");
  out.comment("the face each end node lies on (0 interior, 1..6 the face -x, +x, -y, +y, -z, +z)");
  if (net.periodic) out.comment("periodic network: the end b of a fibre that crosses the box is b's image there, a + d");
  out.block("", "", {"id", "a", "b", "face_a", "face_b", "Xa", "Ya", "Za", "Xb", "Yb", "Zb", "xa", "ya", "za", "xb", "yb", "zb", "stretch", "affine_stretch", "force_N"});
  for (int f = 0; f < net.size(); ++f) {
    const int a = net.fibres[f].a, b = net.fibres[f].b;
    std::vector<std::string> row{std::to_string(f), std::to_string(a), std::to_string(b), std::to_string(net.face[a]), std::to_string(net.face[b])};
    // A periodic fibre that crosses the box ends at b's image, a + d.
    const Eigen::Vector3d Xb = net.periodic ? Eigen::Vector3d(net.X[a] + net.reference_vector(f)) : net.X[b];
    const Eigen::Vector3d xb = net.periodic ? Eigen::Vector3d(x[a] + net.vector(f, x, lambda)) : x[b];
    for (const auto* v : {&net.X[a], &Xb, &x[a], &xb})
      for (int k = 0; k < 3; ++k) row.push_back(fmt((*v)[k]));
    row.push_back(fmt(fs[f].stretch));
    row.push_back(fmt(affine_stretch(net, lambda, f)));
    row.push_back(fmt(fs[f].force * force_unit));
    out.row(row);
  }
  out.commit();
}

// q's interior coordinates displaced by fraction h (2u - 1), h the unknown's length scale
// (Rve::length_scale), u uniform from GSL's mt19937 with this seed, in the order of the unknowns.
void perturb_interior(const Rve& rve, Eigen::VectorXd& q, double fraction, int seed) {
  std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
  gsl_rng_set(rng.get(), static_cast<unsigned long>(seed));
  const Eigen::VectorXd h = rve.length_scale();
  for (Eigen::Index i = 0; i + 2 < q.size(); ++i) q[i] += fraction * h[i] * (2 * gsl_rng_uniform(rng.get()) - 1);
}

// The run's files, by option.
struct Files {
  std::string network, output, fibres, state, initial, outcome, vtp;
  std::vector<RunFile> inputs() const {
    std::vector<RunFile> in{{"network", network}};
    if (!initial.empty()) in.push_back({"initial", initial});
    return in;
  }
  std::vector<RunFile> outputs() const {
    std::vector<RunFile> out{{"output", output}};
    for (const auto& [option, path] : {std::pair<const char*, const std::string&>{"outcome", outcome}, {"fibres", fibres}, {"state", state}, {"vtp", vtp}})
      if (!path.empty()) out.push_back({option, path});
    return out;
  }
};

// The tool's options (add_options declares each with its field).
struct Args {
  Files files;
  double perturb = 0;
  int perturb_seed = 1, axis = 1, load_steps = 1, max_iterations = 1;
  std::string label;
  std::vector<std::string> solver_flags;  // the values of solver_flags(), in its order
  double lambda1 = 0, G = 0, nu_m = 0, B = 0, compression = 0, tol = 0;
  PhysicalArgs physical;
};

// The solver's options: the counts, the trace, then every flag of the table (options.hpp) read
// back through it.
NewtonOptions solver_options(const Args& a, bool verbose) {
  NewtonOptions opt;
  opt.tol = a.tol;
  opt.load_steps = a.load_steps;
  opt.max_iterations = a.max_iterations;
  if (verbose) opt.trace = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  const auto& flags = solver_flags();
  for (size_t i = 0; i < flags.size(); ++i)
    if (const std::string why = flags[i].set(a.solver_flags[i], opt); !why.empty()) throw InputError(std::string("--") + flags[i].flag + ": " + why);
  if (std::string why; !opt.validate(&why)) throw InputError("solver options: " + why);
  return opt;
}


// Where the solve starts: the reference (none), a state (--initial), either perturbed (--perturb).
std::optional<Start> starting_state(const Rve& rve, const Args& a, const std::string& initial, int axis) {
  const double perturb = a.perturb;
  if (initial.empty() && perturb == 0) return std::nullopt;
  Start start;
  if (!initial.empty()) {
    const State st = read_state(initial);
    if (st.axis != axis) throw InputError(initial + ": a state loaded along axis " + std::to_string(st.axis + 1) + ", not --axis " + std::to_string(axis + 1));
    start.q = rve.state(st.x, st.lambda, initial);
    start.lambda1 = st.lambda[axis];
  } else {
    start.q = rve.affine_state(1, 1, 1);
  }
  if (perturb > 0) perturb_interior(rve, start.q, perturb, a.perturb_seed);
  return start;
}

// fn-solve --outcome: how the solve ended, as data.
// How far the solve went: shared by the solution and the outcome.
void add_progress(Solution& s, const NewtonResult& r) {
  s.add("iterations", r.iterations);
  s.add("load_steps", r.load_steps);
  s.add("halvings", r.halvings);
  s.add("escapes", r.escapes);
  s.add("residual", r.residual);
  s.add("residual_force", r.residual_force);
  s.add("residual_force_bound", r.bound_force);
  s.add("residual_stress", r.residual_stress);
  s.add("residual_stress_bound", r.bound_stress);
}

// A converged solve's outcome ends with the answer's headline numbers (the solution's own), so
// that a grid of outcomes (make stability) is its own record; a failed one's are absent.
Solution outcome_record(const NewtonResult& r, Status status, const std::string& reason, const Solution* answer = nullptr) {
  Solution o;
  o.add("status", status_name(status));
  o.add("reason", encode_token(reason.empty() ? "-" : reason));
  add_progress(o, r);
  o.add("inertia_negative", r.inertia.negative);
  o.add("lambda_min", r.inertia.lambda_min);
  o.add("time_solve_s", r.seconds);
  if (answer)
    for (const auto& kv : answer->fields)
      if (kv.first == "poisson" || kv.first == "sigma_tot_11_Pa" || kv.first == "mean_fibre_stretch") o.fields.push_back(kv);
  return o;
}

// The solution's fields (doc/tools.md, "File formats"), in three parts: the run, the answer in
// Pa, how it was found.
void add_run(Solution& s, const Args& a, const Files& files, const NetworkFile& file, const Rve& rve, const Physical& phys,
             double side) {
  const Network& net = file.net;
  s.add("label", a.label);
  s.add("network", encode_token(files.network));
  // (the network's header values, as text: one token each; an empty one is absent)
  for (const char* key : {"seed", "seed_density", "prestretch", "omega_11"}) {
    const std::string v = file.meta_or(key, "");
    s.add(key, v.empty() ? "-" : encode_token(v));
  }
  s.add("fibres", net.size());
  s.add("nodes", net.nodes());
  s.add("interior_degree", net.mean_interior_degree());
  s.add("dofs", rve.dofs());
  s.add("side_um", parameter("side").from_si(side));
  s.add("G_Pa", a.G);
  s.add("nu_m", a.nu_m);
  s.add("B", a.B);
  s.add("E_f_Pa", phys.fibre_modulus);
  s.add("fibre_radius_nm", parameter("fibre-radius").from_si(phys.fibre_radius));
  s.add("side_given_um", parameter("side").from_si(phys.side_given));
  s.add("G_star", rve.matrix_law().G);
}

void add_answer(Solution& s, const Measures& m, int axis, double unit) {
  s.add("lambda1", m.lambda[0]);
  s.add("lambda2", m.lambda[1]);
  s.add("lambda3", m.lambda[2]);
  s.add("J", m.J);
  s.add("poisson", m.poisson);
  s.add("poisson_log", m.poisson_log);
  s.add("poisson_green", m.poisson_green);
  // The stresses per current volume (sigma_, Cauchy) and per reference volume (sigmaV0_, J sigma):
  // the two readings of Eq. 2's V (stress.hpp).
  const char* names[] = {"col", "nfm", "tot"};
  const Eigen::Matrix3d* tensors[] = {&m.sigma_col, &m.sigma_nfm, &m.sigma_tot};
  for (const auto& [prefix, scale] : {std::pair<const char*, double>{"sigma_", unit}, {"sigmaV0_", unit * m.J}})
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          s.add(prefix + std::string(names[k]) + "_" + std::to_string(i + 1) + std::to_string(j + 1) + "_Pa", (*tensors[k])(i, j) * scale);
  s.add("nfm_share", m.sigma_tot(axis, axis) != 0 ? m.sigma_nfm(axis, axis) / m.sigma_tot(axis, axis) : 0.0);
  s.add("pressure_nfm_Pa", m.pressure * unit);
  s.add("pressure_vol_nfm_Pa", m.pressure_vol * unit);
  s.add("sigma_col_lateral_Pa", m.col_lateral * unit);
  s.add("mean_fibre_stretch", m.mean_stretch);
  s.add("tension_fraction", m.tension);
  s.add("compression_fraction", m.compression);
  s.add("unstretched_fraction", m.unstretched);
  // Against the affine motion, and the fibres' orientation before and after (stress.hpp).
  s.add("mean_fibre_stretch_weighted", m.weighted_stretch);
  s.add("affine_mean_fibre_stretch", m.affine_stretch);
  s.add("affine_compression_fraction", m.affine_compression);
  s.add("affine_unstretched_fraction", m.affine_unstretched);
  s.add("non_affinity", m.non_affinity);
  for (const auto& [prefix, omega] : {std::pair<const char*, const Eigen::Matrix3d*>{"omega_reference_", &m.omega_reference},
                                      {"omega_deformed_", &m.omega_deformed}, {"omega_affine_", &m.omega_affine}})
    for (int i = 0; i < 3; ++i) s.add(prefix + std::to_string(11 * (i + 1)), (*omega)(i, i));
}

void add_how_found(Solution& s, const NewtonResult& r) {
  s.add("energy", r.energy);
  s.add("status", status_name(r.status));
  add_progress(s, r);
  s.add("residual_floor", r.floor);
  s.add("stable", r.inertia.stable() ? 1 : 0);
  s.add("inertia_positive", r.inertia.positive);
  s.add("inertia_negative", r.inertia.negative);
  s.add("certificate_shift", r.inertia.shift);
  s.add("lambda_min", r.inertia.lambda_min);
  s.add("lateral_stiffness", r.inertia.lateral);
  // How far lambda_2 and lambda_3 are from the equilibrium, to first order (the lateral part of
  // the certificate's Newton correction): what the answer is determined to.
  s.add("lateral_correction", r.inertia.correction);
  // How it was found: the factorisation (backend, threads, ordering, its factor's size and
  // flops) and every factorisation of the solve, the certificate's included, with those found
  // not positive definite and the runs they came in (each a shift rising until it sufficed).
  s.add("factorisation", kBackendNames(r.backend));
  s.add("factorisation_threads", r.threads);
  s.add("ordering", r.backend == Backend::kCholmod ? ordering_name(r.ordering) : "amd");
  s.add("factor_nonzeros", r.factor_nonzeros);
  s.add("flops_per_factorisation", r.flops);
  s.add("factorisations", r.factorisations);
  s.add("not_positive_definite", r.not_positive_definite);
  s.add("not_positive_definite_runs", r.not_positive_definite_runs);
  s.add("time_solve_s", r.seconds);
  s.add("time_assembly_s", r.seconds_assembly);
  s.add("time_trial_s", r.seconds_trial);
  s.add("time_scale_s", r.seconds_scale);
  s.add("time_certificate_s", r.seconds_certificate);
  s.add("time_factorisation_s", r.seconds_factorisation);
  s.add("cg_iterations", r.cg_iterations);
  // Steps solved with the factor of an earlier one (conjugate gradients preconditioned by it),
  // and the time spent trying (NewtonOptions::reuse).
  s.add("factor_reuse", r.reuse ? "on" : "off");
  s.add("reused_steps", r.reused_steps);
  s.add("time_krylov_s", r.seconds_krylov);
}

Solution results(const Args& a, const NetworkFile& file, const Rve& rve, const NewtonResult& r,
                 const Measures& m, const Physical& phys, double side, double unit) {
  Solution s;
  add_run(s, a, a.files, file, rve, phys, side);
  add_answer(s, m, a.axis - 1, unit);
  add_how_found(s, r);
  return s;
}

}  // namespace

// The options: the files, the start, the solver's settings, then the model's parameters
// (parameters.hpp) and --config.
void add_options(Tool& tool, Args& a) {
  Files& f = a.files;
  tool.options.add_options()
      ("network,n", po::value(&f.network)->required(), "the RVE network (fn-prestretch)")
      ("output,o", po::value(&f.output)->required(), "output: the solution")
      ("fibres", po::value(&f.fibres), "output: per-fibre stretch and deformed coordinates")
      ("state", po::value(&f.state), "output: the equilibrium state (every node's position, the stretches), for --initial")
      ("vtp", po::value(&f.vtp), "output: the network and its solution as VTK XML PolyData, for ParaView: deformed nodes (um) with their "
          "reference positions, displacements and boundary flag, fibres with their stretch, force, rest length and compression flag "
          "(a periodic network's crossing fibres cut at the cell's faces; doc/tools.md)")
      ("outcome", po::value(&f.outcome), "output: how the solve ended ('key value': status, reason, iterations, residual, time ...), "
          "written also when it fails (exit 1): status converged, max_iterations, no_descent, not_positive_definite, saddle, "
          "nonfinite, collapsed, undetermined or unresolved")
      ("initial", po::value(&f.initial), "start from this state (fn-solve --state of the same network and axis, at any lambda_1) "
          "instead of the stress-free reference: a warm start, or the next step of a strain path")
      ("perturb", real("perturb", 0.0, Range::closed(0, 0.5), &a.perturb), "displace every interior node of the start (the reference, or --initial) by a "
          "uniform random amount, along each axis up to this fraction of its shortest fibre, in [0, 0.5]: another start, to find other minima")
      ("perturb-seed", integer("perturb-seed", 1, 1, 2147483647, &a.perturb_seed), "RNG seed of --perturb (gsl_rng_mt19937)")
      ("label", label_option("label", "-", &a.label), "a name for the run (e.g. its group): 1-64 of A-Z a-z 0-9 . _ + -")
      ("axis", integer("axis", 1, 1, 3, &a.axis), "the loaded axis, 1, 2 or 3 (the paper's: 1); the other two are free")
      ("load-steps", integer("load-steps", NewtonOptions{}.load_steps, 1, 100000, &a.load_steps), "initial number of load steps")
      ("max-iterations", integer("max-iterations", NewtonOptions{}.max_iterations, 1, 10000000, &a.max_iterations), "Newton iterations per load step");
  const auto& flags = solver_flags();
  a.solver_flags.resize(flags.size());
  for (size_t i = 0; i < flags.size(); ++i)
    tool.options.add_options()(flags[i].flag, po::value(&a.solver_flags[i])->default_value(flags[i].default_text), flags[i].doc.c_str());
  tool.options.add_options()("verbose,v", "print one line per Newton iteration on stderr");
  add_parameters(tool.options, {{"lambda1", &a.lambda1}, {"G", &a.G}, {"nu-m", &a.nu_m}, {"B", &a.B}, {"compression", &a.compression}, {"tol", &a.tol}});
  add_physical_options(tool.options, a.physical, true);
  tool.enable_config();
  tool.enable_run();
}

int main(int argc, char** argv) {
  Tool tool("fn-solve", "--network RVE.net --output RUN.sol [options]",
            "Applies lambda_1 to the RVE along --axis (default 1), leaves the other faces free, and\n"
            "finds the stable equilibrium of fibres (Eq. 1) in parallel with a neo-Hookean matrix\n"
            "(Eq. 3) by Newton's method with the exact sparse Hessian and a trust region.\n"
            "Exit 1, with the reason, if it cannot.\n\n"
            "A run's name (--run; the pipeline names each run by it) sets, field by field, the\n"
            "options of this tool that its fields name; those of the network's tools it skips:\n" +
                run_fields_help());
  Args a;
  add_options(tool, a);
  tool.examples = {"fn-solve --network s1.net --config data/model.txt --G 720 --label HiAg --output s1-HiAg.sol", "fn-solve --network s1.net --config data/model.txt --G 0 --label NoAg --fibres s1-NoAg.fib --vtp s1-NoAg.vtp --output s1-NoAg.sol",
                   "fn-solve --network s1.net --config data/model.txt --run s1_d120_p2.5_G0_nu0.1_t1e-6 --output s1-NoAg-tol.sol"};
  return tool.main(argc, argv, [&](const po::variables_map& vm) {
    const Files& files = a.files;
    tool.check_files(files.inputs(), files.outputs());
    const NewtonOptions opt = solver_options(a, vm.count("verbose") > 0);
    const Physical phys = a.physical.physical();
    const double l1 = a.lambda1;
    const int axis = a.axis - 1;

    const NetworkFile file = read_network(files.network);
    validate_rve(file);
    const Network& net = file.net;
    const double side = phys.side(net.total_length());
    const double unit = phys.stress_unit(side);  // Pa per natural stress unit
    if (!std::isnormal(side) || !std::isnormal(unit) || !std::isnormal(a.G / unit + 1))
      throw InputError("--fibre-radius, --concentration, --collagen-density, --side, --fibre-modulus: the RVE's side " + shortest(side) +
                       " m and the stress unit E_f A / s^2 = " + shortest(unit) + " Pa under- or overflow a double");
    const Rve rve(net, FibreLaw{a.B, a.compression}, MatrixLaw(a.G / unit, a.nu_m), axis);
    const auto start = starting_state(rve, a, files.initial, axis);
    const NewtonResult r = solve(rve, l1, opt, start ? &*start : nullptr);
    // Every output's header; a solve whose multigrid ran on several MPI ranks says so.
    auto header = [&](const char* kind) {
      Header h = tool.header(kind, vm);
      if (r.ranks > 1) h.add("mpi_ranks", std::to_string(r.ranks));
      return h;
    };
    if (opt.trace && r.ranks > 1) std::fprintf(stderr, "multigrid: hypre's BoomerAMG on %d MPI ranks (this is rank 0)\n", r.ranks);
    if (opt.trace)
      std::fprintf(stderr, "factorisation: %s, %d thread(s) of at most %d, ordering %s, %.4g nonzeros in the factor, %.4g flops\n",
                   r.backend == Backend::kCholmod ? "CHOLMOD supernodal LL^T" : "Eigen simplicial LDL^T", r.threads, r.thread_limit,
                   ordering_name(r.ordering), r.factor_nonzeros, r.flops);
    if (opt.trace)
      std::fprintf(stderr, "certificate: pivots %d+ %d-, shift %g, lambda_min %.6g, lateral stiffness %.6g (ratio to 100x shift %.6g)\n",
                   r.inertia.positive, r.inertia.negative, r.inertia.shift, r.inertia.lambda_min, r.inertia.lateral, r.inertia.lateral_ratio);
    // The outcome as data (--outcome), whether or not the solve gave an answer; then exit 1
    // with the reason where it did not.
    auto fail = [&](Status status, const std::string& reason) {
      if (!files.outcome.empty()) write_solution(files.outcome, outcome_record(r, status, reason), header("outcome"));
      throw NumericalError(reason);
    };
    if (!r.converged()) fail(r.status, r.reason);
    const Measures m = measure(rve, r.q, l1);
    const Solution s = results(a, file, rve, r, m, phys, side, unit);
    // A number this tool prints is the answer: a NaN or infinity in one is a failure.
    for (const auto& key : s.non_finite) fail(Status::kNonFinite, "the result '" + key + "' is not finite");
    // The outputs stand or fall together: the solution last, and the others removed if it fails.
    std::vector<std::string> written;
    const DeferSignals defer;  // (until every output is committed, or all are removed)
    try {
      if (!files.fibres.empty()) {
        write_fibres(files.fibres, rve, r.q, l1, header("fibres"), phys.fibre_modulus * phys.area());
        written.push_back(files.fibres);
      }
      if (!files.vtp.empty()) {
        std::vector<VtkFibre> fd;
        for (const FibreState& f : rve.fibres(r.q, l1)) fd.push_back({f.stretch, f.force * phys.fibre_modulus * phys.area()});
        write_vtp(files.vtp, rve.network(), rve.positions(r.q, l1), m.lambda, parameter("side").from_si(side), fd, header("vtp"));
        written.push_back(files.vtp);
      }
      if (!files.state.empty()) {
        write_state(files.state, State{axis, m.lambda, rve.positions(r.q, l1)}, header("state"));
        written.push_back(files.state);
      }
      const Header h = header("solution");
      write_solution(files.output, s, h);
      written.push_back(files.output);
      if (!files.outcome.empty()) write_solution(files.outcome, outcome_record(r, r.status, "", &s), header("outcome"));
    } catch (...) {
      for (const auto& f : written) std::remove(f.c_str());
      throw;
    }
  });
}
