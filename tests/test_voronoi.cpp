// The Voronoi network (doc/model.md 1) and the RVE made from it (doc/model.md 2): geometric invariants.
#include <gtest/gtest.h>

#include <set>

#include "clip.hpp"
#include "network_io.hpp"
#include "error.hpp"
#include "seeds.hpp"
#include "voronoi.hpp"

using namespace fibnet;

namespace {

TEST(Seeds, SameSeedSamePointsDifferentSeedOthers) {
  const Points a = draw_seed_points(42, 100), b = draw_seed_points(42, 100), c = draw_seed_points(43, 100);
  ASSERT_EQ(a.size(), 100u);
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]);
  EXPECT_NE(a[0], c[0]);
  for (const auto& p : a) EXPECT_LE(p.cwiseAbs().maxCoeff(), 1.0);
  EXPECT_EQ(seed_count(100), 800);
}

TEST(Voronoi, NodesAreCircumcentresOfEmptyDelaunaySpheres) {
  const Points p = draw_seed_points(3, seed_count(30));
  const Voronoi v = voronoi(p);
  ASSERT_GT(v.network.nodes(), 1000);
  for (int i = 0; i < v.network.nodes(); ++i) {
    const auto& gen = v.generators[i];
    ASSERT_EQ(gen.size(), 4u) << "a generic point set has simplicial Delaunay cells";
    const Eigen::Vector3d& x = v.network.X[i];
    const double r = (x - p[gen[0]]).norm();
    for (int g : gen) EXPECT_NEAR((x - p[g]).norm(), r, 1e-9 * std::max(r, 1.0));
    // Empty sphere: no seed point strictly inside (checked on nodes of moderate radius, the
    // hull's far circumcentres being irrelevant to the RVE).
    if (r > 2) continue;
    for (size_t k = 0; k < p.size(); ++k) EXPECT_GE((x - p[k]).norm(), r * (1 - 1e-9));
  }
}

TEST(Voronoi, InteriorNodesHaveDegreeFour) {
  const Voronoi v = voronoi(draw_seed_points(5, seed_count(30)));
  std::vector<int> degree(v.network.nodes(), 0);
  for (const auto& f : v.network.fibres) ++degree[f.a], ++degree[f.b];
  int deep = 0;
  for (int i = 0; i < v.network.nodes(); ++i)
    if (v.network.X[i].cwiseAbs().maxCoeff() < 0.6) {  // well inside the parent box
      EXPECT_EQ(degree[i], 4) << "node " << i;
      ++deep;
    }
  EXPECT_GT(deep, 100);
}

// The Delaunay network is the Voronoi network's dual: a fibre for each pair of seeds that share a
// Delaunay cell (a Voronoi node's generators), and no other; its interior connectivity is far above
// the Voronoi network's 4.
TEST(Delaunay, FibresAreThePairsOfSeedsThatShareADelaunayCell) {
  const Points p = draw_seed_points(5, seed_count(30));
  const Voronoi v = voronoi(p);
  const Network d = delaunay(p);
  ASSERT_EQ(d.nodes(), static_cast<int>(p.size()));
  std::set<std::pair<int, int>> pairs, fibres;
  for (const auto& g : v.generators)
    for (size_t i = 0; i < g.size(); ++i)
      for (size_t j = i + 1; j < g.size(); ++j) pairs.emplace(std::min(g[i], g[j]), std::max(g[i], g[j]));
  for (const auto& f : d.fibres) {
    EXPECT_NE(f.a, f.b);
    EXPECT_TRUE(fibres.emplace(std::min(f.a, f.b), std::max(f.a, f.b)).second) << "a fibre twice";
  }
  EXPECT_EQ(fibres, pairs);
  for (int i = 0; i < d.nodes(); ++i) EXPECT_EQ(d.X[i], p[i]);
  // Independently of Qhull's facets: each seed's nearest seed is a Delaunay neighbour (the
  // nearest-neighbour graph is a subgraph of the Delaunay triangulation).
  for (int i = 0; i < d.nodes(); ++i) {
    int nearest = -1;
    for (int j = 0; j < d.nodes(); ++j)
      if (j != i && (nearest < 0 || (p[j] - p[i]).squaredNorm() < (p[nearest] - p[i]).squaredNorm())) nearest = j;
    EXPECT_TRUE(fibres.count({std::min(i, nearest), std::max(i, nearest)})) << "seed " << i << " and its nearest, " << nearest;
  }
  // Raw networks (every node interior): Voronoi's hull vertices lose their unbounded edges.
  EXPECT_GT(v.network.mean_interior_degree(), 3.5);
  EXPECT_LE(v.network.mean_interior_degree(), 4.0);
  EXPECT_GT(d.mean_interior_degree(), 12.0);
  // Clipped to the RVE, the interior nodes keep their connectivity: a seed's every edge.
  const Network rd = prestretch_and_clip(d, 2.5, 1e-9, nullptr), rv = prestretch_and_clip(v.network, 2.5, 1e-9, nullptr);
  EXPECT_NO_THROW(validate_rve(rd));
  EXPECT_GT(rd.mean_interior_degree(), 12.0);
  EXPECT_LE(rv.mean_interior_degree(), 4.0);
}

class RveNetwork : public ::testing::TestWithParam<double> {};

TEST_P(RveNetwork, IsInsideOnFacesConnectedAndFourValent) {
  const double p = GetParam();
  const Voronoi v = voronoi(draw_seed_points(9, seed_count(60)));
  ClipReport rep;
  const Network net = prestretch_and_clip(v.network, p, 1e-9, &rep);
  EXPECT_EQ(rep.nodes, net.nodes());
  EXPECT_EQ(rep.fibres, net.size());
  std::vector<int> degree(net.nodes(), 0);
  for (const auto& f : net.fibres) ++degree[f.a], ++degree[f.b];
  int boundary = 0;
  for (int i = 0; i < net.nodes(); ++i) {
    EXPECT_LE(net.X[i].cwiseAbs().maxCoeff(), 0.5);
    if (net.boundary(i)) {
      ++boundary;
      EXPECT_EQ(net.X[i][face_axis(net.face[i])], face_coordinate(net.face[i])) << "exactly on its face";
      EXPECT_GE(degree[i], 1);
    } else if (rep.merged_nodes == 0) {
      EXPECT_EQ(degree[i], 4) << "interior node " << i;
    }
  }
  EXPECT_EQ(boundary, rep.boundary_nodes);
  EXPECT_NO_THROW(validate_rve(net));  // nothing floats: every node reaches the boundary
  // The counts add up: raw fibres that reach the RVE = kept + all removals.
  EXPECT_EQ(rep.clipped_fibres, rep.fibres + rep.zero_length_fibres + rep.duplicate_fibres +
                                    rep.component_fibres + rep.pruned_fibres);
}

INSTANTIATE_TEST_SUITE_P(Prestretch, RveNetwork, ::testing::Values(1.0, 1.5, 2.5, 4.0),
                         [](const ::testing::TestParamInfo<double>& i) { return "p" + std::to_string(i.index); });

}  // namespace

// Qhull's own failure (here: coplanar seeds, no 3D tessellation) is a NumericalError that
// carries qhull's message, and nothing is printed on stderr.
TEST(Voronoi, QhullFailureIsAnErrorWithItsMessageAndNoOutput) {
  Points flat;
  for (int i = 0; i < 10; ++i) flat.push_back({0.1 * i, 0.05 * i * i, 0.0});
  testing::internal::CaptureStderr();
  try {
    voronoi(flat);
    ADD_FAILURE() << "coplanar seeds were tessellated";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("qhull failed with exit code"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("QH"), std::string::npos) << "qhull's message: " << e.what();
  }
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}
