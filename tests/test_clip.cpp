// Prestretch, clipping and pruning (doc/model.md 2) on small networks built by hand, and the
// orientation tensor.
#include <gtest/gtest.h>

#include "clip.hpp"
#include "network_io.hpp"
#include "error.hpp"
#include "seeds.hpp"
#include "voronoi.hpp"

using namespace fibnet;

namespace {

Network make(std::vector<Eigen::Vector3d> x, std::vector<Fibre> f) {
  Network n;
  n.X = std::move(x);
  n.face.assign(n.X.size(), 0);
  n.fibres = std::move(f);
  return n;
}

TEST(Clip, CutsAtTheFaceAndKeepsInteriorNodes) {
  // A bar from (-1, 0.1, 0) to (1, 0.1, 0) through an interior node at (0, 0.1, 0); a second
  // bar from the interior node up to (0, 1, 0).
  const Network raw = make({{-1, 0.1, 0}, {0, 0.1, 0}, {1, 0.1, 0}, {0, 1, 0}}, {{0, 1}, {1, 2}, {1, 3}});
  ClipReport r;
  const Network net = prestretch_and_clip(raw, 1.0, 1e-9, &r);
  ASSERT_EQ(net.size(), 3);
  ASSERT_EQ(net.nodes(), 4);
  EXPECT_EQ(r.boundary_nodes, 3);
  int interior = 0;
  for (int i = 0; i < net.nodes(); ++i) {
    if (!net.boundary(i)) { ++interior; EXPECT_EQ(net.X[i], Eigen::Vector3d(0, 0.1, 0)); continue; }
    const int f = net.face[i];
    EXPECT_EQ(std::abs(net.X[i][face_axis(f)]), 0.5);
  }
  EXPECT_EQ(interior, 1);
}

TEST(Clip, PrestretchScalesTheFirstAxis) {
  // (0.3, 0, 0) stretched by 2 leaves the RVE: the bar from the origin is cut at x = 0.5.
  const Network raw = make({{0, 0, 0}, {0.3, 0, 0}, {0, 0.3, 0}, {0, -0.3, 0}},
                           {{0, 1}, {0, 2}, {0, 3}, {1, 2}});
  const Network net = prestretch_and_clip(raw, 2.0, 1e-9, nullptr);
  bool found = false;
  for (int i = 0; i < net.nodes(); ++i)
    if (net.boundary(i) && net.face[i] == 2) {
      found = true;
      EXPECT_DOUBLE_EQ(net.X[i][0], 0.5);
    }
  EXPECT_TRUE(found);
  EXPECT_THROW(prestretch_and_clip(raw, 0.5, 1e-9, nullptr), InputError);
}

TEST(Clip, SegmentPassingThroughBecomesBoundaryToBoundaryFibre) {
  const Network raw = make({{-1, 0, 0}, {1, 0, 0}}, {{0, 1}});
  const Network net = prestretch_and_clip(raw, 1.0, 1e-9, nullptr);
  ASSERT_EQ(net.size(), 1);
  EXPECT_TRUE(net.boundary(0) && net.boundary(1));
  EXPECT_DOUBLE_EQ(net.rest_length(0), 1.0);
}

TEST(Clip, PrunesDanglingEndsAndPartsHangingByOneNode) {
  // A load-bearing triangle-free path A: boundary -> n0 -> n1 -> boundary along x, two paths so
  // it is biconnected through the ground; a dangling chain n1 -> n2 -> n3, and a triangle
  // n4 n5 n6 hanging from n0 by the single fibre n0 -> n4 (n0 is an articulation point).
  const Network raw = make(
      {{-0.9, 0, 0}, {-0.1, 0, 0}, {0.1, 0, 0}, {0.9, 0, 0},      // 0..3: a bar through the RVE
       {0.1, 0.2, 0}, {0.1, 0.3, 0.1},                             // 4, 5: dangling chain from 2
       {-0.1, -0.2, 0}, {-0.2, -0.3, 0}, {0.0, -0.3, 0.05}},       // 6, 7, 8: triangle from 1
      {{0, 1}, {1, 2}, {2, 3}, {2, 4}, {4, 5}, {1, 6}, {6, 7}, {7, 8}, {8, 6}});
  ClipReport r;
  const Network net = prestretch_and_clip(raw, 1.0, 1e-9, &r);
  EXPECT_EQ(net.size(), 3);  // the bar: boundary - 1 - 2 - boundary
  EXPECT_EQ(r.pruned_fibres, 6);
  EXPECT_EQ(r.pruned_nodes, 5);
  EXPECT_NO_THROW(validate_rve(net));
}

TEST(Clip, KeepsTheLargestComponentAndMergesNearDuplicates) {
  // Two separate bars; the longer path (3 fibres) wins. Nodes 1 and 2 are 1e-12 apart: merged.
  const Network raw = make({{-0.9, 0.1, 0}, {-0.2, 0.1, 0}, {-0.2, 0.1, 1e-12}, {0.2, 0.1, 0}, {0.9, 0.1, 0},
                            {-0.9, -0.2, 0}, {0.9, -0.2, 0}},
                           {{0, 1}, {2, 3}, {3, 4}, {1, 3}, {5, 6}});
  ClipReport r;
  const Network net = prestretch_and_clip(raw, 1.0, 1e-9, &r);
  EXPECT_EQ(r.merged_nodes, 1);
  EXPECT_EQ(r.duplicate_fibres, 1);  // 1-3 and 2-3 became the same fibre
  EXPECT_EQ(r.component_fibres, 1);  // the lone bar at y = -0.2
  EXPECT_EQ(net.size(), 3);
}

TEST(Orientation, IsotropicNetworkHasOneThirdAndPrestretchAligns) {
  const Voronoi v = voronoi(draw_seed_points(4, seed_count(80)));
  const Eigen::Matrix3d o1 = orientation_tensor(prestretch_and_clip(v.network, 1.0, 1e-9, nullptr));
  const Eigen::Matrix3d o2 = orientation_tensor(prestretch_and_clip(v.network, 2.5, 1e-9, nullptr));
  EXPECT_NEAR(o1.trace(), 1.0, 1e-12);
  EXPECT_NEAR(o1(0, 0), 1.0 / 3, 0.04);
  EXPECT_NEAR((o1 - o1.transpose()).norm(), 0.0, 1e-15);
  EXPECT_GT(o2(0, 0), o1(0, 0) + 0.2);
}

TEST(Orientation, BisectionFindsTheStretchForATarget) {
  const Voronoi v = voronoi(draw_seed_points(4, seed_count(60)));
  const double p = stretch_for_alignment(v.network, 0.6, 1e-9);
  EXPECT_GT(p, 1.0);
  const double w = orientation_tensor(prestretch_and_clip(v.network, p, 1e-9, nullptr))(0, 0);
  EXPECT_NEAR(w, 0.6, 0.01);  // Omega_11(p) jumps as fibres enter and leave the RVE
  EXPECT_THROW(stretch_for_alignment(v.network, 0.2, 1e-9), InputError);
}

}  // namespace
