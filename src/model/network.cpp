#include "network.hpp"

#include <cmath>

namespace fibnet {

double Network::total_length() const {
  double L = 0;
  for (int f = 0; f < size(); ++f) L += rest_length(f);
  return L;
}

int face_of(const Eigen::Vector3d& x, double tol) {
  for (int k = 0; k < 3; ++k) {
    if (std::abs(x[k] + 0.5) <= tol) return 2 * k + 1;
    if (std::abs(x[k] - 0.5) <= tol) return 2 * k + 2;
  }
  return 0;
}

}  // namespace fibnet
