#include "values.hpp"

#include <algorithm>
#include <cmath>

#include "error.hpp"

namespace fibnet {


// ---- values ------------------------------------------------------------------------------------
double Values::get(const std::string& name) const {
  auto it = v.find(name);
  if (it == v.end()) throw InputError(source + ": no value '" + name + "'");
  return it->second;
}


namespace {
Values parse_values(LineReader& in) {
  Values out;
  out.source = in.path();
  std::vector<std::string> t;
  while (in.next(t)) {
    if (t.size() < 2 || (t.size() > 2 && t[2][0] != '#')) in.fail("expected 'name value', optionally followed by a '#' comment");
    if (out.v.count(t[0])) in.fail("'" + t[0] + "' given twice");
    out.v[t[0]] = in.to_double(t[1], t[0].c_str());
  }
  return out;
}
}  // namespace


Values read_values(const std::string& path) {
  LineReader in(path);
  return parse_values(in);
}

Values parse_values(const std::string& name, const std::string& text) {
  LineReader in(name, text);
  return parse_values(in);
}


std::vector<Group> read_groups(const std::string& path) {
  LineReader in(path);
  std::vector<Group> out;
  std::vector<std::string> t;
  while (in.next(t)) {
    if (t.size() < 3) in.fail("expected 'name G_Pa nu_m ...'");
    out.push_back({t[0], in.to_double(t[1], "G_Pa"), in.to_double(t[2], "nu_m")});
  }
  return out;
}

}  // namespace fibnet
