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
  std::vector<std::vector<Shift>> generator_image;  // periodic only: the image of each generator
  int image_layers = 0;                              // periodic only: the layers of images it took
};

Voronoi voronoi(const Points& seeds);  // throws NumericalError if Qhull fails

// The periodic Voronoi tessellation (doc/model.md 2, "The periodic RVE") of seeds in the box
// of sides `box` centred on the origin, repeated with period box: Qhull's tessellation of the
// seeds and their 26 images (more, for seeds sparse in the box: until every cell in the box has
// a circumsphere within the images' reach and its neighbours among the cells kept), of which
// each Voronoi vertex is kept once (the copy in the box)
// and each edge once, an edge to a vertex's image in a neighbouring box carrying that box's
// shift. A vertex is named by its Delaunay cell's generators (seed, image), taken relative to
// its first generator, so that the copies of one vertex are recognised exactly, not by
// comparing rounded positions. The network is periodic (network.hpp), every node interior;
// generators and generator_image name each node's seeds and the images of them it is
// equidistant from. Throws InputError if the seeds are too few for three layers of images to
// decide every cell, or so few that a cell touches its own image.
Voronoi periodic_voronoi(const Points& seeds, const Eigen::Vector3d& box);

// The Delaunay network of the seeds (the connectivity control, make connectivity): a node per seed
// point and a fibre per edge of the Delaunay tetrahedra (the lower facets of the same Qhull run),
// the Voronoi network's dual, whose interior nodes have a mean degree of about 15.5 where the
// Voronoi network's have 4. Throws NumericalError if Qhull fails.
Network delaunay(const Points& seeds);

const char* qhull_version();  // the Qhull this was compiled against

}  // namespace fibnet
