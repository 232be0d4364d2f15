// A pin-jointed fibre network (doc/model.md 2): the model's geometry. Its text format is
// io/network_io.hpp.
//
// Nodes carry a reference position X (in units of the RVE side; the RVE is [-1/2, 1/2]^3) and a
// face: 0 for an interior node, 1..6 for a boundary node on the face -x, +x, -y, +y, -z, +z.
// Fibres join two distinct nodes; a fibre's rest length is its reference length |X_b - X_a|
// (the clipped geometry is the stress-free reference, doc/model.md 2).
// A periodic network (doc/model.md 2, "The periodic RVE") fills a box of sides `period`
// centred on the origin and repeats with it: every node is interior (face 0), and a fibre that
// leaves the box through one face re-enters through the opposite one. Such a fibre joins a to
// the image of b in the neighbouring box, b + diag(period) S, S its integer shift: its
// reference vector is D = X_b - X_a + diag(period) S, and under a homogeneous stretch F with
// periodic fluctuations, d = x_b - x_a + F diag(period) S.
#pragma once
#include <Eigen/Core>
#include <vector>

namespace fibnet {

// Points in space: seed points (geometry/seeds.hpp draws them; io/points.hpp is their format) and
// a network's positions.
using Points = std::vector<Eigen::Vector3d>;

struct Fibre {
  int a, b;
};
using Shift = Eigen::Vector3i;  // a fibre's period shift, in periods (zero for a non-periodic network)

struct Network {
  Points X;                        // reference positions
  std::vector<int> face;           // 0 interior, 1..6 boundary face
  std::vector<Fibre> fibres;
  // A periodic network's box and, per fibre, its shift (which stays empty when not periodic).
  bool periodic = false;
  Eigen::Vector3d period = Eigen::Vector3d::Ones();
  std::vector<Shift> shift;

  int nodes() const { return static_cast<int>(X.size()); }
  int size() const { return static_cast<int>(fibres.size()); }
  bool boundary(int i) const { return face[i] != 0; }
  // Fibre f's vector from a to b at node positions x under the stretches lambda of the box
  // (the reference: x = X, lambda = 1).
  Eigen::Vector3d vector(int f, const std::vector<Eigen::Vector3d>& x, const Eigen::Vector3d& lambda) const {
    Eigen::Vector3d d = x[fibres[f].b] - x[fibres[f].a];
    if (periodic) d += lambda.cwiseProduct(period).cwiseProduct(shift[f].cast<double>());
    return d;
  }
  Eigen::Vector3d reference_vector(int f) const { return vector(f, X, Eigen::Vector3d::Ones()); }
  double rest_length(int f) const { return reference_vector(f).norm(); }
  double total_length() const;
  // The mean number of fibres at an interior node (a fibre to a node's own image counted at both
  // ends): the network's connectivity (4 for a Voronoi network's generic vertex, about 15.5 for a
  // Delaunay network's); 0 if no node is interior.
  double mean_interior_degree() const;
};

// Length-weighted orientation tensor Omega = sum_f l0_f n_f n_f^T / sum_f l0_f (doc/model.md 2),
// n_f the direction of fibre f at positions x (one per node; the reference positions X by
// default) and the box's stretches lambda (which carry a periodic network's crossing fibres),
// and l0_f its rest length: the same weights before and after a deformation, so that Omega
// changes only as the fibres turn, not as they stretch.
Eigen::Matrix3d orientation_tensor(const Network& net, const std::vector<Eigen::Vector3d>& x, const Eigen::Vector3d& lambda);
inline Eigen::Matrix3d orientation_tensor(const Network& net) { return orientation_tensor(net, net.X, Eigen::Vector3d::Ones()); }

// Face code of a point on the RVE surface (0 if it is on none), and the plane it names.
int face_of(const Eigen::Vector3d& x, double tol);
inline int face_axis(int face) { return (face - 1) / 2; }
inline double face_coordinate(int face) { return face % 2 == 0 ? 0.5 : -0.5; }

}  // namespace fibnet
