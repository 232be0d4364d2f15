#include "table.hpp"

#include <cmath>
#include <cstdlib>

#include "error.hpp"

namespace fibnet {

int Table::column(const std::string& name) const {
  for (size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  throw InputError(source + ": no column '" + name + "'");
}

std::vector<double> Table::numbers(const std::string& name) const {
  const int c = column(name);
  std::vector<double> out;
  for (size_t r = 0; r < rows.size(); ++r) {
    char* end = nullptr;
    double x = std::strtod(rows[r][c].c_str(), &end);
    const std::string where = source + ":" + std::to_string(row_line.empty() ? 0 : row_line[r]) + ": column '" + name + "' ";
    if (end == rows[r][c].c_str() || *end != '\0') throw InputError(where + "is not a number: '" + rows[r][c] + "'");
    if (!std::isfinite(x)) throw InputError(where + "is not finite: '" + rows[r][c] + "'");
    out.push_back(x);
  }
  return out;
}

void write_table(const std::string& path, const Table& t, const Header& header) {
  AtomicFile out(path);
  header.write(out);
  std::string cols;
  for (const auto& c : t.columns) cols += (cols.empty() ? "" : " ") + c;
  out.printf("# columns = %s\n", cols.c_str());
  for (const auto& row : t.rows) {
    std::string line;
    for (const auto& v : row) line += (line.empty() ? "" : " ") + v;
    out.line(line);
  }
  out.printf("# end\n");
  out.commit();
}

namespace {
Table parse(LineReader& in, const std::string& path, const std::string& kind) {
  Table t;
  t.source = path;
  std::string first;
  if (!in.raw(first)) in.fail("empty file (expected '# fibnet " + kind + " 1')");
  if (first != "# fibnet " + kind + " 1") in.fail("not a fibnet " + kind + " file, format 1");
  std::string line, k, v;
  bool ended = false;
  while (in.raw(line)) {
    if (line == "# end") { ended = true; continue; }
    if (line.empty()) continue;
    if (line[0] == '#') {
      if (parse_header_item(line, k, v) && k == "columns") t.columns = split(v);
      continue;
    }
    if (ended) in.fail("content after '# end'");
    if (t.columns.empty()) in.fail("data before the '# columns = ...' line");
    auto row = split(line);
    if (row.size() != t.columns.size())
      in.fail("row has " + std::to_string(row.size()) + " values, the table has " + std::to_string(t.columns.size()) + " columns");
    t.rows.push_back(std::move(row));
    t.row_line.push_back(in.line_number());
  }
  if (!ended) in.fail("truncated: missing '# end'");
  return t;
}
}  // namespace

Table read_table(const std::string& path, const std::string& kind) {
  LineReader in(path);
  return parse(in, path, kind);
}

Table parse_table(const std::string& name, const std::string& text, const std::string& kind) {
  LineReader in(name, text);
  return parse(in, name, kind);
}

}  // namespace fibnet
