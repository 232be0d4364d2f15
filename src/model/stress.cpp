#include "stress.hpp"

#include <cmath>
#include <limits>
#include <vector>

namespace fibnet {

Eigen::Matrix3d collagen_stress(const Rve& rve, const Eigen::VectorXd& q, double l1) {
  const Network& net = rve.network();
  const auto x = rve.positions(q, l1);
  const auto fs = rve.fibres(q, l1);
  Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
  for (int f = 0; f < net.size(); ++f) {
    const Eigen::Vector3d force = fs[f].force * fs[f].direction;  // dU/dx_b; dU/dx_a = -force
    if (net.periodic) {  // no boundary: the virial sum over every fibre, d f^T = F l n n^T
      s += fs[f].length * fs[f].direction * force.transpose();
      continue;
    }
    if (net.boundary(net.fibres[f].b)) s += x[net.fibres[f].b] * force.transpose();
    if (net.boundary(net.fibres[f].a)) s -= x[net.fibres[f].a] * force.transpose();
  }
  return s / rve.stretches(q, l1).prod();
}

Measures measure(const Rve& rve, const Eigen::VectorXd& q, double l1) {
  Measures m;
  m.lambda = rve.stretches(q, l1);
  m.J = m.lambda.prod();
  const double l2 = m.lambda[rve.free_axis(0)], l3 = m.lambda[rve.free_axis(1)];
  const double lateral = 0.5 * (l2 + l3);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  m.poisson = l1 == 1 ? nan : -(lateral - 1) / (l1 - 1);
  m.poisson_log = l1 == 1 ? nan : -(std::log(l2) + std::log(l3)) / (2 * std::log(l1));
  m.poisson_green = l1 == 1 ? nan : -(l2 * l2 + l3 * l3 - 2) / (2 * (l1 * l1 - 1));
  m.sigma_col = collagen_stress(rve, q, l1);
  m.sigma_nfm = rve.matrix_law().cauchy(m.lambda).asDiagonal();
  m.sigma_tot = m.sigma_col + m.sigma_nfm;
  m.pressure = -m.sigma_nfm.trace() / 3;
  m.pressure_vol = rve.matrix_law().volumetric_pressure(m.lambda);
  m.col_lateral = 0.5 * (m.sigma_col(rve.free_axis(0), rve.free_axis(0)) + m.sigma_col(rve.free_axis(1), rve.free_axis(1)));
  const Network& net = rve.network();
  const auto fs = rve.fibres(q, l1);
  double sum = 0, weighted = 0, affine = 0, L = 0;
  for (int f = 0; f < net.size(); ++f) {
    const double l0 = net.rest_length(f), stretch = fs[f].stretch;
    const double a = affine_stretch(net, m.lambda, f);
    sum += stretch, weighted += l0 * stretch, L += l0, affine += a;
    m.tension += stretch > 1;
    m.compression += stretch < 1;
    m.affine_compression += a < 1;
    m.unstretched += std::abs(stretch - 1) < kUnstretchedBand;
    m.affine_unstretched += std::abs(a - 1) < kUnstretchedBand;
  }
  const double n = static_cast<double>(fs.size());
  m.mean_stretch = sum / n, m.tension /= n, m.compression /= n;
  m.weighted_stretch = weighted / L, m.affine_stretch = affine / n, m.affine_compression /= n;
  m.unstretched /= n, m.affine_unstretched /= n;
  const auto x = rve.positions(q, l1);
  std::vector<Eigen::Vector3d> affine_x(net.X.size());
  // A periodic network's fluctuations w = x - F X are defined up to a common translation (its
  // pinned node is arbitrary): their distance is measured from their mean.
  Eigen::Vector3d mean_w = Eigen::Vector3d::Zero();
  for (int i = 0; i < net.nodes(); ++i) {
    affine_x[i] = m.lambda.asDiagonal() * net.X[i];
    if (net.periodic) mean_w += (x[i] - affine_x[i]) / net.nodes();
  }
  double off = 0;
  int interior = 0;
  for (int i = 0; i < net.nodes(); ++i)
    if (!net.boundary(i)) off += (x[i] - affine_x[i] - mean_w).norm(), ++interior;
  m.non_affinity = interior ? off / interior / (L / n) : 0.0;
  m.omega_reference = orientation_tensor(net);
  m.omega_deformed = orientation_tensor(net, x, m.lambda);
  m.omega_affine = orientation_tensor(net, affine_x, m.lambda);
  return m;
}

}  // namespace fibnet
