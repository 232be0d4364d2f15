#include "fibre_law.hpp"

#include <cmath>
#include <gsl/gsl_sf_dawson.h>

namespace fibnet {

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
  const double a = 0.5 * B, du = lambda - 1;
  double sum = 0;
  double an = 0.5;  // a^(n-1) / (2 n!)
  for (int n = 1; n <= 60; ++n) {
    if (n > 1) an *= a / n;
    // inner = sum_k C(n,k) 2^(n-k) du^(n+k+1) / (n+k+1)
    double inner = 0, binom = 1, pow2 = std::ldexp(1.0, n), dupow = std::pow(du, n + 1);
    for (int k = 0; k <= n; ++k) {
      inner += binom * pow2 * dupow / (n + k + 1);
      binom = binom * (n - k) / (k + 1);
      pow2 *= 0.5;
      dupow *= du;
    }
    const double term = an * inner;
    sum += term;
    if (std::abs(term) <= 1e-18 * std::abs(sum) || an == 0) break;
  }
  return sum;
}

}  // namespace fibnet
