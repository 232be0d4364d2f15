#include "matrix_law.hpp"

#include <cmath>
#include <limits>

#include "error.hpp"
#include "format.hpp"

namespace fibnet {

MatrixLaw::MatrixLaw(double G_, double nu_) : G(G_), nu(nu_), beta(nu_ / (1 - 2 * nu_)) {
  if (!(G >= 0) || !std::isfinite(G)) throw InputError("matrix shear modulus G must be finite and >= 0 (got " + fmt(G) + ")");
  if (!(nu > -1 && nu <= kMaxNuM))
    throw InputError("matrix Poisson's ratio nu_m must lie in (-1, " + fmt(kMaxNuM) + "] (got " + fmt(nu) + ")");
}

double MatrixLaw::energy(const Eigen::Vector3d& l) const {
  const double J = l.prod();
  if (!(J > 0) || l.minCoeff() <= 0) return std::numeric_limits<double>::infinity();
  if (G == 0) return 0;  // no matrix (and no 0 * inf where J^(-2 beta) overflows)
  const double lnJ = std::log(J);
  const double vol = beta == 0 ? -lnJ : std::expm1(-2 * beta * lnJ) / (2 * beta);
  return G * (0.5 * (l.squaredNorm() - 3) + vol);
}

Eigen::Vector3d MatrixLaw::gradient(const Eigen::Vector3d& l) const {
  if (G == 0) return Eigen::Vector3d::Zero();
  const double Jb = std::pow(l.prod(), -2 * beta);
  return G * (l - Jb * l.cwiseInverse());
}

Eigen::Matrix3d MatrixLaw::hessian(const Eigen::Vector3d& l) const {
  if (G == 0) return Eigen::Matrix3d::Zero();
  const double Jb = std::pow(l.prod(), -2 * beta);
  const Eigen::Vector3d inv = l.cwiseInverse();
  Eigen::Matrix3d H = 2 * beta * Jb * inv * inv.transpose();
  H.diagonal() += Eigen::Vector3d::Ones() + Jb * inv.cwiseAbs2();
  return G * H;
}

Eigen::Vector3d MatrixLaw::cauchy(const Eigen::Vector3d& l) const {
  if (G == 0) return Eigen::Vector3d::Zero();
  const double J = l.prod();
  return G * (l.cwiseAbs2() / J - std::pow(J, -2 * beta - 1) * Eigen::Vector3d::Ones());
}

double MatrixLaw::volumetric_pressure(const Eigen::Vector3d& l) const {
  if (G == 0) return 0;
  const double J = l.prod();
  return G / J * std::expm1(-2 * beta * std::log(J));
}

}  // namespace fibnet
