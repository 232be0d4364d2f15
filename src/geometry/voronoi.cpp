#include "voronoi.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <unordered_map>

#include "error.hpp"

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
}  // namespace

Voronoi voronoi(const Points& seeds) {
  if (seeds.size() < 5) throw InputError("voronoi: need at least 5 seed points in 3D, got " + std::to_string(seeds.size()));
  std::vector<coordT> coords;
  coords.reserve(3 * seeds.size());
  for (const auto& p : seeds) coords.insert(coords.end(), {p[0], p[1], p[2]});

  Qhull q;
  qhT* qh = &q.qh;
  QHULL_LIB_CHECK
  char options[] = "qhull v Qbb";
  const int exitcode = qh_new_qhull(qh, 3, static_cast<int>(seeds.size()), coords.data(), False, options, nullptr, q.err);
  if (exitcode != 0) throw NumericalError("qhull failed with exit code " + std::to_string(exitcode) + ": " + q.what());
  Voronoi out;
  qh_setvoronoi_all(qh);  // facet->center = circumcentre of each Delaunay facet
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

const char* qhull_version() { return qh_version; }

}  // namespace fibnet
