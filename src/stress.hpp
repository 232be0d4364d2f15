// What a solved RVE reports (doc/model.md 6), in natural units (stress E_f A / s^2).
//
// Network stress, Eq. 2: sigma^col_ij = (1/V) sum over boundary nodes of x_i f_j, with f = dU/dx
// the force the boundary applies to the node and V = J V0 (V0 = 1). At equilibrium it equals
// (1/V) sum_f F_f l_f n_f n_f^T, so it is symmetric; at lambda = 1 it is zero.
// Matrix stress, Eq. 3, and the parallel sum, Eq. 4: sigma^tot = sigma^col + sigma^nfm.
// Poisson's ratio [choice, engineering strains]: nu = -((l2 + l3)/2 - 1) / (l1 - 1), with l1 the
// loaded axis' stretch and l2, l3 the free axes'.
#pragma once
#include <Eigen/Core>

#include "rve.hpp"

namespace fibnet {

struct Measures {
  Eigen::Vector3d lambda;              // in the RVE's axes
  double J = 1, poisson = 0;
  Eigen::Matrix3d sigma_col, sigma_nfm, sigma_tot;
  double mean_stretch = 1;            // mean over fibres of lambda_f
  double tension = 0, compression = 0;  // fractions of fibres with lambda_f > 1, < 1
};

Eigen::Matrix3d collagen_stress(const Rve& rve, const Eigen::VectorXd& q, double l1);
Measures measure(const Rve& rve, const Eigen::VectorXd& q, double l1);

}  // namespace fibnet
