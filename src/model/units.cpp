#include "units.hpp"

#include <cmath>

#include "parameters.hpp"

namespace fibnet {

namespace {
double default_si(const char* name) {
  const Parameter& p = parameter(name);
  return p.to_si(p.value);
}
}  // namespace

Physical::Physical()
    : fibre_modulus(default_si("fibre-modulus")),
      fibre_radius(default_si("fibre-radius")),
      concentration(default_si("concentration")),
      collagen_density(default_si("collagen-density")) {}

double Physical::area() const { return M_PI * fibre_radius * fibre_radius; }

double Physical::side(double total_length) const {
  return side_given > 0 ? side_given : std::sqrt(area() * total_length / volume_fraction());
}

double Physical::stress_unit(double side) const { return fibre_modulus * area() / (side * side); }

}  // namespace fibnet
