// The fibre law (Eq. 1, doc/model.md 4), in natural units (force E_f A, length l0).
//
//   F(lambda) = (exp(B eps) - 1) / B,   eps = (lambda^2 - 1) / 2,   lambda = l / l0,
// the same law in compression (F -> -(1 - exp(-B/2)) / B as lambda -> 0, where eps -> -1/2). B -> 0 is the linear law F = eps.
// The stored energy is U = l0 u(lambda), u(lambda) = int_1^lambda F(t) dt, so dU/dl = F.
//
// With a = B/2 and w = lambda^2 - 1,
//   u = ( [exp(a w) D(sqrt(a) lambda) - D(sqrt(a))] / sqrt(a) - (lambda - 1) ) / B,
// D being Dawson's integral (GSL). That difference cancels catastrophically as a w -> 0 (near
// lambda = 1, or for small B), where the series in a (exact integration of w^n, n >= 1)
//   u = sum_{n>=1} a^(n-1) / (2 n!) sum_{k=0}^{n} C(n,k) 2^(n-k) du^(n+k+1) / (n+k+1),
// du = lambda - 1, converges fast and has no cancellation. The switch is at |a w| = 1/2, where
// n <= 18 terms reach 1e-21; collected by powers of du, the series is a polynomial of degree 37
// whose coefficients depend on B alone, computed once and evaluated by Horner's rule.
//
// The compression control (doc/model.md 4): with a compressive fraction c in [0, 1], a fibre
// shorter than its rest length (lambda < 1) carries c F(lambda), with energy c u(lambda) and
// stiffness c dF/dlambda: c = 1 is Eq. 1 (the paper's law, the same in compression), c = 0 a fibre
// that buckles and carries nothing in compression. F is continuous at lambda = 1 (F(1) = 0), so
// the energy is C^1 there and its second derivative jumps from c to 1 (x E_f A / l0).
#pragma once
#include <array>

namespace fibnet {

struct FibreLaw {
  explicit FibreLaw(double B, double compression = 1);
  const double B;  // nonlinearity (the paper's 3.8: parameters.cpp); const: c_ below is made from it
  const double compression;  // c: the fraction of Eq. 1 carried in compression (1: the paper's)

  double force(double lambda) const;      // F / (E_f A)
  double stiffness(double lambda) const;  // dF/dlambda = exp(B eps) lambda
  double energy(double lambda) const;     // u = U / (E_f A l0)
  // u(b) - u(a), accurate relative to itself however close b is to a: for a short interval
  // int_a^b F by 5-point Gauss-Legendre, else the difference of energies. Near convergence
  // E changes by far less than E's rounding error; these differences resolve that change.
  double energy_difference(double a, double b) const;
  // The two branches of Eq. 1's energy (c = 1), exposed so that tests can check that they agree.
  double energy_series(double lambda) const;
  double energy_closed(double lambda) const;

  static constexpr double kSwitch = 0.5;  // |a w| below which the series is used
  static constexpr int kTerms = 18;       // n = 1..kTerms

 private:
  double side(double lambda) const { return lambda < 1 ? compression : 1; }  // c in compression
  double eq1_force(double lambda) const;   // Eq. 1's F, u and u(b) - u(a): c = 1
  double eq1_energy(double lambda) const;
  double eq1_difference(double a, double b) const;
  std::array<double, 2 * kTerms + 2> c_{};  // u = sum_m c_m du^m, m = 0 .. 2 kTerms + 1
};

}  // namespace fibnet
