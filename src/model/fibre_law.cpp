#include "fibre_law.hpp"

#include <algorithm>
#include <cmath>
#include <gsl/gsl_sf_dawson.h>

namespace fibnet {

FibreLaw::FibreLaw(double B_, double compression_) : B(B_), compression(compression_) {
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

double FibreLaw::eq1_force(double lambda) const {
  const double eps = 0.5 * (lambda - 1) * (lambda + 1);
  return B == 0 ? eps : std::expm1(B * eps) / B;
}

double FibreLaw::eq1_energy(double lambda) const {
  const double w = (lambda - 1) * (lambda + 1);
  return std::abs(0.5 * B * w) <= kSwitch ? energy_series(lambda) : energy_closed(lambda);
}

double FibreLaw::force(double lambda) const { return side(lambda) * eq1_force(lambda); }

double FibreLaw::stiffness(double lambda) const {
  return side(lambda) * (std::exp(0.5 * B * (lambda - 1) * (lambda + 1)) * lambda);
}

double FibreLaw::energy(double lambda) const { return side(lambda) * eq1_energy(lambda); }

namespace {
// 5-point Gauss-Legendre on [-1, 1]: exact for polynomials of degree 9.
constexpr double kGLx[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
constexpr double kGLw[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665, 0.2369268850561891};
}  // namespace

double FibreLaw::energy_difference(double a, double b) const {
  // Each side of lambda = 1 on its own where the law's second derivative jumps there (c < 1).
  if (compression != 1 && (a < 1) != (b < 1)) return side(a) * eq1_difference(a, 1) + side(b) * eq1_difference(1, b);
  return side(a) * eq1_difference(a, b);
}

double FibreLaw::eq1_difference(double a, double b) const {
  const double h = b - a, m = 0.5 * (a + b);
  // F is entire; on an interval of length h its Taylor terms fall like (h B lambda)^k / k!.
  if (std::abs(h) * (1 + B * std::max(std::abs(a), std::abs(b))) > 0.05) return eq1_energy(b) - eq1_energy(a);
  double sum = 0;
  for (int i = 0; i < 5; ++i) sum += kGLw[i] * eq1_force(m + 0.5 * h * kGLx[i]);
  return 0.5 * h * sum;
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
