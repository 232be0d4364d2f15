#include "verify.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <regex>

#include "markdown.hpp"

namespace fibnet {

namespace {

bool number(const std::string& s, double& x) {
  if (s.empty()) return false;
  char* end = nullptr;
  x = std::strtod(s.c_str(), &end);
  return *end == '\0' && std::isfinite(x);
}

// A path's file name (the two runs write into different folders); any other text as it is.
std::string name_of(const std::string& token) {
  const std::string s = decode_token(token);
  const size_t slash = s.rfind('/');
  return slash == std::string::npos ? s : s.substr(slash + 1);
}

bool measured(const std::string& column) { return column.rfind("time_", 0) == 0; }

// Below this fraction of its column's largest |value| a number is at the solver's resolution
// (tolerance 1e-10 in the natural units): zero up to rounding, whatever its sign.
constexpr double kFloor = 1e-8;

std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells;
  size_t a = line.find('|');
  while (a != std::string::npos) {
    const size_t b = line.find('|', a + 1);
    if (b == std::string::npos) break;
    std::string c = line.substr(a + 1, b - a - 1);
    c.erase(0, c.find_first_not_of(' '));
    c.erase(c.find_last_not_of(' ') + 1);
    cells.push_back(c);
    a = b;
  }
  return cells;
}

}  // namespace

std::vector<std::string> diff_tables(const Tables& a, const Tables& b, double rtol) {
  std::vector<std::string> out;
  const std::string where = b.source + " against " + a.source;
  if (a.blocks.size() != b.blocks.size()) return {where + ": " + std::to_string(b.blocks.size()) + " blocks, " + std::to_string(a.blocks.size()) + " committed"};
  for (size_t k = 0; k < a.blocks.size(); ++k) {
    const Table &ta = a.blocks[k], &tb = b.blocks[k];
    const std::string block = where + (ta.name.empty() ? "" : ", block " + ta.name);
    if (ta.name != tb.name || ta.columns != tb.columns) {
      out.push_back(block + ": other columns (or block name)");
      continue;
    }
    if (ta.rows.size() != tb.rows.size()) {
      out.push_back(block + ": " + std::to_string(tb.rows.size()) + " rows, " + std::to_string(ta.rows.size()) + " committed");
      continue;
    }
    for (size_t c = 0; c < ta.columns.size(); ++c) {
      if (measured(ta.columns[c])) continue;
      double scale = 0, x;
      for (const auto& row : ta.rows)
        if (number(row[c], x)) scale = std::max(scale, std::abs(x));
      for (size_t r = 0; r < ta.rows.size(); ++r) {
        const std::string &va = ta.rows[r][c], &vb = tb.rows[r][c];
        double xa, xb;
        const bool same = number(va, xa) && number(vb, xb) ? std::abs(xa - xb) <= rtol * std::max(std::abs(xa), std::abs(xb)) + kFloor * scale
                                                            : name_of(va) == name_of(vb);
        if (!same) out.push_back(block + ", row " + std::to_string(r + 1) + ", column " + ta.columns[c] + ": " + vb + " against " + va);
      }
    }
  }
  return out;
}

std::vector<std::string> diff_markdown(const std::string& name, const std::string& committed, const std::string& made,
                                       const std::vector<std::string>& exact) {
  auto lines = [](const std::string& s) {
    std::vector<std::string> v;
    size_t a = 0;
    while (a < s.size()) {
      size_t b = s.find('\n', a);
      if (b == std::string::npos) b = s.size();
      v.push_back(s.substr(a, b - a));
      a = b + 1;
    }
    return v;
  };
  const auto la = lines(committed), lb = lines(made);
  if (la.size() != lb.size()) return {name + ": " + std::to_string(lb.size()) + " lines, " + std::to_string(la.size()) + " committed"};
  static const std::regex num(R"([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)");
  // Text that agrees between its numbers, each number within one unit of its last printed digit.
  auto agree = [&](const std::string& a, const std::string& b) {
    if (std::regex_replace(a, num, "#") != std::regex_replace(b, num, "#")) return false;
    for (std::sregex_iterator x(a.begin(), a.end(), num), y(b.begin(), b.end(), num), end; x != end && y != end; ++x, ++y) {
      const std::string s = x->str();
      const size_t dot = s.find('.'), e = s.find_first_of("eE");
      const int decimals = dot == std::string::npos ? 0 : static_cast<int>((e == std::string::npos ? s.size() : e) - dot - 1);
      const double unit = std::pow(10.0, -decimals + (e == std::string::npos ? 0 : std::atoi(s.c_str() + e + 1)));
      if (std::abs(std::strtod(s.c_str(), nullptr) - std::strtod(y->str().c_str(), nullptr)) > unit * (1 + 1e-9)) return false;
    }
    return true;
  };
  std::vector<std::string> out, header;
  for (size_t i = 0; i < la.size(); ++i) {
    const std::string where = name + ":" + std::to_string(i + 1) + ": ";
    const auto ca = split_cells(la[i]), cb = split_cells(lb[i]);
    if (i + 1 < la.size() && la[i + 1].rfind("|---", 0) == 0) header = ca;
    const bool row = !ca.empty() && ca.size() == header.size() && cb.size() == ca.size() && la[i].rfind("|---", 0) != 0;
    if (!row) {
      if (!agree(la[i], lb[i])) out.push_back(where + "'" + lb[i] + "' against '" + la[i] + "'");
      continue;
    }
    // A row of a Markdown table, cell by cell: the `exact` columns as text.
    for (size_t c = 0; c < ca.size(); ++c) {
      const bool text = std::find(exact.begin(), exact.end(), header[c]) != exact.end();
      if (text ? ca[c] != cb[c] : !agree(ca[c], cb[c])) out.push_back(where + "column '" + header[c] + "': " + cb[c] + " against " + ca[c]);
    }
  }
  return out;
}


// ---- masking -------------------------------------------------------------------------------------
std::string masked(const std::string& path) {
  LineReader in(path);
  std::string line, out;
  std::vector<bool> mask;  // the time_* columns of the current block
  bool table = false, expect_header = true;
  int blanks = 0;
  auto provenance = [](const std::string& l) {
    for (const char* p : {"# tool = ", "# build = ", "# param.output = ", "# input_sha256."})
      if (l.rfind(p, 0) == 0) return true;
    return false;
  };
  while (in.raw(line)) {
    if (in.line_number() == 1) table = line.rfind("# fibnet ", 0) == 0 && line.size() > 2 && line.compare(line.size() - 2, 2, " 2") == 0;
    if (line.rfind("# slurm_job = ", 0) == 0) continue;  // present only where Slurm ran the tool
    if (provenance(line) && line.find(" = ") != std::string::npos) { out += line.substr(0, line.find(" = ") + 3) + "*\n"; continue; }
    if (!table) {  // "key value" records: a solution, a case
      out += (line.rfind("time_", 0) == 0 ? line.substr(0, line.find(' ')) + " *" : line) + "\n";
      continue;
    }
    if (line.empty()) {
      if (++blanks == 2) expect_header = true;
      out += "\n";
      continue;
    }
    blanks = 0;
    if (line[0] == '#') { out += line + "\n"; continue; }
    std::vector<std::string> f;
    for (size_t a = 0;;) {
      const size_t b = line.find('\t', a);
      f.push_back(line.substr(a, b == std::string::npos ? std::string::npos : b - a));
      if (b == std::string::npos) break;
      a = b + 1;
    }
    if (expect_header) {
      mask.assign(f.size(), false);
      for (size_t i = 0; i < f.size(); ++i) mask[i] = f[i].rfind("time_", 0) == 0 || f[i].find("_time_") != std::string::npos;
      expect_header = false;
    } else {
      for (size_t i = 0; i < f.size() && i < mask.size(); ++i)
        if (mask[i]) f[i] = "*";
    }
    std::string s;
    for (const auto& x : f) s += (s.empty() ? "" : "\t") + x;
    out += s + "\n";
  }
  return out;
}

}  // namespace fibnet
