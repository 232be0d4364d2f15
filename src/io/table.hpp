// Tables: the one format of every tabular output (summaries, statistics, grids, per-fibre data,
// the reports' tables; README, "File formats"). Tab-separated values with a header row, so that
// gnuplot (set datafile columnheaders) and fn-report find every column by its name:
//
//   # fibnet <kind> 2
//   # tool = fn-summarize 1.0.0           provenance: the tool and its parameters
//   # block <name>: <title>               (optional) names the block for gnuplot's  index "block <name>"
//   run<TAB>label<TAB>...                 the header row: the column names
//   <value><TAB><value>...                a row per record; a blank line is a scan break for gnuplot
//   <blank><blank>                        two blank lines, then the next block, if any
//   # end
//
// A value is one token: no tab, no white space (run names are %XX-encoded); "-" is a value that
// is undefined, with the reason in a "# undefined: ..." line above it.
#pragma once
#include <string>
#include <vector>

#include "textio.hpp"

namespace fibnet {

struct Table {
  std::string name;   // of the block ("" for a table of one unnamed block)
  std::string title;  // the rest of the "# block" line
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> row_line;  // source line of each row, when read
  std::string source;

  bool has(const std::string& column) const;
  int column(const std::string& name) const;  // throws InputError if absent
  const std::string& at(size_t row, const std::string& column) const;
  double number(size_t row, const std::string& column) const;  // throws unless numeric and finite
  std::vector<double> numbers(const std::string& name) const;  // the whole column, likewise
};

// A file of one or more blocks, with its "# key = value" header.
struct Tables {
  std::string source;
  std::vector<std::pair<std::string, std::string>> header;
  std::vector<Table> blocks;
  const Table& block(const std::string& name) const;  // throws InputError if absent
  bool has(const std::string& name) const;
};

Tables read_tables(const std::string& path, const std::string& kind);
Tables parse_tables(const std::string& name, const std::string& text, const std::string& kind);  // in memory
// A file that must hold exactly one block.
Table read_table(const std::string& path, const std::string& kind = "summary");
Table parse_table(const std::string& name, const std::string& text, const std::string& kind = "summary");

// Writes a table file block by block; it appears under its name only at commit().
class TableWriter {
 public:
  TableWriter(const std::string& path, const Header& header);
  // Starts a block: its "# block" line (unless name is empty) and its header row.
  void block(const std::string& name, const std::string& title, const std::vector<std::string>& columns);
  void row(const std::vector<std::string>& values);  // throws std::logic_error on a wrong width
  void comment(const std::string& text);              // "# text"
  void gap();                                          // a blank line: a scan break for gnuplot
  void commit();

 private:
  AtomicFile out_;
  size_t width_ = 0;
  bool first_ = true;
};

void write_table(const std::string& path, const Table& t, const Header& header);
void write_tables(const std::string& path, const Tables& t, const Header& header);  // every block, in order

}  // namespace fibnet
