#include "seeds.hpp"

#include <cmath>
#include <gsl/gsl_rng.h>
#include <memory>

#include "error.hpp"

namespace fibnet {

long seed_count(double density) {
  constexpr double kParentVolume = 8.0;  // [-1, 1]^3 in RVE units
  return std::lround(kParentVolume * density);
}

long seed_count(double density, double volume) { return std::lround(volume * density); }

unsigned long parse_seed(const std::string& text) {
  const bool digits = !text.empty() && text.size() <= 10 && text.find_first_not_of("0123456789") == std::string::npos;
  const unsigned long s = digits ? std::stoul(text) : 0;
  if (!digits || s < 1 || s > kMaxSeed)
    throw InputError("--seed: must be an integer in [1, 4294967295] (GSL's mt19937 repeats other seeds' streams), got '" + text + "'");
  return s;
}

// (gsl_rng_uniform is a multiple of 2^-32, so (u - 1/2) 2 = 2u - 1 exactly: the parent box's
// points are the box (2, 2, 2)'s.)
Points draw_seed_points(unsigned long seed, long count) { return draw_seed_points(seed, count, Eigen::Vector3d::Constant(2.0)); }

Points draw_seed_points(unsigned long seed, long count, const Eigen::Vector3d& box) {
  std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
  gsl_rng_set(rng.get(), seed);
  Points p(count);
  for (auto& x : p)
    for (int k = 0; k < 3; ++k) x[k] = (gsl_rng_uniform(rng.get()) - 0.5) * box[k];
  return p;
}

}  // namespace fibnet
