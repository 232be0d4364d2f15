#include "design.hpp"

#include <unordered_map>

#include "error.hpp"

namespace fibnet {

Design::Design(const Table& table, const std::string& group_by, const std::string& pair_by)
    : t(table), gcol(table.column(group_by)), pcol(table.column(pair_by)) {
  auto index = [](std::vector<std::string>& names, std::unordered_map<std::string, size_t>& of, const std::string& name) {
    const auto [it, fresh] = of.emplace(name, names.size());
    if (fresh) names.push_back(name);
    return it->second;
  };
  std::unordered_map<std::string, size_t> group_index, subject_index;
  for (const auto& row : t.rows) {
    group.push_back(index(groups, group_index, row[gcol]));
    subject.push_back(index(subjects, subject_index, row[pcol]));
  }
}

std::vector<std::vector<double>> Design::by_group(const std::string& column) const {
  const auto x = t.numbers(column);
  std::vector<std::vector<double>> g(groups.size());
  for (size_t r = 0; r < t.rows.size(); ++r) g[group_of(r)].push_back(x[r]);
  return g;
}

std::vector<std::vector<double>> Design::paired(const std::string& column) const {
  const auto x = t.numbers(column);
  std::vector<std::vector<double>> g(groups.size(), std::vector<double>(subjects.size()));
  std::vector<std::vector<int>> count(groups.size(), std::vector<int>(subjects.size(), 0));
  for (size_t r = 0; r < t.rows.size(); ++r) {
    g[group_of(r)][subject_of(r)] = x[r];
    ++count[group_of(r)][subject_of(r)];
  }
  for (size_t gi = 0; gi < groups.size(); ++gi)
    for (size_t si = 0; si < subjects.size(); ++si)
      if (count[gi][si] != 1)
        throw InputError(t.source + ": subject '" + subjects[si] + "' appears " + std::to_string(count[gi][si]) + " times in group '" + groups[gi] +
                         "'; pairing needs exactly once");
  return g;
}

std::map<std::vector<double>, std::vector<size_t>> grid_cells(const Table& t, const std::vector<std::string>& keys) {
  std::vector<std::vector<double>> key_values;
  for (const auto& k : keys) key_values.push_back(t.numbers(k));
  std::map<std::vector<double>, std::vector<size_t>> cells;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    std::vector<double> key;
    for (const auto& k : key_values) key.push_back(k[r]);
    cells[key].push_back(r);
  }
  return cells;
}

}  // namespace fibnet
