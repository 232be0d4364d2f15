// A pin-jointed fibre network (doc/model.md 2): the model's geometry. Its text format is
// io/network_io.hpp.
//
// Nodes carry a reference position X (in units of the RVE side; the RVE is [-1/2, 1/2]^3) and a
// face: 0 for an interior node, 1..6 for a boundary node on the face -x, +x, -y, +y, -z, +z.
// Fibres join two distinct nodes; a fibre's rest length is its reference length |X_b - X_a|
// (the clipped geometry is the stress-free reference, doc/model.md 2).
#pragma once
#include <Eigen/Core>
#include <vector>

namespace fibnet {

struct Fibre {
  int a, b;
};

struct Network {
  std::vector<Eigen::Vector3d> X;  // reference positions
  std::vector<int> face;           // 0 interior, 1..6 boundary face
  std::vector<Fibre> fibres;

  int nodes() const { return static_cast<int>(X.size()); }
  int size() const { return static_cast<int>(fibres.size()); }
  bool boundary(int i) const { return face[i] != 0; }
  double rest_length(int f) const { return (X[fibres[f].b] - X[fibres[f].a]).norm(); }
  double total_length() const;
};

// Length-weighted orientation tensor Omega = sum_f l0_f n_f n_f^T / sum_f l0_f (doc/model.md 2),
// n_f the direction of fibre f at positions x (one per node; the reference positions X by
// default) and l0_f its rest length: the same weights before and after a deformation, so that
// Omega changes only as the fibres turn, not as they stretch.
Eigen::Matrix3d orientation_tensor(const Network& net, const std::vector<Eigen::Vector3d>& x);
inline Eigen::Matrix3d orientation_tensor(const Network& net) { return orientation_tensor(net, net.X); }

// Face code of a point on the RVE surface (0 if it is on none), and the plane it names.
int face_of(const Eigen::Vector3d& x, double tol);
inline int face_axis(int face) { return (face - 1) / 2; }
inline double face_coordinate(int face) { return face % 2 == 0 ? 0.5 : -0.5; }

}  // namespace fibnet
