// The Newton solver's guarantees (newton.hpp): what it reports as an equilibrium is one. A saddle
// is never certified, however the stiffnesses are scaled; a lateral stretch left free is
// reported as undetermined; a network whose fibre lengths span 1e8 converges at the default
// tolerance, to the same answer as the network without its tiny fibre; the counts of failed
// factorisations that a solution's header reports are those of the solver's trace; at small
// strains the answer tends to the tangent (exactly 0.1 for a lone fibre in the matrix).
#include <gtest/gtest.h>

#include <sstream>

#include "fixtures.hpp"
#include "network_io.hpp"
#include "newton.hpp"
#include "error.hpp"
#include "stress.hpp"
#include "units.hpp"

#include <Eigen/SparseCholesky>

using namespace fibnet;

namespace {

// A network from nodes (x, y, z, face) and fibres (a, b).
Network make(const std::vector<std::array<double, 4>>& nodes, const std::vector<std::pair<int, int>>& fibres) {
  Network net;
  for (const auto& n : nodes) {
    net.X.emplace_back(n[0], n[1], n[2]);
    net.face.push_back(static_cast<int>(n[3]));
  }
  for (const auto& [a, b] : fibres) net.fibres.push_back({a, b});
  validate_rve(net);
  return net;
}

// Two fibres in a straight line along axis 1, compressed when lambda_1 < 1, their middle node
// held sideways along axis 2 by two fibres to the faces but free along axis 3: a saddle, from
// which the node buckles to a stable state. Beside it, a chain along axis 3 (in tension: the
// matrix widens the sides) that holds a fibre of length 1e-11, whose axial stiffness (~1e11)
// dominates H's diagonal: a shift of 1e-9 max|H_ii| (~100) would hide the negative curvature
// (~ -0.3) of the compressed pair.
Network saddle() {
  return make({{-0.5, 0.0, 0.0, 1}, {0.0, 0.0, 0.0, 0}, {0.5, 0.0, 0.0, 2}, {0.0, -0.5, 0.0, 3}, {0.0, 0.5, 0.0, 4},
               {0.3, 0.3, -0.5, 5}, {0.3, 0.3, 0.0, 0}, {0.3, 0.3, 1e-11, 0}, {0.3, 0.3, 0.5, 6}},
              {{0, 1}, {1, 2}, {3, 1}, {1, 4}, {5, 6}, {6, 7}, {7, 8}});
}

TEST(Certificate, ASaddleHiddenByAStiffFibreIsNeverCertified) {
  const Network net = saddle();
  const Rve rve(net, FibreLaw{3.8}, MatrixLaw(1.0, 0.1));
  // The premise: the straight state is an equilibrium at which the old shift hides the saddle.
  const Eigen::VectorXd straight = rve.affine_state(0.9, 1, 1);
  SparseMatrix H = rve.pattern();
  Eigen::VectorXd g;
  rve.evaluate(straight, 0.9, &g, &H);
  double big = 0;
  for (int k : rve.diagonal_slots()) big = std::max(big, std::abs(H.valuePtr()[k]));
  ASSERT_GT(1e-9 * big, 10.0);
  // The scaled certificate sees the negative curvature at the straight state ...
  const Inertia at_straight = certify(rve, straight, 0.9);
  EXPECT_GT(at_straight.negative, 0);
  EXPECT_FALSE(at_straight.stable());
  // ... and the solver does not stop there: it leaves the saddle for the buckled minimum.
  const NewtonResult r = solve(rve, 0.9, NewtonOptions{});
  ASSERT_TRUE(r.converged()) << r.reason;
  EXPECT_TRUE(r.inertia.stable());
  EXPECT_GT(r.escapes, 0);
  EXPECT_GE(r.inertia.lambda_min, -r.inertia.shift);
  const auto x = rve.positions(r.q, 0.9);
  EXPECT_GT(std::abs(x[1][2]), 0.01) << "the compressed pair did not buckle";
  const Inertia again = certify(rve, r.q, 0.9);
  EXPECT_TRUE(again.stable());
}

TEST(Certificate, BoundIsStatedInScaledUnits) {
  const Network net = fixtures::rve_network(3, 60, 2.0);
  const Rve rve(net, FibreLaw{3.8}, MatrixLaw(1.8, 0.1));
  const NewtonResult r = solve(rve, 1.1, NewtonOptions{});
  ASSERT_TRUE(r.converged()) << r.reason;
  EXPECT_EQ(r.inertia.shift, 1e-9);
  EXPECT_GT(r.inertia.lambda_min, -r.inertia.shift);
  EXPECT_LT(r.inertia.lambda_min, 1.0);  // an upper bound on the smallest eigenvalue of Hs (unit diagonal)
  EXPECT_TRUE(r.inertia.determined());
  EXPECT_GT(r.inertia.lateral, 1e-6);
}

// One fibre along axis 1 through an interior node: without a matrix nothing holds the sides.
Network lone_fibre() {
  return make({{-0.5, 0.1, 0.2, 1}, {0.0, 0.1, 0.2, 0}, {0.5, 0.1, 0.2, 2}}, {{0, 1}, {1, 2}});
}

TEST(Undetermined, ALateralStretchThatNothingHoldsIsReported) {
  const Rve rve(lone_fibre(), FibreLaw{3.8}, MatrixLaw(0.0, 0.1));
  const NewtonResult r = solve(rve, 1.1, NewtonOptions{});
  EXPECT_EQ(r.status, Status::kUndetermined) << r.reason;
  EXPECT_STREQ(status_name(r.status), "undetermined");
  EXPECT_FALSE(r.inertia.determined());
  EXPECT_LT(r.inertia.lateral_ratio, 0.1);
}

TEST(Undetermined, TheMatrixDeterminesIt) {
  const Rve rve(lone_fibre(), FibreLaw{3.8}, MatrixLaw(1.0, 0.1));
  const NewtonResult r = solve(rve, 1.1, NewtonOptions{});
  ASSERT_TRUE(r.converged()) << r.reason;
  EXPECT_TRUE(r.inertia.determined());
  EXPECT_GT(r.inertia.lateral_ratio, 0.9);
}

// The counts of failed positive-definiteness tests, against the solver's trace (NewtonOptions::trace,
// fn-solve --verbose's lines: one line per factorisation of a Newton step, a failed one saying so): the failures, and the runs
// of consecutive failures that bound what a single shift could save. NoAg networks, whose
// descent is indefinite; over a few, so that a run longer than one failure occurs.
TEST(Counts, FailedFactorisationsAndTheirRunsMatchTheTrace) {
  int longer = 0;
  for (unsigned long seed : {1, 2, 3, 4}) {
    const Network net = fixtures::rve_network(seed, 60, 2.0);
    const Rve rve(net, FibreLaw{3.8}, MatrixLaw(0.0, 0.1));
    NewtonOptions opt;
    std::string trace;
    opt.trace = [&](const std::string& line) { trace += line + "\n"; };
    const NewtonResult r = solve(rve, 1.1, opt);
    ASSERT_TRUE(r.converged()) << r.reason;
    std::istringstream in(trace);
    int steps = 0, failed = 0, runs = 0;
    bool last_failed = false;
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("newton: ", 0) != 0) continue;
      const bool f = line.find(": not positive definite") != std::string::npos;
      steps += !f, failed += f, runs += f && !last_failed;
      last_failed = f;
    }
    EXPECT_EQ(r.not_positive_definite, failed) << "seed " << seed;
    EXPECT_EQ(r.not_positive_definite_runs, runs) << "seed " << seed;
    EXPECT_EQ(r.factorisations, steps + failed + r.inertia.factorisations) << "seed " << seed;  // and the certificate's
    longer += failed > runs;
  }
  EXPECT_GT(longer, 0) << "no network had a run of two or more failures";
}

// On a clipped and on a periodic RVE (the fibre split is one that does not cross the periodic box).
class RoundingFloor : public testing::TestWithParam<bool> {};

TEST_P(RoundingFloor, FibreLengthsSpanning1e8ConvergeToTheUnsplitAnswer) {
  const Network net = GetParam() ? fixtures::periodic_network(3, 60, 2.0) : fixtures::rve_network(3, 60, 2.0);
  const Rve plain(net, FibreLaw{3.8}, MatrixLaw(1.8, 0.1));
  const NewtonResult r0 = solve(plain, 1.1, NewtonOptions{});
  ASSERT_TRUE(r0.converged()) << r0.reason;
  // The fibre in the most tension: split at 1e-8 of its length, two fibres in series carry the
  // same force at the same stretch, so the network's answer is unchanged.
  const auto fs = plain.fibres(r0.q, 1.1);
  int f = -1;
  for (int k = 0; k < net.size(); ++k)
    if ((!net.periodic || net.shift[k].isZero()) && (f < 0 || fs[k].force > fs[f].force)) f = k;
  const Network tiny = fixtures::split(net, f, 1e-8);
  double lmin = 1, lmax = 0;
  for (int k = 0; k < tiny.size(); ++k) lmin = std::min(lmin, tiny.rest_length(k)), lmax = std::max(lmax, tiny.rest_length(k));
  ASSERT_GE(lmax / lmin, 1e8);
  const Rve rve(tiny, FibreLaw{3.8}, MatrixLaw(1.8, 0.1));
  const NewtonResult r = solve(rve, 1.1, NewtonOptions{});
  ASSERT_TRUE(r.converged()) << r.reason;
  EXPECT_TRUE(r.inertia.stable());
  EXPECT_GT(r.floor, NewtonOptions{}.tol);  // the floor is what made it converge
  EXPECT_LE(r.residual_force, r.bound_force);
  EXPECT_LE(r.residual_stress, r.bound_stress);
  const Measures m0 = measure(plain, r0.q, 1.1), m = measure(rve, r.q, 1.1);
  EXPECT_NEAR(m.poisson, m0.poisson, 1e-6 * std::abs(m0.poisson));
  EXPECT_NEAR(m.sigma_tot(0, 0), m0.sigma_tot(0, 0), 1e-6 * std::abs(m0.sigma_tot(0, 0)));
}

INSTANTIATE_TEST_SUITE_P(Rve, RoundingFloor, testing::Bool(),
                         [](const testing::TestParamInfo<bool>& i) { return i.param ? "periodic" : "clipped"; });

// ---- small strains: the residual judged against the load's own scale (newton.hpp) ----------

// SolverConstants::resolution: at small strains the lateral stretches are resolved to 1e-5 of
// the strain, so Poisson's ratio to 1e-5.
constexpr double kResolution = 1e-5;

// The strain h = lambda_1 - 1 as the solver sees it (1 + h rounded), for h = 1e-3 ... 1e-10.
std::vector<double> small_strains() {
  std::vector<double> h;
  for (double e = 1e-3; e > 5e-11; e /= 10) h.push_back((1 + e) - 1);
  return h;
}

// A lone fibre along axis 1 in the matrix: the fibre pulls along axis 1 only, so the lateral
// stretches are the matrix's alone, lambda_2 = lambda_3 = lambda_1^(-nu_m) exactly, and
// nu(h) = (1 - (1 + h)^(-nu_m)) / h -> nu_m. The starting guess (nu = 0) and a residual
// absolute in E_f A (nu 0.0917 at h = 1e-7) are both far from it.
TEST(SmallStrain, ALoneFibreInTheMatrixGivesTheExactPoissonsRatio) {
  for (double G : {0.01, 1.0, 100.0}) {
    const Rve rve(lone_fibre(), FibreLaw{3.8}, MatrixLaw(G, 0.1));
    for (double h : small_strains()) {
      const NewtonResult r = solve(rve, 1 + h, NewtonOptions{});
      ASSERT_TRUE(r.converged()) << "G " << G << ", h " << h << ": " << r.reason;
      const double exact = -std::expm1(-0.1 * std::log1p(h)) / h;
      EXPECT_NEAR(measure(rve, r.q, 1 + h).poisson, exact, kResolution) << "G " << G << ", h " << h;
    }
  }
}

// The tangent Poisson's ratio of a network: the linear response at the reference, H x = -b with
// b = d(grad E)/d lambda_1 (central differences at the reference state; the slack network's
// mechanisms regularised by 1e-12 D, to which b is orthogonal), nu_t = -(x_l2 + x_l3) / 2.
double tangent_poisson(const Rve& rve) {
  const Eigen::VectorXd q = rve.affine_state(1, 1, 1);
  SparseMatrix H = rve.pattern();
  Eigen::VectorXd g, up, down;
  rve.evaluate(q, 1, &g, &H);
  const double d = 1e-6;
  rve.evaluate(q, 1 + d, &up, nullptr);
  rve.evaluate(q, 1 - d, &down, nullptr);
  for (int k : rve.diagonal_slots()) H.valuePtr()[k] += 1e-12 * std::abs(H.valuePtr()[k]) + 1e-300;
  const Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower> ldlt(H);
  const Eigen::VectorXd x = ldlt.solve(-(up - down) / (2 * d));
  return -(x[rve.dofs() - 2] + x[rve.dofs() - 1]) / 2;
}

// A LoAg network of the reduced pipeline (seed 1, density 120, p = 2.5; G = 110 Pa): nu(1 + h)
// tends to the tangent as h -> 0, nu(h) = nu_t + O(h) (here |slope| < 1), down to h = 1e-10,
// where a residual absolute in E_f A returned 0.61 and the floor alone 0.89 at h = 1e-9.
TEST(SmallStrain, AGroupNetworkTendsToItsTangentPoissonsRatio) {
  const Network net = fixtures::rve_network(1, 120, 2.5);
  const Physical phys;
  const Rve rve(net, FibreLaw{3.8}, MatrixLaw(110 / phys.stress_unit(phys.side(net.total_length())), 0.1));
  const double nu_t = tangent_poisson(rve);
  ASSERT_GT(nu_t, 0.5);
  for (double h : small_strains()) {
    const NewtonResult r = solve(rve, 1 + h, NewtonOptions{});
    ASSERT_TRUE(r.converged()) << "h " << h << ": " << r.reason;
    EXPECT_NEAR(measure(rve, r.q, 1 + h).poisson, nu_t, h + kResolution) << "h " << h;
    // --tol 1e-15 gives the same answer, to the same resolution
    NewtonOptions tight;
    tight.tol = 1e-15;
    const NewtonResult t = solve(rve, 1 + h, tight);
    ASSERT_TRUE(t.converged()) << "h " << h << ", tol 1e-15: " << t.reason;
    EXPECT_NEAR(measure(rve, t.q, 1 + h).poisson, measure(rve, r.q, 1 + h).poisson, 2 * kResolution) << "h " << h;
  }
}

// Far below what rounding resolves: refused, with the strain it might resolve, in a few
// iterations and without halving the load step.
TEST(SmallStrain, AStrainBelowTheResolutionIsRefused) {
  const Network net = fixtures::rve_network(1, 120, 2.5);
  const Physical phys;
  const Rve rve(net, FibreLaw{3.8}, MatrixLaw(110 / phys.stress_unit(phys.side(net.total_length())), 0.1));
  const NewtonResult r = solve(rve, 1 + 1e-14, NewtonOptions{});
  EXPECT_EQ(r.status, Status::kUnresolved);
  EXPECT_STREQ(status_name(r.status), "unresolved");
  EXPECT_NE(r.reason.find("is below what the tolerance resolves"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("a strain above about "), std::string::npos) << r.reason;
  EXPECT_LT(r.iterations, 50);
  EXPECT_EQ(r.halvings, 0);
}

// ---- every stretch and stiffness: a certified answer is the equilibrium (issue 31) -----------

// A chain of three fibres along axis 1, at (0, y, y/2) (y = 0: on the axis): the fibres pull
// along axis 1 only, so the lateral stretches are the matrix's alone, lambda_2 = lambda_3 =
// lambda_1^(-nu_m) exactly, whatever the fibres carry (at lambda_1 = 4, ~6e11 E_f A, where a
// residual bound relative to the largest force accepted the starting guess, lambda_2 = 1).
Network axial_chain(double y) {
  return make({{-0.5, y, y / 2, 1}, {0.5, y, y / 2, 2}, {-0.1, y, y / 2, 0}, {0.2, y, y / 2, 0}}, {{0, 2}, {2, 3}, {3, 1}});
}
// A few fibres meeting at one interior node, and a clipped Voronoi network of 200 fibres.
Network star() {
  return make({{-0.5, 0.1, 0.05, 1}, {0.5, -0.1, -0.05, 2}, {0.0, 0.02, 0.01, 0}, {0.1, -0.5, 0.2, 3}, {-0.2, 0.3, 0.5, 6}},
              {{0, 2}, {2, 1}, {2, 3}, {2, 4}});
}

struct StretchCase {
  const char* network;
  bool closed_form;  // the lateral stretches are the matrix's alone
};

// The free faces in stress units, from the reported stresses (Eq. 2's boundary sum, not the
// gradient the solver balanced): |sigma^tot_kk| against the larger of the stresses it sums and
// the load's scale min(1, |sigma^tot_11|), to the resolution the solver promises (1e-5 of the
// lateral stretches, so of these stresses, with a margin of 10), beside what rounding leaves of
// any stress computed from the positions (the floor: at lambda_1 = 1 + 1e-9 a fibre's force errs
// by ~eps |x| / l0, 1e-13, where the stresses are 1e-11).
bool free_face(const Measures& m, int k, double floor) {
  const double scale = std::max({std::abs(m.sigma_col(k, k)), std::abs(m.sigma_nfm(k, k)), std::min(1.0, std::abs(m.sigma_tot(0, 0)))});
  return std::abs(m.sigma_tot(k, k)) <= 10 * kResolution * scale + floor;
}

void PrintTo(const StretchCase& c, std::ostream* os) { *os << c.network; }  // (gtest prints a parameter so)

class EveryStretch : public testing::TestWithParam<StretchCase> {};

// lambda_1 from 1 + 1e-9 to 10, G from 0 to its upper bound (1e10 Pa, here up to 6e7 E_f A / s^2,
// the paper's side): every solve either ends in one of the honest refusals, or converges to a
// certified state that is the equilibrium: its free faces free in stress units, its lateral
// stretches the closed form's where there is one, and a solve started from it perturbed (1e-3 of
// each interior unknown's length scale, and of each lateral stretch, times the strain up to 1)
// returning to it.
TEST_P(EveryStretch, ACertifiedAnswerIsTheEquilibrium) {
  const StretchCase c = GetParam();
  const std::string name = c.network;
  const Network net = name == "chain on the axis" ? axial_chain(0) : name == "chain off the axis" ? axial_chain(0.1)
                      : name == "star" ? star() : fixtures::rve_network(1, 20, 1.5);
  int converged = 0, cases = 0;
  for (double G : {0.0, 1e-3, 0.67, 4.4, 1e3, 6e7}) {
    const Rve rve(net, FibreLaw{3.8}, MatrixLaw(G, 0.1));
    for (double l1 : {1 + 1e-9, 1.1, 2.0, 4.0, 10.0}) {
      const std::string at = name + ", G " + std::to_string(G) + ", lambda_1 " + std::to_string(l1);
      ++cases;
      const NewtonResult r = solve(rve, l1, NewtonOptions{});
      if (!r.converged()) {
        EXPECT_TRUE(r.status == Status::kUnresolved || r.status == Status::kUndetermined || r.status == Status::kCollapsed)
            << at << ": " << status_name(r.status) << ", " << r.reason;
        EXPECT_FALSE(r.reason.empty()) << at;
        continue;
      }
      ++converged;
      EXPECT_TRUE(r.inertia.stable()) << at;
      const Measures m = measure(rve, r.q, l1);
      const double h = std::abs(l1 - 1), scale = std::min({h, m.lambda[1], m.lambda[2]});
      for (int k : {1, 2})
        EXPECT_TRUE(free_face(m, k, r.floor)) << at << ", axis " << k + 1 << ": sigma_tot " << m.sigma_tot(k, k) << ", col " << m.sigma_col(k, k)
                                              << ", nfm " << m.sigma_nfm(k, k) << ", floor " << r.floor;
      if (c.closed_form) {
        for (int k : {1, 2}) EXPECT_NEAR(m.lambda[k], std::pow(l1, -0.1), kResolution * scale) << at << ", axis " << k + 1;
      }
      // From the answer perturbed, back to it (a loose acceptance would keep the perturbed state).
      Start from{r.q, l1};
      const Eigen::VectorXd length = rve.length_scale();
      const double p = 1e-3 * std::min(h, 1.0);
      for (int i = 0; i < rve.dofs() - 2; ++i) from.q[i] += p * length[i] * std::sin(7.0 * i + 1);
      from.q[rve.dofs() - 2] *= 1 + p, from.q[rve.dofs() - 1] *= 1 - p;
      const NewtonResult again = solve(rve, l1, NewtonOptions{}, &from);
      ASSERT_TRUE(again.converged()) << at << ", from the answer perturbed: " << again.reason;
      const Measures a = measure(rve, again.q, l1);
      for (int k : {1, 2}) EXPECT_NEAR(a.lambda[k], m.lambda[k], 2 * kResolution * scale) << at << ", perturbed, axis " << k + 1;
    }
  }
  // Not a test that passes by refusing: the chain and the networks answer most cases.
  EXPECT_GE(converged, cases / 2) << name;
}

// n load steps are n steps, the last ending exactly at lambda_1 (summed, 100 steps of 0.001 end
// a rounding short of 1.1, and that rounding was taken and counted as step 101).
TEST(LoadSteps, AreTheStepsAskedFor) {
  const Rve rve(star(), FibreLaw{3.8}, MatrixLaw(0.67, 0.1));
  for (int n : {1, 3, 100, 1000}) {
    NewtonOptions opt;
    opt.load_steps = n;
    const NewtonResult r = solve(rve, 1.1, opt);
    ASSERT_TRUE(r.converged()) << n << ": " << r.reason;
    EXPECT_EQ(r.load_steps, n);
    EXPECT_EQ(r.halvings, 0);
    EXPECT_EQ(r.lambda1, 1.1);
  }
}

INSTANTIATE_TEST_SUITE_P(Networks, EveryStretch,
                         testing::Values(StretchCase{"chain on the axis", true}, StretchCase{"chain off the axis", true},
                                         StretchCase{"star", false}, StretchCase{"voronoi", false}),
                         [](const testing::TestParamInfo<StretchCase>& i) {
                           std::string n = i.param.network;
                           for (char& ch : n) ch = ch == ' ' ? '_' : ch;
                           return n;
                         });

}  // namespace

namespace {

// For G > 0 the minimum is unique: a warm start from a neighbour's equilibrium (nu_m 0.1 ->
// 0.15, or lambda_1 1.05 -> 1.1) must reach the cold start's answer, in fewer iterations.
TEST(WarmStart, ReproducesTheColdAnswerInFewerIterations) {
  const Network net = fixtures::rve_network(3, 60, 2.0);
  const Rve near(net, FibreLaw{3.8}, MatrixLaw(1.8, 0.1)), rve(net, FibreLaw{3.8}, MatrixLaw(1.8, 0.15));
  const NewtonResult neighbour = solve(near, 1.1, NewtonOptions{});
  ASSERT_TRUE(neighbour.converged()) << neighbour.reason;
  const NewtonResult cold = solve(rve, 1.1, NewtonOptions{});
  ASSERT_TRUE(cold.converged()) << cold.reason;
  for (double from : {1.1, 1.05}) {
    Start start{neighbour.q, 1.1};
    if (from != 1.1) {
      const NewtonResult r = solve(rve, from, NewtonOptions{});
      ASSERT_TRUE(r.converged()) << r.reason;
      start = Start{r.q, from};
    }
    const NewtonResult warm = solve(rve, 1.1, NewtonOptions{}, &start);
    ASSERT_TRUE(warm.converged()) << warm.reason;
    EXPECT_TRUE(warm.inertia.stable());
    EXPECT_LT(warm.iterations, cold.iterations);
    const Measures a = measure(rve, cold.q, 1.1), b = measure(rve, warm.q, 1.1);
    EXPECT_NEAR(b.poisson, a.poisson, 1e-8 * std::abs(a.poisson)) << "from lambda_1 = " << from;
    EXPECT_NEAR(b.sigma_tot(0, 0), a.sigma_tot(0, 0), 1e-8 * std::abs(a.sigma_tot(0, 0)));
    EXPECT_NEAR(b.mean_stretch, a.mean_stretch, 1e-10);
  }
}

// A state file's positions become the unknowns again, and a state of another network is refused.
TEST(WarmStart, StateRoundTripsAndChecksItsNetwork) {
  const Network net = fixtures::rve_network(3, 60, 2.0);
  const Rve rve(net, FibreLaw{3.8}, MatrixLaw(1.8, 0.1));
  const NewtonResult r = solve(rve, 1.1, NewtonOptions{});
  ASSERT_TRUE(r.converged()) << r.reason;
  const Eigen::Vector3d l = rve.stretches(r.q, 1.1);
  EXPECT_EQ(rve.state(rve.positions(r.q, 1.1), l, "s"), r.q);
  const Network other = fixtures::rve_network(4, 60, 2.0);
  const Rve wrong(other, FibreLaw{3.8}, MatrixLaw(1.8, 0.1));
  EXPECT_THROW(wrong.state(rve.positions(r.q, 1.1), l, "s"), InputError);
  auto x = rve.positions(r.q, 1.1);
  for (int i = 0; i < net.nodes(); ++i)
    if (net.boundary(i)) { x[i][0] += 1e-3; break; }
  EXPECT_THROW(rve.state(x, l, "s"), InputError);
}

}  // namespace

// The options say which of them is out of range before anything is solved.
TEST(NewtonOptions, ValidateNamesTheOptionOutOfRange) {
  NewtonOptions o;
  std::string why;
  EXPECT_TRUE(o.validate(&why)) << why;
  EXPECT_EQ(o.tol, parameter("tol").value);  // the one default, from the parameter table
  o.tol = 0;
  EXPECT_FALSE(o.validate(&why));
  EXPECT_NE(why.find("tol"), std::string::npos) << why;
  o = NewtonOptions{};
  o.factorisation.threads = -1;
  EXPECT_FALSE(o.validate(&why));
  EXPECT_NE(why.find("threads"), std::string::npos) << why;
  o = NewtonOptions{};
  o.max_iterations = 0;
  EXPECT_FALSE(o.validate(&why));
  const Network net = fixtures::rve_network();
  const Rve rve(net, FibreLaw{3.8}, MatrixLaw(1, 0.1));
  EXPECT_THROW(solve(rve, 1.1, o), InputError);
}
