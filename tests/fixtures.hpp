// Shared test inputs: small clipped networks made by the library itself from fixed seeds.
#pragma once
#include "clip.hpp"
#include "seeds.hpp"
#include "voronoi.hpp"

namespace fibnet::fixtures {

inline Network rve_network(unsigned long seed = 7, double density = 20, double stretch = 1.5) {
  const Voronoi v = voronoi(draw_seed_points(seed, seed_count(density)));
  return prestretch_and_clip(v.network, stretch, 1e-9, nullptr);
}

}  // namespace fibnet::fixtures
