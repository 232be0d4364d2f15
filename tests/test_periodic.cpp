// The periodic RVE (doc/model.md 2 and 6, "The periodic RVE", "Periodic boundaries"): the
// periodic Voronoi tessellation's invariants, the file format, and the solver on periodic
// networks against exact answers and invariances (an affine-deforming lattice that its clipped
// copy must match, a translated and renumbered cell, a rotated load, the virial stress against
// the energy's derivative), and the existing solver's guards (a saddle never certified,
// undetermined stretches refused, the rounding floor) on periodic networks.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <cstdio>
#include <Eigen/Eigenvalues>

#include "cell.hpp"
#include "clip.hpp"
#include "error.hpp"
#include "fixtures.hpp"
#include "network_io.hpp"
#include "newton.hpp"
#include "stress.hpp"

using namespace fibnet;

namespace {

std::vector<Shift> images(int layers = 1) {
  std::vector<Shift> t;
  for (int i = -layers; i <= layers; ++i)
    for (int j = -layers; j <= layers; ++j)
      for (int k = -layers; k <= layers; ++k) t.emplace_back(i, j, k);
  return t;
}

// ---- the tessellation ------------------------------------------------------------------------

// At the paper's density and at the sparsest the studies use (6 seeds, for which one layer of
// images does not decide every cell): against the images within three boxes.
class PeriodicVoronoiOf : public ::testing::TestWithParam<int> {};

TEST_P(PeriodicVoronoiOf, NodesAreCircumcentresOfEmptySpheresAmongEveryImage) {
  const Eigen::Vector3d box(0.4, 1, 1);
  const Points p = draw_seed_points(3, GetParam(), box);
  const Voronoi v = periodic_voronoi(p, box);
  const Network& net = v.network;
  ASSERT_TRUE(net.periodic);
  ASSERT_GT(net.nodes(), 5 * GetParam());
  for (int i = 0; i < net.nodes(); ++i) {
    const Eigen::Vector3d& x = net.X[i];
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(x[k] >= -box[k] / 2 && x[k] < box[k] / 2) << "node " << i << " outside the box";
    ASSERT_EQ(v.generators[i].size(), 4u);
    auto seed = [&](int g) { return Eigen::Vector3d(p[v.generators[i][g]] + box.cwiseProduct(v.generator_image[i][g].cast<double>())); };
    const double r = (x - seed(0)).norm();
    for (int g = 1; g < 4; ++g) EXPECT_NEAR((x - seed(g)).norm(), r, 1e-12);
    for (const Shift& t : images(3))
      for (const auto& s : p) EXPECT_GE((x - s - box.cwiseProduct(t.cast<double>())).norm(), r * (1 - 1e-9)) << "node " << i;
  }
  // Each cell's Voronoi vertices: 2 fibres per node (degree 4), every node's once.
  EXPECT_EQ(net.size(), 2 * net.nodes());
  // 60 seeds are decided by one layer of images, 6 are not (the retry is what this case tests).
  EXPECT_EQ(v.image_layers > 1, GetParam() == 6) << v.image_layers << " layers";
}
INSTANTIATE_TEST_SUITE_P(Seeds, PeriodicVoronoiOf, ::testing::Values(60, 6));

TEST(PeriodicVoronoi, EveryNodeHasDegreeFourAndEveryFibreIsShorterThanTheBox) {
  const Eigen::Vector3d box(0.5, 1, 1);
  const Network net = periodic_voronoi(draw_seed_points(5, 80, box), box).network;
  std::vector<int> degree(net.nodes(), 0);
  int crossing = 0;
  for (int f = 0; f < net.size(); ++f) {
    ++degree[net.fibres[f].a], ++degree[net.fibres[f].b];
    EXPECT_LT(net.rest_length(f), box.minCoeff());
    EXPECT_LE(net.shift[f].cwiseAbs().maxCoeff(), 1);
    crossing += !net.shift[f].isZero();
  }
  for (int i = 0; i < net.nodes(); ++i) EXPECT_EQ(degree[i], 4) << "node " << i;  // no ends: nothing to prune
  EXPECT_EQ(net.size(), 2 * net.nodes());
  EXPECT_GT(crossing, 0);
}

// Translating the seeds (modulo the box) translates the periodic tessellation: the same fibres,
// which a clipped tessellation would not give.
TEST(PeriodicVoronoi, TranslatedSeedsGiveTheSameFibres) {
  const Eigen::Vector3d box(0.5, 1, 1), t(0.13, -0.37, 0.61);
  const Points p = draw_seed_points(8, 60, box);
  Points q = p;
  for (auto& x : q)
    for (int k = 0; k < 3; ++k) x[k] = x[k] + t[k] - box[k] * std::floor((x[k] + t[k]) / box[k] + 0.5);
  const Network a = periodic_voronoi(p, box).network, b = periodic_voronoi(q, box).network;
  ASSERT_EQ(a.nodes(), b.nodes());
  ASSERT_EQ(a.size(), b.size());
  std::vector<double> la, lb;
  for (int f = 0; f < a.size(); ++f) la.push_back(a.rest_length(f)), lb.push_back(b.rest_length(f));
  std::sort(la.begin(), la.end());
  std::sort(lb.begin(), lb.end());
  for (size_t f = 0; f < la.size(); ++f) EXPECT_NEAR(la[f], lb[f], 1e-12);
}

// A box far thinner than the seeds' spacing: circumspheres wider than the images reach.
TEST(PeriodicVoronoi, TooFewSeedsForTheBoxAreAnError) {
  const Eigen::Vector3d box(1, 1, 0.02);
  try {
    periodic_voronoi(draw_seed_points(1, 5, box), box);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("their images within three boxes do not decide every cell"), std::string::npos) << e.what();
  }
}

// ---- the file format ---------------------------------------------------------------------------

TEST(PeriodicNetwork, FileRoundTripsAndIsChecked) {
  const Network net = fixtures::periodic_network();
  const std::string path = ::testing::TempDir() + "/periodic.net";
  Header header;
  header.kind = "network", header.tool = "test";
  write_network(path, net, header);
  const NetworkFile back = read_network(path);
  std::remove(path.c_str());
  ASSERT_TRUE(back.net.periodic);
  EXPECT_EQ(back.net.period, net.period);
  ASSERT_EQ(back.net.size(), net.size());
  for (int f = 0; f < net.size(); ++f) {
    EXPECT_EQ(back.net.shift[f], net.shift[f]);
    EXPECT_EQ(back.net.rest_length(f), net.rest_length(f));
  }
  for (int i = 0; i < net.nodes(); ++i) EXPECT_EQ(back.net.X[i], net.X[i]);
  EXPECT_NO_THROW(validate_rve(back));

  const std::string head = "# fibnet network 1\n# period = 1 1 1\n# nodes = 2\n0 -0.25 0 0 0\n1 0.25 0 0 0\n# fibres = 2\n";
  EXPECT_NO_THROW(parse_network("ok", head + "0 0 1 0 0 0\n1 1 0 1 0 0\n# end\n"));
  auto fails = [&](const std::string& text, const std::string& what) {
    try {
      parse_network("t.net", text);
      ADD_FAILURE() << "accepted: " << what;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  fails(head + "0 0 1 0 0\n1 1 0 1 0 0\n# end\n", "needs 6 columns");
  fails(head + "0 0 1 0 0 0\n1 0 1 2 0 0\n# end\n", "is not -1, 0 or 1");
  fails(head + "0 0 1 1 0 0\n1 1 0 -1 0 0\n# end\n", "duplicate fibre");  // the same fibre, written both ways
  fails("# fibnet network 1\n# period = 1 0 1\n# nodes = 0\n# fibres = 0\n# end\n", "must be positive");
  // The period's own line, not the count's after it; a second period is refused, not the later taken.
  fails("# fibnet network 1\n# period = 1 x 1\n# nodes = 0\n# fibres = 0\n# end\n", "t.net:2: period is not a number: 'x'");
  fails("# fibnet network 1\n# period = 1 1 1\n# period = 2 1 1\n# nodes = 2\n", "t.net:3: 'period' is given twice in the header (first at line 2)");
  // A node joined to its own image is a fibre a period long; to itself with no shift, none.
  EXPECT_NO_THROW(parse_network("ok", "# fibnet network 1\n# period = 1 1 1\n# nodes = 1\n0 0 0 0 0\n# fibres = 1\n0 0 0 1 0 0\n# end\n"));
  fails("# fibnet network 1\n# period = 1 1 1\n# nodes = 1\n0 0 0 0 0\n# fibres = 1\n0 0 0 0 0 0\n# end\n", "joins node 0 to itself (shift 0 0 0)");
  fails("# fibnet network 1\n# period = 1 1 1\n# nodes = 1\n0 0 0 0 0\n# fibres = 2\n0 0 0 1 0 0\n1 0 0 -1 0 0\n# end\n", "duplicate fibre");
  // A refusal prints what decides it, to round-trip precision: the side off by 4e-8, not "1.000000".
  Network off = net;
  off.period[1] = 1 + 4e-8;
  try {
    validate_rve(off, "off.net");
    ADD_FAILURE() << "a period 4e-8 off the unit RVE accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("1 x 1.00000004 x 1, not the unit RVE (a side off by 3.99999999"), std::string::npos) << e.what();
  }
  Network raw = net;
  raw.period[0] = 0.5;
  EXPECT_THROW(validate_rve(raw), InputError);
  Network faced = net;
  faced.face[3] = 2;
  EXPECT_THROW(validate_rve(faced), InputError);
}

// ---- the solver --------------------------------------------------------------------------------

// A Bravais lattice, m^3 nodes on a simple cubic grid of the unit box, each joined to its
// neighbours along the axes and the face diagonals (rigid): every node is alike, so the periodic
// lattice deforms affinely under any stretch.
Network lattice(int m) {
  Network net;
  net.periodic = true;
  auto id = [&](int i, int j, int k) { return (i * m + j) * m + k; };
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < m; ++k) {
        net.X.emplace_back((i + 0.5) / m - 0.5, (j + 0.5) / m - 0.5, (k + 0.5) / m - 0.5);
        net.face.push_back(0);
      }
  const int v[9][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {1, -1, 0}, {1, 0, 1}, {1, 0, -1}, {0, 1, 1}, {0, 1, -1}};
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < m; ++k)
        for (const auto& d : v) {
          const int c[3] = {i + d[0], j + d[1], k + d[2]};
          Shift S;
          int w[3];
          for (int a = 0; a < 3; ++a) S[a] = c[a] < 0 ? -1 : c[a] >= m ? 1 : 0, w[a] = c[a] - S[a] * m;
          net.fibres.push_back({id(i, j, k), id(w[0], w[1], w[2])});
          net.shift.push_back(S);
        }
  validate_rve(net);
  return net;
}

// The periodic network's copies in the 27 boxes around it, as one non-periodic network (every
// fibre whose other end is among them), clipped to the unit RVE by prestretch_and_clip (p = 1):
// the same material, cut at the faces.
Network clipped_copy(const Network& per) {
  Network tiled;
  const auto t = images();
  for (size_t c = 0; c < t.size(); ++c)
    for (int i = 0; i < per.nodes(); ++i) tiled.X.push_back(per.X[i] + t[c].cast<double>()), tiled.face.push_back(0);
  auto copy_of = [&](const Shift& s) { return static_cast<int>(std::find(t.begin(), t.end(), s) - t.begin()); };
  for (size_t c = 0; c < t.size(); ++c)
    for (int f = 0; f < per.size(); ++f) {
      const Shift to = t[c] + per.shift[f];
      if (to.cwiseAbs().maxCoeff() > 1) continue;
      tiled.fibres.push_back({static_cast<int>(c) * per.nodes() + per.fibres[f].a, copy_of(to) * per.nodes() + per.fibres[f].b});
    }
  return prestretch_and_clip(tiled, 1.0, 1e-12, nullptr);
}

NewtonOptions tight() {
  NewtonOptions opt;
  opt.tol = 1e-12;
  return opt;
}

TEST(PeriodicRve, AnAffineLatticeMatchesItsClippedCopy) {
  const Network per = lattice(3), cut = clipped_copy(per);
  ASSERT_FALSE(cut.periodic);
  ASSERT_NO_THROW(validate_rve(cut));
  EXPECT_NEAR(cut.total_length(), per.total_length(), 1e-12);  // the same fibres, cut at the faces
  for (double G : {0.0, 0.3})
    for (double l1 : {1.1, 0.95}) {
      const Rve a(per, FibreLaw{3.8}, MatrixLaw(G, 0.1)), b(cut, FibreLaw{3.8}, MatrixLaw(G, 0.1));
      const NewtonResult ra = solve(a, l1, tight()), rb = solve(b, l1, tight());
      ASSERT_TRUE(ra.converged() && rb.converged()) << ra.reason << rb.reason;
      EXPECT_TRUE(ra.inertia.stable());
      const Measures ma = measure(a, ra.q, l1), mb = measure(b, rb.q, l1);
      EXPECT_NEAR(ma.lambda[1], mb.lambda[1], 1e-10) << "G " << G << " lambda_1 " << l1;
      EXPECT_NEAR(ma.lambda[2], mb.lambda[2], 1e-10);
      EXPECT_NEAR(ma.lambda[1], ma.lambda[2], 1e-10);  // the lattice's cubic symmetry
      EXPECT_LT((ma.sigma_col - mb.sigma_col).cwiseAbs().maxCoeff(), 1e-9 * ma.sigma_col.cwiseAbs().maxCoeff());
      EXPECT_LT(ma.non_affinity, 1e-10);  // every node at F X (up to the common translation)
      EXPECT_NEAR(ma.mean_stretch, ma.affine_stretch, 1e-12);
    }
}

// The cell translated (its nodes wrapped back into the box, its fibres' shifts adjusted so that
// every fibre vector is unchanged) and renumbered, so that another node is the pinned one
// (geometry/cell.hpp): the same material; where its minimum is unique (G > 0), the same answer.
TEST(PeriodicRve, ATranslatedRenumberedCellGivesTheSameAnswer) {
  const Network net = fixtures::periodic_network(3, 60, 2.0);
  const Network shifted = translate_cell(net, Eigen::Vector3d(0.31, -0.12, 0.47)), moved = renumber(shifted, 17);
  ASSERT_NO_THROW(validate_rve(moved));
  for (int f = 0; f < net.size(); ++f) ASSERT_NEAR(shifted.rest_length(f), net.rest_length(f), 1e-14);
  ASSERT_NE(moved.X[0], shifted.X[0]);  // another node pinned (the translation keeps the order)
  const Rve a(net, FibreLaw{3.8}, MatrixLaw(1.8, 0.1)), b(moved, FibreLaw{3.8}, MatrixLaw(1.8, 0.1));
  const NewtonResult ra = solve(a, 1.1, tight()), rb = solve(b, 1.1, tight());
  ASSERT_TRUE(ra.converged() && rb.converged()) << ra.reason << rb.reason;
  const Measures ma = measure(a, ra.q, 1.1), mb = measure(b, rb.q, 1.1);
  EXPECT_NEAR(ma.lambda[1], mb.lambda[1], 1e-10);
  EXPECT_NEAR(ma.lambda[2], mb.lambda[2], 1e-10);
  EXPECT_LT((ma.sigma_col - mb.sigma_col).cwiseAbs().maxCoeff(), 1e-9 * ma.sigma_col.cwiseAbs().maxCoeff());
  EXPECT_NEAR(ma.non_affinity, mb.non_affinity, 1e-9);
  EXPECT_NEAR(ma.weighted_stretch, mb.weighted_stretch, 1e-10);
  EXPECT_NEAR(ra.energy, rb.energy, 1e-10 * std::abs(ra.energy));
}

// X' = (X2, -X1, X3): the periodic cell rotated, its shifts with it.
Network rotated(const Network& net) {
  Network out = net;
  for (int i = 0; i < net.nodes(); ++i) {
    out.X[i] = Eigen::Vector3d(net.X[i][1], -net.X[i][0], net.X[i][2]);
    if (out.X[i][1] == 0.5) out.X[i][1] = -0.5;  // (the box is half-open)
  }
  for (int f = 0; f < net.size(); ++f) out.shift[f] = Shift(net.shift[f][1], -net.shift[f][0], net.shift[f][2]);
  return out;
}

TEST(PeriodicRve, RotatedCellStretchedAlongOneEqualsOriginalAlongTwo) {
  const Network net = fixtures::periodic_network(3, 60, 2.0), rot = rotated(net);
  ASSERT_NO_THROW(validate_rve(rot));
  const Rve a(net, FibreLaw{3.8}, MatrixLaw(1.8, 0.1), 1), b(rot, FibreLaw{3.8}, MatrixLaw(1.8, 0.1), 0);
  const NewtonResult ra = solve(a, 1.1, tight()), rb = solve(b, 1.1, tight());
  ASSERT_TRUE(ra.converged() && rb.converged()) << ra.reason << rb.reason;
  const Measures ma = measure(a, ra.q, 1.1), mb = measure(b, rb.q, 1.1);
  EXPECT_NEAR(mb.lambda[1], ma.lambda[0], 1e-9);
  EXPECT_NEAR(mb.lambda[2], ma.lambda[2], 1e-9);
  EXPECT_NEAR(mb.sigma_tot(0, 0), ma.sigma_tot(1, 1), 1e-9 * std::abs(ma.sigma_tot(1, 1)));
  EXPECT_NEAR(mb.omega_deformed(0, 0), ma.omega_deformed(1, 1), 1e-9);
}

// At equilibrium: the lateral faces free (sigma^tot_22 = sigma^tot_33 = 0), sigma^col symmetric,
// zero at rest, and the virial sum over every fibre equal to the load the energy gives,
// sigma^tot_11 = (lambda_1 / J) dE/dlambda_1 at fixed unknowns (central differences), which
// nothing in the stress code computes; and a certified minimum is one (dense eigenvalues).
// At the default tolerance: the residual bounds every node's force, the pinned node's too (the
// sum of the others' with its sign changed), and the lateral stresses the virial gives.
TEST(PeriodicRve, TheResidualBoundsThePinnedNodeAndTheVirialLateralStress) {
  const Network net = fixtures::periodic_network(4, 60, 2.5);
  for (double G : {0.0, 1.8}) {
    const Rve rve(net, FibreLaw{3.8}, MatrixLaw(G, 0.1));
    const NewtonResult r = solve(rve, 1.1, NewtonOptions{});
    ASSERT_TRUE(r.converged()) << r.reason;
    Eigen::Vector3d f0 = Eigen::Vector3d::Zero();
    const auto fs = rve.fibres(r.q, 1.1);
    for (int f = 0; f < net.size(); ++f)
      if (net.fibres[f].a == 0 || net.fibres[f].b == 0) f0 += (net.fibres[f].a == 0 ? -1.0 : 1.0) * fs[f].force * fs[f].direction;
    EXPECT_LE(f0.cwiseAbs().maxCoeff(), r.bound_force) << "G " << G;
    const Measures m = measure(rve, r.q, 1.1);
    EXPECT_LT(std::abs(m.sigma_tot(1, 1)), 1e-6 * std::abs(m.sigma_tot(0, 0)));
    EXPECT_LT(std::abs(m.sigma_tot(2, 2)), 1e-6 * std::abs(m.sigma_tot(0, 0)));
  }
}

TEST(PeriodicRve, VirialStressIsTheEnergysLoadAndTheMinimumIsCertified) {
  const Network net = fixtures::periodic_network(4, 60, 2.5);
  for (double G : {0.0, 1.8}) {
    const Rve rve(net, FibreLaw{3.8}, MatrixLaw(G, 0.1));
    const Measures rest = measure(rve, rve.affine_state(1, 1, 1), 1);
    EXPECT_EQ(rest.sigma_tot.cwiseAbs().maxCoeff(), 0.0);
    const double l1 = 1.1;
    const NewtonResult r = solve(rve, l1, tight());
    ASSERT_TRUE(r.converged()) << r.reason;
    const Measures m = measure(rve, r.q, l1);
    const double scale = std::abs(m.sigma_tot(0, 0));
    EXPECT_LT(std::abs(m.sigma_tot(1, 1)), 1e-9 * scale);
    EXPECT_LT(std::abs(m.sigma_tot(2, 2)), 1e-9 * scale);
    EXPECT_LT((m.sigma_col - m.sigma_col.transpose()).cwiseAbs().maxCoeff(), 1e-9 * scale);
    const double h = 1e-6;
    const double dE = (rve.energy(r.q, l1 + h) - rve.energy(r.q, l1 - h)) / (2 * h);
    EXPECT_NEAR(m.sigma_tot(0, 0), l1 / m.J * dE, 1e-6 * scale);
    SparseMatrix H;
    Eigen::VectorXd g;
    rve.evaluate(r.q, l1, &g, &H);
    const Eigen::MatrixXd D = Eigen::MatrixXd(H).selfadjointView<Eigen::Lower>();
    const Eigen::VectorXd d = D.diagonal().cwiseAbs().cwiseSqrt().cwiseInverse();
    const double smallest = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(d.asDiagonal() * D * d.asDiagonal()).eigenvalues().minCoeff();
    EXPECT_TRUE(r.inertia.stable());
    EXPECT_GT(smallest, -r.inertia.shift) << "G " << G;
  }
}

// A periodic saddle: a straight chain along axis 1 (nodes 0, pinned, and 1, joined directly and
// across the box), compressed, its node 1 held along axis 2 by a chain through node 2 that
// crosses the box in y. With every node affine and the lateral stretches balanced, the straight
// chain is an exact equilibrium (by symmetry) of negative curvature; started there, the solver
// must not certify it but leave it, and node 1 buckles sideways. The matrix holds the sides.
TEST(PeriodicGuards, ASaddleIsNeverCertified) {
  Network net;
  net.periodic = true;
  net.X = {{-0.25, 0, 0}, {0.25, 0, 0}, {0.25, -0.5, 0}};
  net.face = {0, 0, 0};
  net.fibres = {{0, 1}, {1, 0}, {1, 2}, {1, 2}};
  net.shift = {Shift(0, 0, 0), Shift(1, 0, 0), Shift(0, 0, 0), Shift(0, 1, 0)};
  validate_rve(net);
  const Rve rve(net, FibreLaw{3.8}, MatrixLaw(1.0, 0.1));
  // The straight equilibrium: the affine state whose lateral stretches balance (Newton in 2D).
  Eigen::VectorXd q = rve.affine_state(0.9, 1, 1), g;
  const int n = rve.dofs();
  for (int it = 0; it < 50; ++it) {
    SparseMatrix H;
    rve.evaluate(q, 0.9, &g, &H);
    const Eigen::MatrixXd D = Eigen::MatrixXd(H).selfadjointView<Eigen::Lower>();
    const Eigen::Vector2d step = D.bottomRightCorner(2, 2).ldlt().solve(g.tail(2));
    q = rve.affine_state(0.9, q[n - 2] - step[0], q[n - 1] - step[1]);
  }
  rve.evaluate(q, 0.9, &g, nullptr);
  ASSERT_LT(g.cwiseAbs().maxCoeff(), 1e-14) << "not an equilibrium";
  EXPECT_FALSE(certify(rve, q, 0.9).stable());
  const Start start{q, 0.9};
  const NewtonResult r = solve(rve, 0.9, NewtonOptions{}, &start);
  ASSERT_TRUE(r.converged()) << r.reason;
  EXPECT_TRUE(r.inertia.stable());
  EXPECT_GT(r.escapes, 0);
  const auto x = rve.positions(r.q, 0.9);
  EXPECT_GT(std::hypot(x[1][1], x[1][2]), 0.01) << "the compressed chain did not buckle";
  EXPECT_TRUE(certify(rve, r.q, 0.9).stable());
}

// Two layers of a lattice in the (1, 3) plane, each triangulated, joined along axis 2 and
// braced between them, into a rigid slab that does not cross the box in y: nothing but the
// matrix holds lambda_2.
Network layers() {
  Network net;
  net.periodic = true;
  for (double y : {-0.25, 0.25})
    for (double x : {-0.25, 0.25})
      for (double z : {-0.25, 0.25}) net.X.emplace_back(x, y, z), net.face.push_back(0);
  auto id = [](int y, int x, int z) { return 4 * y + 2 * x + z; };
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x)
      for (int z = 0; z < 2; ++z) {
        // along 1 and 3, directly and across the box; and a diagonal in the (1, 3) plane
        net.fibres.push_back({id(y, 0, z), id(y, 1, z)}), net.shift.push_back(Shift(x == 0 ? 0 : -1, 0, 0));
        net.fibres.push_back({id(y, x, 0), id(y, x, 1)}), net.shift.push_back(Shift(0, 0, z == 0 ? 0 : -1));
        net.fibres.push_back({id(y, x, z), id(y, 1 - x, 1 - z)}), net.shift.push_back(Shift(x, 0, z));
        net.fibres.push_back({id(0, x, z), id(1, x, z)}), net.shift.push_back(Shift(0, 0, 0));
        net.fibres.push_back({id(0, x, z), id(1, 1 - x, z)}), net.shift.push_back(Shift(x, 0, 0));
        net.fibres.push_back({id(0, x, z), id(1, x, 1 - z)}), net.shift.push_back(Shift(0, 0, z));
      }
  // (the loops name some fibres twice; keep each once)
  Network out = net;
  out.fibres.clear(), out.shift.clear();
  std::set<std::array<int, 5>> seen;
  for (int f = 0; f < net.size(); ++f) {
    auto [a, b] = net.fibres[f];
    Shift S = net.shift[f];
    if (a > b) std::swap(a, b), S = -S;
    if (seen.insert({a, b, S[0], S[1], S[2]}).second) out.fibres.push_back({a, b}), out.shift.push_back(S);
  }
  validate_rve(out);
  return out;
}

// The one-seed periodic tessellation: one node, its fibres to its own images along the three
// axes, each a period long. Along axis 1 the fibre takes lambda_1; the lateral fibres take
// lambda_2 = lambda_3 = l, and the free faces give the closed form
//   F(l) l + G (l^2 - J^(-2 beta)) = 0,  J = lambda_1 l^2
// (the virial stress F l / J of a fibre of length l along its axis, and Eq. 3 times J).
TEST(PeriodicRve, AOneNodeCellMeetsItsClosedForm) {
  const Network one = parse_network("one", "# fibnet network 1\n# period = 1 1 1\n# nodes = 1\n0 0 0 0 0\n# fibres = 3\n"
                                           "0 0 0 1 0 0\n1 0 0 0 1 0\n2 0 0 0 0 1\n# end\n").net;
  const FibreLaw law{3.8};
  for (double G : {0.0, 0.67, 4.4}) {
    const MatrixLaw m(G, 0.1);
    const Rve rve(one, law, m);
    const NewtonResult r = solve(rve, 1.1, tight());
    ASSERT_TRUE(r.converged()) << "G " << G << ": " << r.reason;
    const Eigen::Vector3d l = rve.stretches(r.q, 1.1);
    EXPECT_EQ(l[1], l[2]);
    auto f = [&](double x) { return law.force(x) * x + G * (x * x - std::pow(1.1 * x * x, -2 * m.beta)); };
    double lo = 0.5, hi = 1.5;  // bisection on the closed form
    for (int k = 0; k < 200 && hi - lo > 1e-15; ++k) (f(0.5 * (lo + hi)) > 0 ? hi : lo) = 0.5 * (lo + hi);
    EXPECT_NEAR(l[1], 0.5 * (lo + hi), 1e-12) << "G " << G;
  }
}

TEST(PeriodicGuards, AStretchThatNothingHoldsIsUndetermined) {
  const Network net = layers();
  const NewtonResult bare = solve(Rve(net, FibreLaw{3.8}, MatrixLaw(0.0, 0.1)), 1.1, NewtonOptions{});
  EXPECT_EQ(bare.status, Status::kUndetermined) << bare.reason;
  const NewtonResult held = solve(Rve(net, FibreLaw{3.8}, MatrixLaw(1.0, 0.1)), 1.1, NewtonOptions{});
  EXPECT_TRUE(held.converged()) << held.reason;
  EXPECT_TRUE(held.inertia.determined());
}

// (The rounding floor on a periodic RVE: test_newton.cpp, RoundingFloor/periodic.)

}  // namespace
