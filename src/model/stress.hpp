// What a solved RVE reports (doc/model.md 6), in natural units (stress E_f A / s^2).
//
// Network stress, Eq. 2: sigma^col_ij = (1/V) sum over boundary nodes of x_i f_j, with f = dU/dx
// the force the boundary applies to the node (a periodic network, which has no boundary: the
// virial sum over every fibre, below, to which Eq. 2 is equal at equilibrium). The paper calls these "volume-averaged Cauchy
// stresses" with "V the RVE volume" and does not say which volume; both readings are reported
// (doc/model.md 6): V = J V0, the current volume (Cauchy stress, sigma), and V = V0 = 1, the
// reference volume (the same force sums per reference volume, J sigma, the Kirchhoff stress). At
// equilibrium sigma^col equals (1/V) sum_f F_f l_f n_f n_f^T, so it is symmetric; at lambda = 1 it
// is zero. Matrix stress, Eq. 3 (Cauchy), and the parallel sum, Eq. 4: sigma^tot = sigma^col +
// sigma^nfm; per reference volume each is multiplied by the same J, so the matrix's share of
// sigma^tot is the same in both readings.
// The matrix's pressure, as its mean stress p = -tr(sigma^nfm) / 3 and as the part of Eq. 3 that
// resists the volume change, p_vol = (G / J)(J^(-2 beta) - 1) (matrix_law.hpp): p > 0 where the
// matrix is pressurised (Fig. 8).
// Poisson's ratio: the mean lateral strain over the axial strain, -(e(l2) + e(l3)) / (2 e(l1)),
// in three strain measures: engineering e = l - 1 [choice, the study's], logarithmic e = ln l,
// Green e = (l^2 - 1) / 2, with l1 the loaded axis' stretch and l2, l3 the free axes'.
// Kinematics against the affine motion x = F X, F = diag(lambda) (doc/model.md 6): each fibre's
// affine stretch |F D_f| / |D_f|, D_f = X_b - X_a, as the network would stretch if every node
// followed the RVE's own stretches; the non-affinity, the mean over interior nodes of
// |x_i - F X_i| in units of the mean rest length (boundary nodes are affine by the boundary
// condition, so they would only dilute it; a periodic network's every node, from the mean of
// x - F X, which is the network's free translation); the fibre stretch weighted by rest length,
// sum l0 lambda_f / sum l0, beside the unweighted mean (short boundary stubs count as much as
// long fibres in the latter); and the orientation tensor (network.hpp, weighted by rest length)
// before the load, after it, and under the affine motion at the same stretches: how far the
// fibres turn towards the load, and how much of that turn the RVE's stretches alone would give.
#pragma once
#include <Eigen/Core>

#include "rve.hpp"

namespace fibnet {

// Fig. 4 colours a fibre grey when it is "unstretched relative to the undeformed case
// (lambda_f = 1)": a stretch no fibre has exactly, and the paper gives no interval. This
// project's: within 1 % of rest, |lambda_f - 1| < 0.01 (doc/results.md, the compressed-fibres row).
constexpr double kUnstretchedBand = 0.01;

struct Measures {
  Eigen::Vector3d lambda;              // in the RVE's axes
  double J = 1;
  double poisson = 0, poisson_log = 0, poisson_green = 0;  // engineering, logarithmic, Green strain
  Eigen::Matrix3d sigma_col, sigma_nfm, sigma_tot;  // per current volume (Cauchy); per V0: J times these
  double pressure = 0;                 // of the matrix, -tr(sigma^nfm) / 3
  double pressure_vol = 0;             // of the matrix, its volumetric part (G / J)(J^(-2 beta) - 1)
  double col_lateral = 0;              // the network's mean lateral stress, (sigma^col_22 + sigma^col_33) / 2
  double mean_stretch = 1;             // mean over fibres of lambda_f
  double weighted_stretch = 1;         // sum l0 lambda_f / sum l0
  double tension = 0, compression = 0; // fractions of fibres with lambda_f > 1, < 1
  double unstretched = 0;              // fraction with |lambda_f - 1| < kUnstretchedBand: Fig. 4's grey
  double affine_unstretched = 0;       // the same of the affine stretches
  double affine_stretch = 1;           // mean over fibres of the affine stretch |F D| / |D|
  double affine_compression = 0;       // fraction of fibres whose affine stretch is < 1
  double non_affinity = 0;             // mean |x - F X| over interior nodes / mean l0
  Eigen::Matrix3d omega_reference, omega_deformed, omega_affine;  // orientation: before, after, affine
};

Eigen::Matrix3d collagen_stress(const Rve& rve, const Eigen::VectorXd& q, double l1);
// Fibre f's stretch under the affine motion at the RVE's stretches lambda, |F D_f| / |D_f|.
inline double affine_stretch(const Network& net, const Eigen::Vector3d& lambda, int f) {
  return (lambda.asDiagonal() * net.reference_vector(f)).norm() / net.rest_length(f);
}
Measures measure(const Rve& rve, const Eigen::VectorXd& q, double l1);

}  // namespace fibnet
