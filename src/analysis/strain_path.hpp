// make strain-path: the experiment's four steps, solved quasi-statically (each from the previous
// step's equilibrium), and what the steps say about the response's linearity.
//
// Between consecutive steps a -> b of a network (and from the stress-free reference, lambda_1 = 1,
// sigma = 0, lambda_2 = lambda_3 = 1, to the first step), the secant of the path:
//   tangent stiffness  E_t = (sigma_11(b) - sigma_11(a)) / (lambda_1(b) - lambda_1(a))   [Pa]
//   incremental Poisson's ratio  nu_inc = -(l_lat(b) - l_lat(a)) / (lambda_1(b) - lambda_1(a)),
//   l_lat = (lambda_2 + lambda_3) / 2,
// of sigma^tot, sigma^col and sigma^nfm. A linear response has E_t and nu_inc the same in every
// interval; the report gives each interval's and the ratio of the last to the first.
#pragma once
#include <map>
#include <string>

#include "table.hpp"

namespace fibnet {

// path = fn-summarize of the path's solutions (any order): a row per network, group and interval.
Table path_increments(const Table& path);
// grid = fn-stats --grid G_Pa,lambda1 of the path: a row per group and step (Markdown).
std::string path_markdown(const Table& grid, const std::map<double, std::string>& group_names);
// grid = fn-stats --grid G_Pa,lambda_to of path_increments: a row per group and interval, then a
// line per group with the last interval's stiffness over the first's (Markdown).
std::string increments_markdown(const Table& grid, const std::map<double, std::string>& group_names);
// Each network's state at the end of the strain path against its one-step solve.
Table path_vs_one_step(const Table& path, const Table& one_step, double lambda1);

}  // namespace fibnet
