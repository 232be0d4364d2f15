// The equilibrium state of a solved RVE (fn-solve --state), the start of another solve
// (fn-solve --initial): a warm start from a neighbouring run, or the previous step of a
// quasi-static strain path (doc/model.md 6).
//
//   # fibnet state 1
//   # tool = fn-solve 1.0.0  ... parameters
//   # axis = 1                    the loaded axis
//   # lambda1 = ...  # lambda2 = ...  # lambda3 = ...   the stretches of the RVE's axes
//   # nodes = N
//   # columns = id x y z          deformed position of every node, in RVE-side units
//   <id> <x> <y> <z>              ...N lines, ids 0..N-1 in order
//   # end
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "textio.hpp"

namespace fibnet {

struct State {
  int axis = 0;                    // 0, 1 or 2
  Eigen::Vector3d lambda{1, 1, 1};  // along the RVE's axes
  std::vector<Eigen::Vector3d> x;   // per node
};

void write_state(const std::string& path, const State& s, const Header& header);
State read_state(const std::string& path);
State parse_state(const std::string& name, const std::string& text);  // the same, in memory

}  // namespace fibnet
