#include "voronoi.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <unordered_map>
#include <algorithm>
#include <array>
#include <map>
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
}  // namespace

Voronoi voronoi(const Points& seeds) {
  if (seeds.size() < 5) throw InputError("voronoi: need at least 5 seed points in 3D, got " + std::to_string(seeds.size()));
  std::vector<coordT> coords;
  coords.reserve(3 * seeds.size());
  for (const auto& p : seeds) coords.insert(coords.end(), {p[0], p[1], p[2]});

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
  if (seeds.size() < 5) throw InputError("delaunay: need at least 5 seed points in 3D, got " + std::to_string(seeds.size()));
  std::vector<coordT> coords;
  coords.reserve(3 * seeds.size());
  for (const auto& p : seeds) coords.insert(coords.end(), {p[0], p[1], p[2]});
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
    for (size_t i = 0; i < v.size(); ++i)
      for (size_t j = i + 1; j < v.size(); ++j) edges.emplace(std::min(v[i], v[j]), std::max(v[i], v[j]));
  }
  Network net;
  net.X = seeds;
  net.face.assign(seeds.size(), 0);
  for (const auto& [a, b] : edges) net.fibres.push_back({a, b});
  return net;
}

namespace {
// What says that the images reach too short a way to decide every cell in the box.
struct TooFewImages {};

// The periodic tessellation from the seeds' images within `layers` boxes of the box; throws
// TooFewImages where they do not decide it.
Voronoi periodic_voronoi(const Points& seeds, const Eigen::Vector3d& box, int layers) {
  const int n = static_cast<int>(seeds.size());
  // The seeds, then their images: point k is seed k % n in the box shifted by image k / n.
  std::vector<Shift> image{Shift::Zero()};
  for (int i = -layers; i <= layers; ++i)
    for (int j = -layers; j <= layers; ++j)
      for (int k = -layers; k <= layers; ++k)
        if (i || j || k) image.emplace_back(i, j, k);
  std::vector<coordT> coords;
  coords.reserve(3 * image.size() * seeds.size());
  for (const Shift& t : image)
    for (const auto& p : seeds) {
      const Eigen::Vector3d x = p + box.cwiseProduct(t.cast<double>());
      coords.insert(coords.end(), {x[0], x[1], x[2]});
    }
  Qhull q;
  qhT* qh = &q.qh;
  tessellate(q, coords);

  // A Delaunay cell's generators (seed, image) in order of seed and image, and its name: the
  // same list with every image taken relative to the first generator's, common to all copies
  // of the cell; offset is the first generator's image, the box the copy lies in relative to
  // the named one.
  using Name = std::array<int, 16>;
  struct Cell {
    Name name;
    Shift offset;
  };
  auto cell_of = [&](facetT* facet) {
    std::array<std::array<int, 4>, 4> g;
    int m = 0;
    vertexT *vertex, **vertexp;
    FOREACHvertex_(facet->vertices) {
      if (m == 4) throw NumericalError("periodic voronoi: a Delaunay cell with more than 4 vertices (degenerate seed points)");
      const int id = qh_pointid(qh, vertex->point);
      const Shift& t = image[id / n];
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
  };
  const Eigen::Vector3d lo = -0.5 * box;
  // In the box, to a rounding tolerance: Qhull rounds each copy's circumcentre apart, and a
  // vertex on the box's face must not fall out of it in every copy (the name keeps one copy).
  auto in_box = [&](facetT* facet) {
    for (int k = 0; k < 3; ++k) {
      const double tol = 1e-12 * box[k];
      if (!(facet->center[k] >= lo[k] - tol && facet->center[k] < lo[k] + box[k] + tol)) return false;
    }
    return true;
  };
  // The nodes: the copy of each cell whose circumcentre lies in the box, the first one found.
  Voronoi out;
  Network& net = out.network;
  net.periodic = true;
  net.period = box;
  struct Node {
    int id;
    Shift offset;  // the named cell's copy that is the node: X_node = its centre
  };
  std::map<Name, Node> node_of;
  std::vector<std::pair<facetT*, int>> kept;  // each node's cell, the copy that is the node
  facetT* facet;
  FORALLfacets {
    if (facet->upperdelaunay || !in_box(facet)) continue;
    const Cell c = cell_of(facet);
    if (node_of.count(c.name)) continue;
    // Every point of the periodic set within `layers` box sides of the box lies among the
    // images, so the Delaunay cell is the periodic set's own if its circumsphere is no wider.
    const Eigen::Vector3d centre(facet->center[0], facet->center[1], facet->center[2]);
    vertexT* v0 = static_cast<vertexT*>(facet->vertices->e[0].p);
    const Eigen::Vector3d p0(v0->point[0], v0->point[1], v0->point[2]);
    if ((centre - p0).norm() >= layers * box.minCoeff()) throw TooFewImages{};
    node_of.emplace(c.name, Node{net.nodes(), c.offset});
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
    kept.emplace_back(facet, net.nodes() - 1);
  }
  // The fibres: from each node, the edge to each neighbouring cell, whose copy there lies
  // (offset difference) boxes away from the node that names it; each edge once.
  std::set<std::array<int, 5>> seen;
  for (const auto& [f, a] : kept) {
    facetT *neighbor, **neighborp;
    FOREACHneighbor_(f) {
      if (neighbor->upperdelaunay) throw TooFewImages{};
      const Cell c = cell_of(neighbor);
      auto it = node_of.find(c.name);
      if (it == node_of.end()) throw TooFewImages{};  // a cell of the images' hull, not of the periodic set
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
  return out;
}

}  // namespace

Voronoi periodic_voronoi(const Points& seeds, const Eigen::Vector3d& box) {
  const int n = static_cast<int>(seeds.size());
  if (n < 5) throw InputError("periodic voronoi: need at least 5 seed points in 3D, got " + std::to_string(n));
  // One layer of images (27 boxes) decides every cell unless the seeds are sparse for the box;
  // then two, then three.
  for (int layers = 1; layers <= 3; ++layers) try {
      Voronoi v = periodic_voronoi(seeds, box, layers);
      v.image_layers = layers;
      return v;
    } catch (const TooFewImages&) {
    }
  throw InputError("periodic voronoi: " + std::to_string(n) + " seed points are too few for the box " + shortest(box[0]) + " x " + shortest(box[1]) +
                   " x " + shortest(box[2]) + ": their images within three boxes do not decide every cell");
}

const char* qhull_version() { return qh_version; }

}  // namespace fibnet
