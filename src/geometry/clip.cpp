#include "clip.hpp"

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/biconnected_components.hpp>
#include <boost/graph/connected_components.hpp>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <unordered_map>

#include "error.hpp"
#include "format.hpp"

namespace fibnet {

namespace {

constexpr double kHalf = 0.5;

bool inside(const Eigen::Vector3d& x) { return x.cwiseAbs().maxCoeff() <= kHalf; }

// Liang-Barsky: the parameter interval [t0, t1] of a + t (b - a), t in [0, 1], inside the box,
// and the face through which the segment enters (at t0) and leaves (at t1), 0 if it does not.
bool clip_segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double& t0, double& t1,
                  int& f0, int& f1) {
  t0 = 0, t1 = 1, f0 = 0, f1 = 0;
  const Eigen::Vector3d d = b - a;
  for (int k = 0; k < 3; ++k) {
    for (int side = 0; side < 2; ++side) {
      // side 0: x_k >= -1/2, i.e. -d_k t <= a_k + 1/2; side 1: x_k <= 1/2.
      double pk = side == 0 ? -d[k] : d[k];
      double qk = side == 0 ? a[k] + kHalf : kHalf - a[k];
      int face = 2 * k + 1 + side;
      if (pk == 0) {
        if (qk < 0) return false;
        continue;
      }
      double t = qk / pk;
      if (pk < 0) {
        if (t > t0) t0 = t, f0 = face;
      } else {
        if (t < t1) t1 = t, f1 = face;
      }
    }
  }
  return t0 < t1;
}

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int i) { return parent[i] == i ? i : parent[i] = find(parent[i]); }
};

}  // namespace

namespace {

// The network's nodes and fibres in the making: a fibre's ends index net's nodes.
struct Draft {
  Network net;                // nodes (X, face); its fibres are in `fibres`
  std::vector<Fibre> fibres;
  std::vector<char> alive;    // per node, once components are known
};

// 1-2. Stretch by diag(p, 1, 1) and clip to the RVE. Interior nodes keep their raw order; each
//      cut makes a boundary node, placed exactly on its face.
Draft stretch_and_clip(const Network& raw, double p, ClipReport& rep) {
  Draft d;
  Network& net = d.net;
  std::vector<int> interior_id(raw.nodes(), -1);
  auto node = [&](const Eigen::Vector3d& x, int face) {
    net.X.push_back(x);
    net.face.push_back(face);
    return net.nodes() - 1;
  };
  const Eigen::Vector3d stretch(p, 1, 1);
  for (int i = 0; i < raw.nodes(); ++i) {
    Eigen::Vector3d x = raw.X[i].cwiseProduct(stretch);
    if (inside(x)) interior_id[i] = node(x, 0);
  }
  for (const auto& f : raw.fibres) {
    const Eigen::Vector3d a = raw.X[f.a].cwiseProduct(stretch), b = raw.X[f.b].cwiseProduct(stretch);
    double t0, t1;
    int f0, f1;
    if (!clip_segment(a, b, t0, t1, f0, f1)) continue;
    auto end = [&](int raw_id, double t, int face) {
      if (face == 0) return interior_id[raw_id];
      Eigen::Vector3d x = a + t * (b - a);
      x[face_axis(face)] = face_coordinate(face);  // exactly on the face
      return node(x, face);
    };
    d.fibres.push_back({end(f.a, t0, f0), end(f.b, t1, f1)});
  }
  rep.clipped_fibres = static_cast<int>(d.fibres.size());
  if (d.fibres.empty()) throw InputError("no fibre of the network reaches the RVE");
  return d;
}

// 3. Merge nodes closer than merge_tol (hash grid of cell merge_tol; the representative is a
//    boundary node if the group has one, so that the merged node stays on its face), then drop
//    the fibres that became zero-length or duplicates.
void merge_close_nodes(Draft& d, double merge_tol, ClipReport& rep) {
  const Network& net = d.net;
  UnionFind uf(net.nodes());
  if (merge_tol > 0) {
    std::map<std::array<long, 3>, std::vector<int>> grid;
    auto cell = [&](const Eigen::Vector3d& x) {
      return std::array<long, 3>{std::lround(std::floor(x[0] / merge_tol)),
                                 std::lround(std::floor(x[1] / merge_tol)),
                                 std::lround(std::floor(x[2] / merge_tol))};
    };
    for (int i = 0; i < net.nodes(); ++i) grid[cell(net.X[i])].push_back(i);
    for (int i = 0; i < net.nodes(); ++i) {
      auto c = cell(net.X[i]);
      for (long dx = -1; dx <= 1; ++dx)
        for (long dy = -1; dy <= 1; ++dy)
          for (long dz = -1; dz <= 1; ++dz) {
            auto it = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
            if (it == grid.end()) continue;
            for (int j : it->second) {
              if (j <= i || (net.X[i] - net.X[j]).norm() >= merge_tol) continue;
              int ri = uf.find(i), rj = uf.find(j);
              if (ri == rj) continue;
              // keep a boundary representative, else the lower index
              bool bi = net.face[ri] != 0, bj = net.face[rj] != 0;
              if (bj && !bi) std::swap(ri, rj);
              else if (bi == bj && rj < ri) std::swap(ri, rj);
              uf.parent[rj] = ri;
            }
          }
    }
  }
  std::set<std::pair<int, int>> seen;
  std::vector<Fibre> kept;
  for (auto f : d.fibres) {
    f.a = uf.find(f.a), f.b = uf.find(f.b);
    if (f.a == f.b) { ++rep.zero_length_fibres; continue; }
    if (!seen.insert({std::min(f.a, f.b), std::max(f.a, f.b)}).second) { ++rep.duplicate_fibres; continue; }
    kept.push_back(f);
  }
  for (int i = 0; i < net.nodes(); ++i) rep.merged_nodes += uf.find(i) != i;
  d.fibres = std::move(kept);
}

// 4. The largest connected component, among the nodes that still carry a fibre.
void keep_largest_component(Draft& d, ClipReport& rep) {
  const int n = d.net.nodes();
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS>;
  Graph g(n);
  std::vector<int> degree(n, 0);
  for (const auto& f : d.fibres) {
    boost::add_edge(f.a, f.b, g);
    ++degree[f.a], ++degree[f.b];
  }
  std::vector<int> comp(n);
  int ncomp = boost::connected_components(g, comp.data());
  std::vector<int> comp_size(ncomp, 0);
  for (int i = 0; i < n; ++i) comp_size[comp[i]] += degree[i] > 0;
  int giant = static_cast<int>(std::max_element(comp_size.begin(), comp_size.end()) - comp_size.begin());
  d.alive.assign(n, 0);
  for (int i = 0; i < n; ++i) {
    d.alive[i] = degree[i] > 0 && comp[i] == giant;
    rep.component_nodes += degree[i] > 0 && !d.alive[i];
  }
  std::vector<Fibre> giant_fibres;
  for (const auto& f : d.fibres)
    if (d.alive[f.a]) giant_fibres.push_back(f);
    else ++rep.component_fibres;
  d.fibres = std::move(giant_fibres);
}

// 5. Prune what carries no load. Boundary nodes move with the faces, so tie them all to one
//    virtual "ground" vertex: a part of the network that reaches the ground only through a
//    single node (an articulation point) can turn about that node at no cost and carries no
//    load. The load-bearing network is the union of the biconnected components that contain
//    the ground; everything else goes. A dangling end (an interior node of degree 1, and
//    repeatedly) is the simplest such part.
void prune_unloaded(Draft& d, ClipReport& rep) {
  const Network& net = d.net;
  using EdgeProps = boost::property<boost::edge_index_t, std::size_t>;
  using BGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property, EdgeProps>;
  const int ground = net.nodes();
  BGraph bg(net.nodes() + 1);
  std::size_t edge_count = 0;
  for (const auto& f : d.fibres) boost::add_edge(f.a, f.b, edge_count++, bg);
  for (int i = 0; i < net.nodes(); ++i)
    if (d.alive[i] && net.face[i] != 0) boost::add_edge(i, ground, edge_count++, bg);
  std::vector<std::size_t> block(edge_count);
  boost::biconnected_components(bg, boost::make_iterator_property_map(block.begin(), boost::get(boost::edge_index, bg)));
  std::vector<char> grounded_block(edge_count, 0);
  for (std::size_t e = d.fibres.size(); e < edge_count; ++e) grounded_block[block[e]] = 1;
  std::vector<char> used(net.nodes(), 0);
  std::vector<Fibre> loaded;
  for (std::size_t k = 0; k < d.fibres.size(); ++k) {
    if (grounded_block[block[k]]) {
      loaded.push_back(d.fibres[k]);
      used[d.fibres[k].a] = used[d.fibres[k].b] = 1;
    } else {
      ++rep.pruned_fibres;
    }
  }
  for (int i = 0; i < net.nodes(); ++i) {
    if (d.alive[i] && !used[i]) ++rep.pruned_nodes;
    d.alive[i] = d.alive[i] && used[i];
  }
  d.fibres = std::move(loaded);
}

// The live nodes and fibres as a network, in their order.
Network compact(const Draft& d, ClipReport& rep) {
  const Network& net = d.net;
  Network out;
  std::vector<int> new_id(net.nodes(), -1);
  for (int i = 0; i < net.nodes(); ++i)
    if (d.alive[i]) {
      new_id[i] = out.nodes();
      out.X.push_back(net.X[i]);
      out.face.push_back(net.face[i]);
      rep.boundary_nodes += net.face[i] != 0;
    }
  for (const auto& f : d.fibres) out.fibres.push_back({new_id[f.a], new_id[f.b]});
  rep.nodes = out.nodes();
  rep.fibres = out.size();
  return out;
}

}  // namespace

Network prestretch_and_clip(const Network& raw, double p, double merge_tol, ClipReport* report) {
  if (!(p >= 1.0)) throw InputError("prestretch p must be >= 1 (got " + fmt(p) + ")");
  if (!(merge_tol >= 0)) throw InputError("merge tolerance must be >= 0");
  ClipReport rep;
  rep.stretch = p;
  rep.raw_nodes = raw.nodes();
  rep.raw_fibres = raw.size();
  Draft d = stretch_and_clip(raw, p, rep);
  merge_close_nodes(d, merge_tol, rep);
  keep_largest_component(d, rep);
  prune_unloaded(d, rep);
  const Network out = compact(d, rep);
  if (out.size() == 0 || rep.boundary_nodes == 0)
    throw InputError("nothing of the network is left in the RVE after clipping and pruning");
  if (report) *report = rep;
  return out;
}

double stretch_for_alignment(const Network& raw, double target, double merge_tol, double p_max,
                             double p_tol) {
  auto omega11 = [&](double p) {
    return orientation_tensor(prestretch_and_clip(raw, p, merge_tol, nullptr))(0, 0);
  };
  double lo = 1.0, hi = p_max;
  double f_lo = omega11(lo) - target, f_hi = omega11(hi) - target;
  if (f_lo >= 0) {
    if (f_lo == 0) return lo;
    throw InputError("target Omega_11 = " + fmt(target) + " is below the unstretched network's " + fmt(f_lo + target));
  }
  if (f_hi < 0)
    throw InputError("target Omega_11 = " + fmt(target) + " is not reached by p <= " + fmt(p_max) + " (Omega_11 = " + fmt(f_hi + target) + ")");
  while (hi - lo > p_tol) {
    double mid = 0.5 * (lo + hi);
    (omega11(mid) - target < 0 ? lo : hi) = mid;
  }
  return hi;
}

Network prestretch_periodic(const Network& raw, double p, ClipReport* report) {
  if (!raw.periodic) throw InputError("prestretch_periodic: the network is not periodic");
  const Eigen::Vector3d box = Eigen::Vector3d(p, 1, 1).cwiseProduct(raw.period);
  constexpr double kBoxTol = 1e-9;  // of a side: what the refusal below prints decides it, to round-trip precision
  auto sides = [](const Eigen::Vector3d& v) { return shortest(v[0]) + " x " + shortest(v[1]) + " x " + shortest(v[2]); };
  if (const double off = (box - Eigen::Vector3d::Ones()).cwiseAbs().maxCoeff(); off > kBoxTol)
    throw InputError("prestretch " + shortest(p) + " maps the periodic box " + sides(raw.period) + " to " + sides(box) + ", not the unit RVE (a side off by " +
                     shortest(off) + ", more than " + shortest(kBoxTol) + "; generate it with fn-generate --periodic " + shortest(p) + ")");
  Network rve = raw;
  rve.period = Eigen::Vector3d::Ones();
  for (auto& x : rve.X) x[0] = std::clamp(p * x[0], -0.5, 0.5);  // (p x in [-1/2, 1/2) but for rounding)
  if (report) {
    *report = ClipReport{};
    report->stretch = p;
    report->raw_nodes = report->nodes = raw.nodes();
    report->raw_fibres = report->clipped_fibres = report->fibres = raw.size();
  }
  return rve;
}

}  // namespace fibnet
