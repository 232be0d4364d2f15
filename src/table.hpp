// The summary table: a row per run, a column per solution field (README, "File formats").
//
//   # fibnet summary 1
//   # tool = fn-summarize 1.0.0
//   # columns = run <key> <key> ...
//   <run> <value> <value> ...      ...one row per solution file
//   # end
// gnuplot reads it directly (columns by number; the "# columns" line names them in order).
#pragma once
#include <string>
#include <vector>

#include "textio.hpp"

namespace fibnet {

struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> row_line;  // source line of each row, when read
  std::string source;

  int column(const std::string& name) const;  // throws InputError if absent
  std::vector<double> numbers(const std::string& name) const;  // throws unless numeric and finite
};

void write_table(const std::string& path, const Table& t, const Header& header);
Table read_table(const std::string& path, const std::string& kind = "summary");
Table parse_table(const std::string& name, const std::string& text, const std::string& kind = "summary");  // in memory

}  // namespace fibnet
