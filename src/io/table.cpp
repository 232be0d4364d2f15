#include "table.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "error.hpp"

namespace fibnet {

bool Table::has(const std::string& name) const {
  for (const auto& c : columns)
    if (c == name) return true;
  return false;
}

int Table::column(const std::string& name) const {
  for (size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  throw InputError(source + ": " + (this->name.empty() ? "" : "block '" + this->name + "': ") + "no column '" + name + "'");
}

const std::string& Table::at(size_t row, const std::string& name) const { return rows.at(row)[column(name)]; }

double Table::number(size_t r, const std::string& name) const {
  const std::string& s = at(r, name);
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  if (end != s.c_str() && *end == '\0' && std::isfinite(x)) return x;
  // (the place named only for the refusal: a report reads many thousands of cells)
  const std::string where = source + ":" + std::to_string(row_line.empty() ? 0 : row_line[r]) + ": column '" + name + "' ";
  if (end == s.c_str() || *end != '\0') throw InputError(where + "is not a number: '" + s + "'");
  throw InputError(where + "is not finite: '" + s + "'");
}

std::vector<double> Table::numbers(const std::string& name) const {
  std::vector<double> out;
  for (size_t r = 0; r < rows.size(); ++r) out.push_back(number(r, name));
  return out;
}

const Table& Tables::block(const std::string& name) const {
  for (const auto& b : blocks)
    if (b.name == name) return b;
  throw InputError(source + ": no block '" + name + "'");
}

bool Tables::has(const std::string& name) const {
  for (const auto& b : blocks)
    if (b.name == name) return true;
  return false;
}

namespace {
// Tab-separated fields; an empty field (two tabs, a trailing tab) is an error of the file.
std::vector<std::string> fields(const std::string& line, LineReader& in) {
  std::vector<std::string> out;
  size_t a = 0;
  while (true) {
    const size_t b = line.find('\t', a);
    out.push_back(line.substr(a, b == std::string::npos ? std::string::npos : b - a));
    if (out.back().empty()) in.fail("empty field " + std::to_string(out.size()) + " (fields are separated by one tab)");
    if (out.back().find_first_of(" \v\f") != std::string::npos) in.fail("field " + std::to_string(out.size()) + " holds white space: '" + out.back() + "'");
    if (b == std::string::npos) return out;
    a = b + 1;
  }
}

Tables tables_from(LineReader& in, const std::string& kind) {
  Tables t;
  t.source = in.path();
  std::string line, k, v;
  if (!in.raw(line)) in.fail("empty file (expected '# fibnet " + kind + " 2')");
  if (line != "# fibnet " + kind + " 2") in.fail("not a fibnet " + kind + " file, format 2 (first line '" + line.substr(0, 40) + "')");
  bool ended = false, expect_columns = true;
  int blanks = 0;  // consecutive blank lines: two end a block
  std::string name, title;
  while (in.raw(line)) {
    if (line == "# end") { ended = true; continue; }
    if (ended && !line.empty()) in.fail("content after '# end'");
    if (line.empty()) {
      if (++blanks == 2 && !t.blocks.empty()) expect_columns = true;
      continue;
    }
    blanks = 0;
    if (line[0] == '#') {
      if (line.rfind("# block ", 0) == 0) {
        if (!expect_columns) in.fail("a '# block' line inside a block (blocks are separated by two blank lines)");
        const size_t colon = line.find(':');
        name = line.substr(8, colon == std::string::npos ? std::string::npos : colon - 8);
        title = colon == std::string::npos ? "" : line.substr(std::min(line.size(), colon + 2));
        if (name.empty()) in.fail("a '# block' line without a name");
        if (t.has(name)) in.fail("a second block '" + name + "'");
      } else if (t.blocks.empty() && expect_columns && parse_header_item(line, k, v)) {
        t.header.emplace_back(k, v);
      }
      continue;
    }
    if (expect_columns) {
      Table b;
      b.name = name;
      b.title = title;
      b.source = t.source;
      b.columns = fields(line, in);
      for (size_t i = 0; i < b.columns.size(); ++i)
        for (size_t j = 0; j < i; ++j)
          if (b.columns[i] == b.columns[j]) in.fail("column '" + b.columns[i] + "' named twice");
      t.blocks.push_back(std::move(b));
      expect_columns = false;
      name.clear();
      title.clear();
      continue;
    }
    Table& b = t.blocks.back();
    auto row = fields(line, in);
    if (row.size() != b.columns.size())
      in.fail("row has " + std::to_string(row.size()) + " values, the header row names " + std::to_string(b.columns.size()) + " columns");
    b.rows.push_back(std::move(row));
    b.row_line.push_back(in.line_number());
  }
  if (!ended) in.fail("truncated: missing '# end'");
  if (t.blocks.empty()) in.fail("no header row (the column names)");
  return t;
}

Table one(Tables t) {
  if (t.blocks.size() != 1) throw InputError(t.source + ": holds " + std::to_string(t.blocks.size()) + " blocks, expected one table");
  return std::move(t.blocks.front());
}
}  // namespace

Tables read_tables(const std::string& path, const std::string& kind) {
  LineReader in(path);
  return tables_from(in, kind);
}

Tables parse_tables(const std::string& name, const std::string& text, const std::string& kind) {
  LineReader in(name, text);
  return tables_from(in, kind);
}

Table read_table(const std::string& path, const std::string& kind) { return one(read_tables(path, kind)); }

Table parse_table(const std::string& name, const std::string& text, const std::string& kind) {
  return one(parse_tables(name, text, kind));
}

TableWriter::TableWriter(const std::string& path, const Header& header) : out_(path) {
  Header h = header;
  h.version = 2;
  h.write(out_);
}

void TableWriter::block(const std::string& name, const std::string& title, const std::vector<std::string>& columns) {
  if (!first_) out_.printf("\n\n");
  first_ = false;
  if (!name.empty()) out_.printf("# block %s: %s\n", name.c_str(), title.c_str());
  width_ = columns.size();
  std::string s;
  for (const auto& c : columns) s += (s.empty() ? "" : "\t") + c;
  out_.line(s);
}

void TableWriter::row(const std::vector<std::string>& values) {
  if (values.size() != width_) throw std::logic_error("TableWriter: a row of " + std::to_string(values.size()) + " values in a block of " + std::to_string(width_) + " columns");
  std::string s;
  for (const auto& v : values) s += (s.empty() ? "" : "\t") + v;
  out_.line(s);
}

void TableWriter::comment(const std::string& text) { out_.line("# " + encode_value(text)); }

void TableWriter::gap() { out_.printf("\n"); }

void TableWriter::commit() {
  out_.printf("# end\n");
  out_.commit();
}

void write_table(const std::string& path, const Table& t, const Header& header) {
  Tables one;
  one.blocks = {t};
  write_tables(path, one, header);
}

void write_tables(const std::string& path, const Tables& t, const Header& header) {
  TableWriter w(path, header);
  for (const auto& b : t.blocks) {
    w.block(b.name, b.title, b.columns);
    for (const auto& r : b.rows) w.row(r);
  }
  w.commit();
}

}  // namespace fibnet
