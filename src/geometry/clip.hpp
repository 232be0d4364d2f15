// From the raw Voronoi network of the parent box to the RVE network (doc/model.md 2).
//
//  1. Prestretch: x' = diag(p, 1, 1) x aligns the isotropic network along the 1-axis.
//  2. Clip to the RVE [-1/2, 1/2]^3 (Liang-Barsky): an edge crossing the surface is cut at the
//     face and the cut point becomes a boundary node; edges wholly outside are dropped.
//  3. Merge nodes closer than a tolerance; drop the zero-length and duplicate fibres this makes.
//  4. Keep the largest connected component (Boost.Graph).
//  5. Prune dangling parts: delete, repeatedly, interior nodes of degree <= 1 and, more
//     generally [choice, README], every part that reaches the boundary through one node only.
//     Such parts, like floating clusters, are zero-stiffness modes that make the Newton matrix
//     singular; they carry no load.
// The clipped geometry is the new stress-free reference.
#pragma once
#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "network.hpp"

namespace fibnet {

struct ClipReport {
  double stretch = 1;
  int raw_nodes = 0, raw_fibres = 0;
  int clipped_fibres = 0;        // fibres with a part inside the RVE
  int merged_nodes = 0;          // nodes removed by merging near-duplicates
  int zero_length_fibres = 0;    // fibres dropped because merging collapsed them
  int duplicate_fibres = 0;      // fibres dropped as duplicates of another
  int component_nodes = 0, component_fibres = 0;  // removed outside the largest component
  int pruned_nodes = 0, pruned_fibres = 0;        // removed as dangling parts
  int nodes = 0, fibres = 0, boundary_nodes = 0;  // what is left

  // Every count by the name it has in a network file's header, in order.
  std::vector<std::pair<std::string, int>> counts() const {
    return {{"raw_nodes", raw_nodes}, {"raw_fibres", raw_fibres}, {"clipped_fibres", clipped_fibres},
            {"merged_nodes", merged_nodes}, {"dropped_zero_length_fibres", zero_length_fibres},
            {"dropped_duplicate_fibres", duplicate_fibres}, {"removed_component_nodes", component_nodes},
            {"removed_component_fibres", component_fibres}, {"pruned_nodes", pruned_nodes},
            {"pruned_fibres", pruned_fibres}, {"fibre_count", fibres}, {"node_count", nodes},
            {"boundary_node_count", boundary_nodes}};
  }
};

// Throws InputError if p < 1 or nothing of the network is left inside the RVE.
Network prestretch_and_clip(const Network& raw, double p, double merge_tol, ClipReport* report);

// The periodic equivalent (doc/model.md 2, "The periodic RVE"): a periodic network of box
// (1/p, 1, 1) stretched by diag(p, 1, 1) is the periodic unit RVE, with nothing to clip or prune
// (a periodic Voronoi network has no ends). Throws InputError if the network is not periodic or
// its box is not (1/p, 1, 1) to 1e-9.
Network prestretch_periodic(const Network& raw, double p, ClipReport* report);

// The prestretch p in [1, p_max] whose clipped network has Omega_11 = target, by bisection.
// Omega_11(p) jumps as fibres enter and leave the RVE, so the answer is the p where the sign
// of Omega_11(p) - target changes, to tolerance p_tol.
double stretch_for_alignment(const Network& raw, double target, double merge_tol,
                             double p_max = 8.0, double p_tol = 1e-10);

}  // namespace fibnet
