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

size_t DataTable::column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) {
    std::string all;
    for (const auto& c : columns) all += (all.empty() ? "" : " ") + c;
    throw InputError(source + ": no column '" + name + "' (its columns: " + all + ")");
  }
  return static_cast<size_t>(it - columns.begin());
}

double DataTable::number(size_t row, const std::string& name) const {
  const std::string& v = at(row, name);
  double x;
  if (const std::string why = parse_decimal(v, x); !why.empty()) fail(row, name + ": '" + v + "' is not a number");
  return x;
}

void DataTable::fail(size_t row, const std::string& what) const { throw InputError(source + ":" + std::to_string(lines[row]) + ": " + what); }

std::optional<DataTable> read_data_table(const std::string& path) {
  LineReader in(path);
  DataTable d;
  d.source = path;
  std::vector<std::string> t;
  bool more = in.next(t);  // (the header is read by then)
  const auto it = in.header().find("columns");
  if (it == in.header().end()) return std::nullopt;
  d.columns = split(it->second);
  for (; more; more = in.next(t)) {
    if (t.size() != d.columns.size())
      in.fail(std::to_string(t.size()) + " columns, the header names " + std::to_string(d.columns.size()) + " (" + it->second + ")");
    d.rows.push_back(t);
    d.lines.push_back(in.line_number());
  }
  return d;
}

DataTable read_data_table(const std::string& path, const std::vector<std::string>& needed) {
  std::string names;
  for (const auto& c : needed) names += (names.empty() ? "" : " ") + c;
  std::optional<DataTable> d = read_data_table(path);
  if (!d) throw InputError(path + ": no '# columns = ...' line in its header (a data table: its columns by name, at least " + names + ")");
  for (const auto& c : needed) d->column(c);
  if (d->rows.empty()) throw InputError(path + ": no rows");
  std::map<std::string, size_t> first;  // the naming column's value -> row
  for (size_t r = 0; r < d->rows.size(); ++r)
    if (const auto [it, fresh] = first.emplace(d->at(r, needed.front()), r); !fresh)
      d->fail(r, "'" + it->first + "' given twice (first on line " + std::to_string(d->lines[it->second]) + ")");
  return *d;
}

namespace {
DataTable groups_table(const std::string& path) { return read_data_table(path, {"label", "G_Pa", "nu_m"}); }
// The groups of a groups table, checked in order (read_groups).
std::vector<Group> groups_of(const DataTable& d) {
  std::vector<Group> out;
  for (size_t r = 0; r < d.rows.size(); ++r) {
    const Group g{d.at(r, "label"), d.number(r, "G_Pa"), d.number(r, "nu_m")};
    // The pipeline takes the first group as the one without a matrix, the last as the stiffest,
    // and one nu_m for all (the paper's 0.1): a file that says otherwise is refused, not misread.
    if (out.empty() && g.G != 0) d.fail(r, "the first group must be the one without a matrix (G_Pa 0), got " + d.at(r, "G_Pa"));
    if (!out.empty() && !(g.G > out.back().G))
      d.fail(r, "the groups must be in increasing G_Pa, got " + d.at(r, "G_Pa") + " after " + shortest(out.back().G));
    if (!out.empty() && g.nu != out.back().nu) d.fail(r, "every group has the same nu_m (" + shortest(out.back().nu) + "), got " + d.at(r, "nu_m"));
    out.push_back(g);
  }
  return out;
}
}  // namespace

std::vector<Group> read_groups(const std::string& path) { return groups_of(groups_table(path)); }

std::string make_definitions(const DataFiles& f) {
  std::string out = "# made by fn-report make-data from data/*.txt; do not edit\n";
  auto def = [&](const std::string& k, const std::string& v) { out += k + " := " + v + "\n"; };
  const Config cal = read_config(f.calibration);
  for (const auto& e : cal.entries) cal.number(e), def("data." + e.name, e.value);
  // (each value as its file writes it: the runs' names are made of them)
  std::string seeds;
  const DataTable sd = read_data_table(f.seeds, {"seed"});
  for (size_t r = 0; r < sd.rows.size(); ++r) sd.number(r, "seed"), seeds += (seeds.empty() ? "" : " ") + sd.at(r, "seed");
  def("data.seeds", seeds);
  std::string groups;
  const DataTable gd = groups_table(f.groups);
  groups_of(gd);  // in order of G, the first without a matrix, one nu_m
  for (size_t r = 0; r < gd.rows.size(); ++r) {
    const std::string &name = gd.at(r, "label"), &G = gd.at(r, "G_Pa"), &nu = gd.at(r, "nu_m");
    groups += (groups.empty() ? "" : " ") + name;
    def("group_G." + name, G), def("group_nu." + name, nu), def("label." + G + "." + nu, name);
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
  // A reading's values by their columns' names (reading.NAME.E_f_Pa ...).
  std::string readings;
  const std::vector<std::string> names = reading_columns();
  const DataTable rd = read_data_table(f.readings, names);
  for (size_t r = 0; r < rd.rows.size(); ++r) {
    const std::string& name = rd.at(r, names.front());
    readings += (readings.empty() ? "" : " ") + name;
    for (size_t k = 1; k < names.size(); ++k) rd.number(r, names[k]), def("reading." + name + "." + names[k], rd.at(r, names[k]));
  }
  def("data.readings", readings);
  return out;
}

}  // namespace fibnet
