#include "markdown.hpp"

#include <algorithm>
#include <cmath>
#include <regex>

#include "error.hpp"
#include "parameters.hpp"

namespace fibnet {

namespace {
// A cell is one cell: a '|' in its text is escaped and a line end is a space (a reason that
// came from a file cannot add a column or a row).
std::string cell(const std::string& c) {
  std::string s;
  for (char ch : c) s += ch == '|' ? std::string("\\|") : ch == '\n' || ch == '\r' ? std::string(" ") : std::string(1, ch);
  // A mean that rounds to zero from below is zero, not "-0.0": the sign of a rounding error.
  static const std::regex negative_zero(R"((^|[^\w.])-(0(\.0+)?)(?![\d.eE]))");
  return std::regex_replace(s, negative_zero, "$1$2");
}
}  // namespace

std::string Markdown::str() const {
  auto line = [](const std::vector<std::string>& cells) {
    std::string s = "|";
    for (const auto& c : cells) s += " " + cell(c) + " |";
    return s + "\n";
  };
  std::string s = line(header) + "|";
  for (size_t i = 0; i < header.size(); ++i) s += "---|";
  s += "\n";
  for (const auto& r : rows) s += line(r);
  return s;
}

std::string parameters_markdown() {
  Markdown md;
  md.header = {"option", "unit", "default", "range", "what", "source"};
  for (const auto& p : parameters())
    md.rows.push_back({std::string("`--") + p.name + "`", p.unit, shortest(p.value), p.range.text() + (p.range.why.empty() ? "" : ": " + p.range.why), p.doc, p.source});
  return md.str();
}

std::string pm(double m, double h, const char* f) { return strf(f, m) + " ± " + strf(f, h); }

std::string table_markdown(const Tables& t) {
  std::string s;
  for (const auto& b : t.blocks) {
    if (!s.empty()) s += "\n";
    if (!b.title.empty()) s += "*" + b.title + "*\n\n";
    Markdown md;
    md.header = b.columns;
    md.rows = b.rows;
    s += md.str();
  }
  return s;
}

}  // namespace fibnet
