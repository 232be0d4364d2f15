// The Voronoi tessellation of the seed points, with Qhull (doc/model.md 1).
//
// Qhull's "v Qbb" lifts the points to the paraboloid and computes the lower convex hull, whose
// facets are the Delaunay cells. Each lower facet's circumcentre is a Voronoi vertex (a network
// node) and two adjacent lower facets give the Voronoi edge (a fibre) that joins their centres.
// A lower facet next to an upper-Delaunay facet owns an unbounded Voronoi edge; that edge is
// dropped. Interior vertices of a generic point set therefore have degree 4.
#pragma once
#include <array>
#include <vector>

#include "network.hpp"
#include "seeds.hpp"

namespace fibnet {

struct Voronoi {
  Network network;  // all faces 0: the raw network lives in the parent box
  // The seed points whose Delaunay cell defines each node (4 for a generic point set), so a
  // test can check that a node is equidistant from them.
  std::vector<std::vector<int>> generators;
};

Voronoi voronoi(const Points& seeds);  // throws NumericalError if Qhull fails

const char* qhull_version();  // the Qhull this was compiled against

}  // namespace fibnet
