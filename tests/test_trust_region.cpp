// The steps of a Newton iteration (trust_region.hpp): every kind reaches the same certified
// equilibrium where it is unique (G > 0 on the group networks); the steps built on the
// Hessian's convex part H+ cross negative curvature without a failed factorisation (a
// compressed pair that buckles, a NoAg network, whose descent is indefinite); the options and
// constants are validated, each by name.
#include <gtest/gtest.h>

#include "fixtures.hpp"
#include "network_io.hpp"
#include "newton.hpp"
#include "stress.hpp"
#include "units.hpp"

using namespace fibnet;

namespace {

struct Path {
  const char* name;
  StepKind step;
  StepMatrix matrix;
  PreconditionerKind preconditioner;
};
const Path kPaths[] = {{"direct, H", StepKind::kDirect, StepMatrix::kHessian, PreconditionerKind::kFactor},
                       {"direct, H+", StepKind::kDirect, StepMatrix::kConvex, PreconditionerKind::kFactor},
                       {"regularised CG", StepKind::kRegularisedCg, StepMatrix::kHessian, PreconditionerKind::kFactor},
                       {"truncated CG, factor", StepKind::kTruncatedCg, StepMatrix::kHessian, PreconditionerKind::kFactor},
                       {"truncated CG, ichol", StepKind::kTruncatedCg, StepMatrix::kHessian, PreconditionerKind::kIncompleteCholesky},
                       {"truncated CG, amg", StepKind::kTruncatedCg, StepMatrix::kHessian, PreconditionerKind::kAmg},
                       {"regularised CG, amg", StepKind::kRegularisedCg, StepMatrix::kHessian, PreconditionerKind::kAmg},
                       {"regularised CG, scalar amg", StepKind::kRegularisedCg, StepMatrix::kHessian, PreconditionerKind::kAmgScalar}};

NewtonOptions options(const Path& p) {
  NewtonOptions o;
  o.step = p.step, o.matrix = p.matrix, o.preconditioner = p.preconditioner;
  return o;
}

// The group networks' LoAg and HiAg (all five seeds, the paper's density and prestretch): the
// minimum is unique there, so every path gives the same answer, to the tolerance.
TEST(Steps, EveryPathReachesTheSameEquilibriumWithAMatrix) {
  const Physical phys;
  for (unsigned long seed : {1, 2, 3, 4, 5}) {
    const Network net = fixtures::rve_network(seed, 120, 2.5);
    const double unit = phys.stress_unit(phys.side(net.total_length()));
    for (double G : {110.0, 720.0}) {
      const Rve rve(net, FibreLaw{3.8}, MatrixLaw(G / unit, 0.1));
      const NewtonResult ref = solve(rve, 1.1, NewtonOptions{});
      ASSERT_TRUE(ref.converged()) << ref.reason;
      const Measures a = measure(rve, ref.q, 1.1);
      for (const Path& p : kPaths) {
        const NewtonResult r = solve(rve, 1.1, options(p));
        ASSERT_TRUE(r.converged()) << p.name << ", seed " << seed << ", G " << G << ": " << r.reason;
        EXPECT_TRUE(r.inertia.stable()) << p.name;
        const Measures b = measure(rve, r.q, 1.1);
        for (int k : {1, 2}) EXPECT_NEAR(b.lambda[k], a.lambda[k], 1e-9 * a.lambda[k]) << p.name << ", seed " << seed << ", G " << G;
        EXPECT_NEAR(b.sigma_tot(0, 0), a.sigma_tot(0, 0), 1e-9 * std::abs(a.sigma_tot(0, 0))) << p.name;
        if (p.step != StepKind::kDirect || p.matrix == StepMatrix::kConvex) {
          EXPECT_EQ(r.not_positive_definite, 0) << p.name;
        }
      }
    }
  }
}

// Two fibres in a straight line along axis 1, compressed at lambda_1 = 0.9, their middle node
// held sideways along axis 2 but free along axis 3: the straight state is a saddle. From it
// (the reference mapped to 0.9), the steps on H+ find the buckled minimum without a failed
// factorisation, where the direct step on H fails some.
TEST(Steps, NegativeCurvatureIsCrossedWithoutAFailedFactorisation) {
  Network net;
  const double nodes[5][4] = {{-0.5, 0, 0, 1}, {0, 0, 0, 0}, {0.5, 0, 0, 2}, {0, -0.5, 0, 3}, {0, 0.5, 0, 4}};
  for (const auto& v : nodes) net.X.emplace_back(v[0], v[1], v[2]), net.face.push_back(static_cast<int>(v[3]));
  net.fibres = {{0, 1}, {1, 2}, {3, 1}, {1, 4}};
  validate_rve(net);
  const Rve rve(net, FibreLaw{3.8}, MatrixLaw(1.0, 0.1));
  // The start: straight, slightly off the axis along 3 so that the descent sees the buckle.
  Start from{rve.affine_state(0.9, 1, 1), 0.9};
  from.q[2] += 1e-6;
  for (const Path& p : kPaths) {
    const NewtonResult r = solve(rve, 0.9, options(p), &from);
    ASSERT_TRUE(r.converged()) << p.name << ": " << r.reason;
    EXPECT_TRUE(r.inertia.stable()) << p.name;
    EXPECT_GT(std::abs(rve.positions(r.q, 0.9)[1][2]), 0.01) << p.name << ": the compressed pair did not buckle";
    if (p.step != StepKind::kDirect || p.matrix == StepMatrix::kConvex) {
      EXPECT_EQ(r.not_positive_definite, 0) << p.name;
    }
  }
}

// NoAg (no matrix): the descent is indefinite all along; the steps on H+ never fail a
// factorisation, and each ends in a certified minimum.
TEST(Steps, NoAgWithoutAFailedFactorisation) {
  const Network net = fixtures::rve_network(1, 60, 2.0);
  const Rve rve(net, FibreLaw{3.8}, MatrixLaw(0.0, 0.1));
  const NewtonResult direct = solve(rve, 1.1, NewtonOptions{});
  ASSERT_TRUE(direct.converged()) << direct.reason;
  for (const Path& p : kPaths) {
    if (p.step == StepKind::kDirect && p.matrix == StepMatrix::kHessian) continue;
    const NewtonResult r = solve(rve, 1.1, options(p));
    ASSERT_TRUE(r.converged()) << p.name << ": " << r.reason;
    EXPECT_TRUE(r.inertia.stable()) << p.name;
    EXPECT_EQ(r.not_positive_definite, 0) << p.name;
  }
}

// Every field of the options and every constant is checked, and the refusal names it.
TEST(Steps, OptionsAndConstantsAreValidatedByName) {
  std::string why;
  EXPECT_TRUE(NewtonOptions{}.validate(&why)) << why;
  auto refused = [](NewtonOptions o, const char* name) {
    std::string w;
    EXPECT_FALSE(o.validate(&w)) << name;
    EXPECT_EQ(w.rfind(name, 0), 0u) << w;
  };
  NewtonOptions o;
  o.c.mu_min = 0;
  refused(o, "mu_min");
  o = NewtonOptions{}, o.c.radius_shrink = 1;
  refused(o, "radius_shrink");
  o = NewtonOptions{}, o.c.cg_iterations = 0;
  refused(o, "cg_iterations");
  o = NewtonOptions{}, o.c.amg_strong_threshold = 1;
  refused(o, "amg_strong_threshold");
  o = NewtonOptions{}, o.c.rho_good = 0.2;
  refused(o, "rho_good");
  o = NewtonOptions{}, o.c.resolution = 0;
  refused(o, "resolution");
  o = NewtonOptions{}, o.step = StepKind::kTruncatedCg, o.linear_solver = LinearSolver::kPcg;
  refused(o, "linear_solver");
  // The names read back: every value of each enumeration by its own name.
  for (StepKind k : {StepKind::kDirect, StepKind::kRegularisedCg, StepKind::kTruncatedCg}) {
    StepKind back{};
    EXPECT_TRUE(kStepKindNames.parse(kStepKindNames(k), back));
    EXPECT_EQ(back, k);
  }
  StepKind none{};
  EXPECT_FALSE(kStepKindNames.parse("newton", none));
  EXPECT_EQ(kStepKindNames.choices(), "direct, regularised-cg or truncated-cg");
}

}  // namespace

// fn-solve's flags (options.hpp, solver_flags): each default is NewtonOptions{}'s and reads back
// as it; a value it does not name is refused, listing the choices; a value reaches its own field.
TEST(Steps, EveryFlagReadsBackItsDefaultAndSetsItsField) {
  const NewtonOptions defaults;
  NewtonOptions o;
  o.step = StepKind::kTruncatedCg, o.preconditioner = PreconditionerKind::kJacobi, o.factorisation.ordering = Ordering::kAmd;
  std::map<std::string, const SolverFlag*> by_flag;
  for (const SolverFlag& f : solver_flags()) {
    by_flag[f.flag] = &f;
    EXPECT_EQ(f.set(f.default_text, o), "") << f.flag;
    const std::string why = f.set("no-such-value", o);
    EXPECT_EQ(why.rfind("must be ", 0), 0u) << f.flag << ": " << why;
    EXPECT_NE(why.find("got 'no-such-value'"), std::string::npos) << f.flag << ": " << why;
  }
  EXPECT_EQ(o.step, defaults.step);
  EXPECT_EQ(o.matrix, defaults.matrix);
  EXPECT_EQ(o.scaling, defaults.scaling);
  EXPECT_EQ(o.preconditioner, defaults.preconditioner);
  EXPECT_EQ(o.linear_solver, defaults.linear_solver);
  EXPECT_EQ(o.reuse, defaults.reuse);
  EXPECT_EQ(o.factorisation.backend, defaults.factorisation.backend);
  EXPECT_EQ(o.factorisation.ordering, defaults.factorisation.ordering);
  EXPECT_TRUE(o.factorisation.adapt);  // (threads auto)
  ASSERT_EQ(by_flag.size(), 9u);
  EXPECT_EQ(by_flag.at("step")->set("regularised-cg", o), "");
  EXPECT_EQ(o.step, StepKind::kRegularisedCg);
  EXPECT_EQ(by_flag.at("preconditioner")->set("amg", o), "");
  EXPECT_EQ(o.preconditioner, PreconditionerKind::kAmg);
  EXPECT_EQ(by_flag.at("factorisation")->set("cholmod", o), "");
  EXPECT_EQ(o.factorisation.backend, Backend::kCholmod);
  EXPECT_EQ(by_flag.at("threads")->set("3", o), "");
  EXPECT_EQ(o.factorisation.threads, 3);
  EXPECT_FALSE(o.factorisation.adapt);
  EXPECT_EQ(by_flag.at("threads")->set("0", o), "must be auto or an integer in [1, 1024], got '0'");
}
