// Shared test inputs: small clipped and periodic networks made by the library itself from fixed
// seeds.
#pragma once
#include "clip.hpp"
#include "seeds.hpp"
#include "voronoi.hpp"

namespace fibnet::fixtures {

inline Network rve_network(unsigned long seed = 7, double density = 20, double stretch = 1.5) {
  const Voronoi v = voronoi(draw_seed_points(seed, seed_count(density)));
  return prestretch_and_clip(v.network, stretch, 1e-9, nullptr);
}

// The periodic equivalent (doc/model.md 2): the periodic box (1/p, 1, 1) at the same seed
// density, tessellated and stretched by p to the unit RVE.
inline Network periodic_network(unsigned long seed = 7, double density = 20, double stretch = 1.5) {
  const Eigen::Vector3d box(1 / stretch, 1, 1);
  const Voronoi v = periodic_voronoi(draw_seed_points(seed, seed_count(density, box.prod()), box), box);
  return prestretch_periodic(v.network, stretch, nullptr);
}

// Fibre f split at a fraction t of its length by a new interior node (of a periodic network,
// a fibre that does not cross the box: both halves then have shift 0).
inline Network split(const Network& net, int f, double t) {
  Network out = net;
  const auto [a, b] = net.fibres[f];
  out.X.push_back(net.X[a] + t * (net.X[b] - net.X[a]));
  out.face.push_back(0);
  const int c = out.nodes() - 1;
  out.fibres[f] = {a, c};
  out.fibres.push_back({c, b});
  if (net.periodic) out.shift.push_back(Shift::Zero());
  return out;
}

}  // namespace fibnet::fixtures
