// A network and its solution as VTK XML PolyData (.vtp), for ParaView and VTK's own readers
// (doc/tools.md, "The network in ParaView"): the nodes as points at their deformed positions,
// the fibres as lines, in physical units (um).
//   point data  reference (the reference positions, um), displacement (deformed - reference, um),
//               boundary (1 on a face of the RVE, 0 inside; a periodic network's pinned node 0: 1;
//               2 a point where a crossing fibre was cut at the cell's face, 3 a node's image
//               moved into the cell by a period)
//   cell data   fibre (its id in the network file), stretch (l / l0), force_N, rest_length_um,
//               compressed (1 where the stretch is below 1)
// A periodic network's fibre that crosses its cell (a nonzero shift) is cut where it leaves the
// deformed cell and drawn as its pieces inside it, each a line of its own with the fibre's data:
// the picture is of the cell, as a periodic RVE is seen, with no line across it. The header (a
// comment before the VTKFile element) records the tool and its parameters.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "network.hpp"
#include "textio.hpp"

namespace fibnet {

struct VtkFibre {
  double stretch, force_N;
};

// x: every node's deformed position (RVE units); lambda: the cell's stretches (its deformed
// sides are lambda_k times the period); side_um: the RVE's side; fibres: per fibre.
void write_vtp(const std::string& path, const Network& net, const std::vector<Eigen::Vector3d>& x, const Eigen::Vector3d& lambda,
               double side_um, const std::vector<VtkFibre>& fibres, const Header& header);

}  // namespace fibnet
