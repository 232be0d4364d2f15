// The study's data files (data/): the values a report compares with (data/paper.txt,
// data/calibration.txt: "name = value", config.hpp), the simulation groups (data/groups.txt), and
// the definitions the Makefile reads from all of them (fn-report make-data).
#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "textio.hpp"

namespace fibnet {

// "name = value" numbers (data/paper.txt, data/calibration.txt; config.hpp): the values a report compares with.
struct Values {
  std::string source;
  std::map<std::string, double> v;
  double get(const std::string& name) const;  // throws InputError if absent
  bool has(const std::string& name) const { return v.count(name) > 0; }
};
Values read_values(const std::string& path);
Values parse_values(const std::string& name, const std::string& text);

// data/groups.txt: "name G_Pa nu_m" per line, the simulation groups, in increasing G from the
// one without a matrix (G = 0), with one nu_m: a file in another order is refused (file:line).
struct Group {
  std::string name;
  double G, nu;
};
std::vector<Group> read_groups(const std::string& path);

// A data table (data/seeds.txt, groups.txt, readings.txt): whitespace columns named by its header
// line "# columns = NAME ...", a row a line, each with as many tokens as there are names (a row
// of another length refused: file:line). Nullopt for a file without that line ("name = value":
// config.hpp). What a script reads of them, it reads through this (fn-report fields).
struct DataTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
};
std::optional<DataTable> read_data_table(const std::string& path);

// The data files as make definitions (":=" lines), each value as the file writes it (the runs'
// names are made of them): data.<name> of the calibration, data.seeds, the groups (data.groups,
// group_G.<name>, group_nu.<name>, label.<G>.<nu_m> its name), data.sweep_<name>, paper.<name>,
// and the readings (data.readings, reading.<name> := E_f B radius side G_LoAg G_HiAg). Every value
// is checked as a number where it is one; an error names its file and line.
struct DataFiles {
  std::string calibration, seeds, groups, sweep, paper, readings;
};
std::string make_definitions(const DataFiles& files);

}  // namespace fibnet
