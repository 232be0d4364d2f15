// A pin-jointed fibre network and its text format (README, "File formats: network").
//
// Nodes carry a reference position X (in units of the RVE side; the RVE is [-1/2, 1/2]^3) and a
// face: 0 for an interior node, 1..6 for a boundary node on the face -x, +x, -y, +y, -z, +z.
// Fibres join two distinct nodes; a fibre's rest length is its reference length |X_b - X_a|
// (the clipped geometry is the stress-free reference, doc/model.md 2).
//
//   # fibnet network 1
//   # tool = fn-prestretch 1.0.0
//   # <key> = <value>            ...parameters and metadata
//   # nodes = N
//   # columns = id x y z face
//   0 <x> <y> <z> <face>         ...N lines, id = 0..N-1 in order
//   (two blank lines: gnuplot's "index 1" is the fibre block)
//   # fibres = M
//   # columns = id a b
//   0 <a> <b>                    ...M lines
//   # end
#pragma once
#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "textio.hpp"

namespace fibnet {

struct Fibre {
  int a, b;
};

struct Network {
  std::vector<Eigen::Vector3d> X;  // reference positions
  std::vector<int> face;           // 0 interior, 1..6 boundary face
  std::vector<Fibre> fibres;
  // Source lines of each node and fibre when read from a file (for error messages), else empty.
  std::vector<int> node_line, fibre_line;
  std::string source;
  std::map<std::string, std::string> meta;  // the "# key = value" header items, when read

  int nodes() const { return static_cast<int>(X.size()); }
  int size() const { return static_cast<int>(fibres.size()); }
  bool boundary(int i) const { return face[i] != 0; }
  double rest_length(int f) const { return (X[fibres[f].b] - X[fibres[f].a]).norm(); }
  double total_length() const;
  std::string meta_or(const std::string& key, const std::string& fallback) const {
    auto it = meta.find(key);
    return it == meta.end() ? fallback : it->second;
  }
};

// Reads and checks the format: structure, counts, finite coordinates, face codes, node ids,
// no self-loops, no zero-length or duplicate fibres. Throws InputError("file:line: ...").
Network read_network(const std::string& path);
Network parse_network(const std::string& name, const std::string& text);  // the same, in memory
void write_network(const std::string& path, const Network& net, const Header& header);

// The RVE checks the solver needs (doc/model.md 2 and 6): every node inside the RVE, every boundary
// node on the face its code names, at least one fibre, and every node connected to the boundary
// (a part that is not is a rigid-body mode and makes the Newton matrix singular).
void validate_rve(const Network& net);

// Face code of a point on the RVE surface (0 if it is on none), and the plane it names.
int face_of(const Eigen::Vector3d& x, double tol);
inline int face_axis(int face) { return (face - 1) / 2; }
inline double face_coordinate(int face) { return face % 2 == 0 ? 0.5 : -0.5; }

}  // namespace fibnet
