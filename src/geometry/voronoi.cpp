#include "voronoi.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <unordered_map>
#include <algorithm>
#include <array>
#include <map>
#include <optional>
#include <set>

#include "error.hpp"
#include "format.hpp"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace fibnet {

namespace {
// Qhull's state, released on every path out (a C library: no destructors of its own). Qhull
// writes its messages to a FILE*; an in-memory stream (open_memstream) keeps them off stderr
// and puts them into the exception where qhull fails.
struct Qhull {
  qhT qh;
  char* messages = nullptr;
  size_t length = 0;
  FILE* err;
  Qhull() : err(open_memstream(&messages, &length)) { qh_zero(&qh, err); }
  ~Qhull() {
    qh_freeqhull(&qh, !qh_ALL);
    int curlong, totlong;
    qh_memfreeshort(&qh, &curlong, &totlong);
    if (err) std::fclose(err);
    std::free(messages);
  }
  Qhull(const Qhull&) = delete;
  Qhull& operator=(const Qhull&) = delete;
  std::string what() {
    if (err) std::fflush(err);
    std::string m = messages ? std::string(messages, length) : "";
    const size_t end = m.find_first_of("\n", m.find_first_not_of("\n "));
    return m.substr(0, std::min(end, m.size()));
  }
};

// The Delaunay tessellation of the points, each lower facet's circumcentre set (a Voronoi vertex).
void tessellate(Qhull& q, std::vector<coordT>& coords) {
  qhT* qh = &q.qh;
  QHULL_LIB_CHECK
  char options[] = "qhull v Qbb";
  const int exitcode = qh_new_qhull(qh, 3, static_cast<int>(coords.size() / 3), coords.data(), False, options, nullptr, q.err);
  if (exitcode != 0) throw NumericalError("qhull failed with exit code " + std::to_string(exitcode) + ": " + q.what());
  qh_setvoronoi_all(qh);  // facet->center = circumcentre of each Delaunay facet
}

// The seeds as Qhull's coordinates; who (the tessellation) refuses fewer than 5.
std::vector<coordT> coordinates(const Points& seeds, const char* who) {
  if (seeds.size() < 5) throw InputError(std::string(who) + ": need at least 5 seed points in 3D, got " + std::to_string(seeds.size()));
  std::vector<coordT> coords;
  coords.reserve(3 * seeds.size());
  for (const auto& p : seeds) coords.insert(coords.end(), {p[0], p[1], p[2]});
  return coords;
}
}  // namespace

Voronoi voronoi(const Points& seeds) {
  std::vector<coordT> coords = coordinates(seeds, "voronoi");

  Qhull q;
  qhT* qh = &q.qh;
  tessellate(q, coords);
  Voronoi out;
  facetT *facet, *neighbor, **neighborp;
  vertexT *vertex, **vertexp;
  std::unordered_map<unsigned, int> node_of;  // facet id -> node index
  FORALLfacets {
    if (facet->upperdelaunay) continue;
    node_of[facet->id] = out.network.nodes();
    out.network.X.emplace_back(facet->center[0], facet->center[1], facet->center[2]);
    out.network.face.push_back(0);
    std::vector<int> gen;
    FOREACHvertex_(facet->vertices) gen.push_back(qh_pointid(qh, vertex->point));
    out.generators.push_back(std::move(gen));
  }
  FORALLfacets {
    if (facet->upperdelaunay) continue;
    FOREACHneighbor_(facet) {
      if (neighbor->upperdelaunay || neighbor->id < facet->id) continue;  // unbounded, or seen
      out.network.fibres.push_back({node_of.at(facet->id), node_of.at(neighbor->id)});
    }
  }
  return out;
}

Network delaunay(const Points& seeds) {
  std::vector<coordT> coords = coordinates(seeds, "delaunay");
  Qhull q;
  qhT* qh = &q.qh;
  tessellate(q, coords);
  std::set<std::pair<int, int>> edges;  // each tetrahedron's six, each once
  facetT* facet;
  vertexT *vertex, **vertexp;
  FORALLfacets {
    if (facet->upperdelaunay) continue;
    std::vector<int> v;
    FOREACHvertex_(facet->vertices) v.push_back(qh_pointid(qh, vertex->point));
    if (v.size() != 4) throw NumericalError("delaunay: a Delaunay cell with " + std::to_string(v.size()) + " vertices, not 4 (degenerate seed points)");
    for (size_t i = 0; i < v.size(); ++i)
      for (size_t j = i + 1; j < v.size(); ++j) edges.emplace(std::min(v[i], v[j]), std::max(v[i], v[j]));
  }
  Network net;
  net.X = seeds;
  net.face.assign(seeds.size(), 0);
  for (const auto& [a, b] : edges) net.fibres.push_back({a, b});
  return net;
}

// The periodic tessellation, in named steps: the seeds and their images (1), Qhull's
// tessellation of them, each Delaunay cell named so that its copies are recognised exactly (2),
// the nodes: one copy of each cell, the one in the box (3), and the fibres between the nodes (4).
// Steps 3 and 4 find where the images reach too short a way to decide the tessellation; the
// driver then takes another layer of images.
namespace {

// 1. The seeds, then their images within `layers` boxes: point k is seed k % n shifted by image k / n.
struct Images {
  std::vector<Shift> shift{Shift::Zero()};
  std::vector<coordT> coords;
};
Images images_of(const Points& seeds, const Eigen::Vector3d& box, int layers) {
  Images im;
  for (int i = -layers; i <= layers; ++i)
    for (int j = -layers; j <= layers; ++j)
      for (int k = -layers; k <= layers; ++k)
        if (i || j || k) im.shift.emplace_back(i, j, k);
  im.coords.reserve(3 * im.shift.size() * seeds.size());
  for (const Shift& t : im.shift)
    for (const auto& p : seeds) {
      const Eigen::Vector3d x = p + box.cwiseProduct(t.cast<double>());
      im.coords.insert(im.coords.end(), {x[0], x[1], x[2]});
    }
  return im;
}

// 2. A Delaunay cell's generators (seed, image) in order of seed and image, and its name: the
// same list with every image taken relative to the first generator's, common to all copies of
// the cell; offset is the first generator's image, the box the copy lies in relative to the
// named one.
using Name = std::array<int, 16>;
struct Cell {
  Name name;
  Shift offset;
};
Cell cell_of(qhT* qh, facetT* facet, const Images& im, int n) {
  std::array<std::array<int, 4>, 4> g;
  int m = 0;
  vertexT *vertex, **vertexp;
  FOREACHvertex_(facet->vertices) {
    if (m == 4) throw NumericalError("periodic voronoi: a Delaunay cell with more than 4 vertices (degenerate seed points)");
    const int id = qh_pointid(qh, vertex->point);
    const Shift& t = im.shift[id / n];
    g[m++] = {id % n, t[0], t[1], t[2]};
  }
  if (m != 4) throw NumericalError("periodic voronoi: a Delaunay cell with fewer than 4 vertices");
  std::sort(g.begin(), g.end());
  Cell c;
  c.offset = Shift(g[0][1], g[0][2], g[0][3]);
  for (int v = 0; v < 4; ++v) {
    c.name[4 * v] = g[v][0];
    for (int k = 0; k < 3; ++k) c.name[4 * v + 1 + k] = g[v][1 + k] - c.offset[k];
  }
  return c;
}

// In the box, to a rounding tolerance: Qhull rounds each copy's circumcentre apart, and a vertex
// on the box's face must not fall out of it in every copy (the name keeps one copy).
bool in_box(const facetT* facet, const Eigen::Vector3d& box) {
  for (int k = 0; k < 3; ++k) {
    const double tol = 1e-12 * box[k], lo = -0.5 * box[k];
    if (!(facet->center[k] >= lo - tol && facet->center[k] < lo + box[k] + tol)) return false;
  }
  return true;
}

// 3. The nodes: the copy of each cell whose circumcentre lies in the box, the first one found.
// Every point of the periodic set within `layers` box sides of the box lies among the images,
// so a cell is the periodic set's own if its circumsphere is no wider; false if one is wider.
struct Node {
  int id;
  Shift offset;  // the named cell's copy that is the node: X_node = its centre
};
struct Nodes {
  std::map<Name, Node> of;
  std::vector<std::pair<facetT*, int>> kept;  // each node's cell, the copy that is the node
};
bool keep_nodes(qhT* qh, const Images& im, int n, const Eigen::Vector3d& box, int layers, Voronoi& out, Nodes& nodes) {
  Network& net = out.network;
  facetT* facet;
  FORALLfacets {
    if (facet->upperdelaunay || !in_box(facet, box)) continue;
    const Cell c = cell_of(qh, facet, im, n);
    if (nodes.of.count(c.name)) continue;
    const Eigen::Vector3d centre(facet->center[0], facet->center[1], facet->center[2]);
    vertexT* v0 = static_cast<vertexT*>(facet->vertices->e[0].p);
    const Eigen::Vector3d p0(v0->point[0], v0->point[1], v0->point[2]);
    if ((centre - p0).norm() >= layers * box.minCoeff()) return false;
    nodes.of.emplace(c.name, Node{net.nodes(), c.offset});
    net.X.push_back(centre);
    net.face.push_back(0);
    std::vector<int> gen;
    std::vector<Shift> img;
    for (int v = 0; v < 4; ++v) {
      gen.push_back(c.name[4 * v]);
      img.emplace_back(c.name[4 * v + 1] + c.offset[0], c.name[4 * v + 2] + c.offset[1], c.name[4 * v + 3] + c.offset[2]);
    }
    out.generators.push_back(std::move(gen));
    out.generator_image.push_back(std::move(img));
    nodes.kept.emplace_back(facet, net.nodes() - 1);
  }
  return true;
}

// 4. The fibres: from each node, the edge to each neighbouring cell, whose copy there lies
// (offset difference) boxes away from the node that names it; each edge once. False where a
// neighbour is a cell of the images' hull, not of the periodic set.
bool join_fibres(qhT* qh, const Images& im, int n, const Nodes& nodes, Network& net) {
  std::set<std::array<int, 5>> seen;
  for (const auto& [f, a] : nodes.kept) {
    facetT *neighbor, **neighborp;
    FOREACHneighbor_(f) {
      if (neighbor->upperdelaunay) return false;
      const Cell c = cell_of(qh, neighbor, im, n);
      auto it = nodes.of.find(c.name);
      if (it == nodes.of.end()) return false;
      const Node& b = it->second;
      const Shift S = c.offset - b.offset;  // (f is the copy that is node a: its own offset is a's)
      if (b.id == a) throw InputError("periodic voronoi: " + std::to_string(n) + " seed points are too few for the box: a cell touches its own image");
      if (S.cwiseAbs().maxCoeff() > 1) throw InputError("periodic voronoi: " + std::to_string(n) + " seed points are too few for the box: an edge spans more than a box");
      const Shift key = a < b.id ? S : Shift(-S);
      if (!seen.insert({std::min(a, b.id), std::max(a, b.id), key[0], key[1], key[2]}).second) continue;
      net.fibres.push_back({std::min(a, b.id), std::max(a, b.id)});
      net.shift.push_back(key);
    }
  }
  return true;
}

// The tessellation from the images within `layers` boxes, or none where they do not decide it.
std::optional<Voronoi> periodic_voronoi(const Points& seeds, const Eigen::Vector3d& box, int layers) {
  const int n = static_cast<int>(seeds.size());
  Images im = images_of(seeds, box, layers);
  Qhull q;
  tessellate(q, im.coords);
  Voronoi out;
  out.network.periodic = true;
  out.network.period = box;
  out.image_layers = layers;
  Nodes nodes;
  if (!keep_nodes(&q.qh, im, n, box, layers, out, nodes) || !join_fibres(&q.qh, im, n, nodes, out.network)) return std::nullopt;
  return out;
}

}  // namespace

Voronoi periodic_voronoi(const Points& seeds, const Eigen::Vector3d& box) {
  const int n = static_cast<int>(seeds.size());
  if (n < 5) throw InputError("periodic voronoi: need at least 5 seed points in 3D, got " + std::to_string(n));
  // One layer of images (27 boxes) decides every cell unless the seeds are sparse for the box;
  // then two, then three.
  for (int layers = 1; layers <= 3; ++layers)
    if (std::optional<Voronoi> v = periodic_voronoi(seeds, box, layers)) return *std::move(v);
  throw InputError("periodic voronoi: " + std::to_string(n) + " seed points are too few for the box " + shortest(box[0]) + " x " + shortest(box[1]) +
                   " x " + shortest(box[2]) + ": their images within three boxes do not decide every cell");
}

const char* qhull_version() { return qh_version; }

}  // namespace fibnet
