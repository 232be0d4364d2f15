#include "values.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "config.hpp"
#include "error.hpp"

namespace fibnet {

double Values::get(const std::string& name) const {
  auto it = v.find(name);
  if (it == v.end()) throw InputError(source + ": no value '" + name + "'");
  return it->second;
}


namespace {
Values values_of(const Config& c) {
  Values out;
  out.source = c.source;
  for (const auto& e : c.entries) out.v[e.name] = c.number(e);
  return out;
}
}  // namespace

Values read_values(const std::string& path) { return values_of(read_config(path)); }
Values parse_values(const std::string& name, const std::string& text) { return values_of(parse_config(name, text)); }

std::vector<Group> read_groups(const std::string& path) {
  LineReader in(path);
  std::vector<Group> out;
  std::vector<std::string> t;
  while (in.next(t)) {
    if (t.size() < 3) in.fail("expected 'name G_Pa nu_m ...'");
    const Group g{t[0], in.to_double(t[1], "G_Pa"), in.to_double(t[2], "nu_m")};
    // The pipeline takes the first group as the one without a matrix, the last as the stiffest,
    // and one nu_m for all (the paper's 0.1): a file that says otherwise is refused, not misread.
    if (out.empty() && g.G != 0) in.fail("the first group must be the one without a matrix (G_Pa 0), got " + t[1]);
    if (!out.empty() && !(g.G > out.back().G)) in.fail("the groups must be in increasing G_Pa, got " + t[1] + " after " + shortest(out.back().G));
    if (!out.empty() && g.nu != out.back().nu) in.fail("every group has the same nu_m (" + shortest(out.back().nu) + "), got " + t[2]);
    for (const auto& o : out)
      if (o.name == g.name) in.fail("group '" + g.name + "' given twice");
    out.push_back(g);
  }
  if (out.empty()) in.fail("no groups");
  return out;
}

std::optional<DataTable> read_data_table(const std::string& path) {
  LineReader in(path);
  DataTable d;
  std::vector<std::string> t;
  bool more = in.next(t);  // (the header is read by then)
  const auto it = in.header().find("columns");
  if (it == in.header().end()) return std::nullopt;
  d.columns = split(it->second);
  for (; more; more = in.next(t)) {
    if (t.size() != d.columns.size())
      in.fail(std::to_string(t.size()) + " columns, the header names " + std::to_string(d.columns.size()) + " (" + it->second + ")");
    d.rows.push_back(t);
  }
  return d;
}

namespace {
// The rows of a whitespace table (data/groups.txt ...), each of at least `columns` tokens, every
// token of `numeric` a number; the tokens as written.
// A row's first token names it (a seed, a group, a reading): given twice, refused (file:line).
std::vector<std::vector<std::string>> rows_of(const std::string& path, size_t columns, const std::vector<size_t>& numeric, const char* expected) {
  LineReader in(path);
  std::vector<std::vector<std::string>> rows;
  std::map<std::string, int> first;  // name -> line
  std::vector<std::string> t;
  while (in.next(t)) {
    if (t.size() < columns) in.fail(std::string("expected '") + expected + "'");
    for (size_t k : numeric) in.to_double(t[k], expected);
    if (const auto [it, fresh] = first.emplace(t[0], in.line_number()); !fresh)
      in.fail("'" + t[0] + "' given twice (first on line " + std::to_string(it->second) + ")");
    rows.push_back(t);
  }
  if (rows.empty()) throw InputError(path + ": no rows");
  return rows;
}
}  // namespace

std::string make_definitions(const DataFiles& f) {
  std::string out = "# made by fn-report make-data from data/*.txt; do not edit\n";
  auto def = [&](const std::string& k, const std::string& v) { out += k + " := " + v + "\n"; };
  const Config cal = read_config(f.calibration);
  for (const auto& e : cal.entries) cal.number(e), def("data." + e.name, e.value);
  std::string seeds;
  for (const auto& r : rows_of(f.seeds, 1, {0}, "seed")) seeds += (seeds.empty() ? "" : " ") + r[0];
  def("data.seeds", seeds);
  std::string groups;
  read_groups(f.groups);  // in order of G, the first without a matrix, one nu_m
  for (const auto& r : rows_of(f.groups, 3, {1, 2}, "name G_Pa nu_m")) {
    groups += (groups.empty() ? "" : " ") + r[0];
    def("group_G." + r[0], r[1]), def("group_nu." + r[0], r[2]), def("label." + r[1] + "." + r[2], r[0]);
  }
  def("data.groups", groups);
  const Config sweep = read_config(f.sweep);
  for (const auto& e : sweep.entries) {
    std::set<double> values;  // a value twice would be the same runs twice
    for (const auto& w : split(e.value)) {
      double x;
      if (!parse_decimal(w, x).empty()) sweep.fail(e, e.name + ": '" + w + "' is not a number");
      if (!values.insert(x).second) sweep.fail(e, e.name + ": '" + w + "' given twice");
    }
    def("data.sweep_" + e.name, e.value);
  }
  const Config paper = read_config(f.paper);
  for (const auto& e : paper.entries) paper.number(e), def("paper." + e.name, e.value);
  // A reading's values by their columns' names (reading.NAME.E_f_Pa ...), not by position.
  std::string readings;
  const char* columns = "name E_f_Pa B fibre_radius_nm side_um G_LoAg_Pa G_HiAg_Pa";
  const std::vector<std::string> names = split(columns);
  for (const auto& r : rows_of(f.readings, names.size(), {1, 2, 3, 4, 5, 6}, columns)) {
    readings += (readings.empty() ? "" : " ") + r[0];
    for (size_t k = 1; k < names.size(); ++k) def("reading." + r[0] + "." + names[k], r[k]);
  }
  def("data.readings", readings);
  return out;
}

}  // namespace fibnet
