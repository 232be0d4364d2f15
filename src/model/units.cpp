#include "units.hpp"

#include <cmath>

#include "parameters.hpp"

namespace fibnet {

Physical::Physical()
    : fibre_modulus(parameter("fibre-modulus").value),
      fibre_radius(parameter("fibre-radius").value * 1e-9),
      concentration(parameter("concentration").value),
      collagen_density(parameter("collagen-density").value * 1e3) {}

double Physical::area() const { return M_PI * fibre_radius * fibre_radius; }

double Physical::side(double total_length) const {
  return side_given > 0 ? side_given : std::sqrt(area() * total_length / volume_fraction());
}

double Physical::stress_unit(double side) const { return fibre_modulus * area() / (side * side); }

}  // namespace fibnet
