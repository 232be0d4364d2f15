#include "units.hpp"

#include <cmath>

namespace fibnet {

double Physical::area() const { return M_PI * fibre_radius * fibre_radius; }

double Physical::side(double total_length) const {
  return std::sqrt(area() * total_length / volume_fraction());
}

double Physical::stress_unit(double side) const { return fibre_modulus * area() / (side * side); }

}  // namespace fibnet
