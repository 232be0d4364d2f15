#include "vtk.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

#include "error.hpp"
#include "format.hpp"

namespace fibnet {

namespace {

// A line of the picture: its two points (deformed, reference; RVE units), whose fibre it is, and
// whether each end is the fibre's own node (else a point of its own: a cut at the cell's face, or
// a node's image moved into the cell).
struct Piece {
  Eigen::Vector3d a, b, A, B;
  bool node_a, node_b;  // the end is the fibre's node itself
  bool cut_a, cut_b;    // the end is a cut at the cell's face (else the node's image)
};

// Fibre f's pieces inside the deformed cell [-L/2, L/2] (L = lambda x period): cut where the
// straight line from a to b's image crosses a face, each piece moved back into the cell by the
// periods n it lies out (by its midpoint). Its first end is node a where n = 0, its last node b
// where n is the fibre's shift.
std::vector<Piece> pieces(const Network& net, const std::vector<Eigen::Vector3d>& x, const Eigen::Vector3d& lambda, int f) {
  const auto [ia, ib] = net.fibres[f];
  const Eigen::Vector3d d = net.vector(f, x, lambda), D = net.reference_vector(f);
  if (!net.periodic || net.shift[f].isZero()) return {{x[ia], x[ia] + d, net.X[ia], net.X[ia] + D, true, true, false, false}};
  const Eigen::Vector3d L = lambda.cwiseProduct(net.period), P = net.period;
  std::vector<double> t = {0, 1};
  for (int k = 0; k < 3; ++k)
    if (d[k] != 0)
      for (int n = -3; n <= 2; ++n) {  // the faces (n + 1/2) L_k of the cell and its neighbours
        const double s = ((n + 0.5) * L[k] - x[ia][k]) / d[k];
        if (s > 0 && s < 1) t.push_back(s);
      }
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end(), [](double u, double v) { return v - u < 1e-12; }), t.end());
  std::vector<Piece> out;
  for (size_t k = 0; k + 1 < t.size(); ++k) {
    const Eigen::Vector3d mid = x[ia] + 0.5 * (t[k] + t[k + 1]) * d;
    Eigen::Vector3d n;
    for (int c = 0; c < 3; ++c) n[c] = std::round(mid[c] / L[c]);
    const bool first = k == 0, last = k + 2 == t.size();
    out.push_back({x[ia] + t[k] * d - n.cwiseProduct(L), x[ia] + t[k + 1] * d - n.cwiseProduct(L), net.X[ia] + t[k] * D - n.cwiseProduct(P),
                   net.X[ia] + t[k + 1] * D - n.cwiseProduct(P), first && n.isZero(), last && n == net.shift[f].cast<double>(), !first, !last});
  }
  return out;
}

// A header line in an XML comment: "--" may not appear there.
std::string comment_safe(std::string s) {
  for (size_t i = s.find("--"); i != std::string::npos; i = s.find("--", i)) s.replace(i, 2, "- -");
  return s;
}

}  // namespace

void write_vtp(const std::string& path, const Network& net, const std::vector<Eigen::Vector3d>& x, const Eigen::Vector3d& lambda,
               double side_um, const std::vector<VtkFibre>& fibres, const Header& header) {
  if (static_cast<int>(x.size()) != net.nodes() || static_cast<int>(fibres.size()) != net.size())
    throw std::logic_error("write_vtp: positions or fibre data of another network");
  // The points: every node, then each cut end of a crossing fibre's pieces.
  std::vector<Eigen::Vector3d> px(x.begin(), x.end()), pX(net.X.begin(), net.X.end());
  std::vector<int> boundary(static_cast<size_t>(net.nodes()));
  for (int i = 0; i < net.nodes(); ++i) boundary[static_cast<size_t>(i)] = net.boundary(i) || (net.periodic && i == 0) ? 1 : 0;
  std::vector<std::array<int, 2>> lines;
  std::vector<int> of;
  for (int f = 0; f < net.size(); ++f)
    for (const Piece& p : pieces(net, x, lambda, f)) {
      auto point = [&](bool node_end, bool cut, int node, const Eigen::Vector3d& at, const Eigen::Vector3d& ref) {
        if (node_end) return node;
        px.push_back(at), pX.push_back(ref), boundary.push_back(cut ? 2 : 3);
        return static_cast<int>(px.size()) - 1;
      };
      const int a = point(p.node_a, p.cut_a, net.fibres[f].a, p.a, p.A), b = point(p.node_b, p.cut_b, net.fibres[f].b, p.b, p.B);
      lines.push_back({a, b});
      of.push_back(f);
    }
  AtomicFile out(path);
  out.printf("<?xml version=\"1.0\"?>\n<!--\n# fibnet vtp 1\n# tool = %s %s\n", header.tool.c_str(), FIBNET_VERSION);
  for (const auto& [k, v] : header.items) out.printf("# %s = %s\n", comment_safe(k).c_str(), comment_safe(v).c_str());
  out.printf("-->\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n<PolyData>\n");
  out.printf("<Piece NumberOfPoints=\"%zu\" NumberOfVerts=\"0\" NumberOfLines=\"%zu\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n", px.size(), lines.size());
  auto vectors = [&](const char* name, const std::vector<Eigen::Vector3d>& v, const std::vector<Eigen::Vector3d>* minus) {
    out.printf("<DataArray type=\"Float64\"%s%s%s NumberOfComponents=\"3\" format=\"ascii\">\n", name ? " Name=\"" : "", name ? name : "", name ? "\"" : "");
    for (size_t i = 0; i < v.size(); ++i) {
      const Eigen::Vector3d w = side_um * (minus ? Eigen::Vector3d(v[i] - (*minus)[i]) : v[i]);
      out.printf("%s %s %s\n", fmt(w[0]).c_str(), fmt(w[1]).c_str(), fmt(w[2]).c_str());
    }
    out.printf("</DataArray>\n");
  };
  auto scalars = [&](const char* type, const char* name, size_t n, const std::function<std::string(size_t)>& at) {
    out.printf("<DataArray type=\"%s\" Name=\"%s\" format=\"ascii\">\n", type, name);
    for (size_t i = 0; i < n; ++i) out.printf("%s\n", at(i).c_str());
    out.printf("</DataArray>\n");
  };
  out.printf("<PointData Scalars=\"boundary\" Vectors=\"displacement\">\n");
  vectors("reference", pX, nullptr);
  vectors("displacement", px, &pX);
  scalars("Int32", "boundary", boundary.size(), [&](size_t i) { return std::to_string(boundary[i]); });
  out.printf("</PointData>\n<CellData Scalars=\"stretch\">\n");
  scalars("Int32", "fibre", of.size(), [&](size_t i) { return std::to_string(of[i]); });
  scalars("Float64", "stretch", of.size(), [&](size_t i) { return fmt(fibres[static_cast<size_t>(of[i])].stretch); });
  scalars("Float64", "force_N", of.size(), [&](size_t i) { return fmt(fibres[static_cast<size_t>(of[i])].force_N); });
  scalars("Float64", "rest_length_um", of.size(), [&](size_t i) { return fmt(side_um * net.rest_length(of[i])); });
  scalars("Int32", "compressed", of.size(), [&](size_t i) { return std::string(fibres[static_cast<size_t>(of[i])].stretch < 1 ? "1" : "0"); });
  out.printf("</CellData>\n<Points>\n");
  vectors(nullptr, px, nullptr);
  out.printf("</Points>\n<Lines>\n");
  scalars("Int32", "connectivity", lines.size(), [&](size_t i) { return std::to_string(lines[i][0]) + " " + std::to_string(lines[i][1]); });
  scalars("Int32", "offsets", lines.size(), [&](size_t i) { return std::to_string(2 * (i + 1)); });
  out.printf("</Lines>\n</Piece>\n</PolyData>\n</VTKFile>\n");
  out.commit();
}

}  // namespace fibnet
