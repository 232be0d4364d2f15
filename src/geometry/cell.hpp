// The same RVE, described otherwise (make minima BC=periodic): the network is the same body, so
// every equilibrium of one is an equilibrium of the other, but a solve sees another problem --
// other positions and other fibres crossing the cell's faces (a translation), another node pinned
// and another order of the unknowns (a renumbering), other rounding -- and may reach another of a
// network's minima where these are not unique (NoAg, doc/studies.md).
//
// Translation of a periodic cell (doc/model.md 2): the cell's origin moved by t (in periods). Each
// node moves to X + diag(P) t, wrapped back into the box by an integer k per axis,
// X' = X + diag(P)(t - k); a fibre's shift becomes S' = S + k_b - k_a, so that its reference vector
// X'_b - X'_a + diag(P) S' is unchanged. A clipped RVE has faces, which a translation would move:
// only a periodic cell translates.
//
// Renumbering: the nodes and fibres in a random order, and each fibre's ends swapped with
// probability 1/2 (its shift negated): the same network, any boundary.
#pragma once
#include <Eigen/Core>

#include "network.hpp"

namespace fibnet {

// Throws InputError if the network is not periodic or t is not finite.
Network translate_cell(const Network& net, const Eigen::Vector3d& t);
// The translation drawn uniformly from [0, 1)^3 periods by gsl_rng_mt19937 seeded with seed.
Eigen::Vector3d random_translation(unsigned long seed);

// The permutation and the ends' swaps drawn by gsl_rng_mt19937 seeded with seed (gsl_ran_shuffle).
Network renumber(const Network& net, unsigned long seed);

}  // namespace fibnet
