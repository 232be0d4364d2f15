// The non-fibrillar matrix: compressible neo-Hookean, homogeneous, no shear (Eq. 3, doc/model.md 5).
//
// For the diagonal stretch lambda = (l1, l2, l3), J = l1 l2 l3, beta = nu_m / (1 - 2 nu_m),
// the energy per reference volume is
//   Psi = G/2 (l1^2 + l2^2 + l3^2 - 3) + G/(2 beta) (J^(-2 beta) - 1)    (beta -> 0: -G ln J),
// so that dPsi/dl_i = G (l_i - J^(-2 beta) / l_i) and the Cauchy stress (l_i / J) dPsi/dl_i is
//   sigma_ii = G (l_i^2 / J - J^(-2 beta - 1))                                 (Eq. 3).
// The second term is evaluated as G expm1(-2 beta ln J) / (2 beta), exact as beta -> 0.
// Under uniaxial stretch with free sides the matrix alone has l2 = l3 = l1^(-nu_m) exactly.
#pragma once
#include <Eigen/Core>

namespace fibnet {

// The largest nu_m accepted (beta = 2499.5). Nearer 0.5 the volumetric stiffness G beta makes
// the matrix stress's rounding error, ~ eps G (1 + 2 beta), exceed what an equilibrium can be
// resolved to (at nu_m = 0.5 - 6e-17 it is larger than the starting guess's residual), and the
// law tends to incompressibility, which it does not model. Checked: make stability runs 0.499
// and the matrix-only closed form is met to 1e-10 at 0.4999 (tests/test_mechanics.cpp).
constexpr double kMaxNuM = 0.4999;

struct MatrixLaw {
  MatrixLaw(double G, double nu);  // throws InputError unless G >= 0 and -1 < nu <= kMaxNuM
  const double G, nu, beta;  // const: beta is made from nu

  double energy(const Eigen::Vector3d& l) const;            // Psi; +inf if J <= 0
  Eigen::Vector3d gradient(const Eigen::Vector3d& l) const;  // dPsi/dl_i
  Eigen::Matrix3d hessian(const Eigen::Vector3d& l) const;   // d2Psi/dl_i dl_j
  Eigen::Vector3d cauchy(const Eigen::Vector3d& l) const;    // sigma_ii, Eq. 3
  // Eq. 3 as a reaction and a pressure, sigma = (G / J)(B - I) - p_vol I: the part that resists
  // the volume change, p_vol = (G / J)(J^(-2 beta) - 1), zero at J = 1 and positive where the
  // matrix is compressed (J < 1, beta > 0) (Fig. 8's P^nfm; doc/model.md 6).
  double volumetric_pressure(const Eigen::Vector3d& l) const;
};

}  // namespace fibnet
