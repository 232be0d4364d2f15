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

// A data table (data/seeds.txt, groups.txt, readings.txt): whitespace columns named by its header
// line "# columns = NAME ...", a row a line, each with as many tokens as there are names (a row
// of another length refused: file:line). Every reader reads it by those names, the tools here and
// a script through fn-report fields; the order of the columns is the file's to choose.
struct DataTable {
  std::string source;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;  // each row's line in the file, for its errors
  size_t column(const std::string& name) const;  // InputError naming the file and its columns if absent
  const std::string& at(size_t row, const std::string& name) const { return rows[row][column(name)]; }
  double number(size_t row, const std::string& name) const;  // "file:line: NAME: 'x' is not a number"
  [[noreturn]] void fail(size_t row, const std::string& what) const;  // "file:line: what"
};
// Nullopt for a file without a "# columns =" line ("name = value": config.hpp).
std::optional<DataTable> read_data_table(const std::string& path);
// A table that must name each of `needed` (more columns may follow, in any order), at least one
// row; the first of `needed` names a row: a value of it given twice is refused (file:line).
DataTable read_data_table(const std::string& path, const std::vector<std::string>& needed);

// data/readings.txt's columns (a reading of the paper's values, make sensitivity): its name first.
inline std::vector<std::string> reading_columns() { return {"name", "E_f_Pa", "B", "fibre_radius_nm", "side_um", "G_LoAg_Pa", "G_HiAg_Pa"}; }

// data/groups.txt (columns label G_Pa nu_m): the simulation groups, in increasing G from the one
// without a matrix (G = 0), with one nu_m: a file in another order is refused (file:line).
struct Group {
  std::string name;
  double G, nu;
};
std::vector<Group> read_groups(const std::string& path);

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
