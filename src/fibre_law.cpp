#include "fibre_law.hpp"

#include <cmath>
#include <gsl/gsl_sf_dawson.h>

namespace fibnet {

FibreLaw::FibreLaw(double B_) : B(B_) {
  // c_m = sum over n + k + 1 = m of a^(n-1) / (2 n!) C(n,k) 2^(n-k) / m.
  const double a = 0.5 * B;
  double an = 0.5;  // a^(n-1) / (2 n!)
  for (int n = 1; n <= kTerms; ++n) {
    if (n > 1) an *= a / n;
    double binom = 1;
    for (int k = 0; k <= n; ++k) {
      c_[n + k + 1] += an * binom * std::ldexp(1.0, n - k) / (n + k + 1);
      binom = binom * (n - k) / (k + 1);
    }
  }
}

double FibreLaw::force(double lambda) const {
  const double eps = 0.5 * (lambda - 1) * (lambda + 1);
  return B == 0 ? eps : std::expm1(B * eps) / B;
}

double FibreLaw::stiffness(double lambda) const {
  return std::exp(0.5 * B * (lambda - 1) * (lambda + 1)) * lambda;
}

double FibreLaw::energy(double lambda) const {
  const double w = (lambda - 1) * (lambda + 1);
  return std::abs(0.5 * B * w) <= kSwitch ? energy_series(lambda) : energy_closed(lambda);
}

double FibreLaw::energy_closed(double lambda) const {
  const double a = 0.5 * B, ra = std::sqrt(a);
  const double integral =
      (std::exp(a * (lambda * lambda - 1)) * gsl_sf_dawson(ra * lambda) - gsl_sf_dawson(ra)) / ra;
  return (integral - (lambda - 1)) / B;
}

double FibreLaw::energy_series(double lambda) const {
  const double du = lambda - 1;
  double u = 0;
  for (int m = static_cast<int>(c_.size()) - 1; m >= 2; --m) u = (u + c_[m]) * du;
  return u * du;
}

}  // namespace fibnet
