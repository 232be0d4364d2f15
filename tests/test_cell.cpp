// The same RVE described otherwise (geometry/cell.hpp): a translated periodic cell and a
// renumbered network are the same body -- every fibre's reference vector kept, under the
// renumbering's map -- and the readers' checks pass on them. (That a solve gives the same answer
// where the minimum is unique is test_periodic's ATranslatedRenumberedCellGivesTheSameAnswer.)
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <tuple>

#include "cell.hpp"
#include "error.hpp"
#include "fixtures.hpp"
#include "network_io.hpp"

using namespace fibnet;

namespace {

// The fibres as a multiset of reference vectors, each taken in the sign that orders first and
// rounded to 1e-9: two descriptions of one network compare equal whatever their numbering and
// whichever end a fibre starts from.
using Key = std::tuple<long, long, long>;
std::map<Key, int> fibre_vectors(const Network& net) {
  std::map<Key, int> m;
  for (int f = 0; f < net.size(); ++f) {
    Eigen::Vector3d d = net.reference_vector(f);
    if (std::make_tuple(d[0], d[1], d[2]) < std::make_tuple(-d[0], -d[1], -d[2])) d = -d;
    ++m[{std::lround(d[0] * 1e9), std::lround(d[1] * 1e9), std::lround(d[2] * 1e9)}];
  }
  return m;
}

}  // namespace

TEST(Cell, ATranslationKeepsEveryFibreAndMovesEveryNodeByT) {
  const Network net = fixtures::periodic_network(3, 60, 2.0);
  for (unsigned long seed : {1ul, 2ul, 3ul}) {
    const Eigen::Vector3d t = random_translation(seed);
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(t[k] >= 0 && t[k] < 1);
    const Network moved = translate_cell(net, t);
    ASSERT_NO_THROW(validate_rve(moved));
    ASSERT_EQ(moved.nodes(), net.nodes());
    ASSERT_EQ(moved.size(), net.size());
    for (int i = 0; i < net.nodes(); ++i) {
      const Eigen::Vector3d d = moved.X[i] - net.X[i] - t;  // a whole number of periods per axis
      for (int k = 0; k < 3; ++k) {
        EXPECT_TRUE(moved.X[i][k] >= -0.5 && moved.X[i][k] < 0.5) << "node " << i;
        EXPECT_NEAR(d[k], std::round(d[k]), 1e-12) << "node " << i;
      }
    }
    for (int f = 0; f < net.size(); ++f)
      EXPECT_LT((moved.reference_vector(f) - net.reference_vector(f)).norm(), 1e-14) << "fibre " << f;
  }
  EXPECT_NE(random_translation(1), random_translation(2));
  EXPECT_EQ(random_translation(5), random_translation(5));
}

TEST(Cell, AClippedRveDoesNotTranslate) {
  EXPECT_THROW(translate_cell(fixtures::rve_network(), Eigen::Vector3d(0.1, 0, 0)), InputError);
  EXPECT_THROW(translate_cell(fixtures::periodic_network(), Eigen::Vector3d(std::nan(""), 0, 0)), InputError);
}

TEST(Cell, RenumberingKeepsTheNetworkUnderItsMap) {
  for (const Network& net : {fixtures::periodic_network(3, 60, 2.0), fixtures::rve_network()}) {
    const Network r = renumber(net, 11);
    ASSERT_NO_THROW(validate_rve(r));
    ASSERT_EQ(r.nodes(), net.nodes());
    ASSERT_EQ(r.size(), net.size());
    EXPECT_EQ(fibre_vectors(r), fibre_vectors(net));
    // The positions and faces are the same multiset of (position, face); the order is another.
    auto nodes = [](const Network& n) {
      std::vector<std::tuple<double, double, double, int>> v;
      for (int i = 0; i < n.nodes(); ++i) v.emplace_back(n.X[i][0], n.X[i][1], n.X[i][2], n.face[i]);
      return v;
    };
    auto a = nodes(net), b = nodes(r);
    EXPECT_NE(a, b);
    std::sort(a.begin(), a.end()), std::sort(b.begin(), b.end());
    EXPECT_EQ(a, b);
    double rest = 0, rest_r = 0;
    for (int f = 0; f < net.size(); ++f) rest += net.rest_length(f), rest_r += r.rest_length(f);
    EXPECT_NEAR(rest, rest_r, 1e-12 * rest);
    // The same seed, the same order; another, another.
    const Network again = renumber(net, 11), other = renumber(net, 12);
    for (int i = 0; i < net.nodes(); ++i) ASSERT_EQ(again.X[i], r.X[i]);
    int same = 0;
    for (int i = 0; i < net.nodes(); ++i) same += other.X[i] == r.X[i];
    EXPECT_LT(same, net.nodes() / 2);
  }
}

// A translated and renumbered cell written and read back is the network the reader checks.
TEST(Cell, TheDescribedCellRoundTripsThroughItsFormat) {
  const Network net = renumber(translate_cell(fixtures::periodic_network(3, 60, 2.0), random_translation(4)), 4);
  const std::string path = ::testing::TempDir() + "cell.net";
  Header h;
  h.kind = "network";
  h.tool = "test_cell";
  write_network(path, net, h);
  const Network back = read_network(path).net;
  ASSERT_EQ(back.nodes(), net.nodes());
  for (int i = 0; i < net.nodes(); ++i) EXPECT_EQ(back.X[i], net.X[i]);
  for (int f = 0; f < net.size(); ++f) EXPECT_EQ(back.shift[f], net.shift[f]);
}
