// The design of a comparison (fn-stats): the rows of a summary table grouped by one column and
// paired across groups by another (the subject: the same network in every group), both in order of
// first appearance; or grouped into the cells of a grid over two or more numeric columns.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "table.hpp"

namespace fibnet {

struct Design {
  const Table& t;
  int gcol, pcol;
  std::vector<std::string> groups, subjects;
  std::vector<size_t> group, subject;  // of each row (an index each: linear in the rows)
  Design(const Table& table, const std::string& group_by, const std::string& pair_by);
  size_t group_of(size_t r) const { return group[r]; }
  size_t subject_of(size_t r) const { return subject[r]; }
  // The column's values per group.
  std::vector<std::vector<double>> by_group(const std::string& column) const;
  // Paired values: [group][subject]; throws InputError unless each subject is once in each group.
  std::vector<std::vector<double>> paired(const std::string& column) const;
};

// The rows of each cell (the values of the key columns), in numeric order of the keys.
std::map<std::vector<double>, std::vector<size_t>> grid_cells(const Table& t, const std::vector<std::string>& keys);

}  // namespace fibnet
