// The data files of values a report compares with (data/paper.txt, data/calibration.txt: "name value"
// lines) and the simulation groups (data/groups.txt).
#pragma once
#include <map>
#include <string>
#include <vector>

#include "textio.hpp"

namespace fibnet {

// "name value" lines (data/paper.txt, data/calibration.txt): the values a report compares with.
struct Values {
  std::string source;
  std::map<std::string, double> v;
  double get(const std::string& name) const;  // throws InputError if absent
  bool has(const std::string& name) const { return v.count(name) > 0; }
};
Values read_values(const std::string& path);
Values parse_values(const std::string& name, const std::string& text);

// data/groups.txt: "name G_Pa nu_m" per line, the simulation groups.
struct Group {
  std::string name;
  double G, nu;
};
std::vector<Group> read_groups(const std::string& path);

}  // namespace fibnet
