// The paper's tables (make all): per group from fn-stats' block 'describe', the tests, the sweep,
// and the key numbers make test compares.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "markdown.hpp"
#include "table.hpp"

namespace fibnet {

// The per-group statistic FIELD (mean, sd, ci95_half ...) of VARIABLE in GROUP: fn-stats'
// block 'describe'.
double group_stat(const Tables& stats, const std::string& variable, const std::string& group, const std::string& field);
std::vector<std::string> stat_groups(const Tables& stats);  // in the order of the file

// Per group, mean ± 95% CI half-width of each column (fn-stats' block 'describe').
struct Described {
  std::string variable, header;
};
std::string describe_markdown(const Tables& stats, const std::vector<Described>& columns);
std::string groups_markdown(const Tables& stats);    // the paper's variables
std::string pressure_markdown(const Tables& stats);  // Fig. 8's mechanism: the matrix's mean and lateral stresses
// The network against the affine motion, and its orientation before and after the load (model.md 6)
std::string kinematics_markdown(const Tables& stats);
std::string tests_markdown(const Tables& stats);
std::string sweep_markdown(const Table& grid);

// The numbers a reproduction is judged by, one "key value" per line: per-group means, per-cell
// sweep means and Pearson's r (make test compares them with tests/reference/reduced.txt).
std::string key_numbers(const Tables& group_stats, const Table& sweep_grid, const Tables& sweep_stats);

}  // namespace fibnet
