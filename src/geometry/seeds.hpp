// Seed points of the Voronoi tessellation (doc/model.md 1); their text format is io/points.hpp.
//
// The points are uniform in the parent box [-1, 1]^3 (twice the RVE, so that cells cut by the
// parent's boundary never reach the clipped RVE). The draw is portable: GSL's gsl_rng_mt19937
// seeded with gsl_rng_set(seed), and for point i = 0..n-1 three calls to gsl_rng_uniform give
// x, y, z in that order, each mapped u -> 2u - 1. Any MT19937 with GSL's seeding gives the same
// points.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "network.hpp"  // Points

namespace fibnet {

// Seed-point count in the parent box for a density given per unit RVE volume (and in a box of
// that volume, for the periodic tessellation).
long seed_count(double density);
long seed_count(double density, double volume);

// The seeds that name distinct networks: 1 .. 2^32 - 1. GSL's mt19937 keeps the low 32 bits of
// its seed and replaces 0 by its default 4357, so 0 would repeat seed 4357, s + 2^32 would
// repeat s, and "-1" would wrap to 2^64 - 1. parse_seed accepts decimal digits only, in range,
// and throws InputError (naming --seed) otherwise.
constexpr unsigned long kMaxSeed = 4294967295UL;
unsigned long parse_seed(const std::string& text);
Points draw_seed_points(unsigned long seed, long count);
// The same stream in the box of sides `box` centred on the origin: u -> (u - 1/2) box_k (the
// periodic tessellation's, doc/model.md 2).
Points draw_seed_points(unsigned long seed, long count, const Eigen::Vector3d& box);

}  // namespace fibnet
