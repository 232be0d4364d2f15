// The seed points' text format (geometry/seeds.hpp draws them; io stands beside geometry, below
// the tools that join the two):
//
//   # fibnet points 1
//   # tool = fn-generate 1.0.0  ... parameters
//   # points = N
//   # columns = x y z
//   <x> <y> <z>                  ...N lines
//   # end
#pragma once
#include <string>

#include "network.hpp"  // Points
#include "textio.hpp"

namespace fibnet {

void write_points(const std::string& path, const Points& p, const Header& header);
Points read_points(const std::string& path);
Points parse_points(const std::string& name, const std::string& text);  // the same, in memory

}  // namespace fibnet
