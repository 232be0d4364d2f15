#include "network.hpp"

#include <cmath>

namespace fibnet {

double Network::total_length() const {
  double L = 0;
  for (int f = 0; f < size(); ++f) L += rest_length(f);
  return L;
}

Eigen::Matrix3d orientation_tensor(const Network& net, const std::vector<Eigen::Vector3d>& x, const Eigen::Vector3d& lambda) {
  Eigen::Matrix3d omega = Eigen::Matrix3d::Zero();
  double L = 0;
  for (int f = 0; f < net.size(); ++f) {
    const Eigen::Vector3d d = net.vector(f, x, lambda);
    const double l = d.norm(), l0 = net.rest_length(f);
    omega += d * d.transpose() / l * (l0 / l);  // l0 n n^T (at the reference l0 / l is exactly 1)
    L += l0;
  }
  return omega / L;
}

int face_of(const Eigen::Vector3d& x, double tol) {
  for (int k = 0; k < 3; ++k) {
    if (std::abs(x[k] + 0.5) <= tol) return 2 * k + 1;
    if (std::abs(x[k] - 0.5) <= tol) return 2 * k + 2;
  }
  return 0;
}

double Network::mean_interior_degree() const {
  long ends = 0, interior = 0;
  for (const Fibre& f : fibres) ends += !boundary(f.a) + !boundary(f.b);
  for (int i = 0; i < nodes(); ++i) interior += !boundary(i);
  return interior ? static_cast<double>(ends) / interior : 0.0;
}

}  // namespace fibnet
